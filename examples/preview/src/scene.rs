//! The scene file: JSON with the parameter names of CONVENTIONS.md, read with serde.
//!
//! Unknown fields are refused; every error carries the JSON path of the value at fault.

use lightcore::{Error as CoreError, Fx, Parameter, Scalar};
use lightcore_host_tests::params::{HemisphereParams, LightParams, MaterialParams, SpecularParams};
use lightcore_host_tests::scene_json;
use serde::Deserialize;
use std::fmt;

/// The largest number of lights a scene may have (the capacity of the light sets built).
pub const MAX_LIGHTS: usize = 16;

/// The largest number of surfaces a scene may have: every pixel is traced against each.
pub const MAX_SURFACES: usize = 1024;

/// A scene as written in the file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// `La`, the ambient light colour.
    #[serde(rename = "La", default)]
    pub ambient_light: [f32; 3],
    /// A hemisphere ambient light, in place of `La`.
    #[serde(default)]
    pub hemisphere: Option<HemisphereFile>,
    /// The lights, each `{"type": "spot", ...}` with the fields of its model
    /// (`lightcore-params`' serde form, read through [`parse_scene`]).
    pub lights: Vec<LightParams>,
    /// The material of every surface that names none of its own.
    pub material: MaterialFile,
    /// The pinhole camera.
    pub camera: Camera,
    /// The analytic surfaces.
    pub surfaces: Vec<Surface>,
}

/// A hemisphere ambient light: `ground · (1 − k) + sky · k`, `k = clamp(0.5 (n . up) + 0.5)`.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HemisphereFile {
    /// The colour from above.
    pub sky: [f32; 3],
    /// The colour from below.
    pub ground: [f32; 3],
    /// Toward the sky (default: +y).
    #[serde(default = "y_up")]
    pub up: [f32; 3],
}

fn y_up() -> [f32; 3] {
    [0.0, 1.0, 0.0]
}

/// The specular BRDF of a material.
#[derive(Clone, Copy, Debug, Default, Deserialize, PartialEq, Eq)]
#[serde(rename_all = "snake_case")]
pub enum SpecularModel {
    /// None.
    #[default]
    None,
    /// Phong.
    Phong,
    /// Blinn.
    Blinn,
}

/// A material as written in the file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialFile {
    /// Lambert diffuse colour; absent: no diffuse part.
    pub md: Option<[f32; 3]>,
    /// The specular BRDF.
    #[serde(default)]
    pub specular: SpecularModel,
    /// Specular colour.
    #[serde(default)]
    pub ms: [f32; 3],
    /// Specular exponent.
    #[serde(default = "default_gamma")]
    pub gamma: u16,
    /// Emitted colour.
    #[serde(rename = "Le", default)]
    pub emission: [f32; 3],
    /// Ambient colour.
    #[serde(default)]
    pub ma: [f32; 3],
}

fn default_gamma() -> u16 {
    32
}

/// A pinhole camera.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Camera {
    /// The eye.
    pub position: [f32; 3],
    /// The point looked at.
    pub target: [f32; 3],
    /// Vertical field of view in degrees.
    #[serde(default = "default_fov")]
    pub fov_y_degrees: f32,
}

fn default_fov() -> f32 {
    40.0
}

/// An analytic surface, tagged by its `type` as a light is.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "snake_case", deny_unknown_fields)]
pub enum Surface {
    /// The plane through `point` with normal `normal`.
    Plane {
        /// A point on the plane.
        point: [f32; 3],
        /// Its normal (any length).
        normal: [f32; 3],
        /// Its own material.
        material: Option<MaterialFile>,
    },
    /// A sphere.
    Sphere {
        /// Centre.
        center: [f32; 3],
        /// Radius, > 0.
        radius: f32,
        /// Its own material.
        material: Option<MaterialFile>,
    },
}

impl Surface {
    /// The surface's own material, if it names one.
    pub fn material(&self) -> Option<&MaterialFile> {
        match self {
            Surface::Plane { material, .. } | Surface::Sphere { material, .. } => material.as_ref(),
        }
    }
}

/// A scene file that was refused: where, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneError {
    /// The JSON path of the value at fault (`lights[2].c_in`), or empty for the whole file.
    pub path: String,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.path.is_empty() {
            write!(f, "{}", self.message)
        } else {
            write!(f, "{}: {}", self.path, self.message)
        }
    }
}

