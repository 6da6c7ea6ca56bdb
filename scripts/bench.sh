#!/usr/bin/env bash
# The benchmarks: instructions per light-shade on emulated Cortex-M0 and Cortex-M4F (QEMU with
# -icount shift=0, read from SysTick), lightcore's flash share, host throughput against a glam
# loop, and wasm against JavaScript in Node. Prints one line per figure as
# `figure NAME VALUE UNIT`, then writes BENCHMARKS.md from scripts/BENCHMARKS.template.md
# (each `{{NAME}}` there is the figure NAME). `--smoke` measures every figure once, quickly, and
# rewrites nothing (the test command runs that, so the figures do not rot).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=need.sh
source "$here/need.sh"
need qemu-system-arm qemu-system-arm
smoke=false
[ "${1:-}" = "--smoke" ] && smoke=true
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
figures="$work/figures"
touch "$figures"
cd "$here/../examples/firmware"

# bench TARGET MACHINE CORE FACTOR [SUFFIX FEATURES TARGET_DIR]: FACTOR instructions per
# SysTick tick under icount; SUFFIX is added to each figure's name. The builds share one target
# directory (as in firmware.sh: cargo keeps each variant's artifacts apart there), but for
# RUSTC_BOOTSTRAP=1 (firmware.sh's target/float-math).
bench() {
    local dir=${7:-target}
    cargo build -q --release --target "$1" --bin bench --features "bench${6:-}" --target-dir "$dir"
    timeout 300 qemu-system-arm -machine "$2" -icount shift=0 -nographic \
        -semihosting-config enable=on,target=native -kernel "$dir/$1/release/bench" > "$work/qemu.log" 2>&1
    awk -v core="$3" -v k="$4" -v suffix="${5:-}" '$1 == "ticks" {
        printf "figure instructions_%s_%s%s %.0f instructions\n", core, $2, suffix, ($3 - $4) * k / $5
    }' "$work/qemu.log" | tee -a "$figures"
}
bench thumbv6m-none-eabi microbit cortex-m0 62.5
bench thumbv7em-none-eabihf mps2-an386 cortex-m4f 40
# Through a `Shader` made once (`Shader::shade`), as a loop over many points uses it: a build
# of its own, as a firmware holding both paths compiles each differently.
bench thumbv6m-none-eabi microbit cortex-m0 62.5 _prepared ,prepared
bench thumbv7em-none-eabihf mps2-an386 cortex-m4f 40 _prepared ,prepared
# The f32 backend with the hardware square root (`--cfg lightcore_float_math`, which needs
# nightly's `core_float_math`: RUSTC_BOOTSTRAP=1 lets the pinned stable compiler build it).
RUSTC_BOOTSTRAP=1 RUSTFLAGS="-C link-arg=-Tlink.x --cfg lightcore_float_math" \
    bench thumbv7em-none-eabihf mps2-an386 cortex-m4f 40 _hardware_sqrt "" target/float-math \
    | grep '_f32_hardware_sqrt'
# As a user's own firmware may build it: the compiler's default release profile (opt-level 3,
# no LTO, 16 codegen units). Without LTO the no-panic proof does not hold (panic paths of
# other crates stay in), so this build's panic handler exits instead (`exit-on-panic`).
for core in "thumbv6m-none-eabi microbit cortex-m0 62.5" "thumbv7em-none-eabihf mps2-an386 cortex-m4f 40"; do
    # shellcheck disable=SC2086
    CARGO_PROFILE_RELEASE_OPT_LEVEL=3 CARGO_PROFILE_RELEASE_LTO=false CARGO_PROFILE_RELEASE_CODEGEN_UNITS=16 \
        bench $core _default_profile ,exit-on-panic
done
value() { awk -v n="$1" '$2 == n { print $3 }' "$figures"; }
awk -v f="$(value instructions_cortex-m0_point+lambert+blinn_f32)" -v x="$(value instructions_cortex-m0_point+lambert+blinn_fixed)" \
    'BEGIN { printf "figure instructions_cortex-m0_point+lambert+blinn_fixed_speedup_over_f32 %.2f times\n", f / x }' | tee -a "$figures"

# Flash: the size probe with lightcore minus without (firmware.sh prints the figures and a table).
bash "$here/firmware.sh" --sizes-only > "$work/sizes"
grep '^figure' "$work/sizes" | tee -a "$figures"
# The two tables: five columns (the run-time probe), two (the scene made at compile time).
grep -E '^\| (thumb|riscv)' "$work/sizes" | awk -F'|' 'NF == 8' > "$work/sizes.table"
grep -E '^\| (thumb|riscv)' "$work/sizes" | awk -F'|' 'NF == 4' > "$work/sizes_const.table"

