//! The built-in gallery: one panel per light model and one per BRDF, on a sphere over a floor,
//! one each for a range window and a hemisphere ambient light, and one per area light.

use crate::scene::{Scene, from_json};
use serde_json::{Value, json};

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
    // A bright bulb low over the floor whose range ends before the back of the floor.
    let ranged =
        json!({ "type": "point", "p": [1.0, 0.9, 1.2], "l": [1.2, 1.1, 1.0], "beta": 0, "r": 2.5 });
    // Sky above, warm ground below, and a dim sun so the form still shows.
    let sky =
        json!({ "sky": [0.35, 0.5, 0.85], "ground": [0.35, 0.22, 0.1], "up": [0.0, 1.0, 0.0] });
    let dim_sun = json!({ "type": "directional", "d": [-0.4, 1.0, 0.6], "l": [0.25, 0.25, 0.22] });
    let ambient_lambert = json!({ "md": [0.8, 0.8, 0.8], "ma": [0.9, 0.9, 0.9] });
    // The area lights over a glossy sphere: the highlight takes the light's shape.
    let glossy =
        json!({ "md": [0.6, 0.6, 0.6], "specular": "blinn", "ms": [0.5, 0.5, 0.5], "gamma": 200 });
    let sphere_light = json!({ "type": "sphere", "p": [1.2, 1.6, 1.8], "radius": 0.5, "l": [1.0, 0.95, 0.85], "g": 2.0 });
    let disk_light = json!({ "type": "disk", "p": [0.0, 2.1, 1.3], "facing": [0.0, -1.0, -0.4],
        "radius": 0.7, "l": [0.9, 0.95, 1.1], "g": 2.0 });
    let quad_light = json!({ "type": "quad", "p": [0.0, 2.3, 0.9], "u": [1.8, 0.0, 0.0],
        "v": [0.0, 0.0, 0.7], "l": [1.1, 1.0, 0.9], "g": 2.0 });
    let none = Value::Null;
    let specs: Vec<(&'static str, Value, Value, Value)> = vec![
        ("directional", json!([sun]), lambert.clone(), none.clone()),
        (
            "point, beta = 0",
            json!([bulb(0)]),
            lambert.clone(),
            none.clone(),
        ),
        (
            "point, beta = 1",
            json!([bulb(1)]),
            lambert.clone(),
            none.clone(),
        ),
        (
            "point, beta = 2",
            json!([bulb(2)]),
            lambert.clone(),
            none.clone(),
        ),
        ("spot (point)", json!([spot]), lambert.clone(), none.clone()),
        (
            "spot (directional)",
            json!([directional_spot]),
            lambert.clone(),
            none.clone(),
        ),
        (
            "cosine light",
            json!([cosine]),
            lambert.clone(),
            none.clone(),
        ),
        (
            "point, range r = 2.5",
            json!([ranged]),
            lambert.clone(),
            none.clone(),
        ),
        ("hemisphere ambient", json!([dim_sun]), ambient_lambert, sky),
        (
            "sphere light, R = 0.5",
            json!([sphere_light]),
            glossy.clone(),
            none.clone(),
        ),
        (
            "disk light, R = 0.7",
            json!([disk_light]),
            glossy.clone(),
            none.clone(),
        ),
        (
            "quad light, 1.8 x 0.7",
            json!([quad_light]),
            glossy,
            none.clone(),
        ),
        ("Lambert", brdf_lights.clone(), lambert, none.clone()),
        (
            "Phong, gamma = 32",
            brdf_lights.clone(),
            phong,
            none.clone(),
        ),
        ("Blinn, gamma = 64", brdf_lights, blinn, none),
    ];
    specs
        .into_iter()
        .map(|(label, lights, material, hemisphere)| {
            let scene = json!({
                "La": [0.0, 0.0, 0.0],
                "hemisphere": hemisphere,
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
