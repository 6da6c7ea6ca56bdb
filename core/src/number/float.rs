//! The `f32` backend.
//!
//! Plain IEEE single precision, for cores with an FPU (Cortex-M4F, desktop, wasm). On a core
//! without one (Cortex-M0+) it runs in soft float; the fixed-point backend is the one to use there.
//!
//! Square roots: stable `core` has no `f32::sqrt`, and libm's `sqrtf` is software even on a
//! Cortex-M4F. So the inverse square root is, by target:
//!
//! | where | `1/sqrt(x)` | bits |
//! | --- | --- | --- |
//! | ARM with the hard-float ABI (Cortex-M4F, M7, M33) | `VSQRT.F32(1/x)`, from `lightcore-vsqrt` (one audited `asm!` block in a crate of its own, so that lightcore keeps `forbid(unsafe_code)`) | a correctly rounded quotient and root: within 0.84 ulp |
//! | with the feature `std` (a host, wasm32) | `(1/x).sqrt()`, std's (`sqrtss`, or `sqrtps` in the vectorised batch, on x86_64) | the same |
//! | `RUSTFLAGS="--cfg lightcore_float_math"`, nightly | `core::f32::math::sqrt(1/x)` (unstable `core_float_math`) | the same |
//! | anywhere else (Cortex-M0+ soft float, RISC-V, wasm32 and hosts without `std`) | micromath's bit-trick estimate (about 3.5% off), two Newton steps and a residual correction | within 1.25 ulp |
//!
//! The two kinds of bits differ by an ulp here and there, within the same bounds: the test
//! command checks the golden cases within bound on the Cortex-M4F (and that its
//! `lightcore-vsqrt` and `lightcore_float_math` builds give the same bits), and runs the host
//! tests with `std` once. micromath is called through its `F32` wrapper, never through a
//! `sqrt` method, so a std host without the feature runs exactly the maths the Cortex-M0+
//! runs. `lightcore_float_math` is a cfg rather than a feature, so that `--all-features`
//! builds on stable.
//!
//! # Domain
//! Colours, target distances and material colours up to 2^20; distances from 2^-20 up to
//! about 1.8e19 (where the squared length overflows; farther points receive nothing). Within
//! it no intermediate overflows; sums beyond `f32::MAX` saturate ([`Scalar::sanitize`]).
//!
//! # Accuracy against the f64 formulas
//! Asserted by `lightcore-host-tests` over its domain (coordinates within ±100, distances
//! 0.1 to 500, up to 100 units of light, cones with `c_in − c_out ≥ 0.01`, exponents up to
//! 256, and up to 1024 for the high-exponent tests):
//!
//! `|f32 − f64| ≤ 1e-5 · max(1, |f64|) + 4 · 2^-24 · A`
//!
//! where `A` measures how much the formula amplifies the rounding of a cosine: 0 for the
//! directional and point lights and Lambert (the plain 1e-5 holds), `l · (g/d)^beta /
//! (c_in − c_out)` for the spot lights, `gamma · ms` for Phong and Blinn. Directions are
//! within 5e-7 per component. README quotes the measured figures.

use crate::number::scalar::Scalar;

