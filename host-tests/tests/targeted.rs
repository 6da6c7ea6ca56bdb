//! Targeted cases: grazing angles, both cone edges, the smallest and largest distances,
//! high exponents.

use lightcore::{
    Brdf, Cone, Decay, Fx, Illumination, Lambert, LightModel, PointLight, Scalar, SpotLight, Vec3,
};
use lightcore_host_tests::domain::{MAX_DISTANCE, MIN_DISTANCE};
use lightcore_host_tests::measure::{brdf_values, light_values};
use lightcore_host_tests::params::{LightParams, MaterialParams, SpecularParams};
use lightcore_host_tests::reference::{Amplified, amplification};
use lightcore_host_tests::{F32_BOUND, FX_BOUND};

fn both_backends_within_bounds_light(light: &LightParams, x: [f32; 3]) {
    let a = amplification(Amplified::Light(light, x));
    let v = light_values::<f32>(light, x);
    assert!(
        F32_BOUND.ratio(v.intensity, v.want_intensity, a) <= 1.0,
        "f32 {light:?} at {x:?}: {:?} vs {:?}",
        v.intensity,
        v.want_intensity
    );
    let v = light_values::<Fx>(light, x);
    assert!(
        FX_BOUND.ratio(v.intensity, v.want_intensity, a) <= 1.0,
        "fixed {light:?} at {x:?}: {:?} vs {:?}",
        v.intensity,
        v.want_intensity
    );
    assert!(FX_BOUND.ratio(v.direction, v.want_direction, 0.0) <= 1.0);
}

fn both_backends_within_bounds_brdf(m: &MaterialParams, lx: [f32; 3], n: [f32; 3], wr: [f32; 3]) {
    let a = amplification(Amplified::Brdf(m));
    let (got, want) = brdf_values::<f32>(m, lx, n, wr);
    assert!(
        F32_BOUND.ratio(got, want, a) <= 1.0,
        "f32 {m:?}: {got:?} vs {want:?}"
    );
    let (got, want) = brdf_values::<Fx>(m, lx, n, wr);
    assert!(
        FX_BOUND.ratio(got, want, a) <= 1.0,
        "fixed {m:?}: {got:?} vs {want:?}"
    );
}

fn unit_at(angle: f64) -> [f32; 3] {
    [angle.sin() as f32, angle.cos() as f32, 0.0]
}

#[test]
fn grazing_angles() {
    let n = [0.0, 1.0, 0.0];
    let materials = [
        MaterialParams {
            diffuse: Some([1.0; 3]),
            specular: SpecularParams::None,
            emission: [0.0; 3],
            ambient: [0.0; 3],
        },
        MaterialParams {
            diffuse: None,
            specular: SpecularParams::Phong {
                ms: [1.0; 3],
                gamma: 16,
            },
            emission: [0.0; 3],
            ambient: [0.0; 3],
        },
        MaterialParams {
            diffuse: None,
            specular: SpecularParams::Blinn {
                ms: [1.0; 3],
                gamma: 16,
            },
            emission: [0.0; 3],
            ambient: [0.0; 3],
        },
    ];
    // Light from 89.0° to 90.5° off the normal, viewed from the mirror side and from above.
    for step in 0..=150 {
        let angle = (89.0 + step as f64 * 0.01).to_radians();
        let lx = unit_at(angle);
        let mirror = [-lx[0], lx[1], 0.0];
        for m in &materials {
            // Within 0.05° of 90° the mirror viewer looks straight back at the light: Blinn's
            // half vector lx + wr vanishes there (tested below), and near it n . h is
            // ill-conditioned, so that case is left to `blinn_half_vector_undefined`.
            if !(matches!(m.specular, SpecularParams::Blinn { .. }) && step >= 95) {
                both_backends_within_bounds_brdf(m, lx, n, mirror);
            }
            both_backends_within_bounds_brdf(m, lx, n, n);
        }
    }
    // Exactly at 90° Lambert gives 0 in both backends; just past it, still 0.
    let side = Vec3::new(1.0, 0.0, 0.0);
    let up = Vec3::new(0.0, 1.0, 0.0);
    assert_eq!(
        Lambert::<f32>::new([1.0; 3])
            .unwrap()
            .reflectance(side, up, up)
            .r,
        0.0
    );
    let below = Vec3::<Fx>::from_f32([1.0, -1e-6, 0.0]);
    assert_eq!(
        Lambert::<Fx>::new([1.0; 3])
            .unwrap()
            .reflectance(below, Vec3::from_f32([0.0, 1.0, 0.0]), below)
            .r,
        Fx::ZERO
    );
}

/// A spot 10 units above the origin shining down; a floor point at the given angle off the axis.
fn floor_point(angle: f64) -> [f32; 3] {
    [(10.0 * angle.tan()) as f32, 0.0, 0.0]
}

