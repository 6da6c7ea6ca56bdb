//! The area lights against the rendering integral, and the backends against their f64
//! formulas.
//!
//! Two questions, kept apart:
//! - how good is each approximation: lightcore's formulas in f64 (`area::factors`) against
//!   the integral over the light's surface by quadrature (`area::integral`), over seeded
//!   random configurations (`area::sample`), with the bounds the docs state. Errors are
//!   fractions of what the light gives face on (`sample::face_on`);
//! - how exactly the backends compute them: f32 and fixed point against the same f64
//!   formulas, within the plain bounds of the punctual lights.
//!
//! `cargo run -p lightcore-host-tests --release --bin area-report` prints the figures.

use lightcore::{
    DiskLight, Fx, LightModel, LightSet, Material, PointLight, QuadLight, Rgb, Scalar, Shader,
    SphereLight, SurfacePoint, SurfacePoints,
};
use lightcore_host_tests::area::{self, sample::*};
use lightcore_host_tests::params::{LightParams, MaterialParams, SpecularParams};
use lightcore_host_tests::reference::{self, V3};
use lightcore_host_tests::{F32_PLAIN, FX_PLAIN};

/// Configurations per light and size class: the very ones `area-report` measures by default
/// (same seeds, same count).
const CONFIGS: usize = 2000;

/// What the docs state, per light and size class ([`SIZES`]): the largest error of the
/// diffuse part, of the diffuse part with the light wholly above the horizon, and the 90th
/// percentile and largest error of the specular part, as fractions of the face-on value.
struct Stated {
    diffuse: f64,
    diffuse_above: f64,
    specular_p90: f64,
    specular_max: f64,
}

fn stated(shape: Shape, size_class: usize) -> Stated {
    let small = size_class == 0;
    let (specular_p90, specular_max) = if small { (0.05, 0.7) } else { (0.2, 0.8) };
    let (diffuse, diffuse_above) = match shape {
        // The horizon wrap is the only approximation; above the horizon it is exact.
        Shape::Sphere => (if small { 0.01 } else { 0.07 }, 1e-9),
        // Exact where the sphere of the same vector irradiance is above the horizon; the rest
        // of "wholly above" is a disk seen nearly edge on at the horizon.
        Shape::Disk => (
            if small { 0.01 } else { 0.07 },
            if small { 1e-3 } else { 2.5e-3 },
        ),
        // Lambert's formula with the horizon clipping is exact: what is left is quadrature.
        Shape::Quad => (1e-4, 1e-9),
    };
    Stated {
        diffuse,
        diffuse_above,
        specular_p90,
        specular_max,
    }
}

#[test]
fn each_approximation_is_within_its_stated_bounds_of_the_integral() {
    for shape in Shape::ALL {
        for (i, size) in SIZES.into_iter().enumerate() {
            let e = measure(shape, size, CONFIGS, 0x5eed_0000 + i as u64, 24);
            let s = stated(shape, i);
            let what = format!("{shape:?}, size {size:?}");
            let max = |v: &[f64]| quantile(v, 1.0);
            assert!(
                max(&e.diffuse) <= s.diffuse,
                "{what}: diffuse {:e}",
                max(&e.diffuse)
            );
            assert!(
                e.diffuse_above.len() > CONFIGS / 5,
                "{what}: too few cases wholly above the horizon"
            );
            assert!(
                max(&e.diffuse_above) <= s.diffuse_above,
                "{what}: diffuse above the horizon {:e}",
                max(&e.diffuse_above)
            );
            let p90 = quantile(&e.specular, 0.9);
            assert!(p90 <= s.specular_p90, "{what}: specular p90 {p90:e}");
            assert!(
                max(&e.specular) <= s.specular_max,
                "{what}: specular {:e}",
                max(&e.specular)
            );
        }
    }
}

#[test]
fn the_quadrature_is_converged_far_below_the_bounds() {
    // The reference's own error: 24² cells against 48² on configurations of every kind.
    let mut rng = Rng(0x0c0f_fee0);
    let x = [0.0; 3];
    for shape in Shape::ALL {
        for size in SIZES {
            for _ in 0..4 {
                let l = light(&mut rng, shape, size, x);
                let n = rng.unit();
                let wr = rng.above(n, 0.05);
                let spec = specular(&mut rng);
                let (d1, s1) = area::integral(&l, x, n, wr, &spec, 24);
                let (d2, s2) = area::integral(&l, x, n, wr, &spec, 48);
                let scale = face_on(&l, x);
                assert!((d1 - d2).abs() <= 2e-5 * scale, "{l:?}: {d1} vs {d2}");
                assert!(
                    (s1 - s2).abs() <= 1e-4 * scale,
                    "{l:?} {spec:?}: {s1} vs {s2}"
                );
            }
        }
    }
}

