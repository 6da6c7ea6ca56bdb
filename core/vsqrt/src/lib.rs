//! # lightcore-vsqrt
//!
//! [`sqrt`]: `VSQRT.F32`, the square root instruction of every ARM core with a hard-float FPU
//! (VFPv2 and later: Cortex-M4F, M7, M33 with its FPU, Cortex-A), as a safe function. It is
//! the only `unsafe` that lightcore's f32 backend needs: stable Rust's `core` has no
//! `f32::sqrt` (`core::f32::math::sqrt` is nightly), and libm's `sqrtf` is an integer routine
//! on these cores (about 70 instructions where `VSQRT.F32` is one).
//!
//! The function exists where the instruction does: on `target_arch = "arm"` with the
//! hard-float ABI (`target_abi = "eabihf"`, which implies the FPU). Elsewhere the crate is
//! empty, so lightcore names it only as a dependency of those targets.
#![no_std]
#![warn(missing_docs)]

/// `sqrt(x)`, correctly rounded (IEEE 754): `VSQRT.F32`. `sqrt(-0) = -0`, `sqrt(+∞) = +∞`,
/// a negative `x` or NaN gives NaN, as `f32::sqrt` does in std.
///
/// Three instructions: `VSQRT.F32` (14 cycles on a Cortex-M4F, by ARM's Technical Reference
/// Manual) and a move into and out of `s0`. The operand and result pass through integer
/// registers because Rust 1.95 gives `asm!` the FPU's registers (`sreg`) only with the `vfp2`
/// target feature, which a single-precision FPU such as the Cortex-M4F's does not have (later
/// compilers ask only for `fpregs`, rust-lang/rust#159988).
#[cfg(all(target_arch = "arm", target_abi = "eabihf"))]
#[inline(always)]
#[must_use]
pub fn sqrt(x: f32) -> f32 {
    let root: u32;
    // SAFETY: the block moves `x` into s0, takes its root there and moves it out, and says it
    // overwrites s0. It touches no memory and no stack, and of the flags only FPSCR's
    // cumulative exception bits (invalid operation for a negative input, inexact), which are
    // not the condition flags that `preserves_flags` speaks of; on Cortex-M a floating-point
    // exception raises no fault. The hard-float ABI guarantees the FPU is there (and enabled
    // before `main` by cortex-m-rt, as every hard-float program needs).
    unsafe {
        core::arch::asm!(
            "vmov s0, {x}",
            "vsqrt.f32 s0, s0",
            "vmov {root}, s0",
            x = in(reg) x.to_bits(),
            root = lateout(reg) root,
            out("s0") _,
            options(pure, nomem, nostack, preserves_flags),
        );
    }
    f32::from_bits(root)
}
