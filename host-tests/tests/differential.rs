//! The accuracy contract over everything the constructors accept
//! ([`lightcore_host_tests::accepted`]), both backends against the f64 reference: f32 within
//! its bound; fixed point within its bound of `min(f64, top)`, where Q12.20 saturates
//! ([`contract_share`]). `LightSet::shade` and `Shader::shade` agree bit for bit.
//! `LIGHTCORE_DIFFERENTIAL_CASES` sets the number of cases; `differential-report` runs long.

use lightcore::Scalar;
use lightcore_host_tests::accepted::shade_case;
use lightcore_host_tests::measure::{Path, contract_share, shade_by};
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestCaseError, TestRng, TestRunner};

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
            let (used, got, want) = checked_share::<S>(&case)?;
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

/// How many of [`AREA_CASES`] fall outside the contract, per light model and backend, today
/// (docs/RELIABILITY.md has the long run and what these cases are: mostly slivers seen from
/// thousands of times their width, then points almost on a large light). Of 2128 spheres,
/// 2260 disks and 1612 quads. Since the draws' edges are on the 2^-20 grid (other cases),
/// from sphere 0/1, disk 0/0 and quad 10/7: the sphere's fixed-point case was a point 1.17 R
/// from the smallest sphere, whose radius, 1.001 · 2^-11 and off the grid, the two backends
/// held 0.1% apart. Before, since the draws gained hemisphere ambient lights, the sphere's
/// highlight seen from near a small sphere
/// (`exactness::a_small_sphere_light_seen_from_near_it_keeps_its_highlight`) and the
/// smallest disk seen from near (`exactness::a_small_disk_light_seen_from_near_it_keeps_the_bound`)
/// had each brought a fixed-point case in. The f32 quads from 5 to 1 since slivers seen from
/// near beside their long edges are summed without cancellation
/// (`exactness::a_sliver_seen_from_near_beside_it_keeps_the_f32_bound`); the fixed-point
/// quads from 4 to 2 since fixed point sums slivers so too, from differences times `4^k`,
/// and to 1 since a sliver seen small is summed as a sliver
/// (`exactness::a_sliver_seen_small_keeps_the_bound`); the f32 quads to 0 since a sliver
/// seen from far takes its long diagonal from the corners' differences
/// (`exactness::a_thin_quad_seen_small_from_far_takes_its_diagonal_from_the_corners`); the
/// fixed-point quads to 0 since the quad's frame is doubled, so that its corners are exact
/// (docs/RELIABILITY.md).
const AREA_OUTSIDE: [(&str, usize, usize); 3] = [("sphere", 0, 0), ("disk", 0, 0), ("quad", 0, 0)];

/// The share of the contract one backend uses on `case` ([`contract_share`]: the share, the
/// colour and f64's), after the checks every case must pass: finite, non-negative colours,
/// the same bits from `LightSet::shade` and `Shader::shade`.
fn checked_share<S: Scalar + 'static>(
    case: &lightcore_host_tests::domain::ShadeCase,
) -> Result<(f64, [f64; 3], [f64; 3]), TestCaseError> {
    let (general, _) = shade_by::<S>(case, Path::LightSet);
    let (prepared, _) = shade_by::<S>(case, Path::Shader);
    prop_assert_eq!(
        general,
        prepared,
        "LightSet::shade and Shader::shade differ"
    );
    let (used, got, want) = contract_share::<S>(case);
    prop_assert!(got.iter().all(|c| c.is_finite() && *c >= 0.0), "{got:?}");
    Ok((used, got, want))
}

/// One area light each, a fixed seed.
const AREA_CASES: u32 = 6_000;

/// The area lights are not yet within the contract everywhere; this holds them to what they
/// reach, a ratchet: over these fixed cases no more may fall outside than
/// [`AREA_OUTSIDE`] (lower it when a change brings some in), every colour is finite and
/// non-negative, and `LightSet::shade` and `Shader::shade` agree bit for bit. Where the
/// limit is 0 (today every light and backend) each case is asserted against the contract as
/// it is drawn, and a failure names it. A change to the kernel that
/// loses accuracy anywhere in the area lights' domain fails here.
#[test]
fn area_lights_keep_their_share_of_the_accepted_domain() {
    use lightcore_host_tests::accepted::area_light_case;
    use std::cell::RefCell;
    let config = Config {
        cases: AREA_CASES,
        failure_persistence: None,
        ..Config::default()
    };
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[11; 32]);
    let outside = RefCell::new([(0usize, 0usize, 0usize); 3]);
    TestRunner::new_with_rng(config, rng)
        .run(&area_light_case(), |case| {
            let name = case.lights.first().map_or("", |l| l.model_name());
            let Some(model) = AREA_OUTSIDE.iter().position(|(n, _, _)| *n == name) else {
                return Err(TestCaseError::fail(format!("not an area light: {name}")));
            };
            let (_, f32_limit, fixed_limit) = AREA_OUTSIDE[model];
            let mut shares = [0.0; 2];
            for (i, (backend, (share, got, want), limit)) in [
                ("f32", checked_share::<f32>(&case)?, f32_limit),
                (
                    "fixed point",
                    checked_share::<lightcore::Fx>(&case)?,
                    fixed_limit,
                ),
            ]
            .into_iter()
            .enumerate()
            {
                prop_assert!(
                    limit > 0 || share <= 1.0,
                    "{name} in {backend}: {share:.3} of the bound, {got:?} vs {want:?}"
                );
                shares[i] = share;
            }
            let mut o = outside.borrow_mut();
            o[model].2 += 1;
            o[model].0 += usize::from(shares[0] > 1.0);
            o[model].1 += usize::from(shares[1] > 1.0);
            Ok(())
        })
        .unwrap();
    let outside = outside.into_inner();
    let report: Vec<String> = AREA_OUTSIDE
        .iter()
        .zip(outside)
        .map(|((name, _, _), (f32_out, fixed_out, cases))| {
            format!("{name}: {cases} cases, {f32_out} outside in f32, {fixed_out} in fixed point")
        })
        .collect();
    println!("{}", report.join("; "));
    for ((name, f32_limit, fixed_limit), (f32_out, fixed_out, _)) in
        AREA_OUTSIDE.iter().zip(outside)
    {
        assert!(
            f32_out <= *f32_limit && fixed_out <= *fixed_limit,
            "{name}: {f32_out} cases outside the contract in f32 (at most {f32_limit}), {fixed_out} in fixed point (at most {fixed_limit})"
        );
    }
}
