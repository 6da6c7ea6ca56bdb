#!/usr/bin/env bash
# The test command (README): everything lightcore promises, checked from a clean clone.
# Installs what it needs itself: the toolchain's targets and components come from
# rust-toolchain.toml through rustup.
#
#   scripts/test.sh           everything (CI runs this)
#   scripts/test.sh --quick   the edit loop: format, clippy, the workspace's tests and docs/'s
#                             images (minutes)
set -euo pipefail
cd "$(dirname "$0")/.."

quick=false
[ "${1:-}" = --quick ] && quick=true

# Each step says when it starts, and how long the run has taken so far: where CI's time goes.
start=$SECONDS
step() { printf '\n== %s (at %d s)\n' "$*" $((SECONDS - start)); }

# Everything the run (and each tool it starts) writes to the temporary directory goes into one
# folder, removed when it ends, passed or not.
scratch="$(mktemp -d)"
export TMPDIR="$scratch"
trap 'rm -rf "$scratch"' EXIT

# README's main command and the examples' images in docs/: each must be what its command
# writes (a change to the kernel that moves a pixel fails here, in the quick tier too).
images() {
    step "README's main command: the gallery, which must match the image README shows"
    local gallery tmp
    gallery="$(mktemp -d)/gallery.png"
    cargo run --release -p lightcore-preview -- render -o "$gallery"
    cmp "$gallery" docs/gallery.png || { echo "docs/gallery.png is not what the command writes: regenerate it"; exit 1; }

    step "the examples' images in docs/ are what their commands write"
    tmp="$(mktemp -d)"
    cargo run -q --release -p lightcore-preview -- render examples/scenes/studio.json --backend all --size 240x180 -o "$tmp/studio.png" > /dev/null
    cmp "$tmp/studio.png" docs/studio.png || { echo "docs/studio.png is stale: regenerate it (README's command)"; exit 1; }
    cargo run -q --release -p lightcore-led-strip --example strip-png -- "$tmp/led-strip.png"
    cmp "$tmp/led-strip.png" docs/led-strip.png || { echo "docs/led-strip.png is stale: regenerate it"; exit 1; }
    cargo run -q --release -p lightcore-display --example sphere-png -- "$tmp/display.png"
    cmp "$tmp/display.png" docs/display.png || { echo "docs/display.png is stale: regenerate it"; exit 1; }
}

# lightcore's features but `std` (which takes the f32 square root from std): the tests run
# lightcore's own maths, as firmware does, and the bare-metal targets have no std. The std
# maths get a run of their own below.
but_std=$(sed -n '/^\[features\]/,/^\[/s/^\([a-z0-9-]*\) = .*/\1/p' core/Cargo.toml | grep -vx -e default -e std | paste -sd, -)
workspace_but_std=$(echo "$but_std" | sed 's/[^,]*/lightcore\/&/g')

if $quick; then
    step "quick: format, clippy, the workspace's tests, docs/ images (the full run adds targets, firmware, web, fuzzing, benchmarks)"
    cargo fmt --all --check
    cargo clippy --workspace --all-targets -- -D warnings
    cargo test --workspace --features "$workspace_but_std"
    images
    echo
    echo "Quick checks passed in $((SECONDS - start)) s (scripts/test.sh without --quick runs everything)."
    exit 0
fi

step "toolchain, targets and components from rust-toolchain.toml"
rustup toolchain install
rustc --version

step "format"
cargo fmt --all --check

step "clippy"
cargo clippy --workspace --all-targets -- -D warnings
cargo clippy -p lightcore --all-targets --all-features -- -D warnings
cargo clippy -p lightcore --all-targets --no-default-features -- -D warnings
# lightcore-vsqrt's function, and lightcore's path through it, exist on hard-float ARM only.
cargo clippy -p lightcore-vsqrt -p lightcore --target thumbv7em-none-eabihf -- -D warnings
# The fuzz crate is a workspace of its own with the same locked versions: in the main target
# directory it reuses the checks above rather than checking every dependency again.
(cd host-tests/fuzz && cargo fmt --check && CARGO_TARGET_DIR=../../target cargo clippy --all-targets -- -D warnings)