fn refused(path: impl Into<String>, message: impl Into<String>) -> SceneError {
    SceneError {
        path: cut(path.into()),
        message: cut(message.into()),
    }
}

/// The longest path or message echoed, in bytes: a 10 MB field name in a file is not printed
/// whole.
const ECHOED: usize = 200;

fn cut(mut text: String) -> String {
    if text.len() > ECHOED {
        let total = text.len();
        let mut end = ECHOED;
        while !text.is_char_boundary(end) {
            end -= 1;
        }
        text.truncate(end);
        text.push_str(&format!("… ({total} bytes in all)"));
    }
    text
}

/// Reads a scene file: as [`parse`], with each light and surface, written
/// `{"type": "spot", ...}`, read as `{"spot": {...}}` and a light's `target` as its `aim`
/// (`lightcore_host_tests::scene_json`). serde reads an internally tagged object into a
/// buffer first and loses the JSON path inside it; so an error in a light's field is
/// reported as `lights[0].p`, not `lights[0]` at the object's end.
pub fn parse_scene(text: &str) -> Result<SceneFile, SceneError> {
    use serde_json::Value;
    let mut value: Value = parse(text)?;
    let mut targeted = Vec::new();
    for key in ["lights", "surfaces"] {
        let items = value.get_mut(key).and_then(Value::as_array_mut);
        for (i, item) in items.into_iter().flatten().enumerate() {
            let moved = if key == "lights" {
                scene_json::light_outside(item).map(|had| targeted.push(had))
            } else {
                scene_json::tag_outside(item)
            };
            moved.map_err(|e| {
                let path = match e.key {
                    "" => format!("{key}[{i}]"),
                    k => format!("{key}[{i}].{k}"),
                };
                refused(path, e.message)
            })?;
        }
    }
    serde_path_to_error::deserialize(value).map_err(|e| {
        use serde_path_to_error::Segment;
        let mut segments = e.path().iter();
        let had_target = match (segments.next(), segments.next()) {
            (Some(Segment::Map { key }), Some(Segment::Seq { index })) if key == "lights" => {
                targeted.get(*index) == Some(&true)
            }
            _ => false,
        };
        let message = scene_json::as_written(&e.inner().to_string(), had_target);
        let mut path = json_path(e.path());
        if had_target && message.starts_with("unknown field `target`") {
            // The `aim` that `light_outside` put in the `target`'s place.
            if let Some(light) = path.strip_suffix(".aim") {
                path = format!("{light}.target");
            }
        }
        if message.starts_with("unknown variant") {
            path.push_str(".type");
        }
        refused(path, message)
    })
}

/// A JSON path as the file has it: `lights[0].p`. An enum's variant is left out: it is the
/// model's name, the `type` tag, not a level of the file.
fn json_path(path: &serde_path_to_error::Path) -> String {
    use serde_path_to_error::Segment;
    let mut out = String::new();
    for segment in path.iter() {
        match segment {
            Segment::Seq { index } => out.push_str(&format!("[{index}]")),
            Segment::Map { key } if out.is_empty() => out.push_str(key),
            Segment::Map { key } => out.push_str(&format!(".{key}")),
            Segment::Enum { .. } => {}
            Segment::Unknown => out.push_str(".?"),
        }
    }
    out
}

/// Parses JSON text into `T`, with the JSON path in the error.
pub fn parse<T: for<'de> Deserialize<'de>>(text: &str) -> Result<T, SceneError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let value = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = json_path(e.path());
        let inner = e.into_inner();
        // serde_json's message ends with "at line L column C": keep it, it helps.
        refused(path, inner.to_string())
    })?;
    // One document: a second one, or anything but white space after it, is refused.
    de.end().map_err(|e| refused("", e.to_string()))?;
    Ok(value)
}

