//! The golden cases: one fixture of expected fixed-point bits that every target must
//! reproduce exactly (`fixtures/golden.json`).
//!
//! The cases are 96 scenes drawn deterministically from the [`domain`](crate::domain), five
//! edge cases (a point at a light, zero and NaN normals, coordinates beyond fixed point's
//! range, an infinite view), and seven of range windows and hemisphere ambient lights (one beyond
//! fixed point's range once times `ma`). Each holds its inputs, the Q12.20 bits that
//! [`LightSet::shade`](lightcore::LightSet::shade) gives on x86_64, its f32 result there
//! (for information: f32 promises its bound, not its bits), and the f64 reference with the
//! f32 bound. Who reads it:
//! - `tests/determinism.rs`: the file is what [`generate`] writes, and x86_64 gives its bits;
//! - the firmware's build script (thumbv6m, thumbv7em, riscv32 under QEMU);
//! - the wasm module's Node test (wasm32), through the `wasm-fixture` bin.
//!
//! Regenerate after a change to the domain or to lightcore's fixed-point results:
//! `cargo run -p lightcore-host-tests --bin golden-fixture`. Every `f32` is written as its
//! bits (`"0x3f800000"`), every `f64` too, so NaN and infinity survive and nothing is rounded
//! on the way.

use crate::domain::{ShadeCase, shade_case};
use crate::measure::{allowance, shade_both};
use crate::params::{HemisphereParams, LightParams, MaterialParams, SpecularParams};
use lightcore::Fx;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;
use serde_json::{Map, Value, json};
use std::path::PathBuf;

/// Random scenes from the host-tests domain.
pub const RANDOM_CASES: usize = 96;

/// The most lights a golden case has.
pub const MAX_LIGHTS: usize = 4;

/// One golden case.
#[derive(Clone, Debug)]
pub struct GoldenCase {
    /// The scene and the point.
    pub case: ShadeCase,
    /// The fixed-point result of `LightSet::shade`, as raw Q12.20 bits (value × 2^20).
    pub fixed_bits: [i32; 3],
    /// The f32 result of `LightSet::shade` on the generating machine, as bits: what the
    /// other targets are compared with for information (f32 promises its bound, not bits).
    pub f32_bits: [u32; 3],
    /// The f64 reference.
    pub want: [f64; 3],
    /// The f32 bound of each channel.
    pub tol_f32: [f64; 3],
    /// Whether the case lies in the domain (edge cases are only checked for a finite,
    /// non-negative f32 colour, and for their fixed-point bits).
    pub in_domain: bool,
}

/// Where the fixture lives.
pub fn fixture_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fixtures/golden.json")
}

