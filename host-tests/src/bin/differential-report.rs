//! The differential run over everything the constructors accept, long: `cargo run -p
//! lightcore-host-tests --release --bin differential-report [CASES] [MAX_LIGHTS] [--area]
//! [--outside] [--seed N]`. Prints per light model and BRDF how many cases, how many outside the
//! contract, the largest share of the contract used, and the worst case; exits 1 if any case
//! of punctual lights is outside. With `--area`, area lights are among the lights one in
//! five: their rows are measured, not a failure (docs/RELIABILITY.md). With `--outside`,
//! every case outside the contract too, as it is met (its number in the run, the backend,
//! the share, the colours and the case), for classifying what is left. The draws are proptest's
//! deterministic ones, so a run repeats case for case; `--seed N` (a whole number) draws
//! others, repeatably too (proptest's `RngSeed::Fixed(N)`).
//! It also counts the cases within the contract only with the area lights' conditioning
//! term `P` (`reference::position_conditioning`), per backend and light model.

use lightcore::Fx;
use lightcore_host_tests::accepted::{shade_case, shade_case_with_area_lights};
use lightcore_host_tests::domain::ShadeCase;
use lightcore_host_tests::measure::contract_shares;
use lightcore_host_tests::params::{LightParams, SpecularParams};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, RngSeed, TestRunner};
use std::collections::BTreeMap;

fn model(l: &LightParams) -> &'static str {
    match l {
        LightParams::Directional { .. } => "directional",
        LightParams::Point { range: None, .. } => "point",
        LightParams::Point { .. } => "point+range",
        LightParams::Spot { range: None, .. } => "spot",
        LightParams::Spot { .. } => "spot+range",
        LightParams::DirectionalSpot { .. } => "directional spot",
        LightParams::Cosine { .. } => "cosine",
        LightParams::Sphere { .. } => "sphere",
        LightParams::Disk { .. } => "disk",
        LightParams::Quad { .. } => "quad",
    }
}

fn main() {
    let mut args = std::env::args().skip(1);
    let cases: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(100_000);
    let max_lights: usize = args.next().and_then(|a| a.parse().ok()).unwrap_or(1);
    let flags: Vec<String> = args.collect();
    let area = flags.iter().any(|f| f == "--area");
    let every_outside = flags.iter().any(|f| f == "--outside");
    let seed = match flags.iter().position(|f| f == "--seed") {
        None => None,
        Some(i) => match flags.get(i + 1).and_then(|n| n.parse::<u64>().ok()) {
            Some(n) => Some(n),
            None => {
                eprintln!("differential-report: --seed takes a whole number");
                std::process::exit(2);
            }
        },
    };
    let strategy = if area {
        shade_case_with_area_lights(max_lights)
    } else {
        shade_case(max_lights)
    };
    let mut runner = match seed {
        None => TestRunner::deterministic(),
        // proptest's own seeding (ChaCha from the seed), as `PROPTEST_RNG_SEED` gives it.
        Some(n) => TestRunner::new(Config {
            rng_seed: RngSeed::Fixed(n),
            rng_algorithm: RngAlgorithm::ChaCha,
            ..Config::default()
        }),
    };
    type Row = (usize, usize, f64, Option<(ShadeCase, [f64; 3], [f64; 3])>);
    let mut rows: BTreeMap<(String, &str), Row> = BTreeMap::new();
    let mut outside = 0usize;
    // Cases within the contract only with the area lights' conditioning term `P`.
    let mut only_with_p: BTreeMap<String, usize> = BTreeMap::new();
    for number in 0..cases {
        let case = strategy.new_tree(&mut runner).unwrap().current();
        let brdf = match (case.material.diffuse.is_some(), case.material.specular) {
            (_, SpecularParams::Phong { .. }) => "Phong",
            (_, SpecularParams::Blinn { .. }) => "Blinn",
            (true, SpecularParams::None) => "Lambert",
            (false, SpecularParams::None) => "none",
        };
        let key = match case.lights.as_slice() {
            [one] => model(one).to_string(),
            many => format!("{} lights", many.len()),
        };
        for (backend, (u, without_p, got, want)) in [
            ("f32", contract_shares::<f32>(&case)),
            ("fixed", contract_shares::<Fx>(&case)),
        ] {
            if u <= 1.0 && without_p > 1.0 {
                *only_with_p.entry(format!("{backend} {key}")).or_insert(0) += 1;
            }
            let row = rows
                .entry((format!("{backend} {key}"), brdf))
                .or_insert((0, 0, 0.0, None));
            row.0 += 1;
            if u > 1.0 {
                row.1 += 1;
                if every_outside {
                    println!(
                        "outside #{number} {backend} {key} {brdf} ({u:.3}): got {got:?} want {want:?}\n{case:?}\n"
                    );
                }
                let punctual = case.lights.iter().all(|l| {
                    !matches!(
                        l,
                        LightParams::Sphere { .. }
                            | LightParams::Disk { .. }
                            | LightParams::Quad { .. }
                    )
                });
                if punctual {
                    outside += 1;
                }
            }
            if u > row.2 {
                row.2 = u;
                row.3 = Some((case.clone(), got, want));
            }
        }
    }
    println!("| backend, lights | BRDF | cases | outside | within | largest share of the bound |");
    println!("| --- | --- | --- | --- | --- | --- |");
    for ((k, brdf), (n, bad, worst, _)) in &rows {
        let within = 100.0 * (n - bad) as f64 / *n as f64;
        println!("| {k} | {brdf} | {n} | {bad} | {within:.3}% | {worst:.3} |");
    }
    if !only_with_p.is_empty() {
        let each: Vec<String> = only_with_p
            .iter()
            .map(|(k, n)| format!("{k} {n}"))
            .collect();
        println!(
            "\nwithin only with the area lights' conditioning term P: {}",
            each.join(", ")
        );
    }
    for ((k, brdf), (_, bad, worst, case)) in &rows {
        if *bad > 0 {
            let (case, got, want) = case.as_ref().unwrap();
            println!("\nworst {k} {brdf} ({worst:.3}): got {got:?} want {want:?}\n{case:?}");
        }
    }
    if outside > 0 {
        println!("\n{outside} cases of punctual lights outside the contract");
        std::process::exit(1);
    }
}
