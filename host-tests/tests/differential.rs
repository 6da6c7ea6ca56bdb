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

/// The area lights' conditioning term `P` ([`position_conditioning`]) is what a point nearly
/// in a small quad's plane needs, and nothing elsewhere. The first case, of the deterministic
/// `differential-report 1000000 1 --area` (its light and material as there): a 1.7 by 4.3 mm
/// quad 71 mm away, seen 89.92° off its axis, the point 9.3e-5 from its plane. Moving the
/// point six units of the backend along the light's normal moves f64's colour by about
/// `L · δ/h`; f32 is 4.7e-5 off (4.3 times the bound without `P`), fixed point 4% (3.3
/// times), from its grid alone: `x` and `c` held to 2^-20 move the plane by up to 1.7e-6, 2%
/// of the height. With `P` both are within. The second, the same quad seen face on from 1:
/// there `P` is the light's fall-off over `δ`, `2 δ/d` of it, under a tenth of the plain
/// bound (7% of f32's, 1.6% of fixed point's).
#[test]
fn the_conditioning_term_is_what_a_point_nearly_in_a_quads_plane_needs_and_little_elsewhere() {
    use lightcore_host_tests::domain::ShadeCase;
    use lightcore_host_tests::measure::contract_shares;
    use lightcore_host_tests::params::{LightParams, MaterialParams, SpecularParams};
    use lightcore_host_tests::reference::position_conditioning;
    let quad = LightParams::Quad {
        center: [631.65186, 0.014674187, 618.07684],
        u: [-0.0014705658, -0.0009212494, 3.71933e-5],
        v: [0.0005712509, -0.0010795593, -0.0041484833],
        color: [8.69078, 0.0, 0.010325432],
        g: 0.046203613,
    };
    let material = MaterialParams {
        diffuse: Some([822.6412; 3]),
        specular: SpecularParams::None,
        emission: [0.0; 3],
        ambient: [0.0; 3],
    };
    let case = |position, normal| ShadeCase {
        lights: vec![quad],
        ambient_light: [0.0; 3],
        hemisphere: None,
        material,
        position,
        normal,
        view: [0.24606514, -0.6182451, -0.7464752],
    };
    let edge_on = case(
        [631.60236, -9.536743e-7, 618.1254],
        [0.5354328, -0.233181, -0.8117504],
    );
    for (backend, (with_p, without_p, got, want)) in [
        ("f32", contract_shares::<f32>(&edge_on)),
        ("fixed point", contract_shares::<lightcore::Fx>(&edge_on)),
    ] {
        assert!(
            with_p <= 1.0 && without_p > 2.0,
            "{backend}: {got:?} for {want:?}: {with_p:.3} of the bound with P, {without_p:.3} without"
        );
    }
    // Face on from 1: the point on the light's axis in front of it (`u × v` is the way it
    // faces), the normal toward it.
    let (u, v) = (
        [-0.0014705658f64, -0.0009212494, 3.71933e-5],
        [0.0005712509f64, -0.0010795593, -0.0041484833],
    );
    let f = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let l = (f[0] * f[0] + f[1] * f[1] + f[2] * f[2]).sqrt();
    let axis = [f[0] / l, f[1] / l, f[2] / l];
    let c = [631.65186f64, 0.014674187, 618.07684];
    let x = [0, 1, 2].map(|i| (c[i] + axis[i]) as f32);
    let n = axis.map(|a| -a as f32);
    let face_on = case(x, n);
    let want = lightcore_host_tests::reference::shade(
        &face_on.lights,
        [0.0f32; 3],
        &material,
        lightcore_host_tests::reference::wide(x),
        lightcore_host_tests::reference::wide(n),
        lightcore_host_tests::reference::wide(face_on.view),
    );
    let light = want.iter().fold(0.0f64, |a, &b| a.max(b));
    assert!(light > 1e-3, "{want:?}");
    // The plain bounds: 1e-5 and 2^-9 of the light (above 1).
    for (unit, offset, plain) in [
        (2f64.powi(-24), 0.0, 1e-5 * light),
        (2f64.powi(-20), 3f64.sqrt(), light / 512.0),
    ] {
        let p = position_conditioning(
            &face_on.lights,
            &material,
            x,
            (n, face_on.view),
            (unit, offset),
        );
        assert!(p < 0.1 * plain, "P = {p:e} for a light of {light}");
    }
}
