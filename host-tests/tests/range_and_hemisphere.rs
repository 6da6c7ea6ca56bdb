//! The range window of point and spot lights, `(clamp(1 − (d/r)^4))^2`, and the hemisphere
//! ambient light, `ground · (1 − k) + sky · k` with `k = clamp(0.5 (n . up) + 0.5)`, in both
//! backends against the f64 reference, within the bounds of `lib.rs`.
//!
//! That a light without a range gives the bits it gave before range windows existed is
//! checked by `determinism.rs`: the golden fixture was written before them, and is still
//! reproduced exactly.

use lightcore::{Fx, LightSet, Material, Rgb, Scalar, Shader, SurfacePoint, Vec3};
use lightcore_host_tests::domain::{Model, color, light_case, seeded, unit};
use lightcore_host_tests::measure::{Bound, light_values, rgb64, shade_batch_of};
use lightcore_host_tests::params::LightParams;
use lightcore_host_tests::reference::{self, Amplified, amplification, wide};
use lightcore_host_tests::{F32_BOUND, F32_PLAIN, FX_BOUND, FX_PLAIN};
use proptest::prelude::*;

fn distance(a: [f32; 3], b: [f32; 3]) -> f64 {
    reference::length([
        a[0] as f64 - b[0] as f64,
        a[1] as f64 - b[1] as f64,
        a[2] as f64 - b[2] as f64,
    ])
}

/// A point or spot light near `x` with a range from 0.3 to 3 times its distance: the points
/// lie inside the window, near its edge and beyond it.
fn ranged_case() -> impl Strategy<Value = (LightParams, [f32; 3])> {
    let model = prop_oneof![
        Just(Model::Point(0)),
        Just(Model::Point(1)),
        Just(Model::Point(2)),
        Just(Model::Spot)
    ];
    (model, 0.3f64..3.0).prop_flat_map(|(model, s)| {
        light_case(model).prop_map(move |(light, x)| {
            let p = light.position().expect("point and spot lights have one");
            let r = (distance(p, x) * s) as f32;
            (light.with_range(Some(r)), x)
        })
    })
}

fn within<S: Scalar>(bound: Bound, light: &LightParams, x: [f32; 3]) -> Result<(), TestCaseError> {
    let a = amplification(Amplified::Light(light, x));
    let v = light_values::<S>(light, x);
    prop_assert!(
        bound.ratio(v.intensity, v.want_intensity, a) <= 1.0,
        "{light:?} at {x:?}: {:?} vs {:?}",
        v.intensity,
        v.want_intensity
    );
    Ok(())
}

proptest! {
    #![proptest_config(seeded(4000))]

    #[test]
    fn range_window_matches_f64_in_both_backends((light, x) in ranged_case()) {
        within::<f32>(F32_BOUND, &light, x)?;
        within::<Fx>(FX_BOUND, &light, x)?;
    }

    #[test]
    fn hemisphere_ambient_matches_f64_in_both_backends(
        sky in color(2.0),
        ground in color(2.0),
        up in unit(),
        up_length in 0.01f32..100.0,
        n in unit(),
        ma in color(1.0),
        le in color(1.0),
    ) {
        let up = up.map(|c| c * up_length);
        let m = lightcore_host_tests::params::MaterialParams {
            diffuse: Some([0.5; 3]),
            specular: lightcore_host_tests::params::SpecularParams::None,
            emission: le,
            ambient: ma,
        };
        let la = reference::hemisphere(sky, ground, up, wide(n));
        let want: [f64; 3] = std::array::from_fn(|i| le[i] as f64 + la[i] * ma[i] as f64);
        fn got<S: Scalar>(sky: [f32; 3], ground: [f32; 3], up: [f32; 3], n: [f32; 3], m: &lightcore_host_tests::params::MaterialParams) -> [f64; 3] {
            let mut set = LightSet::<S, 1>::new();
            set.set_hemisphere_ambient(sky, ground, up).unwrap();
            let p = SurfacePoint::from_f32([0.0; 3], n, n);
            rgb64(set.shade(&m.build::<S>().unwrap(), &p))
        }
        prop_assert!(F32_PLAIN.ratio(got::<f32>(sky, ground, up, n, &m), want, 0.0) <= 1.0);
        prop_assert!(FX_PLAIN.ratio(got::<Fx>(sky, ground, up, n, &m), want, 0.0) <= 1.0);
    }
}