/// The edge cases: a point at a light, zero and NaN normals, coordinates beyond fixed
/// point's range, an infinite view.
pub fn edge_cases() -> Vec<ShadeCase> {
    let bulb = LightParams::Point {
        position: [0.5, 1.0, 0.0],
        color: [2.0; 3],
        beta: 2,
        g: 1.0,
        range: None,
    };
    let spot = LightParams::Spot {
        position: [0.0, 2.0, 0.0],
        aim: [0.0, -1.0, 0.0],
        color: [1.0; 3],
        c_in: 0.9,
        c_out: 0.8,
        beta: 1,
        g: 2.0,
        range: None,
    };
    let m = MaterialParams {
        diffuse: Some([0.8; 3]),
        specular: SpecularParams::Phong {
            ms: [0.5; 3],
            gamma: 8,
        },
        emission: [0.0; 3],
        ambient: [0.0; 3],
    };
    let case = |x: [f32; 3], n: [f32; 3], wr: [f32; 3]| ShadeCase {
        lights: vec![bulb, spot],
        ambient_light: [0.1; 3],
        hemisphere: None,
        material: m,
        position: x,
        normal: n,
        view: wr,
    };
    vec![
        case([0.5, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
        case([0.0, 0.0, 0.0], [0.0; 3], [0.0, 0.6, 0.8]),
        case([0.0, 0.0, 0.0], [f32::NAN, 1.0, 0.0], [0.0, 0.6, 0.8]),
        case([5000.0, -5000.0, 1e30], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
        case([0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [f32::INFINITY, 0.0, 0.0]),
    ]
}

/// Cases of range windows and a hemisphere ambient light: ranged point and spot lights seen
/// inside their range, at its edge and beyond, under a sky-and-ground ambient light.
pub fn range_and_hemisphere_cases() -> Vec<ShadeCase> {
    let bulb = LightParams::Point {
        position: [1.0, 2.0, 0.0],
        color: [3.0, 2.5, 2.0],
        beta: 2,
        g: 1.5,
        range: Some(4.0),
    };
    let spot = LightParams::Spot {
        position: [-1.0, 3.0, 0.5],
        aim: [0.2, -1.0, 0.0],
        color: [2.0, 2.0, 3.0],
        c_in: 0.95,
        c_out: 0.6,
        beta: 1,
        g: 2.0,
        range: Some(5.5),
    };
    let m = MaterialParams {
        diffuse: Some([0.7, 0.6, 0.5]),
        specular: SpecularParams::Blinn {
            ms: [0.4; 3],
            gamma: 24,
        },
        emission: [0.0; 3],
        ambient: [0.8; 3],
    };
    let sky = HemisphereParams {
        sky: [0.3, 0.45, 0.8],
        ground: [0.15, 0.1, 0.05],
        up: [0.0, 2.0, 0.0],
    };
    let bright = HemisphereParams {
        sky: [2047.0, 900.0, 3.0],
        ground: [0.5, 1500.0, 0.0],
        up: [0.0, 1.0, 0.0],
    };
    let case = |x: [f32; 3], n: [f32; 3], hemisphere| ShadeCase {
        lights: vec![bulb, spot],
        ambient_light: [0.05; 3],
        hemisphere,
        material: m,
        position: x,
        normal: n,
        view: [0.0, 0.6, 0.8],
    };
    let up = [0.0, 1.0, 0.0];
    let tilted = [0.6, 0.8, 0.0];
    vec![
        case([0.0, 0.0, 0.0], up, Some(sky)),
        case([1.5, 0.5, 0.5], tilted, Some(sky)),
        case([3.0, -1.0, 0.0], up, Some(sky)), // at the bulb's range edge: beyond 4
        case([-6.0, 0.0, 0.0], tilted, Some(sky)), // beyond both ranges
        case([0.0, 0.0, 0.0], [0.0, -1.0, 0.0], Some(sky)), // facing the ground
        case([0.5, 0.0, 0.0], up, None),       // ranges with the constant La
        // A hemisphere beyond fixed point's range once times `ma`, with an emission: its
        // products saturate only after the blend.
        ShadeCase {
            material: MaterialParams {
                emission: [0.25; 3],
                ambient: [2.0, 1.5, 0.75],
                ..m
            },
            ..case([0.5, 0.0, 0.0], tilted, Some(bright))
        },
    ]
}

/// Cases of area lights: a sphere, a disk and a quad over points that see them whole, cut
/// by the horizon, from behind (disk and quad give nothing there) and at a grazing view,
/// with Blinn and Phong highlights.
pub fn area_light_cases() -> Vec<ShadeCase> {
    let lights = vec![
        LightParams::Sphere {
            center: [0.0, 3.0, 0.0],
            radius: 0.8,
            color: [2.0, 1.6, 1.2],
            g: 2.0,
        },
        LightParams::Disk {
            center: [2.5, 2.0, 0.5],
            facing: [-1.0, -1.0, 0.0],
            radius: 0.7,
            color: [1.0, 1.2, 2.0],
            g: 1.5,
        },
        LightParams::Quad {
            center: [-2.0, 2.5, 0.0],
            u: [0.0, 0.0, 1.5],
            v: [0.6, -1.2, 0.0],
            color: [1.5; 3],
            g: 1.2,
        },
    ];
    let blinn = MaterialParams {
        diffuse: Some([0.7, 0.6, 0.5]),
        specular: SpecularParams::Blinn {
            ms: [0.4; 3],
            gamma: 24,
        },
        emission: [0.0; 3],
        ambient: [0.5; 3],
    };
    let phong = MaterialParams {
        specular: SpecularParams::Phong {
            ms: [0.5; 3],
            gamma: 40,
        },
        ..blinn
    };
    let case = |x: [f32; 3], n: [f32; 3], wr: [f32; 3], material| ShadeCase {
        lights: lights.clone(),
        ambient_light: [0.05; 3],
        hemisphere: None,
        material,
        position: x,
        normal: n,
        view: wr,
    };
    let up = [0.0, 1.0, 0.0];
    vec![
        case([0.0; 3], up, [0.0, 0.6, 0.8], blinn),
        case([0.5, 0.0, -0.5], [0.6, 0.8, 0.0], [-0.6, 0.8, 0.0], blinn),
        case([0.0, 2.6, 1.5], [0.0, 0.0, 1.0], [0.0, 0.6, 0.8], blinn), // the sphere at the horizon
        case([4.0, 3.5, 0.0], up, [0.0, 1.0, 0.0], blinn),              // behind the disk
        case([1.0, 0.0, 0.0], up, [0.995, 0.1, 0.0], blinn),            // grazing view
        case([-1.0, 0.0, 0.3], [-0.6, 0.8, 0.0], [0.6, 0.8, 0.0], phong),
        case([0.0; 3], up, [0.0, 0.6, 0.8], phong),
        case([-2.0, 4.0, 0.0], up, up, phong), // behind the quad, above it
        // In the highlights: looking up the mirror direction into the sphere, and into the quad.
        case([0.0; 3], up, up, blinn),
        case([-2.0, 0.0, 0.0], up, [0.0, 1.0, 0.0], phong),
    ]
}

/// The golden cases, with this machine's fixed-point bits.
pub fn generate() -> Vec<GoldenCase> {
    let strategy = shade_case(MAX_LIGHTS);
    let mut runner = TestRunner::deterministic();
    let random = (0..RANDOM_CASES).map(|_| {
        let case = strategy
            .new_tree(&mut runner)
            .expect("the domain strategy always draws")
            .current();
        (case, true)
    });
    let edges = edge_cases().into_iter().map(|c| (c, false));
    let extensions = range_and_hemisphere_cases()
        .into_iter()
        .chain(area_light_cases())
        .map(|c| (c, true));
    random
        .chain(edges)
        .chain(extensions)
        .map(|(case, in_domain)| {
            let (fixed, want) = shade_both::<Fx>(&case);
            let (float, _) = shade_both::<f32>(&case);
            let (bound, a, absolute) = allowance::<f32>(&case);
            let tol_f32 = bound.allowed(want, a, absolute);
            GoldenCase {
                fixed_bits: [fixed.r.to_bits(), fixed.g.to_bits(), fixed.b.to_bits()],
                f32_bits: [float.r.to_bits(), float.g.to_bits(), float.b.to_bits()],
                case,
                want,
                tol_f32,
                in_domain,
            }
        })
        .collect()
}

fn f(v: f32) -> Value {
    Value::String(format!("{:#010x}", v.to_bits()))
}

fn v3(v: [f32; 3]) -> Value {
    Value::Array(v.iter().map(|&x| f(x)).collect())
}

fn d3(v: [f64; 3]) -> Value {
    Value::Array(
        v.iter()
            .map(|x| Value::String(format!("{:#018x}", x.to_bits())))
            .collect(),
    )
}

/// A light as the fixture holds it: as a scene file writes it (`lightcore-params`' serde form
/// with the model in `type`, [`scene_json`](crate::scene_json)), every `f32` as the hex
/// string of its bits (as every other value in the fixture), so that nothing rounds.
fn light_json(l: &LightParams) -> Value {
    fn bits(v: Value) -> Value {
        match v {
            Value::Number(n) if n.is_f64() => f(n.as_f64().unwrap_or(0.0) as f32),
            Value::Array(a) => Value::Array(a.into_iter().map(bits).collect()),
            Value::Object(o) => Value::Object(o.into_iter().map(|(k, v)| (k, bits(v))).collect()),
            other => other,
        }
    }
    crate::scene_json::tag_inside(bits(serde_json::to_value(l).unwrap_or(Value::Null)))
}

fn material_json(m: &MaterialParams) -> Value {
    let specular = match m.specular {
        SpecularParams::None => Value::Null,
        SpecularParams::Phong { ms, gamma } => {
            json!({"model": "phong", "ms": v3(ms), "gamma": gamma})
        }
        SpecularParams::Blinn { ms, gamma } => {
            json!({"model": "blinn", "ms": v3(ms), "gamma": gamma})
        }
    };
    json!({
        "diffuse": m.diffuse.map_or(Value::Null, v3),
        "specular": specular,
        "emission": v3(m.emission),
        "ambient": v3(m.ambient),
    })
}

/// The fixture's text: a header, then one case a line.
pub fn to_json(cases: &[GoldenCase]) -> String {
    let lines: Vec<String> = cases
        .iter()
        .map(|g| {
            let c = &g.case;
            let mut line = json!({
                "lights": c.lights.iter().map(light_json).collect::<Vec<_>>(),
                "ambient_light": v3(c.ambient_light),
                "material": material_json(&c.material),
                "position": v3(c.position),
                "normal": v3(c.normal),
                "view": v3(c.view),
                "fixed_bits": g.fixed_bits,
                "f32": v3(g.f32_bits.map(f32::from_bits)),
                "want": d3(g.want),
                "tol_f32": d3(g.tol_f32),
                "in_domain": g.in_domain,
            });
            // Only where there is one, so that the other cases' lines stay as they were.
            if let (Some(h), Some(o)) = (c.hemisphere, line.as_object_mut()) {
                o.insert(
                    "hemisphere".into(),
                    json!({"sky": v3(h.sky), "ground": v3(h.ground), "up": v3(h.up)}),
                );
            }
            line.to_string()
        })
        .collect();
    format!(
        "{{\"about\": \"lightcore golden cases: inputs, Q12.20 bits of LightSet::shade (the same on every target), f64 reference and f32 bound; f32 and f64 values as their bits. Written by `cargo run -p lightcore-host-tests --bin golden-fixture`.\",\n\"cases\": [\n{}\n]}}\n",
        lines.join(",\n")
    )
}

/// Reads a fixture written by [`to_json`]; the error names the case and the field.
pub fn from_json(text: &str) -> Result<Vec<GoldenCase>, String> {
    let root: Value = serde_json::from_str(text).map_err(|e| e.to_string())?;
    let cases = root
        .get("cases")
        .and_then(Value::as_array)
        .ok_or("no `cases` array")?;
    cases
        .iter()
        .enumerate()
        .map(|(k, c)| case_from(c).map_err(|e| format!("case {k}: {e}")))
        .collect()
}

type Obj = Map<String, Value>;

fn field<'a>(o: &'a Obj, name: &str) -> Result<&'a Value, String> {
    o.get(name).ok_or_else(|| format!("missing `{name}`"))
}

fn bits(v: &Value, name: &str) -> Result<u64, String> {
    let s = v
        .as_str()
        .and_then(|s| s.strip_prefix("0x"))
        .ok_or_else(|| format!("`{name}`: expected a \"0x…\" bit pattern"))?;
    u64::from_str_radix(s, 16).map_err(|e| format!("`{name}`: {e}"))
}

fn to_f32(v: &Value, name: &str) -> Result<f32, String> {
    u32::try_from(bits(v, name)?)
        .map(f32::from_bits)
        .map_err(|_| format!("`{name}`: more than 32 bits"))
}

fn array3<'a>(v: &'a Value, name: &str) -> Result<[&'a Value; 3], String> {
    match v.as_array().map(Vec::as_slice) {
        Some([a, b, c]) => Ok([a, b, c]),
        _ => Err(format!("`{name}`: expected three values")),
    }
}

fn get_v3(o: &Obj, name: &str) -> Result<[f32; 3], String> {
    let [a, b, c] = array3(field(o, name)?, name)?;
    Ok([to_f32(a, name)?, to_f32(b, name)?, to_f32(c, name)?])
}

fn get_d3(o: &Obj, name: &str) -> Result<[f64; 3], String> {
    let [a, b, c] = array3(field(o, name)?, name)?;
    let one = |v: &Value| bits(v, name).map(f64::from_bits);
    Ok([one(a)?, one(b)?, one(c)?])
}

fn get_int<T: TryFrom<i64>>(o: &Obj, name: &str) -> Result<T, String> {
    field(o, name)?
        .as_i64()
        .and_then(|i| T::try_from(i).ok())
        .ok_or_else(|| format!("`{name}`: expected an integer in range"))
}

fn object<'a>(v: &'a Value, what: &str) -> Result<&'a Obj, String> {
    v.as_object()
        .ok_or_else(|| format!("{what}: expected an object"))
}