#[test]
fn the_quad_formula_and_the_quadrature_agree_where_nothing_is_approximated() {
    // A 2 × 2 panel one unit above the point: ½ · 4 · acos(1/3)/√2 per unit radiance.
    let l = LightParams::Quad {
        center: [0.0, 1.0, 0.0],
        u: [2.0, 0.0, 0.0],
        v: [0.0, 0.0, 2.0],
        color: [1.0; 3],
        g: 2.0,
    };
    let (n, x) = ([0.0, 1.0, 0.0], [0.0; 3]);
    let exact = 2.0 * (1.0f64 / 3.0).acos() / 2f64.sqrt();
    let (kd, _) = area::factors(&l, x, n, n, &SpecularParams::None).unwrap();
    let (td, _) = area::integral(&l, x, n, n, &SpecularParams::None, 24);
    assert!(
        (kd - exact).abs() < 1e-12 && (td - exact).abs() < 1e-9,
        "{kd} {td} {exact}"
    );
}

/// One configuration through a backend: `(kd·l, ks·l)` from lightcore's `reflected`, with a
/// Lambert-only and a specular-only material of colour 1.
fn backend<S: Scalar>(l: &LightParams, x: V3, n: V3, wr: V3, spec: &SpecularParams) -> (f64, f64) {
    let light = l.build::<S>().expect("a valid light");
    let point = SurfacePoint::from_f32(f32x3(x), f32x3(n), f32x3(wr));
    let lambert = MaterialParams {
        diffuse: Some([1.0; 3]),
        specular: SpecularParams::None,
        emission: [0.0; 3],
        ambient: [0.0; 3],
    };
    let shiny = MaterialParams {
        diffuse: None,
        specular: *spec,
        ..lambert
    };
    let d = light.reflected(&lambert.build::<S>().unwrap(), &point);
    let s = light.reflected(&shiny.build::<S>().unwrap(), &point);
    (d.r.to_f64(), s.r.to_f64())
}

#[test]
fn both_backends_compute_the_documented_formulas_within_the_plain_bounds() {
    let mut rng = Rng(0x0bad_cafe_1234_5678);
    for shape in Shape::ALL {
        let mut worst = [0.0f64; 4];
        for _ in 0..1500 {
            let x = narrow([
                rng.range(-20.0, 20.0),
                rng.range(-20.0, 20.0),
                rng.range(-20.0, 20.0),
            ]);
            let l = light(&mut rng, shape, (0.02, 0.9), x);
            let n = rng.unit();
            let wr = rng.above(n, 0.05);
            let spec = specular(&mut rng);
            let (kd, ks) = area::factors(&l, x, n, wr, &spec).unwrap_or((0.0, 0.0));
            let (fd, fs) = backend::<f32>(&l, x, n, wr, &spec);
            let (qd, qs) = backend::<Fx>(&l, x, n, wr, &spec);
            let what = format!("{l:?} x={x:?} n={n:?} wr={wr:?} {spec:?}");
            for (k, (got, want, bound)) in [
                (fd, kd, F32_PLAIN.base),
                (fs, ks, F32_PLAIN.base),
                (qd, kd, FX_PLAIN.base),
                (qs, ks, FX_PLAIN.base),
            ]
            .into_iter()
            .enumerate()
            {
                let e = (got - want).abs() / want.abs().max(1.0);
                worst[k] = worst[k].max(e);
                assert!(e <= bound, "{what}: got {got}, want {want} (part {k})");
            }
        }
        println!(
            "{shape:?}: f32 {:.1e} {:.1e}, Fx {:.1e} {:.1e}",
            worst[0], worst[1], worst[2], worst[3]
        );
    }
}

