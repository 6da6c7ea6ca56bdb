//! Writes the JSON fixtures the wasm module's Node tests check against:
//! - `OUT.json`: scenes from the host-tests domain as the module's parameter block, their
//!   points, the f64 reference and the f32 and fixed-point bounds of each channel;
//! - `golden.json` beside it: the golden cases (host-tests/fixtures/golden.json, the one
//!   fixture of expected fixed-point bits) as parameter blocks, with their expected bits.
//!
//! `cargo run -p lightcore-host-tests --release --bin wasm-fixture -- OUT.json [CASES]`

use lightcore_host_tests::FX_BOUND;
use lightcore_host_tests::domain::{ShadeCase, shade_case};
use lightcore_host_tests::golden;
use lightcore_host_tests::measure::allowance;
use lightcore_host_tests::params::{LightParams, SpecularParams};
use lightcore_host_tests::reference::{self, Amplified, amplification};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;
use std::fmt::Write as _;

/// The parameter block of `examples/wasm` (see its crate docs for the layout).
fn params(case: &lightcore_host_tests::domain::ShadeCase) -> Vec<f32> {
    let m = &case.material;
    let mut p = vec![0.0f32; 18 + 16 * 8 + 10];
    p[0..3].copy_from_slice(&case.ambient_light);
    if let Some(h) = case.hemisphere {
        let at = 18 + 16 * 8;
        p[at] = 1.0;
        p[at + 1..at + 4].copy_from_slice(&h.sky);
        p[at + 4..at + 7].copy_from_slice(&h.ground);
        p[at + 7..at + 10].copy_from_slice(&h.up);
    }
    p[3..6].copy_from_slice(&m.diffuse.unwrap_or([0.0; 3]));
    let (kind, ms, gamma) = match m.specular {
        SpecularParams::None => (0.0, [0.0; 3], 1),
        SpecularParams::Phong { ms, gamma } => (1.0, ms, gamma),
        SpecularParams::Blinn { ms, gamma } => (2.0, ms, gamma),
    };
    p[6] = kind;
    p[7..10].copy_from_slice(&ms);
    p[10] = gamma as f32;
    p[11..14].copy_from_slice(&m.emission);
    p[14..17].copy_from_slice(&m.ambient);
    p[17] = case.lights.len() as f32;
    for (i, l) in case.lights.iter().enumerate() {
        let at = 18 + 16 * i;
        let mut set = |k: usize, v: &[f32]| p[at + k..at + k + v.len()].copy_from_slice(v);
        match *l {
            LightParams::Directional { toward, color } => {
                set(0, &[0.0]);
                set(4, &toward);
                set(7, &color);
            }
            LightParams::Point {
                position,
                color,
                beta,
                g,
                range,
            } => {
                set(0, &[1.0]);
                set(1, &position);
                set(7, &color);
                set(12, &[beta as f32, g, range.unwrap_or(0.0)]);
            }
            LightParams::Spot {
                position,
                aim,
                color,
                c_in,
                c_out,
                beta,
                g,
                range,
            } => {
                set(0, &[2.0]);
                set(1, &position);
                set(4, &aim);
                set(7, &color);
                set(10, &[c_in, c_out, beta as f32, g, range.unwrap_or(0.0)]);
            }
            LightParams::DirectionalSpot {
                position,
                aim,
                color,
                c_in,
                c_out,
            } => {
                set(0, &[3.0]);
                set(1, &position);
                set(4, &aim);
                set(7, &color);
                set(10, &[c_in, c_out]);
            }
            LightParams::Cosine {
                position,
                aim,
                color,
            } => {
                set(0, &[4.0]);
                set(1, &position);
                set(4, &aim);
                set(7, &color);
            }
            LightParams::Sphere {
                center,
                radius,
                color,
                g,
            } => {
                set(0, &[5.0]);
                set(1, &center);
                set(7, &color);
                set(10, &[radius]);
                set(13, &[g]);
            }
            LightParams::Disk {
                center,
                facing,
                radius,
                color,
                g,
            } => {
                set(0, &[6.0]);
                set(1, &center);
                set(4, &facing);
                set(7, &color);
                set(10, &[radius]);
                set(13, &[g]);
            }
            LightParams::Quad {
                center,
                u,
                v,
                color,
                g,
            } => {
                set(0, &[7.0]);
                set(1, &center);
                set(4, &u);
                set(7, &color);
                set(10, &v);
                set(13, &[g]);
            }
        }
    }
    p
}

