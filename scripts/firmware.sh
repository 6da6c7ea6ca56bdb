#!/usr/bin/env bash
# lightcore on bare metal: the golden cases under QEMU on Cortex-M0 (microbit), Cortex-M4F
# (mps2-an386) and RISC-V (virt), the no-panic link proof, and the size figures.
# Part of scripts/test.sh; run alone with `scripts/firmware.sh [--sizes-only]`.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
# shellcheck source=need.sh
source "$here/need.sh"
cd "$here/../examples/firmware"

sizes_only=false
[ "${1:-}" = "--sizes-only" ] && sizes_only=true

# One target directory for the builds: cargo keeps each feature set's, profile's and
# RUSTFLAGS' artifacts side by side there (only the binary in release/ is replaced), so the
# host-side build dependencies are compiled once. Not for RUSTC_BOOTSTRAP=1 builds: that
# variable reruns build scripts (proc-macro2's) and rebuilds the host side in place, both ways.
elf() { echo "target/$1/release/$2"; }

llvm_bin="$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin"
[ -x "$llvm_bin/llvm-nm" ] || { echo "error: llvm-nm is missing: rustup component add llvm-tools"; exit 1; }
soft_float() { # the soft-float routines an ELF links (compiler-builtins' and libm's), one a line
    "$llvm_bin/llvm-nm" -j -C "$1" | grep -E '^(__aeabi_[fd]|__aeabi_[iul]+2[fd]|__(add|sub|mul|div|neg|eq|ne|lt|le|gt|ge|unord|cmp|extend|trunc|float|fix)[a-z]*[sd]f[0-9]?|fmaxf?$|fminf?$|sqrtf?$)|compiler_builtins::float' || true
}
no_soft_float() { # fails if the ELF links any soft-float routine
    local found; found=$(soft_float "$1")
    if [ -n "$found" ]; then
        echo "error: $1 links soft float:"; echo "$found" | sed 's/^/  /'; exit 1
    fi
    echo "  $(basename "$1"): no soft-float routine linked"
}

