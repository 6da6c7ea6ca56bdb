#!/usr/bin/env bash
# The benchmarks: instructions per light-shade on emulated Cortex-M0 and Cortex-M4F (QEMU with
# -icount shift=0, read from SysTick), and lightcore's flash share. Prints one line per figure
# as `figure NAME VALUE UNIT` and rewrites BENCHMARKS.md; `--smoke` runs them and prints the
# figures without rewriting anything (the test command runs that, so they do not rot).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=need.sh
source "$here/need.sh"
need qemu-system-arm qemu-system-arm
smoke=false
[ "${1:-}" = "--smoke" ] && smoke=true
cd "$here/../examples/firmware"

figures=$(mktemp)
# bench TARGET MACHINE CORE FACTOR: FACTOR instructions per SysTick tick under icount.
bench() {
    cargo build -q --release --target "$1" --bin bench --features bench
    local log; log=$(mktemp)
    timeout 300 qemu-system-arm -machine "$2" -icount shift=0 -nographic \
        -semihosting-config enable=on,target=native -kernel "target/$1/release/bench" > "$log" 2>&1
    awk -v core="$3" -v k="$4" '$1 == "ticks" {
        printf "figure instructions_%s_%s %.0f instructions\n", core, $2, ($3 - $4) * k / $5
    }' "$log" | tee -a "$figures"
}
bench thumbv6m-none-eabi microbit cortex-m0 62.5
bench thumbv7em-none-eabihf mps2-an386 cortex-m4f 40

# Host throughput, one core (criterion): lightcore's batch paths against a glam scalar loop.
cd "$here/.."
if $smoke; then
    cargo bench -q -p lightcore-host-tests --bench throughput -- --test
else
    cargo bench -q -p lightcore-host-tests --bench throughput | grep '^figure' | tee -a "$figures"
fi

# wasm against JavaScript in Node (the modules are built by scripts/web.sh).
[ -f examples/web/pkg/lightcore.wasm ] || bash "$here/web.sh" build
if $smoke; then
    node examples/web/bench.mjs --smoke
    exit 0
fi
node examples/web/bench.mjs | tee -a "$figures"
cd "$here/../examples/firmware"

# Where the instructions go: QEMU logs every executed block of a 200-shade run of the profile
# build (point + Lambert + Blinn), and profile.py sums them per function.
profile() { # profile TARGET MACHINE
    cargo build -q --release --target "$1" --bin bench --features profile --target-dir target/profile
    local log; log=$(mktemp)
    timeout 600 qemu-system-arm -machine "$2" -icount shift=0 -nographic -semihosting-config enable=on,target=native \
        -d in_asm,exec,nochain -D "$log" -kernel "target/profile/$1/release/bench" > /dev/null
    python3 profile.py "$log"
    rm -f "$log"
}
profile_m0=$(profile thumbv6m-none-eabi microbit)
profile_m4f=$(profile thumbv7em-none-eabihf mps2-an386)

sizes=$(bash "$here/firmware.sh" --sizes-only | grep -E '^\| (thumb|riscv)')
value() { awk -v n="$1" '$2 == n { print $3 }' "$figures"; }
met() { # met VALUE LIMIT: yes when VALUE <= LIMIT
    awk -v v="$1" -v l="$2" 'BEGIN { if (v <= l) print "yes"; else printf "no: %.1f times the goal\n", v / l }'
}
flash_m0=$(echo "$sizes" | awk -F'|' '$2 ~ /thumbv6m/ && $3 ~ /fixed/ { gsub(/ /, "", $4); print $4 }')
m0_fixed=$(value instructions_cortex-m0_point+lambert+blinn_fixed)
m0_f32=$(value instructions_cortex-m0_point+lambert+blinn_f32)
ratio=$(awk -v f="$m0_f32" -v x="$m0_fixed" 'BEGIN { printf "%.2f", f / x }')
host_ratio=$(awk -v a="$(value host_f32_batch_8_lights)" -v b="$(value host_glam_scalar_8_lights)" 'BEGIN { printf "%.2f", a / b }')
cat > "$here/../BENCHMARKS.md" <<MD
# Benchmarks

