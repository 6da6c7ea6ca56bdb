//! Prints the measured errors of every light model, BRDF and whole-scene shade, per
//! backend, against the f64 reference: the figures README quotes.
//!
//! `cargo run -p lightcore-host-tests --release --bin error-report [CASES]`
//! (CASES per row, default 100000; the sampling is deterministic, so figures repeat).

use lightcore::{Encoding, Fx, Scalar};
use lightcore_host_tests::domain::{BrdfKind, Model, brdf_case, light_case, shade_case};
use lightcore_host_tests::measure::{
    Bound, Path, Stats, brdf_values, error3, light_values, rgb64, shade_by,
};
use lightcore_host_tests::reference::{Amplified, amplification, encode};

const ENCODINGS: [Encoding; 3] = [Encoding::Linear, Encoding::Srgb, Encoding::Gamma22];
use lightcore_host_tests::{F32_BOUND, FX_BOUND};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;

fn sample<T: std::fmt::Debug>(s: &impl Strategy<Value = T>, runner: &mut TestRunner) -> T {
    s.new_tree(runner).expect("strategy draws").current()
}

/// One table row: the plain errors, the share of samples within the plain bound, and the
/// largest share of the asserted bound used.
fn row(what: &str, backend: &str, errors: &Stats, ratios: &Stats) {
    let used = ratios.max();
    let plain = if backend == "f32" {
        F32_BOUND.base
    } else {
        FX_BOUND.base
    };
    println!(
        "| {what} | {backend} | {} | {:.2e} | {:.2e} | {:.3}% | {:.2}{} |",
        errors.len(),
        errors.max(),
        errors.quantile(0.999),
        100.0 * errors.share_at_most(plain),
        used,
        if used <= 1.0 { "" } else { " EXCEEDS" }
    );
}

fn light_rows<S: Scalar>(backend: &str, bound: Bound, cases: usize) {
    for model in Model::ALL {
        let strategy = light_case(model);
        let mut runner = TestRunner::deterministic();
        let (mut dir, mut dir_ratio) = (Stats::default(), Stats::default());
        let (mut int, mut int_ratio) = (Stats::default(), Stats::default());
        for _ in 0..cases {
            let (light, x) = sample(&strategy, &mut runner);
            let v = light_values::<S>(&light, x);
            let a = amplification(Amplified::Light(&light, x));
            dir.push(error3(v.direction, v.want_direction));
            dir_ratio.push(bound.ratio(v.direction, v.want_direction, 0.0));
            int.push(error3(v.intensity, v.want_intensity));
            int_ratio.push(bound.ratio(v.intensity, v.want_intensity, a));
        }
        row(
            &format!("{} intensity", model.name()),
            backend,
            &int,
            &int_ratio,
        );
        row(
            &format!("{} direction", model.name()),
            backend,
            &dir,
            &dir_ratio,
        );
    }
}

fn brdf_rows<S: Scalar>(backend: &str, bound: Bound, cases: usize) {
    for kind in BrdfKind::ALL {
        let strategy = brdf_case(kind);
        let mut runner = TestRunner::deterministic();
        let (mut errors, mut ratios) = (Stats::default(), Stats::default());
        for _ in 0..cases {
            let (m, lx, n, wr) = sample(&strategy, &mut runner);
            let (got, want) = brdf_values::<S>(&m, lx, n, wr);
            errors.push(error3(got, want));
            ratios.push(bound.ratio(got, want, amplification(Amplified::Brdf(&m))));
        }
        row(kind.name(), backend, &errors, &ratios);
    }
}

/// Shade errors, and for each encoding the share of 8-bit codes equal to f64's and the
/// largest code difference.
fn shade_rows<S: Scalar>(backend: &str, bound: Bound, cases: usize, path: Path) -> [(f64, i32); 3] {
    let strategy = shade_case(8);
    let mut runner = TestRunner::deterministic();
    let (mut stats, mut ratios) = (Stats::default(), Stats::default());
    let mut equal = [0usize; 3];
    let mut worst = [0i32; 3];
    let mut total = 0usize;
    for _ in 0..cases {
        let case = sample(&strategy, &mut runner);
        let (got, want) = shade_by::<S>(&case, path);
        let a = amplification(Amplified::Shade(
            &case.lights,
            &case.material,
            case.position,
        ));
        stats.push(error3(rgb64(got), want));
        ratios.push(bound.ratio(rgb64(got), want, a));
        for (k, enc) in ENCODINGS.iter().enumerate() {
            let codes = got.to_rgb8(*enc);
            for c in 0..3 {
                let diff = (codes[c] as i32 - encode(*enc, want[c]) as i32).abs();
                equal[k] += (diff == 0) as usize;
                worst[k] = worst[k].max(diff);
            }
        }
        total += 3;
    }
    let what = match path {
        Path::LightSet => "shade, 1 to 8 lights (LightSet::shade)",
        Path::Shader => "shade, 1 to 8 lights (Shader)",
    };
    row(what, backend, &stats, &ratios);
    let mut out = [(0.0, 0); 3];
    for k in 0..3 {
        out[k] = (100.0 * equal[k] as f64 / total as f64, worst[k]);
    }
    out
}

fn main() {
    let cases: usize = std::env::args()
        .nth(1)
        .map(|a| a.parse().expect("CASES is a whole number"))
        .unwrap_or(100_000);
    println!(
        "error = |lightcore - f64| / max(1, |f64|); {cases} samples per row, {} for shade.",
        cases / 4
    );
    println!(
        "plain bound: f32 1e-5, fixed 2^-9. asserted bound: f32 1e-5 * max(1, |f64|) + 4 * 2^-24 * A,"
    );
    println!(
        "fixed 2^-9 * max(1, |f64|) + 4 * 2^-20 * A, where A is the case's amplification of a cosine's rounding."
    );
    println!();
    println!(
        "| case | backend | samples | max error | 99.9th percentile | within plain bound | asserted bound used |"
    );
    println!("| --- | --- | --- | --- | --- | --- | --- |");
    light_rows::<f32>("f32", F32_BOUND, cases);
    light_rows::<Fx>("fixed", FX_BOUND, cases);
    brdf_rows::<f32>("f32", F32_BOUND, cases);
    brdf_rows::<Fx>("fixed", FX_BOUND, cases);
    let f32_codes = shade_rows::<f32>("f32", F32_BOUND, cases / 4, Path::LightSet);
    let fx_codes = shade_rows::<Fx>("fixed", FX_BOUND, cases / 4, Path::LightSet);
    shade_rows::<f32>("f32", F32_BOUND, cases / 4, Path::Shader);
    shade_rows::<Fx>("fixed", FX_BOUND, cases / 4, Path::Shader);
    println!();
    println!(
        "| 8-bit encoding of the shaded colour | backend | equal to f64 | largest difference |"
    );
    println!("| --- | --- | --- | --- |");
    for (backend, codes) in [("f32", f32_codes), ("fixed", fx_codes)] {
        for (name, (pct, worst)) in ["linear", "sRGB", "gamma 2.2"].iter().zip(codes) {
            println!("| {name} | {backend} | {pct:.3}% | {worst} |");
        }
    }
}