if ! $sizes_only; then
    need qemu-system-arm qemu-system-arm
    need qemu-system-riscv32 qemu-system-misc

    echo "-- format and clippy of the firmware crates (their own workspaces)"
    cargo fmt --check
    cargo clippy --release --target thumbv6m-none-eabi --bins -- -D warnings
    cargo clippy --release --target thumbv7em-none-eabihf --bins --features defmt -- -D warnings
    (cd ../led-strip-rp2040 && cargo fmt --check && cargo clippy --release -- -D warnings)

    run_qemu() { # run_qemu NAME QEMU ARGS...: run the golden firmware, output to a file.
        local name=$1; shift
        local log; log=$(mktemp)
        local status=0
        timeout 120 "$@" > "$log" 2>&1 || status=$?
        sed "s/^/  [$name] /" "$log"
        golden_line=$(grep "^golden cases:" "$log" || true)
        if [ "$status" != 0 ] || ! grep -q "golden: PASS" "$log"; then
            echo "error: golden cases failed on $name (exit status $status)"
            exit 1
        fi
    }
    semihosting=(-nographic -semihosting-config enable=on,target=native)

    echo "-- golden cases, built with the no-panic handler (a reachable panic fails the link)"
    for target in thumbv6m-none-eabi thumbv7em-none-eabihf riscv32imc-unknown-none-elf; do
        cargo build --release --target "$target" --bin golden
    done
    run_qemu "Cortex-M0, microbit" qemu-system-arm -machine microbit "${semihosting[@]}" -kernel "$(elf thumbv6m-none-eabi golden)"
    run_qemu "Cortex-M4F, mps2-an386" qemu-system-arm -machine mps2-an386 "${semihosting[@]}" -kernel "$(elf thumbv7em-none-eabihf golden)"
    m4f_line=$golden_line
    run_qemu "RISC-V, virt" qemu-system-riscv32 -machine virt -bios none "${semihosting[@]}" -kernel "$(elf riscv32imc-unknown-none-elf golden)"

    echo "-- the f32 backend with nightly's square root (--cfg lightcore_float_math, core_float_math"
    echo "   through RUSTC_BOOTSTRAP=1): the golden cases within bound on the Cortex-M4F, and the same"
    echo "   bits as the default build's VSQRT.F32 from lightcore-vsqrt (both correctly rounded)"
    RUSTC_BOOTSTRAP=1 RUSTFLAGS="-C link-arg=-Tlink.x --cfg lightcore_float_math" \
        cargo build --release --target thumbv7em-none-eabihf --bin golden --target-dir target/float-math
    run_qemu "Cortex-M4F, core::f32::math::sqrt" qemu-system-arm -machine mps2-an386 "${semihosting[@]}" -kernel "target/float-math/thumbv7em-none-eabihf/release/golden"
    if [ "$golden_line" != "$m4f_line" ]; then
        echo "error: the Cortex-M4F's f32 results differ between lightcore-vsqrt and core::f32::math::sqrt:"
        echo "  $m4f_line"; echo "  $golden_line"; exit 1
    fi
    echo "  the same results and checksum as the default build (lightcore-vsqrt)"

    echo "-- the display example on Cortex-M4F: same RGB565 bits as on the host"
    cargo build --release --target thumbv7em-none-eabihf --bin display
    log=$(mktemp)
    timeout 120 qemu-system-arm -machine mps2-an386 "${semihosting[@]}" -kernel "$(elf thumbv7em-none-eabihf display)" > "$log" 2>&1
    sed 's/^/  [Cortex-M4F, display] /' "$log"
    host=$(cd ../.. && cargo run -q --release -p lightcore-display --example sphere-png -- "$(mktemp -d)/display.png" | grep "fixed point")
    echo "  [host] $host"
    grep -qF "$host" "$log" || { echo "error: the display firmware's fixed-point frames differ from the host's"; exit 1; }

    echo "-- the defmt firmware (lightcore's defmt feature, logging over semihosting)"
    cargo build --release --target thumbv7em-none-eabihf --bin golden-defmt --features defmt
    timeout 120 qemu-system-arm -machine mps2-an386 "${semihosting[@]}" -kernel "$(elf thumbv7em-none-eabihf golden-defmt)" > "$log" 2>&1 \
        || { echo "error: the defmt firmware failed"; exit 1; }
    echo "  ran; $(wc -c < "$log") bytes of defmt frames (decode with defmt-print)"

    echo "-- the LED strip on Cortex-M0 (microbit): a scene made at compile time, shaded in integers,"
    echo "   no soft float linked, the same frames as on the host"
    cargo build --release --target thumbv6m-none-eabi --bin led-strip
    no_soft_float "$(elf thumbv6m-none-eabi led-strip)"
    timeout 120 qemu-system-arm -machine microbit "${semihosting[@]}" -kernel "$(elf thumbv6m-none-eabi led-strip)" > "$log" 2>&1 \
        || { cat "$log"; echo "error: the LED strip firmware failed"; exit 1; }
    sed 's/^/  [Cortex-M0, LED strip] /' "$log"
    host=$(cd ../.. && cargo run -q --release -p lightcore-led-strip --example checksum)
    echo "  [host] $host"
    grep -qF "$host" "$log" || { echo "error: the LED strip firmware's frames differ from the host's"; exit 1; }
    echo "-- fixed-point lights built at run time from f32 values (the size probe): no soft float"
    echo "   linked either (the f32 inputs are checked and converted in integers)"
    cargo build -q --release --target thumbv6m-none-eabi --bin size --features probe-fixed
    no_soft_float "$(elf thumbv6m-none-eabi size)"
    # The check itself sees soft float where there is some: the probe in the f32 backend.
    cargo build -q --release --target thumbv6m-none-eabi --bin size --features probe-float
    if [ -z "$(soft_float "$(elf thumbv6m-none-eabi size)")" ]; then
        echo "error: the soft-float check found nothing in the f32 size probe: it checks nothing"; exit 1
    fi

    echo "-- the LED strip firmware for an RP2040 board (no soft float linked either)"
    (cd ../led-strip-rp2040 && cargo build --release)
    no_soft_float ../led-strip-rp2040/target/thumbv6m-none-eabi/release/lightcore-led-strip-rp2040

    echo "-- a build with a deliberately reachable panic must fail to link"
    log=$(mktemp)
    if cargo build --release --target thumbv6m-none-eabi --bin golden --features deliberate-panic > "$log" 2>&1; then
        echo "error: the deliberately panicking build linked: the no-panic proof proves nothing"
        exit 1
    fi
    grep -q "undefined symbol: lightcore_firmware_has_a_reachable_panic" "$log" || { cat "$log"; echo "error: it failed for another reason"; exit 1; }
    echo "  refused as expected: undefined symbol lightcore_firmware_has_a_reachable_panic"