/// The JSON field that holds a lightcore parameter.
fn field(p: Parameter) -> &'static str {
    match p {
        Parameter::Direction => "d",
        Parameter::Position => "p",
        Parameter::Target => "target",
        Parameter::Aim => "aim",
        Parameter::LightColor => "l",
        Parameter::TargetDistance => "g",
        Parameter::Beta => "beta",
        Parameter::InnerCosine => "c_in",
        Parameter::OuterCosine => "c_out",
        Parameter::InnerAngle => "inner_angle",
        Parameter::OuterAngle => "outer_angle",
        Parameter::DiffuseColor => "md",
        Parameter::SpecularColor => "ms",
        Parameter::Exponent => "gamma",
        Parameter::Emission => "Le",
        Parameter::AmbientColor => "ma",
        Parameter::AmbientLight => "La",
        Parameter::Range => "r",
        Parameter::SkyColor => "sky",
        Parameter::GroundColor => "ground",
        Parameter::Up => "up",
        Parameter::Radius => "radius",
        Parameter::Facing => "facing",
        Parameter::EdgeU => "u",
        Parameter::EdgeV => "v",
        _ => "",
    }
}

fn core_error(base: &str, e: CoreError) -> SceneError {
    let name = field(e.parameter);
    let path = if name.is_empty() || base.is_empty() {
        format!("{base}{name}")
    } else {
        format!("{base}.{name}")
    };
    refused(path, e.reason.describe())
}

/// A scene, checked: the parameters of every light and material, ready for any backend.
#[derive(Clone, Debug)]
pub struct Scene {
    /// `La`.
    pub ambient_light: [f32; 3],
    /// The hemisphere ambient light that replaces `La`, if any.
    pub hemisphere: Option<HemisphereParams>,
    /// The lights.
    pub lights: Vec<LightParams>,
    /// The scene's material (used by `shade`, and by surfaces that name none).
    pub material: MaterialParams,
    /// The surfaces with their materials.
    pub surfaces: Vec<(Surface, MaterialParams)>,
    /// The camera.
    pub camera: Camera,
}

/// What a non-finite number in the file is refused with (JSON numbers beyond f32, such as
/// 1e39, are read as infinity).
const NOT_FINITE: &str = "must be finite (got NaN or infinity, or a number beyond f32)";

fn material_params(m: &MaterialFile) -> MaterialParams {
    MaterialParams {
        diffuse: m.md,
        specular: match m.specular {
            SpecularModel::None => SpecularParams::None,
            SpecularModel::Phong => SpecularParams::Phong {
                ms: m.ms,
                gamma: m.gamma,
            },
            SpecularModel::Blinn => SpecularParams::Blinn {
                ms: m.ms,
                gamma: m.gamma,
            },
        },
        emission: m.emission,
        ambient: m.ma,
    }
}