// The backend's part of the sealed contract: its constants and exact helpers.
impl crate::number::scalar::sealed::Sealed for f32 {
    const LIMIT: f32 = 1_048_576.0;
    // Soft float where there is no FPU: ARM without the hard-float ABI (the Cortex-M0),
    // RISC-V without the F extension (the ESP32-C3). There a product is a routine of some
    // 50 instructions (the Cortex-M0's soft-float ambient products: 203 at every shade).
    const DEAR_PRODUCTS: bool = cfg!(any(
        all(target_arch = "arm", not(target_abi = "eabihf")),
        all(target_arch = "riscv32", not(target_feature = "f"))
    ));
    const MAGNIFIER: f32 = 1024.0;
    #[inline]
    fn ratio_over_pi(n: u32, k: u32) -> f32 {
        n as f32 / ((1u32 << k) as f32 * core::f32::consts::PI)
    }
    #[inline]
    fn finite(self) -> bool {
        self.is_finite()
    }
    #[inline]
    fn at_an_end(self) -> bool {
        false
    }
    type Pow2 = ();
    #[inline(always)]
    fn mul_split(self, rhs: f32) -> (f32, ()) {
        (self * rhs, ())
    }
    #[inline(always)]
    fn mul_inv_length_split(self, inv: f32) -> (f32, ()) {
        (Scalar::mul_inv_length(self, inv), ())
    }
    fn inv_length_times_pow2(inv: f32, k: i32) -> f32 {
        let p = (1u32 << (k.unsigned_abs() & 31)) as f32;
        if k >= 0 { inv * p } else { inv / p }
    }
    #[inline(always)]
    fn pow2_product(_: (), _: ()) {}
    #[inline(always)]
    fn times_pow2(self, _: ()) -> f32 {
        self
    }
    #[inline(always)]
    fn mul_near_unit(self, rhs: f32) -> f32 {
        self * rhs
    }
    #[inline(always)]
    fn mul_unit_interval(self, rhs: f32) -> f32 {
        self * rhs
    }
    fn srgb_decoded(code: u8) -> f32 {
        crate::number::scalar::SRGB_DECODED_F32
            .get(code as usize)
            .copied()
            .unwrap_or(0.0)
    }

    #[cfg(feature = "area-lights")]
    const THETA_OVER_SINE: [f32; 9] = {
        let c = crate::number::scalar::THETA_OVER_SINE;
        let mut out = [0.0; 9];
        let mut i = 0;
        while i < 9 {
            out[i] = c[i] as f32;
            i += 1;
        }
        out
    };
    #[cfg(feature = "area-lights")]
    const SMALL_EDGE: [f32; 4] = {
        let c = crate::number::scalar::SMALL_EDGE;
        [c[0] as f32, c[1] as f32, c[2] as f32, c[3] as f32]
    };
    #[cfg(feature = "area-lights")]
    const PI: f32 = core::f32::consts::PI;
    #[cfg(feature = "area-lights")]
    #[inline(always)]
    fn exactly_negative(
        dot: f32,
        _a: crate::number::Vec3<f32>,
        _b: crate::number::Vec3<f32>,
    ) -> bool {
        // Each product rounded to nearest: no bias toward either side.
        dot < 0.0
    }
    #[cfg(feature = "area-lights")]
    #[inline(always)]
    fn dot_rounded(a: crate::number::Vec3<f32>, b: crate::number::Vec3<f32>) -> f32 {
        a.dot(b)
    }
}

// No `inline` hints: these are a few instructions each, which every build inlines on its
// own, across crates too, with LTO or without; hints only lengthened the Cortex-M4F's path.
// The policy, and what was measured, is in docs/ARCHITECTURE.md.

/// `1/sqrt(x)` for finite `x > 0`: micromath's estimate (within 3.5%), two Newton steps
/// `y ← y (1.5 − 0.5 x y²)` (to about 5e-6), then one correction `y ← y + y (1 − x y²) / 2`
/// computed from the small residual, which lands within 1.25 ulp of the true value and on the
/// correctly rounded one for 84% of inputs (exact for powers of four). Measured over
/// 2.8e5 values from 1e-6 to 1e6 (the tests of `inverse_square_root_accuracy`).
#[cfg(not(any(
    lightcore_float_math,
    feature = "std",
    all(target_arch = "arm", target_abi = "eabihf")
)))]
fn inv_sqrt(x: f32) -> f32 {
    let mut y = micromath::F32(x).invsqrt().0;
    let half = 0.5 * x;
    y = y * (1.5 - half * y * y);
    y = y * (1.5 - half * y * y);
    let residual = 1.0 - x * y * y;
    y + 0.5 * y * residual
}

