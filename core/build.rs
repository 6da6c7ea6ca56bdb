//! Generates the output-encoding tables from their f64 definitions, so the tables in the
//! binary cannot drift from the formulas (host-tests checks every code against f64 as well).

use std::fmt::Write as _;
use std::{env, fs, path::PathBuf};

/// sRGB decoding (IEC 61966-2-1): encoded value to linear.
fn srgb_to_linear(e: f64) -> f64 {
    if e <= 0.04045 {
        e / 12.92
    } else {
        ((e + 0.055) / 1.055).powf(2.4)
    }
}

fn gamma22_to_linear(e: f64) -> f64 {
    e.powf(2.2)
}

/// The most thresholds `Curve::bucketed` looks at from a bucket's first code
/// (src/output/encode.rs).
const STEPS: usize = 3;

/// For each code k in 1..=255, the smallest linear value (as a Q0.24 key) that rounds to at
/// least k: ceil(decode((k - 0.5) / 255) · 2^24). Then the curve's buckets (`Curve` in
/// src/output/encode.rs): each octave of keys from the one of the first threshold (at least 5)
/// up to 2^24, cut into 32, and for each bucket how many thresholds lie below it (its first
/// code).
fn thresholds(name: &str, decode: fn(f64) -> f64, out: &mut String) {
    let table: Vec<u32> = (1..=255u32)
        .map(|k| (decode((k as f64 - 0.5) / 255.0) * 16_777_216.0).ceil() as u32)
        .collect();
    assert!(table.windows(2).all(|w| w[0] <= w[1]));
    // Three bytes each on `lightcore_no_clz` cores (below).
    assert!(table.iter().all(|&t| t < 1 << 24));
    // The bucket formula takes the five bits below a key's top one.
    let low = (31 - table[0].leading_zeros()).max(5);
    let buckets = ((24 - low) * 32) as usize;
    writeln!(out, "pub(crate) static {name}: Curve<{buckets}> = Curve {{").unwrap();
    // Each representation only where it is used: a static's fields are linked with it.
    let cfg = "#[cfg(any(not(lightcore_no_clz), test))]";
    writeln!(out, "    {cfg}\n    thresholds: padded([").unwrap();
    for t in &table {
        writeln!(out, "        {t},").unwrap();
    }
    writeln!(out, "    ]),").unwrap();
    let compact = "#[cfg(any(lightcore_no_clz, test))]";
    writeln!(out, "    {compact}\n    low_halves: [").unwrap();
    for t in &table {
        writeln!(out, "        {},", t & 0xFFFF).unwrap();
    }
    writeln!(out, "    ],").unwrap();
    writeln!(out, "    {compact}\n    high_bytes: [").unwrap();
    for t in &table {
        writeln!(out, "        {},", t >> 16).unwrap();
    }
    writeln!(out, "    ],").unwrap();
    // The buckets only where they are used (not on `lightcore_no_clz` cores, where they
    // would cost flash).
    writeln!(out, "    {cfg}\n    low_octave: {low},").unwrap();
    writeln!(out, "    {cfg}\n    first_codes: [").unwrap();
    // The keys below 2^low are looked up from code 0.
    let mut widest = table.iter().filter(|&&t| t < 1 << low).count();
    for e in low..24 {
        for m in 0..32u32 {
            let lo = (32 + m) << (e - 5);
            let hi = (33 + m) << (e - 5);
            let below = table.iter().filter(|&&t| t < lo).count();
            let inside = table.iter().filter(|&&t| lo <= t && t < hi).count();
            widest = widest.max(inside);
            writeln!(out, "        {below},").unwrap();
        }
    }
    writeln!(out, "    ],").unwrap();
    writeln!(out, "}};").unwrap();
    assert!(widest <= STEPS, "{name}: {widest} thresholds in one bucket");
}

/// For each sRGB code k, its linear value: as f32 (rounded to nearest) and as Q12.20 bits
/// (rounded to nearest), for `Rgb::from_srgb8`.
fn decoded(out: &mut String) {
    writeln!(out, "pub(crate) static SRGB_DECODED_F32: [f32; 256] = [").unwrap();
    for k in 0..=255u32 {
        writeln!(out, "    {:e},", srgb_to_linear(k as f64 / 255.0) as f32).unwrap();
    }
    writeln!(out, "];").unwrap();
    writeln!(out, "pub(crate) static SRGB_DECODED_Q20: [i32; 256] = [").unwrap();
    for k in 0..=255u32 {
        let bits = (srgb_to_linear(k as f64 / 255.0) * 1_048_576.0).round() as i32;
        writeln!(out, "    {bits},").unwrap();
    }
    writeln!(out, "];").unwrap();
}

fn main() {
    let out_dir = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    let cfg = "#[cfg(any(not(lightcore_no_clz), test))]";
    let mut out = format!("{cfg}\npub(crate) const STEPS: usize = {STEPS};\n");
    writeln!(out, "{cfg}\npub(crate) const PAD: usize = STEPS;").unwrap();
    thresholds("SRGB_THRESHOLDS", srgb_to_linear, &mut out);
    thresholds("GAMMA22_THRESHOLDS", gamma22_to_linear, &mut out);
    fs::write(out_dir.join("encode_tables.rs"), out).unwrap();
    // The decoding tables are the number layer's (`Rgb::from_srgb8`), the encoders the output's.
    let mut out = String::new();
    decoded(&mut out);
    fs::write(out_dir.join("srgb_decoded.rs"), out).unwrap();

    // ARMv6-M (Cortex-M0, M0+, M1) and ARMv8-M Baseline (Cortex-M23) have only a 32 × 32 → 32
    // multiply: there a 64-bit product is a call to `__aeabi_lmul`, so the fixed-point backend
    // builds its wide products from 16-bit halves (the same bits; `fixed_point::wide`). Stable
    // Rust does not expose ARM target features to `cfg`, hence the target name.
    println!("cargo::rustc-check-cfg=cfg(lightcore_short_multiplier)");
    // Set by the user (RUSTFLAGS, on nightly): the f32 backend's `core::f32::math::sqrt`.
    println!("cargo::rustc-check-cfg=cfg(lightcore_float_math)");
    let target = env::var("TARGET").unwrap_or_default();
    let short_multiplier = target.starts_with("thumbv6m") || target.starts_with("thumbv8m.base");
    if short_multiplier {
        println!("cargo::rustc-cfg=lightcore_short_multiplier");
    }
    // Cores without a count-leading-zeros instruction: those and RISC-V without Zbb (the
    // ESP32-C3's riscv32imc), where `leading_zeros` is a routine. The 8-bit encoders use a
    // binary search there rather than their bucket tables (`output::encode`).
    println!("cargo::rustc-check-cfg=cfg(lightcore_no_clz)");
    let arch = env::var("CARGO_CFG_TARGET_ARCH").unwrap_or_default();
    let features = env::var("CARGO_CFG_TARGET_FEATURE").unwrap_or_default();
    let zbb = features.split(',').any(|f| f == "zbb");
    if short_multiplier || (arch.starts_with("riscv") && !zbb) {
        println!("cargo::rustc-cfg=lightcore_no_clz");
    }
    println!("cargo::rerun-if-changed=build.rs");
}
