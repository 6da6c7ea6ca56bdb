//! The accuracy contract over everything the constructors accept
//! ([`lightcore_host_tests::accepted`]), both backends against the f64 reference: f32 within
//! its bound; fixed point within its bound of `min(f64, top)`, where Q12.20 saturates
//! ([`contract_share`]). `LightSet::shade` and `Shader::shade` agree bit for bit.
//! `LIGHTCORE_DIFFERENTIAL_CASES` sets the number of cases; `differential-report` runs long.

use lightcore::Scalar;
use lightcore_host_tests::accepted::shade_case;
use lightcore_host_tests::measure::{Path, contract_share, shade_by};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

fn run<S: Scalar + 'static>(cases: u32) {
    let config = Config {
        cases: std::env::var("LIGHTCORE_DIFFERENTIAL_CASES")
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(cases),
        failure_persistence: None,
        ..Config::default()
    };
    // A fixed seed: the same cases on every run, in the test command. The long runs
    // (`differential-report`, fuzz target `differential`) draw fresh ones.
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]);
    TestRunner::new_with_rng(config, rng)
        .run(&shade_case(8), |case| {
            let (general, _) = shade_by::<S>(&case, Path::LightSet);
            let (prepared, _) = shade_by::<S>(&case, Path::Shader);
            prop_assert_eq!(
                general,
                prepared,
                "LightSet::shade and Shader::shade differ"
            );
            let (used, got, want) = contract_share::<S>(&case);
            prop_assert!(got.iter().all(|c| c.is_finite() && *c >= 0.0), "{got:?}");
            prop_assert!(used <= 1.0, "{got:?} vs {want:?}: {used:.3} of the bound");
            Ok(())
        })
        .unwrap();
}

#[test]
fn f32_within_its_bound_over_the_accepted_domain() {
    run::<f32>(10_000);
}

#[test]
fn fixed_within_its_bound_or_saturated_over_the_accepted_domain() {
    run::<lightcore::Fx>(10_000);
}