/// `1/sqrt(x)` as `sqrt(1/x)`, with the hardware square root ([`hardware_sqrt`]). Within
/// 0.84 ulp and correctly rounded for 87% of inputs, measured as for the estimate above: the
/// root halves the quotient's rounding error, where `1 / sqrt(x)` (within 1.46 ulp, 73%)
/// would pass the root's on whole, which took punctual Phong highlights of exponent 1024
/// past the bound (3 cases in `differential-report 1000000 1 --area`, 2026-12-23; none with
/// this form). `1/x` is subnormal only for `x` above 2^126, far beyond any squared length
/// of the accepted domain.
#[cfg(any(
    lightcore_float_math,
    feature = "std",
    all(target_arch = "arm", target_abi = "eabihf")
))]
fn inv_sqrt(x: f32) -> f32 {
    hardware_sqrt(1.0 / x)
}

/// `core::f32::math::sqrt` (`--cfg lightcore_float_math`, nightly): `vsqrt.f32` on a
/// Cortex-M4F, whatever the core has elsewhere.
#[cfg(lightcore_float_math)]
fn hardware_sqrt(x: f32) -> f32 {
    core::f32::math::sqrt(x)
}

/// std's `f32::sqrt` (the feature `std`, without `lightcore_float_math`): `sqrtss`, and
/// `sqrtps` where the batch vectorises, on x86_64; `f32.sqrt` on wasm32. The same bits as
/// the others: every one is correctly rounded.
#[cfg(all(feature = "std", not(lightcore_float_math)))]
fn hardware_sqrt(x: f32) -> f32 {
    x.sqrt()
}

/// `VSQRT.F32` (`lightcore-vsqrt`) on an ARM core with the hard-float ABI (Cortex-M4F, M7,
/// M33), without std or `lightcore_float_math`: the instruction the nightly cfg reaches, on
/// stable.
#[cfg(all(
    target_arch = "arm",
    target_abi = "eabihf",
    not(any(lightcore_float_math, feature = "std"))
))]
fn hardware_sqrt(x: f32) -> f32 {
    lightcore_vsqrt::sqrt(x)
}

impl Scalar for f32 {
    const ZERO: Self = 0.0;
    const ONE: Self = 1.0;
    const HALF: Self = 0.5;
    const MAX_VALUE: f32 = 1_048_576.0;
    const MIN_DISTANCE: f32 = 1.0 / 1_048_576.0;

    fn from_f32(value: f32) -> Self {
        // As the trait promises for every backend: NaN as 0, the infinities saturated to
        // ±f32::MAX (found by the fuzz target `constructors`: it was the value as it came).
        if value.is_nan() {
            0.0
        } else {
            value.clamp(-f32::MAX, f32::MAX)
        }
    }

    fn to_f32(self) -> f32 {
        self
    }

    fn to_f64(self) -> f64 {
        self as f64
    }

    fn clamp01(self) -> Self {
        compare::clamp01(self)
    }

    fn max0(self) -> Self {
        if self > 0.0 { self } else { 0.0 }
    }

    type InvLength = f32;

    fn inv_length(x: Self, y: Self, z: Self) -> Option<Self> {
        let d2 = x * x + y * y + z * z;
        let min = Self::MIN_DISTANCE * Self::MIN_DISTANCE;
        // `!(..)` so that NaN is refused too.
        if !(d2 >= min && d2 <= f32::MAX) {
            return None;
        }
        Some(inv_sqrt(d2))
    }

    fn length(x: Self, y: Self, z: Self) -> Self {
        let d2 = x * x + y * y + z * z;
        if d2.is_nan() || d2 < f32::MIN_POSITIVE {
            return 0.0;
        }
        if d2 > f32::MAX {
            return f32::MAX;
        }
        d2 * inv_sqrt(d2)
    }