Measured by \`scripts/bench.sh\` on $(date -u +%F), on this machine: $(nproc) cores,
$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'), $(qemu-system-arm --version | head -1).
Instruction counts are exact and repeat run to run: QEMU counts instructions (\`-icount
shift=0\`), and SysTick (clock source: the core) ticks once every 62.5 instructions on
\`microbit\` and every 40 on \`mps2-an386\`. Each figure is over 1000 shades of one light at
one point through \`LightSet::shade\`, minus the same loop without the shading
(\`examples/firmware/src/bin/bench.rs\`).

## Instructions per light-shade

| case | Cortex-M0 fixed | Cortex-M0 f32 (soft float) | Cortex-M4F f32 | Cortex-M4F fixed |
| --- | --- | --- | --- | --- |
| directional + Lambert | $(value instructions_cortex-m0_directional+lambert_fixed) | $(value instructions_cortex-m0_directional+lambert_f32) | $(value instructions_cortex-m4f_directional+lambert_f32) | $(value instructions_cortex-m4f_directional+lambert_fixed) |
| point (beta 2) + Lambert + Blinn (32) | $(value instructions_cortex-m0_point+lambert+blinn_fixed) | $(value instructions_cortex-m0_point+lambert+blinn_f32) | $(value instructions_cortex-m4f_point+lambert+blinn_f32) | $(value instructions_cortex-m4f_point+lambert+blinn_fixed) |
| spot + Lambert + Blinn (32) | $(value instructions_cortex-m0_spot+lambert+blinn_fixed) | $(value instructions_cortex-m0_spot+lambert+blinn_f32) | $(value instructions_cortex-m4f_spot+lambert+blinn_f32) | $(value instructions_cortex-m4f_spot+lambert+blinn_fixed) |
| point with range + hemisphere ambient + Lambert + Blinn (32) | $(value instructions_cortex-m0_ranged-point+hemisphere+lambert+blinn_fixed) | $(value instructions_cortex-m0_ranged-point+hemisphere+lambert+blinn_f32) | $(value instructions_cortex-m4f_ranged-point+hemisphere+lambert+blinn_f32) | $(value instructions_cortex-m4f_ranged-point+hemisphere+lambert+blinn_fixed) |
| sphere light + Lambert + Blinn (32) | $(value instructions_cortex-m0_sphere+lambert+blinn_fixed) | $(value instructions_cortex-m0_sphere+lambert+blinn_f32) | $(value instructions_cortex-m4f_sphere+lambert+blinn_f32) | $(value instructions_cortex-m4f_sphere+lambert+blinn_fixed) |
| disk light + Lambert + Blinn (32) | $(value instructions_cortex-m0_disk+lambert+blinn_fixed) | $(value instructions_cortex-m0_disk+lambert+blinn_f32) | $(value instructions_cortex-m4f_disk+lambert+blinn_f32) | $(value instructions_cortex-m4f_disk+lambert+blinn_fixed) |
| quad light + Lambert + Blinn (32) | $(value instructions_cortex-m0_quad+lambert+blinn_fixed) | $(value instructions_cortex-m0_quad+lambert+blinn_f32) | $(value instructions_cortex-m4f_quad+lambert+blinn_f32) | $(value instructions_cortex-m4f_quad+lambert+blinn_fixed) |

## Host throughput, one core

Shades per second over a 1024 × 1024 G-buffer (point lights with beta 2, Lambert + Blinn 32),
default target flags, criterion's mean (\`cargo bench -p lightcore-host-tests --bench
throughput\`, \`host-tests/benches/throughput.rs\`):

| lights | f32 batch | fixed batch | glam scalar loop (std \`sqrt\`, \`powi\`) |
| --- | --- | --- | --- |
| 1 | $(value host_f32_batch_1_lights) | $(value host_fixed_batch_1_lights) | $(value host_glam_scalar_1_lights) |
| 4 | $(value host_f32_batch_4_lights) | $(value host_fixed_batch_4_lights) | $(value host_glam_scalar_4_lights) |
| 8 | $(value host_f32_batch_8_lights) | $(value host_fixed_batch_8_lights) | $(value host_glam_scalar_8_lights) |

The same with a range of 2.5 on every light (each reaches part of the G-buffer; the rest is
culled by the box test) and a hemisphere ambient light:

| lights | f32 batch | fixed batch |
| --- | --- | --- |
| 1 | $(value host_f32_batch_ranged_1_lights) | $(value host_fixed_batch_ranged_1_lights) |
| 4 | $(value host_f32_batch_ranged_4_lights) | $(value host_fixed_batch_ranged_4_lights) |
| 8 | $(value host_f32_batch_ranged_8_lights) | $(value host_fixed_batch_ranged_8_lights) |

With area lights instead of the point lights (a sphere of radius 0.3, a disk of radius 0.3
and a 0.6 × 0.4 quad in turn, of the same power, facing down):

| lights | f32 batch | fixed batch |
| --- | --- | --- |
| 1 | $(value host_f32_batch_area_1_lights) | $(value host_fixed_batch_area_1_lights) |
| 4 | $(value host_f32_batch_area_4_lights) | $(value host_fixed_batch_area_4_lights) |
| 8 | $(value host_f32_batch_area_8_lights) | $(value host_fixed_batch_area_8_lights) |

## wasm against JavaScript, Node $(node --version)

Shades per second over 1024 × 1024 points (16 calls of 65536), one point light, Lambert +
Blinn 32, best of 5 (\`node examples/web/bench.mjs\`):

| wasm f32 | wasm fixed | wasm simd128 f32 | wasm simd128 fixed | plain JavaScript (f64) |
| --- | --- | --- | --- | --- |
| $(value node_wasm_f32) | $(value node_wasm_fixed) | $(value node_wasm_simd128_f32) | $(value node_wasm_simd128_fixed) | $(value node_javascript) |

## Where the instructions go

Point light + Lambert + Blinn, 200 shades (and the setup before them), every executed block
counted by QEMU (\`-d in_asm,exec,nochain\`) and summed per function by
\`examples/firmware/profile.py\`. Functions inlined into the benchmark loop count as \`bench::run\`.

Cortex-M0, fixed point:

$profile_m0

Cortex-M4F, f32:

$profile_m4f

## Flash: lightcore's share

Five light models built at run time, Lambert + Blinn, one shaded point, gamma to 8 bits
(\`scripts/firmware.sh --sizes-only\`):

| target | backend | flash (bytes) | flash without area lights (bytes) | RAM (bytes) |
| --- | --- | --- | --- | --- |
$sizes

## Against the goals of issue 6

| goal | measured | met |
| --- | --- | --- |
| Cortex-M4F f32, directional + Lambert ≤ 12 instructions | $(value instructions_cortex-m4f_directional+lambert_f32) | $(met "$(value instructions_cortex-m4f_directional+lambert_f32)" 12) |
| Cortex-M4F f32, point + Lambert + Blinn ≤ 90 | $(value instructions_cortex-m4f_point+lambert+blinn_f32) | $(met "$(value instructions_cortex-m4f_point+lambert+blinn_f32)" 90) |
| Cortex-M0 fixed, point + Lambert + Blinn ≤ 300 | $m0_fixed | $(met "$m0_fixed" 300) |
| Cortex-M0 fixed at least 15 times fewer than f32 soft float | $ratio times fewer | $(awk -v r="$ratio" 'BEGIN { print (r >= 15 ? "yes" : "no") }') |
| flash ≤ 4 KiB (4096 bytes) on thumbv6m, fixed | $flash_m0 bytes | $(met "$flash_m0" 4096) |
| host: f32 batch at least 4 times the glam scalar loop (8 lights) | $host_ratio times | $(awk -v r="$host_ratio" 'BEGIN { print (r >= 4 ? "yes" : "no") }') |
| wasm simd128 at least 4 times plain JavaScript | $(value node_wasm_simd128_f32_over_javascript) times | $(awk -v r="$(value node_wasm_simd128_f32_over_javascript)" 'BEGIN { print (r >= 4 ? "yes" : "no") }') |

What bounds the figures, from the profiles above: on the Cortex-M0 most of the fixed-point
time is \`__aeabi_lmul\`, the software 64-bit multiplication behind every Q12.20 product, with
saturation checks around it; on the Cortex-M4F the f32 time is the shading loop itself and the
inverse square roots (two per shade with Blinn; a quarter of all instructions). Further: \`LightSet::shade\` multiplies whole
colours where scalar factors would do (\`Shader\` already avoids some of that); and the f32
figures include the inverse square root's two Newton steps and correction, and the exponent's
repeated squaring.

On the host and in wasm the f32 path is the same code as in the Cortex-M4F profile, and the
gaps to the glam loop and to the 4x goals come from the same places: no hardware square root
is used (stable \`core\` has none, so the inverse square root is micromath's estimate plus
refinement, where the glam loop uses the CPU's \`sqrtss\` and \`divss\`), and the batch loop
does not vectorise: each light's \`toward\` returns an \`Option\` and the light models branch,
so LLVM keeps the loop scalar (simd128 changes nothing, as the wasm figures show). What would
close them is in the closing note of issue 6: Q1.15 unit vectors with 32-bit products on the
Cortex-M0, a branch-free batch loop per light model, and scalar factors instead of colour
products inside it.
MD
echo "wrote BENCHMARKS.md"
