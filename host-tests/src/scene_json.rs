//! A light as a scene file writes it, `{"type": "spot", "p": ..., "target": ...}`, and as
//! [`LightParams`](crate::params::LightParams)' serde reads it, `{"spot": {"p": ..., "aim":
//! ...}}`: the preview's scene files and the golden fixture go through these functions, so
//! the one description of each light model's fields is the params crate's.
//!
//! Externally tagged for serde, because serde reads an internally tagged object into a
//! buffer first and loses the JSON path of an error inside it (`lights[0]` at the object's
//! end, not `lights[0].p`).

use serde_json::{Map, Value};

/// Why an object could not be moved to serde's form: the key at fault (empty for the object
/// itself) and what is wrong.
#[derive(Clone, Debug, PartialEq)]
pub struct Refused {
    /// The key at fault below the object (`type`, `target`), or empty for the object.
    pub key: &'static str,
    /// What is wrong.
    pub message: String,
}

fn refused(key: &'static str, message: impl Into<String>) -> Refused {
    Refused {
        key,
        message: message.into(),
    }
}

/// `{"type": "sphere", ...}` as `{"sphere": {...}}`: the file's form of a tagged object
/// (a light, a surface) as serde's externally tagged enums read it. A value that is not an
/// object is left as it is (serde names its type).
pub fn tag_outside(item: &mut Value) -> Result<(), Refused> {
    let Some(object) = item.as_object_mut() else {
        return Ok(());
    };
    let tag = match object.remove("type") {
        Some(Value::String(tag)) => tag,
        Some(other) => {
            return Err(refused(
                "type",
                format!("invalid type: {other}, expected a string"),
            ));
        }
        None => return Err(refused("", "missing field `type`")),
    };
    let fields = std::mem::take(object);
    object.insert(tag, Value::Object(fields));
    Ok(())
}

/// A light from its file form: [`tag_outside`], with a `target` (an aimed light's point
/// `t`) made the `aim` `t − p` the params crate holds, whatever the model (one without an
/// `aim` is then refused by serde, which [`as_written`] says as the file has it).
/// Whether there was a `target`.
pub fn light_outside(item: &mut Value) -> Result<bool, Refused> {
    let mut had_target = false;
    if let Some(object) = item.as_object_mut()
        && let Some(target) = object.remove("target")
    {
        if object.contains_key("aim") {
            return Err(refused("", "give `aim` or `target`, not both"));
        }
        let aim = aim_toward(object.get("p"), &target)?;
        object.insert("aim".into(), aim);
        had_target = true;
    }
    tag_outside(item)?;
    Ok(had_target)
}

/// `t − p` for the target `t` of a light at `p`, each three finite `f32`s.
fn aim_toward(p: Option<&Value>, target: &Value) -> Result<Value, Refused> {
    const NOT_FINITE: &str = "must be finite (got NaN or infinity, or a number beyond f32)";
    let t: [f32; 3] =
        serde_json::from_value(target.clone()).map_err(|e| refused("target", e.to_string()))?;
    let Some(p) = p else {
        return Err(refused(
            "",
            "missing field `p` (a `target` is aimed at from `p`)",
        ));
    };
    let p: [f32; 3] = serde_json::from_value(p.clone()).map_err(|e| refused("p", e.to_string()))?;
    if !t.iter().all(|c| c.is_finite()) {
        return Err(refused("target", NOT_FINITE));
    }
    if !p.iter().all(|c| c.is_finite()) {
        return Err(refused("p", NOT_FINITE));
    }
    if t == p {
        return Err(refused(
            "target",
            "must differ from the light's position `p`",
        ));
    }
    let aim = [t[0] - p[0], t[1] - p[1], t[2] - p[2]];
    if !aim.iter().all(|c| c.is_finite()) {
        return Err(refused(
            "target",
            "too far from `p`: `target − p` is beyond f32",
        ));
    }
    Ok(serde_json::json!(aim))
}

/// [`tag_outside`] undone: `{"spot": {...}}` as `{"type":
/// "spot", ...}`. Anything else is left as it is.
pub fn tag_inside(item: Value) -> Value {
    let Value::Object(outer) = &item else {
        return item;
    };
    match outer.iter().next() {
        Some((tag, Value::Object(fields))) if outer.len() == 1 => {
            let mut object = Map::new();
            object.insert("type".into(), Value::String(tag.clone()));
            object.extend(fields.clone());
            Value::Object(object)
        }
        _ => item,
    }
}