fi

echo "-- lightcore's share of flash and RAM (size probe with lightcore minus without)"
llvm_size="$llvm_bin/llvm-size"
[ -x "$llvm_size" ] || { echo "error: llvm-size is missing: rustup component add llvm-tools"; exit 1; }
flash_ram() { # prints "FLASH RAM" of an ELF: flash = text (with rodata) + data, RAM = data + bss
    "$llvm_size" "$1" | awk 'NR == 2 { print $1 + $2, $2 + $3 }'
}
sizes=$(mktemp -d)
flash_of() { # flash_of TARGET NAME FEATURES...: builds the size probe, copies it to $sizes/NAME
    local target=$1 name=$2; shift 2
    cargo build -q --release --target "$target" --bin size "$@"
    cp "target/$target/release/size" "$sizes/$name"
    flash_ram "$sizes/$name"
}
measure() { # measure TARGET FEATURE LABEL
    # One target directory: only this crate is rebuilt between the feature sets. The probe's
    # set holds `PunctualLight`s: with lightcore's default features (area lights) and without
    # them (`default-features = false`) it links the same code. A set of `Light`s links every
    # model (`probe-light-enum`).
    local f1 r1 f0 r0 n1 n0 e1
    read -r f1 r1 < <(flash_of "$1" with --features "$2")
    read -r f0 r0 < <(flash_of "$1" without)
    read -r n1 _ < <(flash_of "$1" with-punctual --no-default-features --features "$2")
    read -r n0 _ < <(flash_of "$1" without-punctual --no-default-features)
    read -r e1 _ < <(flash_of "$1" light-enum --features "$2,probe-light-enum")
    echo "figure flash_${1}_${2} $((f1 - f0)) bytes"
    echo "figure ram_${1}_${2} $((r1 - r0)) bytes"
    echo "figure flash_${1}_${2}_without_area_lights $((n1 - n0)) bytes"
    echo "figure flash_${1}_${2}_light_enum $((e1 - f0)) bytes"
    printf '| %s | %s | %d | %d | %d | %d |\n' "$1" "$3" $((f1 - f0)) $((n1 - n0)) $((e1 - f0)) $((r1 - r0)) >> "$table"
}
measure_const() { # measure_const TARGET: the probe with its scene made at compile time
    local c1 c0
    read -r c1 _ < <(flash_of "$1" const --features probe-const)
    read -r c0 _ < <(flash_of "$1" without)
    echo "figure flash_${1}_probe-const $((c1 - c0)) bytes"
    no_soft_float "$sizes/const" >&2
    printf '| %s | %d |\n' "$1" $((c1 - c0)) >> "$const_table"
}
table=$(mktemp)
const_table=$(mktemp)
measure thumbv6m-none-eabi probe-fixed "fixed point"
measure thumbv6m-none-eabi probe-float "f32 (soft float)"
measure thumbv7em-none-eabihf probe-fixed "fixed point"
measure thumbv7em-none-eabihf probe-float "f32"
measure riscv32imc-unknown-none-elf probe-fixed "fixed point"
for target in thumbv6m-none-eabi thumbv7em-none-eabihf riscv32imc-unknown-none-elf; do
    measure_const "$target"
done
echo
echo "| target | backend | flash (bytes) | without area lights (bytes) | a set of \`Light\`s (bytes) | RAM (bytes) |"
echo "| --- | --- | --- | --- | --- | --- |"
cat "$table"
echo
echo "| target | flash, scene made at compile time (bytes) |"
echo "| --- | --- |"
cat "$const_table"
