//! The whole rendering equation, 1 to 8 lights of every model, against the f64 reference;
//! and the 8-bit criteria.

use lightcore::{Encoding, Fx, Scalar};
use lightcore_host_tests::domain::{seeded, shade_case};
use lightcore_host_tests::measure::{Bound, Path, rgb64, shade_batch_of, shade_both, shade_by};
use lightcore_host_tests::reference::{Amplified, amplification, encode};
use lightcore_host_tests::{F32_BOUND, FX_BOUND};
use proptest::prelude::*;
use proptest::strategy::ValueTree;
use proptest::test_runner::TestRunner;

fn check<S: Scalar>(max_lights: usize, bound: Bound) {
    check_path::<S>(max_lights, bound, Path::LightSet);
}

fn check_path<S: Scalar>(max_lights: usize, bound: Bound, path: Path) {
    let mut runner = TestRunner::new(seeded(3000));
    runner
        .run(&shade_case(max_lights), |case| {
            let (got, want) = shade_by::<S>(&case, path);
            let got = rgb64(got);
            let a = amplification(Amplified::Shade(
                &case.lights,
                &case.material,
                case.position,
            ));
            let used = bound.ratio(got, want, a);
            prop_assert!(
                used <= 1.0,
                "{got:?} vs f64 {want:?}: {used:.2} of the bound"
            );
            prop_assert!(got.iter().all(|c| c.is_finite() && *c >= 0.0));
            Ok(())
        })
        .unwrap();
}

#[test]
fn shade_f32() {
    check::<f32>(8, F32_BOUND);
}

#[test]
fn shade_fixed() {
    check::<Fx>(8, FX_BOUND);
}

#[test]
fn many_lights_at_once_f32() {
    check::<f32>(16, F32_BOUND);
}

#[test]
fn many_lights_at_once_fixed() {
    check::<Fx>(16, FX_BOUND);
}

#[test]
fn shader_f32() {
    check_path::<f32>(8, F32_BOUND, Path::Shader);
}

#[test]
fn shader_fixed() {
    check_path::<Fx>(8, FX_BOUND, Path::Shader);
}

/// The prepared shader and the light set agree up to rounding: in f32 within 1e-6, in fixed
/// point within 2^-11 (a quarter of its bound; the two round in different places, and a
/// light's factor `k` up to 100 multiplies a rounding of the colour in one and of the cosine
/// in the other). Both are checked against f64 above.
#[test]
fn shader_matches_light_set() {
    let strategy = shade_case(8);
    let mut runner = TestRunner::deterministic();
    for _ in 0..5000 {
        let case = strategy.new_tree(&mut runner).unwrap().current();
        let (a, _) = shade_by::<f32>(&case, Path::LightSet);
        let (b, _) = shade_by::<f32>(&case, Path::Shader);
        for (x, y) in rgb64(a).iter().zip(rgb64(b)) {
            assert!((x - y).abs() <= 1e-6 * x.abs().max(1.0), "f32 {x} vs {y}");
        }
        let (a, _) = shade_by::<Fx>(&case, Path::LightSet);
        let (b, _) = shade_by::<Fx>(&case, Path::Shader);
        for (x, y) in rgb64(a).iter().zip(rgb64(b)) {
            assert!(
                (x - y).abs() <= x.abs().max(1.0) / 2048.0,
                "fixed {x} vs {y}"
            );
        }
    }
}

