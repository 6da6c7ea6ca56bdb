//! Lambert, Phong and Blinn in both backends against the f64 reference.

use lightcore::{Fx, Scalar};
use lightcore_host_tests::domain::{BrdfKind, brdf_case, brdf_case_with, seeded};
use lightcore_host_tests::measure::{Bound, brdf_values};
use lightcore_host_tests::reference::{Amplified, amplification};
use lightcore_host_tests::{F32_BOUND, F32_PLAIN, FX_BOUND, FX_PLAIN};
use proptest::prelude::*;
use proptest::strategy::BoxedStrategy;
use proptest::test_runner::TestRunner;

fn check<S: Scalar>(
    cases: u32,
    strategy: BoxedStrategy<lightcore_host_tests::domain::BrdfCase>,
    bound: Bound,
) {
    let mut runner = TestRunner::new(seeded(cases));
    runner
        .run(&strategy, |(m, lx, n, wr)| {
            let (got, want) = brdf_values::<S>(&m, lx, n, wr);
            let used = bound.ratio(got, want, amplification(Amplified::Brdf(&m)));
            prop_assert!(
                used <= 1.0,
                "{got:?} vs f64 {want:?}: {used:.2} of the bound"
            );
            prop_assert!(got.iter().all(|&c| c >= 0.0));
            Ok(())
        })
        .unwrap();
}

macro_rules! brdf_tests {
    ($($name:ident: $kind:expr, $backend:ty, $bound:expr;)*) => {$(
        #[test]
        fn $name() {
            check::<$backend>(4000, brdf_case($kind), $bound);
        }
    )*};
}

brdf_tests! {
    lambert_f32: BrdfKind::Lambert, f32, F32_BOUND;
    lambert_fixed: BrdfKind::Lambert, Fx, FX_BOUND;
    phong_f32: BrdfKind::Phong, f32, F32_BOUND;
    phong_fixed: BrdfKind::Phong, Fx, FX_BOUND;
    blinn_f32: BrdfKind::Blinn, f32, F32_BOUND;
    blinn_fixed: BrdfKind::Blinn, Fx, FX_BOUND;
}

/// Exponents beyond the fixed-point domain, up to the largest accepted, in f32: the
/// amplified bound still holds.
#[test]
fn high_exponents_f32() {
    for kind in [BrdfKind::Phong, BrdfKind::Blinn] {
        check::<f32>(
            2000,
            brdf_case_with(kind, 257, lightcore::MAX_EXPONENT),
            F32_BOUND,
        );
    }
}

/// Exponents 257 to 512 in fixed point: the error grows with the exponent (about
/// `gamma · 2^-20` near the highlight); 2^-8 holds up to 512.
#[test]
fn high_exponents_fixed_within_2_pow_minus_8() {
    let loose = Bound {
        base: 1.0 / 256.0,
        per_unit: 0.0,
    };
    for kind in [BrdfKind::Phong, BrdfKind::Blinn] {
        check::<Fx>(2000, brdf_case_with(kind, 257, 512), loose);
    }
}

/// The plain 1e-5 holds in f32 for Lambert, and for specular exponents up to 32.
#[test]
fn f32_plain_bound_for_low_exponents() {
    let plain = F32_PLAIN;
    check::<f32>(2000, brdf_case(BrdfKind::Lambert), plain);
    for kind in [BrdfKind::Phong, BrdfKind::Blinn] {
        check::<f32>(2000, brdf_case_with(kind, 1, 32), plain);
    }
}

/// Fixed point meets the plain 2^-9 for every BRDF of the domain (exponents up to 256).
#[test]
fn fixed_plain_bound() {
    for kind in BrdfKind::ALL {
        check::<Fx>(2000, brdf_case(kind), FX_PLAIN);
    }
}

/// A BRDF of your own through `shade_with_brdf`: the material itself as the BRDF (with no
/// emission or ambient) gives what the light set gives, within the backends' bounds, for
/// every punctual model from many points.
#[test]
fn shade_with_brdf_takes_any_brdf() {
    fn check<S: lightcore::Scalar>(tolerance: f64) {
        use lightcore::{
            Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, LightSet, Material,
            PointLight, SpotLight, SurfacePoint, Vec3, shade_with_brdf,
        };
        let mut set = LightSet::<S, 5>::new();
        let cone = Cone::new(0.9, 0.7).unwrap();
        set.push(DirectionalLight::new([0.3, 1.0, 0.2], [0.8, 0.7, 0.6]).unwrap())
            .unwrap();
        set.push(
            PointLight::new(
                [1.0, 2.0, 0.5],
                [2.0; 3],
                Decay::inverse_squared(1.5).unwrap(),
            )
            .unwrap(),
        )
        .unwrap();
        set.push(
            SpotLight::new(
                [0.0, 3.0, 0.0],
                [0.1, -1.0, 0.0],
                [3.0; 3],
                cone,
                Decay::inverse_linear(2.0).unwrap(),
            )
            .unwrap(),
        )
        .unwrap();
        set.push(
            DirectionalSpotLight::new([-1.0, 2.0, 0.0], [0.3, -1.0, 0.0], [1.0; 3], cone).unwrap(),
        )
        .unwrap();
        set.push(CosineLight::new([0.0, 2.0, 2.0], [0.0, -1.0, -1.0], [1.5; 3]).unwrap())
            .unwrap();
        let m = Material::lambert([0.5, 0.4, 0.3])
            .unwrap()
            .with_blinn([0.3; 3], 16)
            .unwrap();
        let mut compared = 0;
        for i in 0..200 {
            let t = i as f32 / 200.0;
            let x = [t * 2.0 - 1.0, 0.0, 1.0 - t];
            let n = [0.2 * t, 1.0, 0.1];
            let wr = [0.3, 1.0, t - 0.5];
            let norm = |v: [f32; 3]| {
                let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
                [v[0] / l, v[1] / l, v[2] / l]
            };
            let p = SurfacePoint::new(
                Vec3::from_f32(x),
                Vec3::from_f32(norm(n)),
                Vec3::from_f32(norm(wr)),
            );
            let ours = shade_with_brdf(set.lights(), &m, &p);
            let set_shade = set.shade(&m, &p);
            for (a, b) in [
                (ours.r, set_shade.r),
                (ours.g, set_shade.g),
                (ours.b, set_shade.b),
            ] {
                let (a, b) = (a.to_f64(), b.to_f64());
                assert!(
                    (a - b).abs() <= tolerance * b.abs().max(1.0),
                    "{a} vs {b} at {x:?}"
                );
                compared += 1;
            }
        }
        assert_eq!(compared, 600);
    }
    check::<f32>(1e-5);
    check::<lightcore::Fx>(2.0f64.powi(-9));
}