# Host throughput, one core (criterion), and the ratios to the glam loop (alternating runs):
# with lightcore's `std`, as a host user builds it, then the ratios without it.
cd "$here/.."
if $smoke; then
    cargo bench -q -p lightcore-host-tests --features std --bench throughput -- --test | grep '^figure' | tee -a "$figures"
    cargo bench -q -p lightcore-host-tests --bench throughput -- --test --ratios-only | grep '^figure' | tee -a "$figures"
else
    cargo bench -q -p lightcore-host-tests --features std --bench throughput | grep '^figure' | tee -a "$figures"
    cargo bench -q -p lightcore-host-tests --bench throughput -- --ratios-only | grep '^figure' | tee -a "$figures"
fi

# wasm against JavaScript in Node; the modules (and their sizes) from scripts/web.sh.
bash "$here/web.sh" build | grep '^figure' | tee -a "$figures"
if $smoke; then
    node examples/web/bench.mjs --smoke | tee -a "$figures"
    exit 0
fi
node examples/web/bench.mjs | tee -a "$figures"

# Where the instructions go: QEMU logs every executed block of a 200-shade run of the profile
# build (point + Lambert + Blinn), and profile.py sums them per function.
cd "$here/../examples/firmware"
need addr2line binutils
profile() { # profile TARGET MACHINE [--lines]: per function, or per source line
    cargo build -q --release --target "$1" --bin bench --features profile
    timeout 600 qemu-system-arm -machine "$2" -icount shift=0 -nographic -semihosting-config enable=on,target=native \
        -d in_asm,exec,nochain -D "$work/trace.log" -kernel "target/$1/release/bench" > /dev/null
    if [ "${3:-}" = --lines ]; then
        python3 profile.py "$work/trace.log" --lines "target/$1/release/bench"
    else
        python3 profile.py "$work/trace.log"
    fi
    rm -f "$work/trace.log"
}
profile thumbv6m-none-eabi microbit > "$work/profile_m0"
# On the Cortex-M4F everything is inlined into the benchmark loop: per source line.
profile thumbv7em-none-eabihf mps2-an386 --lines > "$work/profile_m4f"

# BENCHMARKS.md from its template: figures by name, and what describes this machine and run.
{
    echo "date $(date -u +%F)"
    # The commit measured, and whether the tree had changes beside it.
    echo "commit $(git -C "$here/.." rev-parse --short HEAD)$(git -C "$here/.." diff --quiet HEAD -- core examples host-tests scripts || echo ' with uncommitted changes')"
    echo "machine $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')"
    echo "qemu $(qemu-system-arm --version | head -1)"
    echo "node $(node --version)"
} > "$work/about"
python3 - "$here/BENCHMARKS.template.md" "$here/../BENCHMARKS.md" "$figures" "$work" <<'PY'
import re, sys
template, out, figures, work = sys.argv[1:]
values = {}
for line in open(figures):
    parts = line.split()
    if len(parts) >= 3 and parts[0] == "figure":
        values[parts[1]] = parts[2]
for line in open(f"{work}/about"):
    key, _, rest = line.rstrip("\n").partition(" ")
    values[key] = rest
for name in ["profile_m0", "profile_m4f", "sizes.table", "sizes_const.table"]:
    values[name] = open(f"{work}/{name}").read().rstrip("\n")

def met(m):
    # {{met NAME OP LIMIT}}: whether the figure meets its goal, and by how much it misses.
    name, op, limit = m.group(1), m.group(2), float(m.group(3))
    v = float(values[name])
    if (v <= limit) if op == "<=" else (v >= limit):
        return "yes"
    return f"no: {v / limit:.2f} times the goal" if op == "<=" else f"no: {v / limit:.2f} of the goal"

text = open(template).read()
text = re.sub(r"\{\{met ([^ }]+) (<=|>=) ([0-9.]+)\}\}", met, text)
missing = set()
def figure(m):
    if m.group(1) not in values:
        missing.add(m.group(1))
        return "?"
    return values[m.group(1)]
text = re.sub(r"\{\{([^ }]+)\}\}", figure, text)
if missing:
    sys.exit("BENCHMARKS.template.md names figures no command printed: " + ", ".join(sorted(missing)))
open(out + ".tmp", "w").write(text)
import os
os.replace(out + ".tmp", out)
PY
echo "wrote BENCHMARKS.md"