/// Seeded scenes of one area light of each kind (any size) over a point, with a dim sun.
fn area_cases(count: usize) -> Vec<ShadeCase> {
    use lightcore_host_tests::area::sample::{Rng, Shape, f32x3, light};
    let mut rng = Rng(0xa5ea_0001);
    (0..count)
        .map(|k| {
            let x = [
                rng.range(-3.0, 3.0),
                rng.range(-1.0, 1.0),
                rng.range(-3.0, 3.0),
            ];
            let n = rng.unit();
            let wr = rng.above(n, 0.05);
            let area = light(&mut rng, Shape::ALL[k % 3], (0.05, 0.8), x);
            let (ms, gamma) = ([0.4, 0.5, 0.6], [4u16, 16, 64, 200][k % 4]);
            ShadeCase {
                lights: vec![
                    area,
                    LightParams::Directional {
                        toward: [0.3, 1.0, 0.2],
                        color: [0.2; 3],
                    },
                ],
                ambient_light: [0.02; 3],
                hemisphere: None,
                material: lightcore_host_tests::params::MaterialParams {
                    diffuse: Some([0.7, 0.6, 0.5]),
                    specular: if k % 2 == 0 {
                        SpecularParams::Blinn { ms, gamma }
                    } else {
                        SpecularParams::Phong { ms, gamma }
                    },
                    emission: [0.0; 3],
                    ambient: [0.5; 3],
                },
                position: f32x3(x),
                normal: f32x3(n),
                view: f32x3(wr),
            }
        })
        .collect()
}

fn list<T: std::fmt::Display>(v: impl IntoIterator<Item = T>) -> String {
    let items: Vec<String> = v.into_iter().map(|x| x.to_string()).collect();
    format!("[{}]", items.join(","))
}

fn main() {
    let mut args = std::env::args().skip(1);
    let out = args.next().expect("usage: wasm-fixture OUT.json [CASES]");
    let cases: usize = args
        .next()
        .map_or(300, |c| c.parse().expect("CASES is a number"));
    let strategy = shade_case(8);
    let mut runner = TestRunner::deterministic();
    let mut json = String::from("{\"cases\":[\n");
    // The domain's scenes, then scenes with area lights (the golden ones and seeded random
    // ones), so that the module and the JavaScript baseline are checked on those too.
    let random: Vec<ShadeCase> = (0..cases)
        .map(|_| strategy.new_tree(&mut runner).unwrap().current())
        .collect();
    let all: Vec<ShadeCase> = random
        .into_iter()
        .chain(golden::area_light_cases())
        .chain(area_cases(60))
        .collect();
    let cases = all.len();
    for (k, case) in all.into_iter().enumerate() {
        let want = reference::shade(
            &case.lights,
            reference::AmbientLight::of(case.ambient_light, case.hemisphere),
            &case.material,
            reference::wide(case.position),
            reference::wide(case.normal),
            reference::wide(case.view),
        );
        // f32: the contract's allowance, as the golden fixture's; fixed point: the domain's
        // bound (these are the domain's cases and the area lights' golden ones).
        let (f32_bound, f32_a, f32_absolute) = allowance::<f32>(&case);
        let a = amplification(Amplified::Shade(
            &case.lights,
            &case.material,
            case.position,
        ));
        let _ = writeln!(
            json,
            "{{\"params\":{},\"x\":{},\"n\":{},\"wr\":{},\"want\":{},\"tol_f32\":{},\"tol_fixed\":{}}}{}",
            list(params(&case)),
            list(case.position),
            list(case.normal),
            list(case.view),
            list(want),
            list(f32_bound.allowed(want, f32_a, f32_absolute)),
            list(FX_BOUND.allowed(want, a, 0.0)),
            if k + 1 < cases { "," } else { "" }
        );
    }
    json.push_str("]}\n");
    std::fs::write(&out, json).expect("write the fixture");
    println!("wrote {out}: {cases} cases");

    let text = std::fs::read_to_string(golden::fixture_path()).expect("the golden fixture");
    let golden = golden::from_json(&text).expect("the golden fixture parses");
    let mut json = String::from("{\"cases\":[\n");
    for (k, g) in golden.iter().enumerate() {
        let c = &g.case;
        let _ = writeln!(
            json,
            "{{\"params\":{},\"x\":{},\"n\":{},\"wr\":{},\"fixed_bits\":{},\"f32\":{}}}{}",
            exact(&params(c)),
            exact(&c.position),
            exact(&c.normal),
            exact(&c.view),
            list(g.fixed_bits),
            exact(&g.f32_bits.map(f32::from_bits)),
            if k + 1 < golden.len() { "," } else { "" }
        );
    }
    json.push_str("]}\n");
    let path = std::path::Path::new(&out).with_file_name("golden.json");
    std::fs::write(&path, json).expect("write the golden cases");
    println!("wrote {}: {} golden cases", path.display(), golden.len());
}

/// `f32`s as JSON, exactly: a finite value as the shortest decimal of its f64 widening (which
/// JavaScript reads back as that very double, so `Float32Array` stores the same bits), and
/// NaN and the infinities as the strings `Number()` reads.
fn exact(v: &[f32]) -> String {
    let one = |x: f32| {
        if x.is_nan() {
            "\"NaN\"".to_string()
        } else if x.is_infinite() {
            format!("\"{}Infinity\"", if x < 0.0 { "-" } else { "" })
        } else {
            format!("{}", x as f64)
        }
    };
    let items: Vec<String> = v.iter().map(|&x| one(x)).collect();
    format!("[{}]", items.join(","))
}