#[test]
fn a_sphere_wholly_above_the_horizon_is_a_point_light_to_lambert() {
    let mut rng = Rng(42);
    for _ in 0..500 {
        let x = [0.0; 3];
        let l = light(&mut rng, Shape::Sphere, (0.02, 0.9), x);
        let n = rng.unit();
        let LightParams::Sphere {
            center, radius, g, ..
        } = l
        else {
            unreachable!()
        };
        if !wholly_above(&l, x, n) {
            continue;
        }
        let sphere = SphereLight::<f32>::new(center, radius, [1.0; 3], g).unwrap();
        let point = PointLight::<f32>::new(
            center,
            [1.0; 3],
            lightcore::Decay::inverse_squared(g).unwrap(),
        )
        .unwrap();
        let chalk = Material::lambert([1.0; 3]).unwrap();
        let p = SurfacePoint::from_f32([0.0; 3], f32x3(n), f32x3(n));
        let (a, b) = (
            sphere.reflected(&chalk, &p).r,
            point.reflected(&chalk, &p).r,
        );
        assert!((a - b).abs() <= 2e-6 * b.max(1.0), "{l:?}: {a} vs {b}");
    }
}

fn shade_paths_agree<S: Scalar>() {
    let mut set = LightSet::<S, 4>::new();
    set.push(SphereLight::new([0.0, 3.0, 0.0], 0.8, [2.0, 1.5, 1.0], 2.0).unwrap())
        .unwrap();
    set.push(
        DiskLight::new(
            [2.0, 2.0, 0.0],
            [-1.0, -1.0, 0.0],
            0.7,
            [1.0, 1.0, 2.0],
            1.5,
        )
        .unwrap(),
    )
    .unwrap();
    set.push(
        QuadLight::new(
            [-2.0, 2.5, 0.0],
            [0.0, 0.0, 1.5],
            [0.5, -1.0, 0.0],
            [1.5; 3],
            1.0,
        )
        .unwrap(),
    )
    .unwrap();
    let m = Material::lambert([0.6, 0.5, 0.4])
        .unwrap()
        .with_blinn([0.3; 3], 24)
        .unwrap();
    let shader = Shader::new(&set, &m);
    let mut rng = Rng(7);
    let mut coords: [Vec<S>; 9] = Default::default();
    let mut points = vec![];
    for _ in 0..64 {
        let x = [
            rng.range(-3.0, 3.0),
            rng.range(-0.5, 0.5),
            rng.range(-3.0, 3.0),
        ];
        let n = rng.above([0.0, 1.0, 0.0], 0.0);
        let wr = rng.above(n, 0.05);
        let p = SurfacePoint::<S>::from_f32(f32x3(x), f32x3(n), f32x3(wr));
        for (k, v) in [p.position, p.normal, p.view].iter().enumerate() {
            coords[3 * k].push(v.x);
            coords[3 * k + 1].push(v.y);
            coords[3 * k + 2].push(v.z);
        }
        points.push((p, x, n, wr));
    }
    let batch_points = SurfacePoints {
        positions: [&coords[0], &coords[1], &coords[2]],
        normals: [&coords[3], &coords[4], &coords[5]],
        views: [&coords[6], &coords[7], &coords[8]],
    };
    let (mut r, mut g, mut b) = (vec![S::ZERO; 64], vec![S::ZERO; 64], vec![S::ZERO; 64]);
    assert_eq!(
        shader.shade_batch(&batch_points, [&mut r, &mut g, &mut b]),
        64
    );
    let params = [
        LightParams::Sphere {
            center: [0.0, 3.0, 0.0],
            radius: 0.8,
            color: [2.0, 1.5, 1.0],
            g: 2.0,
        },
        LightParams::Disk {
            center: [2.0, 2.0, 0.0],
            facing: [-1.0, -1.0, 0.0],
            radius: 0.7,
            color: [1.0, 1.0, 2.0],
            g: 1.5,
        },
        LightParams::Quad {
            center: [-2.0, 2.5, 0.0],
            u: [0.0, 0.0, 1.5],
            v: [0.5, -1.0, 0.0],
            color: [1.5; 3],
            g: 1.0,
        },
    ];
    let mp = MaterialParams {
        diffuse: Some([0.6, 0.5, 0.4]),
        specular: SpecularParams::Blinn {
            ms: [0.3; 3],
            gamma: 24,
        },
        emission: [0.0; 3],
        ambient: [0.0; 3],
    };
    let mut lit = 0;
    for (i, (p, x, n, wr)) in points.iter().enumerate() {
        let one = shader.shade(p);
        // The batch is the shader, bit for bit.
        assert_eq!(Rgb::new(r[i], g[i], b[i]), one);
        // The light set's path (colour products not taken in advance) and the f64 formulas.
        let set_path = set.shade(&m, p);
        let want = reference::shade(&params, [0.0; 3], &mp, *x, *n, *wr);
        let bound = if S::MAX_VALUE > 1e6 {
            F32_PLAIN.base
        } else {
            FX_PLAIN.base
        };
        for (got, w) in [
            (one.r, want[0]),
            (set_path.r, want[0]),
            (one.b, want[2]),
            (set_path.b, want[2]),
        ] {
            assert!(
                (got.to_f64() - w).abs() <= bound * w.abs().max(1.0),
                "{x:?}: {got:?} vs {w}"
            );
        }
        if want[0] > 0.05 {
            lit += 1;
        }
    }
    assert!(lit > 32, "most points should be lit: {lit}");
}