step "docs (broken links fail)"
RUSTDOCFLAGS="-D warnings" cargo doc -p lightcore --no-deps --all-features
# And the maintainers' view, with the private items (their links resolve in their modules).
RUSTDOCFLAGS="-D warnings" cargo doc -p lightcore --no-deps --all-features --document-private-items
RUSTDOCFLAGS="-D warnings" cargo doc -p lightcore-vsqrt --no-deps --target thumbv7em-none-eabihf

step "lightcore on every target: checked with default, all and no default features, built with all (but std)"
# A library's build adds only code generation to the check (generic code waits for a user);
# the firmware and the wasm modules below build and run release binaries with the default
# features and without them on each target, so the release build here is the one with all.
for target in thumbv6m-none-eabi thumbv7em-none-eabihf riscv32imc-unknown-none-elf wasm32-unknown-unknown; do
    echo "-- $target"
    cargo check -p lightcore --target "$target"
    cargo check -p lightcore --target "$target" --no-default-features
    cargo build -p lightcore --target "$target" --release --features "$but_std"
done

step "tests: unit, doc and host-tests (debug, so integer overflow would panic)"
cargo test --workspace --features "$workspace_but_std"
cargo test -p lightcore --no-default-features
echo "-- with lightcore's std (the f32 square root from std; release): every host test but the"
echo "   golden fixture's staleness, ignored there (the fixture holds lightcore's own f32 maths)"
cargo test -q --release -p lightcore-host-tests --features std
cargo test -q -p lightcore --lib --features std

step "the published crate: cargo package, the packaged crate's doc tests outside the workspace, the MSRV"
# No verify build: the packaged crate's doc tests below build it outside the workspace. With
# lightcore-vsqrt, which lightcore depends on for hard-float ARM targets and which is not on
# crates.io yet: packaged together, and patched in as if published.
cargo package -p lightcore-vsqrt -p lightcore --no-verify
root="$(pwd)"
pkg="$(mktemp -d)"
version=$(sed -n 's/^version = "\(.*\)"/\1/p' core/Cargo.toml)
vsqrt_version=$(sed -n 's/^version = "\(.*\)"/\1/p' core/vsqrt/Cargo.toml)
tar -xzf "target/package/lightcore-$version.crate" -C "$pkg"
tar -xzf "target/package/lightcore-vsqrt-$vsqrt_version.crate" -C "$pkg"
# The packaged crate's own artefacts cleaned first: on a second run on the same machine cargo
# reused the earlier build of it, its build script's tables too, though the sources had changed.
patch="patch.crates-io.lightcore-vsqrt.path=\"$pkg/lightcore-vsqrt-$vsqrt_version\""
(cd "$pkg/lightcore-$version" && CARGO_TARGET_DIR="$root/target/packaged" cargo clean -q -p lightcore --config "$patch" \
    && CARGO_TARGET_DIR="$root/target/packaged" cargo test -q --doc --all-features --config "$patch")
msrv=$(sed -n 's/^rust-version = "\(.*\)"/\1/p' Cargo.toml)
echo "-- installing Rust $msrv (minimal profile) for the MSRV check, if missing"
rustup toolchain install "$msrv" --profile minimal
cargo "+$msrv" check -p lightcore --all-features
cargo "+$msrv" check -p lightcore --no-default-features

images

step "on the metal: golden cases under QEMU, the no-panic link proof, the examples, sizes"
bash scripts/firmware.sh

step "in the browser: the wasm module (sizes), Node tests against f64, the page in Chromium"
bash scripts/web.sh

step "fuzzing, smoke: each cargo-fuzz target for a few seconds, after its regression inputs"
bash scripts/fuzz.sh 8

step "benchmarks, smoke mode: QEMU instruction counts, host and Node throughput (nothing rewritten)"
bash scripts/bench.sh --smoke

step "measured errors against f64 (the figures README quotes; 20000 samples per row here)"
cargo run -p lightcore-host-tests --release --bin error-report 20000

step "the area lights against the rendering integral (the table README quotes)"
cargo run -p lightcore-host-tests --release --bin area-report

echo
echo "All checks passed in $((SECONDS - start)) s."