#[test]
fn both_cone_edges() {
    for (c_in, c_out) in [(0.95f32, 0.94f32), (0.9, 0.8), (0.5, -0.5), (1.0, 0.99)] {
        for directional in [false, true] {
            let light = if directional {
                LightParams::DirectionalSpot {
                    position: [0.0, 10.0, 0.0],
                    aim: [0.0, -1.0, 0.0],
                    color: [1.0; 3],
                    c_in,
                    c_out,
                }
            } else {
                LightParams::Spot {
                    position: [0.0, 10.0, 0.0],
                    aim: [0.0, -1.0, 0.0],
                    color: [1.0; 3],
                    c_in,
                    c_out,
                    beta: 0,
                    g: 1.0,
                    range: None,
                }
            };
            let inner = (c_in as f64).acos();
            let outer = (c_out as f64).acos();
            if outer >= std::f64::consts::FRAC_PI_2 {
                continue; // the floor does not reach that edge
            }
            // Across both edges, in fine steps.
            for step in 0..=200 {
                let t = step as f64 / 200.0;
                let angle = (inner - 0.02).max(0.0) + t * (outer - inner + 0.04);
                if angle >= std::f64::consts::FRAC_PI_2 - 1e-3 {
                    continue;
                }
                both_backends_within_bounds_light(&light, floor_point(angle));
            }
            // On the axis and well inside the inner cone: full light; outside the outer: none.
            for backend_fx in [false, true] {
                let inside = floor_point(inner * 0.5);
                let outside = floor_point((outer + 0.05).min(1.5));
                let (i, o) = if backend_fx {
                    let l = light.build::<Fx>().unwrap();
                    (
                        l.illuminate(Vec3::from_f32(inside)).intensity.r.to_f64(),
                        l.illuminate(Vec3::from_f32(outside)).intensity.r.to_f64(),
                    )
                } else {
                    let l = light.build::<f32>().unwrap();
                    (
                        l.illuminate(Vec3::from_f32(inside)).intensity.r as f64,
                        l.illuminate(Vec3::from_f32(outside)).intensity.r as f64,
                    )
                };
                if c_in < 1.0 {
                    assert_eq!(i, 1.0, "{light:?} inside");
                } else {
                    // A zero-width inner cone: full light only exactly on the axis.
                    assert!(i >= 1.0 - 1e-3, "{light:?} on the axis: {i}");
                }
                assert_eq!(o, 0.0, "{light:?} outside");
            }
        }
    }
}

#[test]
fn smallest_and_largest_domain_distances() {
    let x = [3.0f32, -2.0, 1.0];
    for d in [
        MIN_DISTANCE,
        MIN_DISTANCE * 1.01,
        1.0,
        MAX_DISTANCE * 0.99,
        MAX_DISTANCE,
    ] {
        for beta in 0..=2u8 {
            let g = if beta == 0 { 1.0 } else { (d * 0.5) as f32 };
            let light = LightParams::Point {
                position: [x[0] + d as f32 * 0.6, x[1] + d as f32 * 0.8, x[2]],
                color: [10.0, 1.0, 0.1],
                beta,
                g,
                range: None,
            };
            both_backends_within_bounds_light(&light, x);
        }
    }
}

/// Below a backend's smallest distance a positional light gives nothing; just above it, light.
#[test]
fn backend_smallest_distance() {
    fn check<S: Scalar>() {
        let p = [1.0f32, 1.0, 1.0];
        let light = PointLight::<S>::new(p, [1.0; 3], Decay::CONSTANT).unwrap();
        let spot = SpotLight::<S>::new(
            p,
            [0.0, -1.0, 0.0],
            [1.0; 3],
            Cone::new(0.9, 0.8).unwrap(),
            Decay::CONSTANT,
        )
        .unwrap();
        let near = S::MIN_DISTANCE * 0.5;
        let far = S::MIN_DISTANCE * 4.0;
        let at = |off: f32| Vec3::from_f32([p[0], p[1] - off, p[2]]);
        assert_eq!(light.illuminate(at(0.0)), Illumination::NONE);
        assert_eq!(light.illuminate(at(near)), Illumination::NONE);
        assert_eq!(spot.illuminate(at(near)), Illumination::NONE);
        let lit = light.illuminate(at(far));
        assert_eq!(lit.intensity.r, S::ONE);
        assert!((lit.direction.y.to_f64() - 1.0).abs() < 1e-5);
        assert_eq!(spot.illuminate(at(far)).intensity.g, S::ONE);
    }
    check::<f32>();
    check::<Fx>();
}

#[test]
fn high_exponents_near_the_highlight() {
    let n = [0.0f32, 1.0, 0.0];
    for gamma in [64u16, 128, 255, 256] {
        for step in 0..=100 {
            // The viewer from 0° to 10° off the mirror direction.
            let off = (step as f64 * 0.1).to_radians();
            let lx = unit_at(0.6);
            let wr = unit_at(-0.6 + off);
            for specular in [
                SpecularParams::Phong {
                    ms: [1.0; 3],
                    gamma,
                },
                SpecularParams::Blinn {
                    ms: [1.0; 3],
                    gamma,
                },
            ] {
                let m = MaterialParams {
                    diffuse: None,
                    specular,
                    emission: [0.0; 3],
                    ambient: [0.0; 3],
                };
                both_backends_within_bounds_brdf(&m, lx, n, wr);
            }
        }
    }
    // Up to the largest exponent in f32.
    for gamma in [512u16, 1024] {
        let m = MaterialParams {
            diffuse: None,
            specular: SpecularParams::Blinn {
                ms: [1.0; 3],
                gamma,
            },
            emission: [0.0; 3],
            ambient: [0.0; 3],
        };
        let a = amplification(Amplified::Brdf(&m));
        for step in 0..=100 {
            let wr = unit_at(-0.6 + (step as f64 * 0.02).to_radians());
            let (got, want) = brdf_values::<f32>(&m, unit_at(0.6), n, wr);
            assert!(F32_BOUND.ratio(got, want, a) <= 1.0);
        }
    }
}

/// When the viewer looks straight back at the light, `lx + wr = 0`: the half vector is
/// undefined and Blinn gives 0, as documented, in both backends.
#[test]
fn blinn_half_vector_undefined() {
    fn check<S: Scalar>() {
        let b = lightcore::Blinn::<S>::new([1.0; 3], 8).unwrap();
        let lx = Vec3::<S>::from_f32([1.0, 0.0, 0.0]);
        let n = Vec3::<S>::from_f32([0.0, 1.0, 0.0]);
        assert_eq!(b.reflectance(lx, n, -lx), lightcore::Rgb::BLACK);
    }
    check::<f32>();
    check::<Fx>();
}
