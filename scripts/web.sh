#!/usr/bin/env bash
# lightcore in the browser: builds the wasm module with and without simd128, shrinks both with
# wasm-opt, prints their sizes, writes the f64 fixture and the golden cases (from
# host-tests/fixtures/golden.json), and runs the Node and browser tests.
# Part of scripts/test.sh. `scripts/web.sh serve` builds and serves the demo on 127.0.0.1:8000;
# `scripts/web.sh build` only builds the modules.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
web="$root/examples/web"
# shellcheck source=need.sh
source "$root/scripts/need.sh"

need wasm-opt binaryen

# rustc's wasm32 target uses these post-MVP features; binaryen must be told.
features="--enable-sign-ext --enable-nontrapping-float-to-int --enable-bulk-memory --enable-mutable-globals --enable-reference-types --enable-multivalue"
mkdir -p "$web/pkg"
cd "$root/examples/wasm"
cargo fmt --check
cargo clippy --release -- -D warnings
cargo build --release
# The simd128 module is built for speed: rustc vectorises loops only at opt-level 2 and 3
# (not at "s"), so at "s" simd128 would change nothing. The plain module is built for size.
CARGO_PROFILE_RELEASE_OPT_LEVEL=3 RUSTFLAGS="-C target-feature=+simd128" cargo build --release --target-dir target/simd
raw="target/wasm32-unknown-unknown/release/lightcore_wasm.wasm"
raw_simd="target/simd/wasm32-unknown-unknown/release/lightcore_wasm.wasm"
wasm-opt -Oz $features "$raw" -o "$web/pkg/lightcore.wasm"
wasm-opt -O3 $features --enable-simd "$raw_simd" -o "$web/pkg/lightcore-simd.wasm"
size() { stat -c %s "$1"; }
echo "figure wasm_size $(size "$web/pkg/lightcore.wasm") bytes"
echo "figure wasm_size_simd128 $(size "$web/pkg/lightcore-simd.wasm") bytes"
echo "figure wasm_size_before_wasm_opt $(size "$raw") bytes"
echo "figure wasm_size_simd128_before_wasm_opt $(size "$raw_simd") bytes"

[ "${1:-}" = "build" ] && exit 0
if [ "${1:-}" = "serve" ]; then
    echo "open http://127.0.0.1:8000/ (Ctrl-C to stop)"
    cd "$web" && exec python3 -m http.server 8000 --bind 127.0.0.1
fi

cd "$root"
cargo run -q --release -p lightcore-host-tests --bin wasm-fixture -- "$web/pkg/fixture.json"
need chromium chromium
cd "$web"
npm ci --no-audit --no-fund --loglevel=error
# The wrapper's types (lightcore.d.ts) against a consumer, as `tsc --strict` checks a page.
npx tsc -p tsconfig.json
echo "-- lightcore.d.ts: tsc --strict accepts types/consumer.ts"
node --test test/