    #[inline(always)]
    fn inv_length_or_zero(x: Self, y: Self, z: Self) -> (Self, bool) {
        let d2 = x * x + y * y + z * z;
        let min = Self::MIN_DISTANCE * Self::MIN_DISTANCE;
        let ok = compare::within(d2, min);
        // Selects, not branches: the root of a stand-in where the length is refused.
        let y = inv_sqrt(if ok { d2 } else { 1.0 });
        (if ok { y } else { 0.0 }, ok)
    }

    fn mul_inv_length(self, inv: f32) -> Self {
        self * inv
    }

    fn inv_sqrt(self) -> Option<Self> {
        // NaN is refused too; subnormals would lose the seed's accuracy.
        if !(f32::MIN_POSITIVE..=f32::MAX).contains(&self) {
            return None;
        }
        Some(inv_sqrt(self))
    }

    fn recip(self) -> Option<Self> {
        let r = 1.0 / self;
        if r.is_finite() { Some(r) } else { None }
    }

    fn unit_q24(self) -> u32 {
        // Scaling by a power of two is exact; `as` saturates and maps NaN to 0.
        (self.clamp01() * 16_777_216.0) as u32
    }

    fn sanitize(self) -> Self {
        compare::sanitize(self)
    }
}

/// The comparisons of `clamp01`, `sanitize` and the distance check, in two forms that give the
/// same value for every input (tested on the host, where both are compiled). On ARM (the
/// Cortex-M4F) a float comparison is a `vcmp` and a `vmrs`, so they compare the bits as
/// integers there, `sanitize` with its rare cases off the common path. On x86_64 and wasm32 a
/// float comparison is one instruction and the batch loops vectorise it into float selects,
/// which the integer form made larger and slower: there they are comparisons
/// (docs/ARCHITECTURE.md, BENCHMARKS.md).
mod compare {
    #[cfg(target_arch = "arm")]
    pub(super) use bits::{clamp01, sanitize, within};
    #[cfg(not(target_arch = "arm"))]
    pub(super) use floats::{clamp01, sanitize, within};

    #[cfg(any(target_arch = "arm", test))]
    pub(super) mod bits {
        /// Positive floats are ordered as their bits, negatives (also −0) are negative as
        /// `i32`, and NaN lies beyond +∞.
        pub(crate) fn clamp01(v: f32) -> f32 {
            let bits = v.to_bits() as i32;
            if bits <= 0 {
                0.0
            } else if bits < 1.0f32.to_bits() as i32 {
                v
            } else if bits <= f32::INFINITY.to_bits() as i32 {
                1.0
            } else {
                0.0
            }
        }

        /// Below the bits of +∞ are the non-negative finite values (negatives and NaN lie
        /// above as `u32`): one comparison in the common case.
        pub(crate) fn sanitize(v: f32) -> f32 {
            if v.to_bits() < f32::INFINITY.to_bits() {
                v
            } else {
                beyond(v)
            }
        }

        /// +∞ saturates, negatives and NaN give 0: off the common path.
        #[cold]
        #[inline(never)]
        fn beyond(v: f32) -> f32 {
            if v.to_bits() == f32::INFINITY.to_bits() {
                f32::MAX
            } else {
                0.0
            }
        }

        /// `min <= d2 <= f32::MAX` for `d2` not negative (a sum of squares) or NaN, and
        /// `min` positive: one unsigned comparison.
        pub(crate) fn within(d2: f32, min: f32) -> bool {
            d2.to_bits().wrapping_sub(min.to_bits()) <= f32::MAX.to_bits() - min.to_bits()
        }
    }

    #[cfg(any(not(target_arch = "arm"), test))]
    pub(super) mod floats {
        /// Written so that NaN fails both comparisons and lands on 0.
        pub(crate) fn clamp01(v: f32) -> f32 {
            if v > 0.0 {
                if v < 1.0 { v } else { 1.0 }
            } else {
                0.0
            }
        }

