#!/usr/bin/env bash
# The fuzz command: runs each cargo-fuzz target of host-tests/fuzz for SECONDS (default 60),
# starting from the seed corpus in the repo, after replaying every saved regression input.
#
#   scripts/fuzz.sh [--record] [--save-corpus] [SECONDS] [TARGET...]
#
# Targets: constructors, shade, scene, param_block, differential (all by default). Each starts from its
# seed corpus, host-tests/fuzz/corpus/TARGET.tar.gz (a minimised corpus, packed so that the
# repo holds one file a target); new inputs go to a temporary copy. A crash stops the run
# with its input saved under host-tests/fuzz/artifacts/ and the command that replays it
# (copy it into host-tests/fuzz/regressions/TARGET/ with the fix, and add a named test).
# --record: the figures of the run (executions, time) replace the table in
# docs/RELIABILITY.md. --save-corpus: the run's corpus, minimised (cargo fuzz cmin), replaces
# the seed corpus.
# scripts/test.sh runs a smoke: `scripts/fuzz.sh 8`.
#
# Needs cargo-fuzz (installed with cargo when missing) and a nightly toolchain for the
# sanitizer flags; without nightly it uses the pinned toolchain with RUSTC_BOOTSTRAP=1.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
cd "$root/host-tests"

record=false
save=false
while [ $# -gt 0 ]; do
    case "$1" in
        --record) record=true ;;
        --save-corpus) save=true ;;
        *) break ;;
    esac
    shift
done
seconds="${1:-60}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(constructors shade scene param_block differential)

if ! cargo fuzz --version > /dev/null 2>&1; then
    # A debug build: cargo-fuzz only starts cargo and libFuzzer, and it installs in 55 s
    # instead of 139 (2026-12-17, this machine, 2 cores).
    echo "-- installing cargo-fuzz 0.13.2 from crates.io (cargo install --debug)"
    cargo install cargo-fuzz --locked --version 0.13.2 --debug
fi
if rustup run nightly rustc --version > /dev/null 2>&1; then
    fuzz=(cargo +nightly fuzz)
    echo "-- toolchain: $(rustup run nightly rustc --version)"
else
    # No nightly on this machine: the pinned toolchain, allowed its unstable flags.
    export RUSTC_BOOTSTRAP=1
    fuzz=(cargo fuzz)
    echo "-- toolchain: $(rustc --version) with RUSTC_BOOTSTRAP=1 (no nightly found)"
fi

echo "-- building the fuzz targets (address sanitizer, debug assertions)"
"${fuzz[@]}" build --fuzz-dir fuzz

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
bin=fuzz/target/x86_64-unknown-linux-gnu/release
rows=()
for t in "${targets[@]}"; do
    regressions=(fuzz/regressions/"$t"/*)
    if [ -e "${regressions[0]}" ]; then
        echo "-- $t: replaying ${#regressions[@]} regression input(s)"
        "$bin/$t" "${regressions[@]}" > "$work/$t.replay" 2>&1 \
            || { cat "$work/$t.replay"; echo "error: a regression input of $t fails again"; exit 1; }
    fi
    mkdir -p "$work/corpus/$t" fuzz/artifacts/"$t"
    seeds=fuzz/corpus/"$t".tar.gz
    [ -f "$seeds" ] && tar -xzf "$seeds" -C "$work/corpus/$t"
    seeded=$(find "$work/corpus/$t" -type f | wc -l)
    extra=()
    options=(-max_total_time="$seconds" -print_final_stats=1 -artifact_prefix=fuzz/artifacts/"$t"/)
    if [ "$t" = scene ]; then
        extra=("$root/examples/scenes")
        options+=(-dict=fuzz/scene.dict)
    fi
    echo "-- $t: ${seconds} s from $seeded seed inputs"
    status=0
    "$bin/$t" "${options[@]}" "$work/corpus/$t" "${extra[@]}" > "$work/$t.log" 2>&1 || status=$?
    if [ "$status" != 0 ]; then
        tail -n 40 "$work/$t.log"
        echo "error: fuzz target $t failed (status $status); the input is under host-tests/fuzz/artifacts/$t/"
        echo "replay: (cd host-tests && ${fuzz[*]} run --fuzz-dir fuzz $t fuzz/artifacts/$t/<file>)"
        exit 1
    fi
    runs=$(sed -n 's/^Done \([0-9]*\) runs in \([0-9]*\) second.*/\1/p' "$work/$t.log")
    secs=$(sed -n 's/^Done \([0-9]*\) runs in \([0-9]*\) second.*/\2/p' "$work/$t.log")
    cov=$(grep -o 'cov: [0-9]*' "$work/$t.log" | tail -n 1 | cut -d' ' -f2)
    units=$(find "$work/corpus/$t" -type f | wc -l)
    echo "figure fuzz_${t}_runs $runs executions"
    echo "figure fuzz_${t}_seconds $secs s"
    echo "   $t: $runs executions in $secs s, no crash; coverage $cov edges, corpus $units inputs"
    rows+=("| \`$t\` | $runs | $secs | $cov | $units | none |")
    if $save; then
        # Minimise into a fresh folder, then pack it reproducibly (same files, same bytes).
        mkdir -p "$work/min/$t"
        "$bin/$t" -merge=1 "$work/min/$t" "$work/corpus/$t" > "$work/$t.merge" 2>&1
        tmp="$seeds.tmp"
        tar --sort=name --mtime=@0 --owner=0 --group=0 --numeric-owner -C "$work/min/$t" -cf - . | gzip -n -9 > "$tmp"
        mv "$tmp" "$seeds"
        echo "   $t: seed corpus saved, $(find "$work/min/$t" -type f | wc -l) inputs, $(stat -c %s "$seeds") bytes packed"
    fi
done

if $record; then
    doc="$root/docs/RELIABILITY.md"
    table="$work/table.md"
    {
        echo "<!-- fuzz: begin -->"
        flags="--record"
        $save && flags="$flags --save-corpus"
        echo "Last long run: \`scripts/fuzz.sh $flags $seconds\`, $(date -u +%Y-%m-%d), on commit $(git rev-parse --short HEAD), on this project's machine ($(nproc) cores), $(rustup run nightly rustc --version 2>/dev/null || rustc --version)."
        echo
        echo "| target | executions | seconds | coverage (edges) | corpus inputs | crashes |"
        echo "| --- | --- | --- | --- | --- | --- |"
        printf '%s\n' "${rows[@]}"
        echo "<!-- fuzz: end -->"
    } > "$table"
    python3 - "$doc" "$table" <<'PY'
import sys, pathlib
doc, table = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2]).read_text()
text = doc.read_text()
a, b = text.index("<!-- fuzz: begin -->"), text.index("<!-- fuzz: end -->") + len("<!-- fuzz: end -->\n")
tmp = doc.with_suffix(".tmp")
tmp.write_text(text[:a] + table + text[b:])
tmp.replace(doc)
PY
    echo "-- recorded in docs/RELIABILITY.md"
fi
echo "fuzz: ${#targets[@]} targets, no crash"
