//! The built-in gallery: one panel per light model and one per BRDF, on a sphere over a floor.

use crate::scene::{from_json, Scene};
use serde_json::{json, Value};

/// The panels of the gallery, in order: their labels and scenes.
pub fn panels() -> Vec<(&'static str, Scene)> {
    let lambert = json!({ "md": [0.8, 0.8, 0.8] });
    let sun = json!({ "type": "directional", "d": [-0.4, 1.0, 0.6], "l": [1.0, 1.0, 1.0] });
    let bulb = |beta: u8| json!({ "type": "point", "p": [1.2, 1.6, 1.8], "l": [1.0, 0.95, 0.85], "beta": beta, "g": 2.0 });
    let spot = json!({ "type": "spot", "p": [0.0, 3.5, 1.0], "target": [0.0, 0.0, 0.0],
        "l": [1.6, 1.5, 1.3], "c_in": 0.96, "c_out": 0.9, "beta": 0 });
    let directional_spot = json!({ "type": "directional_spot", "p": [0.0, 3.5, 1.0],
        "target": [0.0, 0.0, 0.0], "l": [1.6, 1.5, 1.3], "c_in": 0.96, "c_out": 0.9 });
    let cosine = json!({ "type": "cosine", "p": [0.0, 2.5, 1.5], "target": [0.0, 0.0, 0.0],
        "l": [1.3, 1.3, 1.3] });
    let phong =
        json!({ "md": [0.5, 0.5, 0.5], "specular": "phong", "ms": [0.8, 0.8, 0.8], "gamma": 32 });
    let blinn =
        json!({ "md": [0.5, 0.5, 0.5], "specular": "blinn", "ms": [0.8, 0.8, 0.8], "gamma": 64 });
    let brdf_lights =
        json!([bulb(0), { "type": "directional", "d": [-1.0, 0.6, 0.3], "l": [0.3, 0.3, 0.4] }]);
    let specs: Vec<(&'static str, Value, Value)> = vec![
        ("directional", json!([sun]), lambert.clone()),
        ("point, beta = 0", json!([bulb(0)]), lambert.clone()),
        ("point, beta = 1", json!([bulb(1)]), lambert.clone()),
        ("point, beta = 2", json!([bulb(2)]), lambert.clone()),
        ("spot (point)", json!([spot]), lambert.clone()),
        (
            "spot (directional)",
            json!([directional_spot]),
            lambert.clone(),
        ),
        ("cosine light", json!([cosine]), lambert.clone()),
        ("Lambert", brdf_lights.clone(), lambert),
        ("Phong, gamma = 32", brdf_lights.clone(), phong),
        ("Blinn, gamma = 64", brdf_lights, blinn),
    ];
    specs
        .into_iter()
        .map(|(label, lights, material)| {
            let scene = json!({
                "La": [0.0, 0.0, 0.0],
                "lights": lights,
                "material": material,
                "camera": { "position": [0.0, 2.0, 5.0], "target": [0.0, 0.5, 0.0], "fov_y_degrees": 40.0 },
                "surfaces": [
                    { "type": "plane", "point": [0.0, 0.0, 0.0], "normal": [0.0, 1.0, 0.0] },
                    { "type": "sphere", "center": [0.0, 0.7, 0.0], "radius": 0.7 }
                ]
            });
            let scene = from_json(&scene.to_string()).expect("the gallery's scenes are valid");
            (label, scene)
        })
        .collect()
}