/// Encoded to 8 bits, fixed point equals the f64 result in at least 99% of components and is
/// never more than one code away, in every encoding.
#[test]
fn fixed_8_bit_codes_match_f64() {
    let strategy = shade_case(8);
    let mut runner = TestRunner::deterministic();
    let encodings = [Encoding::Linear, Encoding::Srgb, Encoding::Gamma22];
    let mut equal = [0usize; 3];
    let mut total = 0usize;
    for _ in 0..20_000 {
        let case = strategy.new_tree(&mut runner).unwrap().current();
        let (got, want) = shade_both::<Fx>(&case);
        for (k, enc) in encodings.iter().enumerate() {
            let codes = got.to_rgb8(*enc);
            for c in 0..3 {
                let expected = encode(*enc, want[c]);
                let diff = (codes[c] as i32 - expected as i32).abs();
                assert!(
                    diff <= 1,
                    "{enc:?}: code {} vs f64 {expected} for {case:?}",
                    codes[c]
                );
                equal[k] += (diff == 0) as usize;
            }
        }
        total += 3;
    }
    for (k, enc) in encodings.iter().enumerate() {
        let share = equal[k] as f64 / total as f64;
        assert!(share >= 0.99, "{enc:?}: only {:.3}% equal", 100.0 * share);
    }
}

/// The batch of lights order does not matter beyond rounding: shading is a plain sum.
#[test]
fn light_order_changes_fixed_result_by_rounding_only() {
    let strategy = shade_case(8);
    let mut runner = TestRunner::deterministic();
    for _ in 0..2000 {
        let mut case = strategy.new_tree(&mut runner).unwrap().current();
        let (a, _) = shade_both::<Fx>(&case);
        case.lights.reverse();
        let (b, _) = shade_both::<Fx>(&case);
        for (x, y) in rgb64(a).iter().zip(rgb64(b)) {
            // Saturating sums are exact below the range: reordering changes nothing.
            assert_eq!(*x, y);
        }
    }
}

/// The points of `cols` (x, n and wr, one column per component), shaded by `shader`'s batch
/// ([`shade_batch_of`]): asserts that each equals `Shader::shade` at its point bit for bit,
/// and returns the points.
fn batch_equals_shade<S: Scalar, const N: usize>(
    shader: &lightcore::Shader<'_, S, N>,
    cols: &[Vec<S>],
    label: &str,
) -> Vec<lightcore::SurfacePoint<S>> {
    let v = |c: usize, i: usize| lightcore::Vec3::new(cols[c][i], cols[c + 1][i], cols[c + 2][i]);
    let points: Vec<_> = (0..cols[0].len())
        .map(|i| lightcore::SurfacePoint::new(v(0, i), v(3, i), v(6, i)))
        .collect();
    for (i, (p, batch)) in points
        .iter()
        .zip(shade_batch_of(shader, &points))
        .enumerate()
    {
        let one = shader.shade(p);
        assert_eq!(
            [one.r, one.g, one.b],
            [batch.r, batch.g, batch.b],
            "point {i} of {label}"
        );
    }
    points
}

/// The batch path gives the per-point results bit for bit, in both backends.
#[test]
fn batch_equals_per_point_bit_for_bit() {
    fn check<S: Scalar>() {
        let strategy = shade_case(8);
        let mut runner = TestRunner::deterministic();
        for _ in 0..300 {
            let case = strategy.new_tree(&mut runner).unwrap().current();
            let mut set = lightcore::LightSet::<S, 16>::new();
            for l in &case.lights {
                set.push(l.build::<S>().unwrap()).unwrap();
            }
            set.set_ambient(case.ambient_light).unwrap();
            let m = case.material.build::<S>().unwrap();
            let shader = lightcore::Shader::new(&set, &m);
            // 33 points around the case's: the case's own and nudged copies.
            let mut cols: Vec<Vec<S>> = vec![Vec::new(); 9];
            for k in 0..33 {
                let d = k as f32 * 0.01;
                let v = [
                    case.position[0] + d,
                    case.position[1] - d,
                    case.position[2],
                    case.normal[0],
                    case.normal[1],
                    case.normal[2] + d,
                    case.view[0] - d,
                    case.view[1],
                    case.view[2],
                ];
                for (c, x) in cols.iter_mut().zip(v) {
                    c.push(S::from_f32(x));
                }
            }
            batch_equals_shade(&shader, &cols, &format!("{case:?}"));
        }
    }
    check::<f32>();
    check::<Fx>();
}

