//! Writes the golden fixture, `host-tests/fixtures/golden.json`: the inputs of the golden
//! cases and the fixed-point bits this machine computes for them, which every target must
//! reproduce (see `lightcore_host_tests::golden`).
//!
//! `cargo run -p lightcore-host-tests --bin golden-fixture`

use lightcore_host_tests::golden::{fixture_path, generate, to_json};

fn main() -> std::io::Result<()> {
    // The fixture holds lightcore's own f32 maths, as firmware without an FPU runs them.
    if cfg!(feature = "std") {
        eprintln!(
            "error: built with the feature `std` (std's square root): the golden fixture holds \
             lightcore's own f32 maths; run it without `--features std` (or `--all-features`)"
        );
        std::process::exit(2);
    }
    let cases = generate();
    let path = fixture_path();
    // Whole or not at all: write beside it, then rename over it.
    let tmp = path.with_extension("json.tmp");
    std::fs::write(&tmp, to_json(&cases))?;
    std::fs::rename(&tmp, &path)?;
    println!("wrote {}: {} cases", path.display(), cases.len());
    Ok(())
}