/// [`light_json`] read back: the hex strings as the `f32`s they hold, then serde.
fn light_from(v: &Value) -> Result<LightParams, String> {
    fn numbers(v: &Value, key: &str) -> Result<Value, String> {
        Ok(match v {
            Value::String(s) if key != "type" => {
                let bits = u32::from_str_radix(s.trim_start_matches("0x"), 16)
                    .map_err(|e| format!("light.{key}: `{s}` is not f32 bits: {e}"))?;
                serde_json::json!(f32::from_bits(bits) as f64)
            }
            Value::Array(a) => Value::Array(
                a.iter()
                    .map(|x| numbers(x, key))
                    .collect::<Result<_, _>>()?,
            ),
            Value::Object(o) => Value::Object(
                o.iter()
                    .map(|(k, x)| Ok((k.clone(), numbers(x, k)?)))
                    .collect::<Result<_, String>>()?,
            ),
            other => other.clone(),
        })
    }
    let mut light = numbers(v, "")?;
    crate::scene_json::light_outside(&mut light)
        .map_err(|e| format!("light.{}: {}", e.key, e.message))?;
    serde_json::from_value(light).map_err(|e| format!("light: {e}"))
}

fn material_from(v: &Value) -> Result<MaterialParams, String> {
    let o = object(v, "material")?;
    let diffuse = match field(o, "diffuse")? {
        Value::Null => None,
        _ => Some(get_v3(o, "diffuse")?),
    };
    let specular = match field(o, "specular")? {
        Value::Null => SpecularParams::None,
        s => {
            let so = object(s, "specular")?;
            let (ms, gamma) = (get_v3(so, "ms")?, get_int(so, "gamma")?);
            match field(so, "model")?.as_str() {
                Some("phong") => SpecularParams::Phong { ms, gamma },
                Some("blinn") => SpecularParams::Blinn { ms, gamma },
                _ => return Err("specular `model`: expected \"phong\" or \"blinn\"".into()),
            }
        }
    };
    Ok(MaterialParams {
        diffuse,
        specular,
        emission: get_v3(o, "emission")?,
        ambient: get_v3(o, "ambient")?,
    })
}