/// serde's message about a light, said as the file has it: a light that needs an `aim` may
/// give a `target` instead (named in "missing field" and in the fields expected), and for
/// one whose file gave a `target` ([`light_outside`] made it an `aim`), "unknown field
/// `aim`" is about that `target`.
pub fn as_written(message: &str, had_target: bool) -> String {
    if message.starts_with("missing field `aim`") {
        return "give `aim` or `target`".to_string();
    }
    let message = match message.strip_prefix("unknown field `aim`") {
        Some(rest) if had_target => format!("unknown field `target`{rest}"),
        _ => message.to_string(),
    };
    message.replace("`aim`,", "`aim` (or `target`),")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::LightParams;
    use serde_json::json;

    #[test]
    fn a_file_light_reads_as_the_params_and_writes_back_the_same() {
        let mut file = json!({"type": "point", "p": [0.0, 3.0, 0.0], "l": [1.0, 1.0, 1.0], "beta": 2, "g": 2.0});
        let written = file.clone();
        assert!(!light_outside(&mut file).unwrap());
        let light: LightParams = serde_json::from_value(file).unwrap();
        assert_eq!(
            light,
            LightParams::Point {
                position: [0.0, 3.0, 0.0],
                color: [1.0; 3],
                beta: 2,
                g: 2.0,
                range: None
            }
        );
        assert_eq!(tag_inside(serde_json::to_value(light).unwrap()), written);
    }

    #[test]
    fn a_target_becomes_the_aim_from_p_and_its_faults_are_named() {
        let mut file = json!({"type": "cosine", "p": [0.0, 3.0, 0.0], "target": [1.0, 0.0, 0.0], "l": [1.0, 1.0, 1.0]});
        assert!(light_outside(&mut file).unwrap());
        let light: LightParams = serde_json::from_value(file).unwrap();
        let LightParams::Cosine { aim, .. } = light else {
            panic!("{light:?}");
        };
        assert_eq!(aim, [1.0, -3.0, 0.0]);
        let fault = |v: Value| light_outside(&mut v.clone()).unwrap_err();
        let both =
            fault(json!({"type": "spot", "p": [0, 0, 0], "aim": [1, 0, 0], "target": [1, 0, 0]}));
        assert_eq!(
            (both.key, both.message.as_str()),
            ("", "give `aim` or `target`, not both")
        );
        let same = fault(json!({"type": "spot", "p": [0, 1, 0], "target": [0, 1, 0]}));
        assert_eq!(same.key, "target");
        assert_eq!(
            fault(json!({"type": "spot", "p": [0, 1, 0], "target": [1e39, 0, 0]})).key,
            "target"
        );
        assert_eq!(
            fault(json!({"type": "spot", "p": "x", "target": [0, 0, 0]})).key,
            "p"
        );
        assert_eq!(fault(json!({"type": "spot", "target": [0, 0, 0]})).key, "");
        assert_eq!(fault(json!({"type": 3})).key, "type");
        assert_eq!(
            fault(json!({"p": [0, 0, 0]})).message,
            "missing field `type`"
        );
    }

    /// The `scene` fuzz target's dictionary (host-tests/fuzz/scene.dict) holds every light
    /// model's name and field as scene files write them, read off the golden fixture's
    /// lights (every model is among them): a model or field added to the params crate is
    /// added there too, or this fails naming it.
    #[test]
    fn the_fuzz_dictionary_names_every_light_model_and_field() {
        let dict = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/fuzz/scene.dict"))
            .expect("host-tests/fuzz/scene.dict");
        let fixture = std::fs::read_to_string(crate::golden::fixture_path()).expect("the fixture");
        let cases = crate::golden::from_json(&fixture).expect("the fixture parses");
        let mut names = std::collections::BTreeSet::new();
        for light in cases.iter().flat_map(|c| c.case.lights.iter()) {
            let Value::Object(file) = tag_inside(serde_json::to_value(light).unwrap()) else {
                panic!("{light:?} is not an object");
            };
            for (key, value) in &file {
                names.insert(key.clone());
                if key == "type" {
                    names.insert(value.as_str().unwrap_or_default().to_string());
                }
            }
        }
        assert!(names.len() > 20, "{names:?}");
        let missing: Vec<_> = names
            .iter()
            .filter(|name| !dict.contains(&format!("\"\\\"{name}\\\"\"")))
            .collect();
        assert!(missing.is_empty(), "scene.dict lacks {missing:?}");
    }

    #[test]
    fn serdes_messages_about_an_aim_are_said_as_the_file_has_it() {
        assert_eq!(
            as_written("missing field `aim`", false),
            "give `aim` or `target`"
        );
        assert_eq!(
            as_written("unknown field `aim`, expected one of `p`, `l`", true),
            "unknown field `target`, expected one of `p`, `l`"
        );
        assert_eq!(
            as_written("unknown field `x`, expected one of `p`, `aim`, `l`", false),
            "unknown field `x`, expected one of `p`, `aim` (or `target`), `l`"
        );
    }
}
