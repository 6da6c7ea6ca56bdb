#!/usr/bin/env bash
# lightcore in the browser: builds the npm package's four wasm modules (examples/web/package),
# prints their sizes, writes the f64 fixture and the golden cases (from
# host-tests/fixtures/golden.json), and runs the Node and browser tests (which pack the
# package, install it into a scratch project and use it there).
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
mkdir -p "$web/pkg" "$web/package/wasm"
cd "$root/examples/wasm"
cargo fmt --check
cargo clippy --release -- -D warnings
cargo clippy --release --no-default-features --features batch -- -D warnings
# Four modules: the full one (both backends, every light model) and the small one (f32, the
# punctual lights), each plain (point by point, opt-level "s", wasm-opt -Oz: for size) and
# with simd128 (the batch path at opt-level 3, wasm-opt -O3: for speed; rustc vectorises
# loops only at opt-levels 2 and 3). The package loads the simd128 one where the engine has it.
stack="-C link-arg=-zstack-size=65536" # as .cargo/config.toml, which RUSTFLAGS replaces
# One target directory: cargo keeps each module's artifacts (features, flags, opt-level) apart
# there and builds the dependencies they share once; only the module in release/ is replaced.
module=target/wasm32-unknown-unknown/release/lightcore_wasm.wasm
build() { # build NAME SIMD CARGO-ARGS...
    local name=$1 simd=$2; shift 2
    local dir="target/modules/$name"
    mkdir -p "$dir"
    if [ "$simd" = simd ]; then
        CARGO_PROFILE_RELEASE_OPT_LEVEL=3 RUSTFLAGS="-C target-feature=+simd128 $stack" \
            cargo build -q --release --features batch "$@"
        wasm-opt -O3 $features --enable-simd "$module" -o "$web/package/wasm/$name.wasm"
    else
        cargo build -q --release "$@"
        wasm-opt -Oz $features "$module" -o "$web/package/wasm/$name.wasm"
    fi
    cp "$module" "$dir/before-wasm-opt.wasm"
}
build lightcore plain
build lightcore-simd simd
build lightcore-f32 plain --no-default-features
build lightcore-f32-simd simd --no-default-features
size() { stat -c %s "$1"; }
for pair in "lightcore wasm_size" "lightcore-simd wasm_size_simd128" "lightcore-f32 wasm_size_f32_punctual" "lightcore-f32-simd wasm_size_f32_punctual_simd128"; do
    read -r file figure <<< "$pair"
    echo "figure $figure $(size "$web/package/wasm/$file.wasm") bytes"
    echo "figure ${figure}_before_wasm_opt $(size "target/modules/$file/before-wasm-opt.wasm") bytes"
done
small=$(size "$web/package/wasm/lightcore-f32.wasm")
[ "$small" -le 16384 ] || { echo "error: lightcore-f32.wasm is $small bytes, more than 16 KiB"; exit 1; }
cp "$root/LICENSE-MIT" "$root/LICENSE-APACHE" "$web/package/"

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
# The package's types (package/index.d.ts) against a consumer, as `tsc --strict` checks a page
# (test/package.test.mjs checks the same consumer against the installed package).
npx tsc -p tsconfig.json
echo "-- package/index.d.ts: tsc --strict accepts types/consumer.ts"
node --test test/*.test.mjs