/// Beyond its range a light gives exactly nothing, and at its position's distance 0 it gives
/// its full (decayed) colour.
#[test]
fn beyond_the_range_a_light_gives_exactly_nothing() {
    fn check<S: Scalar>() {
        let spot = LightParams::Spot {
            position: [0.0, 4.0, 0.0],
            aim: [0.0, -1.0, 0.0],
            color: [2.0; 3],
            c_in: 0.9,
            c_out: 0.1,
            beta: 2,
            g: 4.0,
            range: Some(5.0),
        };
        let bulb = LightParams::Point {
            position: [0.0, 4.0, 0.0],
            color: [2.0; 3],
            beta: 0,
            g: 1.0,
            range: Some(5.0),
        };
        for light in [spot, bulb] {
            let l = light.build::<S>().unwrap();
            for x in [
                [0.0, -1.0, 0.0],
                [0.0, -1.001, 0.0],
                [3.0, 0.0, 0.0],
                [0.0, -100.0, 0.0],
                [1e6, 0.0, 0.0],
            ] {
                let lit = lightcore::LightModel::illuminate(&l, Vec3::from_f32(x));
                assert_eq!(lit.intensity, Rgb::BLACK, "{light:?} at {x:?}");
            }
            // Inside: the window is (1 − (4/5)^4)^2 = 0.35006...
            let lit = lightcore::LightModel::illuminate(&l, Vec3::ZERO);
            let want = 2.0 * (1.0f64 - 0.8f64.powi(4)).powi(2);
            assert!(
                (lit.intensity.r.to_f64() - want).abs() < 1e-4,
                "{light:?}: {lit:?}"
            );
        }
        // Refused ranges.
        for r in [0.0, -1.0, f32::NAN, f32::INFINITY, 3e6] {
            let e = bulb_with(r).build::<S>().unwrap_err();
            assert_eq!(e.parameter, lightcore::Parameter::Range, "r = {r}");
        }
    }
    fn bulb_with(r: f32) -> LightParams {
        LightParams::Point {
            position: [0.0; 3],
            color: [1.0; 3],
            beta: 0,
            g: 1.0,
            range: Some(r),
        }
    }
    check::<f32>();
    check::<Fx>();
}

/// The shader and its batch path agree bit for bit with ranged lights and a hemisphere
/// ambient light, in both backends.
#[test]
fn shader_batch_equals_shader_with_ranges_and_hemisphere() {
    fn check<S: Scalar>() {
        let mut set = LightSet::<S, 4>::new();
        set.set_hemisphere_ambient([0.3, 0.5, 0.9], [0.2, 0.1, 0.05], [0.1, 1.0, 0.0])
            .unwrap();
        set.push(
            LightParams::Point {
                position: [1.0, 2.0, 0.0],
                color: [3.0; 3],
                beta: 2,
                g: 1.0,
                range: Some(3.0),
            }
            .build::<S>()
            .unwrap(),
        )
        .unwrap();
        set.push(
            LightParams::Spot {
                position: [-1.0, 3.0, 0.0],
                aim: [0.2, -1.0, 0.0],
                color: [2.0; 3],
                c_in: 0.95,
                c_out: 0.7,
                beta: 1,
                g: 2.0,
                range: Some(4.0),
            }
            .build::<S>()
            .unwrap(),
        )
        .unwrap();
        let m = Material::<S>::lambert([0.7; 3])
            .unwrap()
            .with_blinn([0.4; 3], 24)
            .unwrap()
            .with_ambient([1.0; 3])
            .unwrap();
        let shader = Shader::new(&set, &m);
        let count = 64;
        let point = |i: usize| {
            let t = i as f32 / count as f32;
            let n =
                Vec3::<S>::from_f32([(t * 6.0).sin(), (t * 6.0).cos(), 0.3]).normalize_or_zero();
            SurfacePoint::new(Vec3::from_f32([t * 8.0 - 4.0, 0.0, t - 0.5]), n, n)
        };
        let points: Vec<_> = (0..count).map(point).collect();
        let batch = shade_batch_of(&shader, &points);
        let mut lit_by_range = 0;
        for (i, p) in points.iter().enumerate() {
            let one = shader.shade(p);
            assert_eq!(batch[i], one, "point {i}");
            // And within 2^-11 of the light set's own path (they round in other places).
            let other = set.shade(&m, p);
            for (a, b) in rgb64(one).into_iter().zip(rgb64(other)) {
                assert!((a - b).abs() <= 1.0 / 2048.0, "point {i}: {a} vs {b}");
            }
            lit_by_range += (rgb64(one)[0] > rgb64(set.ambient().at(p.normal))[0] + 1e-3) as usize;
        }
        assert!(lit_by_range > 0 && lit_by_range < count, "{lit_by_range}");
    }
    check::<f32>();
    check::<Fx>();
}