/// Lights that do not reach a point (a spot aimed away, a point light beyond its range) add
/// nothing there: per point their BRDF and colour products are then left out
/// (`kernel::punctual`, `shade_point`), and the result is
/// the constant term alone, sanitised, the bits of the batch (which computes every term) and
/// of `LightSet::shade`, also for normals and views that are NaN, infinite or huge.
#[test]
fn lights_that_do_not_reach_add_nothing() {
    fn check<S: Scalar>() {
        let m = lightcore::Material::<S>::lambert([0.8, 0.7, 0.6])
            .unwrap()
            .with_blinn([0.5; 3], 32)
            .unwrap()
            .with_ambient([1.0; 3])
            .unwrap();
        let cone = lightcore::Cone::new(0.95, 0.8).unwrap();
        let decay = lightcore::Decay::new(2, 1.5).unwrap();
        let away = lightcore::SpotLight::aimed_at(
            [0.5, 2.0, 0.5],
            [10.0, 0.0, 0.0],
            [2.0; 3],
            cone,
            decay,
        )
        .unwrap();
        let bulb = lightcore::PointLight::new([0.5, 2.0, 0.5], [2.0; 3], decay)
            .unwrap()
            .with_range(1.0)
            .unwrap();
        let mut set = lightcore::LightSet::<S, 2>::new();
        set.set_ambient([0.1, 0.2, 0.3]).unwrap();
        set.push(away).unwrap();
        set.push(bulb).unwrap();
        let shader = lightcore::Shader::new(&set, &m);
        let odd = [0.0, 1.0, -1.0, f32::NAN, f32::INFINITY, -3e38, 0.6];
        let cols: Vec<Vec<S>> = (0..9)
            .map(|c| {
                (0..odd.len())
                    .map(|i| match c {
                        0 => 0.1,
                        1 => 0.0,
                        2 => -0.2,
                        _ => odd[(i + c) % odd.len()],
                    })
                    .map(S::from_f32)
                    .collect()
            })
            .collect();
        let ambient = lightcore::Rgb::<S>::from_f32([0.1, 0.2, 0.3]);
        for p in batch_equals_shade(&shader, &cols, "unreached") {
            let c = set.shade(&m, &p);
            assert_eq!(c, shader.shade(&p));
            assert_eq!(c, ambient, "only the ambient term at {p:?}");
        }
    }
    check::<f32>();
    check::<Fx>();
}

/// With no light, the batch is the constant term alone (its first light's sums start from a
/// constant term otherwise, and its last sanitises them): sanitised, as per point, under a
/// constant ambient light of every kind of value and under a hemisphere one.
#[test]
fn batch_without_lights_equals_per_point() {
    fn check<S: Scalar>() {
        let m = lightcore::Material::<S>::lambert([0.5; 3])
            .unwrap()
            .with_ambient([1.0, 0.5, 2.0])
            .unwrap()
            .with_emission([0.25; 3])
            .unwrap();
        let normals = [[0.0, 1.0, 0.0], [0.6, -0.8, 0.0], [0.0, 0.0, -1.0]];
        let cols: Vec<Vec<S>> = (0..9)
            .map(|c| {
                normals
                    .iter()
                    .map(|n| S::from_f32(if (3..6).contains(&c) { n[c - 3] } else { 0.5 }))
                    .collect()
            })
            .collect();
        for hemisphere in [false, true] {
            let mut set = lightcore::LightSet::<S, 2>::new();
            if hemisphere {
                set.set_hemisphere_ambient([0.3, 0.4, 0.6], [0.2, 0.15, 0.1], [0.0, 1.0, 0.0])
                    .unwrap();
            } else {
                set.set_ambient([0.1, 0.2, 0.3]).unwrap();
            }
            let shader = lightcore::Shader::new(&set, &m);
            let label = format!("hemisphere {hemisphere}");
            for p in batch_equals_shade(&shader, &cols, &label) {
                assert_eq!(shader.shade(&p), set.shade(&m, &p), "{label}");
            }
        }
    }
    check::<f32>();
    check::<Fx>();
}