        pub(crate) fn sanitize(v: f32) -> f32 {
            if v > 0.0 {
                if v <= f32::MAX { v } else { f32::MAX }
            } else {
                0.0
            }
        }

        pub(crate) fn within(d2: f32, min: f32) -> bool {
            d2 >= min && d2 <= f32::MAX
        }
    }

    #[cfg(test)]
    mod tests {
        use super::{bits, floats};

        #[test]
        fn both_forms_agree_on_every_kind_of_value() {
            let specials = [
                0.0,
                -0.0,
                1.0,
                -1.0,
                f32::MIN_POSITIVE,
                f32::MAX,
                -f32::MAX,
                f32::INFINITY,
                f32::NEG_INFINITY,
                f32::NAN,
                -f32::NAN,
                f32::from_bits(1),
                f32::from_bits(0x7FC0_0001),
                f32::from_bits(0xFF80_0001),
                1.0 - f32::EPSILON / 2.0,
                1.0 + f32::EPSILON,
            ];
            // Every 997th bit pattern as well: all signs, exponents and NaN payloads.
            let sweep = (0..=u32::MAX / 997).map(|k| f32::from_bits(k * 997));
            let min = 2f32.powi(-40); // MIN_DISTANCE², as `inv_length_or_zero` passes it
            for v in specials.into_iter().chain(sweep) {
                assert_eq!(
                    bits::clamp01(v).to_bits(),
                    floats::clamp01(v).to_bits(),
                    "{v:e}"
                );
                assert_eq!(
                    bits::sanitize(v).to_bits(),
                    floats::sanitize(v).to_bits(),
                    "{v:e}"
                );
                assert_eq!(bits::within(v, min), floats::within(v, min), "{v:e}");
            }
        }
    }
}

/// The inverse square roots' accuracy, as their docs state it: over 2.8e5 values from 1e-6 to
/// 1e6, against the correctly rounded `1/sqrt(x)` of f64.
#[cfg(test)]
mod inverse_square_root_accuracy {
    /// `(largest error in ulp, share correctly rounded)` of `f`.
    fn measure(f: impl Fn(f32) -> f32) -> (f64, f64) {
        let n = 280_000;
        let (mut worst, mut exact) = (0f64, 0usize);
        for i in 0..n {
            let x = (1e-6f64 * 1e12f64.powf(i as f64 / n as f64)) as f32;
            let truth = 1.0 / (x as f64).sqrt();
            let rounded = truth as f32;
            let ulp = f32::from_bits(rounded.to_bits() + 1) as f64 - rounded as f64;
            let y = f(x);
            worst = worst.max((y as f64 - truth).abs() / ulp);
            exact += (y == rounded) as usize;
        }
        (worst, exact as f64 / n as f64)
    }

    /// The form this build compiles: the estimate and its steps, or the hardware root's.
    #[test]
    fn the_inverse_square_root_is_within_its_stated_ulps() {
        let (worst, exact) = measure(super::inv_sqrt);
        let hardware = cfg!(any(
            lightcore_float_math,
            feature = "std",
            all(target_arch = "arm", target_abi = "eabihf")
        ));
        let (bound, share) = if hardware { (0.84, 0.87) } else { (1.25, 0.83) };
        assert!(worst <= bound && exact >= share, "{worst} ulp, {exact}");
    }

    /// Why the hardware root's form is `sqrt(1/x)`: it halves the quotient's rounding, where
    /// `1 / sqrt(x)` passes the root's on whole.
    #[test]
    fn the_root_of_the_reciprocal_is_closer_than_the_reciprocal_of_the_root() {
        let (worst, exact) = measure(|x| (1.0 / x).sqrt());
        assert!(worst <= 0.84 && exact >= 0.87, "{worst} ulp, {exact}");
        let (worst, exact) = measure(|x| 1.0 / x.sqrt());
        assert!(worst > 1.4 && exact < 0.75, "{worst} ulp, {exact}");
    }
}