/// A small deterministic generator for the accuracy sweeps below.
fn uniform(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

/// The accuracy `RangeWindow`'s docs state, over ranges from 0.05 to 500 and distances up to
/// 1.2 r: within 4.4e-7 in f32, and within `1.3e-6 / r + 4e-6` in fixed point (the distance's
/// own rounding, 2^-21, times the window's largest slope, 2.6, over `r`).
#[test]
fn range_window_accuracy_as_documented() {
    let mut seed = 12345;
    let (mut worst_f32, mut worst_fx) = (0f64, 0f64);
    for _ in 0..200_000 {
        let r = 0.05 + uniform(&mut seed) * 500.0;
        let d = uniform(&mut seed) * r * 1.2;
        let want = reference::window(Some(r as f32), (d as f32) as f64);
        let r = r as f32;
        let w32 = lightcore::RangeWindow::<f32>::new(r)
            .unwrap()
            .factor(d as f32);
        let wfx = lightcore::RangeWindow::<Fx>::new(r)
            .unwrap()
            .factor(Fx::from_f32(d as f32));
        worst_f32 = worst_f32.max((w32 as f64 - want).abs());
        let bound = 1.3e-6 / r as f64 + 4e-6;
        worst_fx = worst_fx.max((wfx.to_f64() - want).abs() / bound);
    }
    assert!(worst_f32 <= 4.4e-7, "{worst_f32:e}");
    assert!(worst_fx <= 1.0, "fixed point uses {worst_fx} of its bound");
}

/// The accuracy `HemisphereAmbient`'s docs state: for unit normals and colours up to 2, a few
/// ulp in f32 (within 2.4e-7) and within 2^-18 in fixed point.
#[test]
fn hemisphere_accuracy_as_documented() {
    let mut seed = 54321;
    let (mut worst_f32, mut worst_fx) = (0f64, 0f64);
    for _ in 0..200_000 {
        let mut c = || std::array::from_fn::<f32, 3, _>(|_| (uniform(&mut seed) * 2.0) as f32);
        let (sky, ground) = (c(), c());
        let v: [f64; 3] = std::array::from_fn(|_| uniform(&mut seed) * 2.0 - 1.0);
        let Some(n) = reference::normalize(v) else {
            continue;
        };
        let n = n.map(|x| x as f32);
        let up = [0.0, 1.0, 0.0];
        let want = reference::hemisphere(sky, ground, up, wide(n));
        let h32 = lightcore::HemisphereAmbient::<f32>::new(sky, ground, up).unwrap();
        let hfx = lightcore::HemisphereAmbient::<Fx>::new(sky, ground, up).unwrap();
        let (a, b) = (
            rgb64(h32.at(Vec3::from_f32(n))),
            rgb64(hfx.at(Vec3::from_f32(n))),
        );
        for ch in 0..3 {
            worst_f32 = worst_f32.max((a[ch] - want[ch]).abs());
            worst_fx = worst_fx.max((b[ch] - want[ch]).abs());
        }
    }
    assert!(worst_f32 <= 2.4e-7, "{worst_f32:e}");
    assert!(worst_fx <= 1.0 / 262_144.0, "{worst_fx:e}");
}