/// Checks a parsed scene: every value lightcore would refuse, in either backend, is refused
/// here with its JSON path.
pub fn check(file: SceneFile) -> Result<Scene, SceneError> {
    if file.surfaces.len() > MAX_SURFACES {
        return Err(refused(
            "surfaces",
            format!(
                "at most {MAX_SURFACES} surfaces, got {}",
                file.surfaces.len()
            ),
        ));
    }
    if file.lights.len() > MAX_LIGHTS {
        return Err(refused(
            "lights",
            format!("at most {MAX_LIGHTS} lights, got {}", file.lights.len()),
        ));
    }
    // Validate through lightcore itself, in both backends: fixed point has the smaller domain.
    fn validate<S: Scalar>(
        file: &SceneFile,
        lights: &[LightParams],
        materials: &[(String, MaterialParams)],
    ) -> Result<(), SceneError> {
        let mut set = lightcore::LightSet::<S, MAX_LIGHTS>::new();
        set.set_ambient(file.ambient_light)
            .map_err(|e| core_error("", e))?;
        if let Some(h) = &file.hemisphere {
            set.set_hemisphere_ambient(h.sky, h.ground, h.up)
                .map_err(|e| core_error("hemisphere", e))?;
        }
        for (i, l) in lights.iter().enumerate() {
            let light = l
                .build::<S>()
                .map_err(|e| core_error(&format!("lights[{i}]"), e))?;
            let _ = set.push(light);
        }
        for (path, m) in materials {
            m.build::<S>().map_err(|e| core_error(path, e))?;
        }
        Ok(())
    }
    let lights = file.lights.clone();
    let mut materials = vec![("material".to_string(), material_params(&file.material))];
    let mut files = vec![("material".to_string(), &file.material)];
    for (i, s) in file.surfaces.iter().enumerate() {
        if let Some(m) = s.material() {
            materials.push((format!("surfaces[{i}].material"), material_params(m)));
            files.push((format!("surfaces[{i}].material"), m));
        }
        let finite = |v: &[f32; 3]| v.iter().all(|c| c.is_finite());
        let bad = match s {
            Surface::Plane { point, .. } if !finite(point) => Some(("point", NOT_FINITE)),
            Surface::Sphere { center, .. } if !finite(center) => Some(("center", NOT_FINITE)),
            Surface::Plane { normal, .. } => (!finite(normal) || normal == &[0.0; 3])
                .then_some(("normal", "must be finite and non-zero")),
            Surface::Sphere { radius, .. } => (!(radius.is_finite() && *radius > 0.0))
                .then_some(("radius", "must be greater than zero")),
        };
        if let Some((name, why)) = bad {
            return Err(refused(format!("surfaces[{i}].{name}"), why));
        }
    }
    let c = &file.camera;
    if c.position == c.target {
        return Err(refused("camera.target", "must differ from camera.position"));
    }
    if !(c.fov_y_degrees > 0.0 && c.fov_y_degrees < 180.0) {
        return Err(refused("camera.fov_y_degrees", "must lie in (0, 180)"));
    }
    // `ms` and `gamma` without a specular BRDF are not used, but a wrong value there is as
    // wrong as anywhere: checked as they would be with one.
    for (path, m) in files {
        if matches!(m.specular, SpecularModel::None) {
            let unused = MaterialParams {
                diffuse: None,
                specular: SpecularParams::Phong {
                    ms: m.ms,
                    gamma: m.gamma,
                },
                emission: [0.0; 3],
                ambient: [0.0; 3],
            };
            materials.push((path, unused));
        }
    }
    validate::<f32>(&file, &lights, &materials)?;
    validate::<Fx>(&file, &lights, &materials)?;
    materials.truncate(
        1 + file
            .surfaces
            .iter()
            .filter(|s| s.material().is_some())
            .count(),
    );
    let default_material = materials[0].1;
    let surfaces = file
        .surfaces
        .iter()
        .map(|s| {
            (
                s.clone(),
                s.material().map_or(default_material, material_params),
            )
        })
        .collect();
    Ok(Scene {
        ambient_light: file.ambient_light,
        hemisphere: file.hemisphere.map(|h| HemisphereParams {
            sky: h.sky,
            ground: h.ground,
            up: h.up,
        }),
        lights,
        material: default_material,
        surfaces,
        camera: file.camera,
    })
}

/// Reads and checks a scene from JSON text.
pub fn from_json(text: &str) -> Result<Scene, SceneError> {
    check(parse_scene(text)?)
}

/// Reads a `--points` file, a JSON array of points, calling `f` on each as it is read: the
/// file is never held whole. Errors carry the JSON path (`[3].wr`), as [`parse`]'s do.
pub fn for_each_point(
    reader: impl std::io::Read,
    f: impl FnMut(ShadePoint),
) -> Result<(), SceneError> {
    use serde::de::{Deserializer, SeqAccess, Visitor};
    struct Points<F>(F);
    impl<'de, F: FnMut(ShadePoint)> Visitor<'de> for Points<F> {
        type Value = ();
        fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
            f.write_str("an array of points")
        }
        fn visit_seq<A: SeqAccess<'de>>(mut self, mut seq: A) -> Result<(), A::Error> {
            while let Some(p) = seq.next_element::<ShadePoint>()? {
                (self.0)(p);
            }
            Ok(())
        }
    }
    let mut de = serde_json::Deserializer::from_reader(reader);
    let mut track = serde_path_to_error::Track::new();
    let tracked = serde_path_to_error::Deserializer::new(&mut de, &mut track);
    tracked
        .deserialize_seq(Points(f))
        .map_err(|e| refused(json_path(&track.path()), e.to_string()))?;
    de.end().map_err(|e| refused("", e.to_string()))
}

/// One point of a `--points` file.
#[derive(Clone, Copy, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShadePoint {
    /// The position `x`.
    pub x: [f32; 3],
    /// The unit normal `n`.
    pub n: [f32; 3],
    /// The unit direction toward the viewer `wr`.
    pub wr: [f32; 3],
}