fn case_from(v: &Value) -> Result<GoldenCase, String> {
    let o = object(v, "case")?;
    let lights = field(o, "lights")?
        .as_array()
        .ok_or("`lights`: expected an array")?
        .iter()
        .map(light_from)
        .collect::<Result<Vec<_>, _>>()?;
    let [r, g, b] = array3(field(o, "fixed_bits")?, "fixed_bits")?;
    let int = |v: &Value| {
        v.as_i64()
            .and_then(|i| i32::try_from(i).ok())
            .ok_or("`fixed_bits`: expected i32 values")
    };
    Ok(GoldenCase {
        case: ShadeCase {
            lights,
            ambient_light: get_v3(o, "ambient_light")?,
            hemisphere: match o.get("hemisphere") {
                None => None,
                Some(h) => {
                    let h = object(h, "hemisphere")?;
                    Some(HemisphereParams {
                        sky: get_v3(h, "sky")?,
                        ground: get_v3(h, "ground")?,
                        up: get_v3(h, "up")?,
                    })
                }
            },
            material: material_from(field(o, "material")?)?,
            position: get_v3(o, "position")?,
            normal: get_v3(o, "normal")?,
            view: get_v3(o, "view")?,
        },
        fixed_bits: [int(r)?, int(g)?, int(b)?],
        f32_bits: get_v3(o, "f32")?.map(f32::to_bits),
        want: get_d3(o, "want")?,
        tol_f32: get_d3(o, "tol_f32")?,
        in_domain: field(o, "in_domain")?
            .as_bool()
            .ok_or("`in_domain`: expected true or false")?,
    })
}