#[test]
fn light_set_shader_and_batch_agree_on_area_lights_in_both_backends() {
    shade_paths_agree::<f32>();
    shade_paths_agree::<Fx>();
}

#[test]
fn nothing_behind_a_disk_or_quad_and_nothing_at_a_sphere_centre() {
    let m = Material::<Fx>::lambert([1.0; 3])
        .unwrap()
        .with_phong([1.0; 3], 8)
        .unwrap();
    let up = [0.0, 1.0, 0.0];
    let disk = DiskLight::<Fx>::new([0.0, 2.0, 0.0], [0.0, 1.0, 0.0], 1.0, [1.0; 3], 1.0).unwrap();
    let quad = QuadLight::<Fx>::new(
        [0.0, 2.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 0.0, -1.0],
        [1.0; 3],
        1.0,
    )
    .unwrap();
    let sphere = SphereLight::<Fx>::new([0.0, 2.0, 0.0], 0.5, [1.0; 3], 1.0).unwrap();
    let below = SurfacePoint::from_f32([0.0; 3], up, up);
    assert_eq!(disk.reflected(&m, &below), Rgb::BLACK); // it faces up, away from the point
    assert_eq!(quad.reflected(&m, &below), Rgb::BLACK); // u × v = +y
    let at_centre = SurfacePoint::from_f32([0.0, 2.0, 0.0], up, up);
    assert_eq!(sphere.reflected(&m, &at_centre), Rgb::BLACK);
    // In the light's own plane, and with a zero normal: finite and not negative.
    for p in [
        SurfacePoint::from_f32([3.0, 2.0, 0.0], up, up),
        SurfacePoint::from_f32([0.0; 3], [0.0; 3], up),
    ] {
        for c in [
            disk.reflected(&m, &p),
            quad.reflected(&m, &p),
            sphere.reflected(&m, &p),
        ] {
            assert!(c.r >= Fx::ZERO && c.g >= Fx::ZERO && c.b >= Fx::ZERO);
        }
    }
}

/// Found by the fuzz target `constructors` (its input is kept in
/// host-tests/fuzz/regressions/constructors/area-light-huge-normal): a normal with a component
/// of `f32::MAX` gave an infinite colour, as the area lights' cosine was not clamped.
#[test]
fn fuzz_regression_a_huge_normal_cannot_brighten_an_area_light() {
    fn check<S: Scalar>() {
        let m = Material::<S>::lambert([0.5; 3])
            .unwrap()
            .with_blinn([0.5; 3], 521)
            .unwrap();
        let lights: [lightcore::Light<S>; 3] = [
            SphereLight::new([0.5; 3], 0.5, [1.0; 3], 1000.0)
                .unwrap()
                .into(),
            DiskLight::new([0.5, 2.0, 0.5], [0.0, -1.0, 0.0], 0.5, [1.0; 3], 100.0)
                .unwrap()
                .into(),
            QuadLight::new(
                [0.5, 2.0, 0.5],
                [1.0, 0.0, 0.0],
                [0.0, 0.0, 1.0],
                [1.0; 3],
                10.0,
            )
            .unwrap()
            .into(),
        ];
        for l in lights {
            // The most md + ms can give: the light seen as a point, times md + ms.
            let most = l.illuminate(lightcore::Vec3::ZERO).intensity.r.to_f64() * (0.5 + 0.5);
            let huge =
                SurfacePoint::from_f32([0.0; 3], [0.5, f32::MAX, -0.0], [9.5e-7, 4.0, 4.9e-4]);
            let c = l.reflected(&m, &huge);
            for y in [c.r, c.g, c.b] {
                let y = y.to_f64();
                assert!(y.is_finite() && y >= 0.0, "{l:?}: {c:?}");
                assert!(y <= most * 1.02 + 1e-3, "{l:?}: {c:?} brighter than {most}");
            }
        }
    }
    check::<f32>();
    check::<Fx>();
}
