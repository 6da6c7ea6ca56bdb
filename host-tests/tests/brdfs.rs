//! Lambert, Phong and Blinn in both backends against the f64 reference.

use lightcore::{Fx, Scalar};
use lightcore_host_tests::domain::{BrdfKind, brdf_case, brdf_case_with};
use lightcore_host_tests::measure::{Bound, brdf_values};
use lightcore_host_tests::reference::{Amplified, amplification};
use lightcore_host_tests::{F32_BOUND, F32_PLAIN, FX_BOUND, FX_PLAIN};
use proptest::prelude::*;
use proptest::strategy::BoxedStrategy;
use proptest::test_runner::{Config, TestRunner};

fn check<S: Scalar>(
    cases: u32,
    strategy: BoxedStrategy<lightcore_host_tests::domain::BrdfCase>,
    bound: Bound,
) {
    let mut runner = TestRunner::new(Config {
        cases,
        ..Config::default()
    });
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
