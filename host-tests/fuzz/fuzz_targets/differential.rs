//! The accuracy contract, fuzzed: a whole-domain case (`accepted::case_from_seed`, 1 to 8
//! punctual lights, any material, parameters from everything the constructors accept) through
//! both backends against the f64 reference. Fails if a case is outside the contract
//! (`measure::contract_share` above 1), a colour is not finite and non-negative, or
//! `LightSet::shade` and `Shader::shade` differ.
#![no_main]

use libfuzzer_sys::fuzz_target;
use lightcore::{Fx, Scalar};
use lightcore_host_tests::accepted::case_from_seed;
use lightcore_host_tests::domain::ShadeCase;
use lightcore_host_tests::measure::{contract_share, shade_by, Path};

fn check<S: Scalar + 'static>(case: &ShadeCase) {
    let (general, _) = shade_by::<S>(case, Path::LightSet);
    let (prepared, _) = shade_by::<S>(case, Path::Shader);
    assert_eq!(
        general, prepared,
        "LightSet::shade and Shader::shade differ: {case:?}"
    );
    let (used, got, want) = contract_share::<S>(case);
    assert!(
        got.iter().all(|c| c.is_finite() && *c >= 0.0),
        "{got:?} for {case:?}"
    );
    assert!(
        used <= 1.0,
        "{got:?} vs f64 {want:?}: {used:.3} of the bound, for {case:?}"
    );
}

fuzz_target!(|data: &[u8]| {
    let mut seed = [0u8; 32];
    for (s, d) in seed.iter_mut().zip(data) {
        *s = *d;
    }
    let case = case_from_seed(seed);
    check::<f32>(&case);
    check::<Fx>(&case);
});
