//! The fixed-point backend: [`Fx`], a saturating Q12.20 number on [`fixed::types::I12F20`].
//!
//! For cores without an FPU or a divider (Cortex-M0+, RISC-V `imc`). Every operation is
//! integer arithmetic, so the same inputs give the same bits on every target. Nothing wraps:
//! sums and products saturate at the ends of the range.
//!
//! # Why Q12.20
//! One format serves positions, colours and unit vectors alike, so each formula is written
//! once. Twenty fractional bits keep a cosine within a few 2^-20 of the truth, which a
//! specular exponent of 256 amplifies to about 2^-12: well inside the 2^-9 bound. Twelve
//! integer bits leave room for HDR colours and scenes a few thousand units across.
//!
//! # Domain
//! | quantity | supported range |
//! | --- | --- |
//! | representable values | −2048 to 2048 − 2^-20, step 2^-20 (≈ 9.5e-7) |
//! | coordinates | \|component\| ≤ 1024, so that every difference p − x is exact |
//! | distance \|p − x\| | 2^-11 (≈ 0.00049) to 3547; closer points receive nothing |
//! | colours, target distance g | 0 to 2047 (constructors refuse more) |
//! | shaded colour | 0 to 2048 − 2^-20, saturated above |
//!
//! The squared distance is computed in 64-bit integers (it would overflow Q12.20 beyond a
//! distance of 45), so it never wraps, whatever the input, and the inverse length keeps a
//! 30-bit mantissa ([`InvLength`]) so that directions far from a light keep every bit.
//!
//! # Accuracy against the f64 formulas
//! Asserted by `lightcore-host-tests` over its domain (coordinates within ±100, distances
//! 0.1 to 500, up to 100 units of light, cones with `c_in − c_out ≥ 0.01`, exponents up to
//! 256):
//!
//! `|fixed − f64| ≤ 2^-9 · max(1, |f64|) + 4 · 2^-20 · A`
//!
//! where `A` is the amplification of a cosine's rounding (see [`crate::number::float`]). The plain
//! 2^-9 holds for every BRDF, for the directional, point and cosine lights, and for spot
//! lights of strength up to 1; encoded to 8 bits, results equal the f64 result in at least
//! 99.9% of cases and are never more than one code away. Directions are within 2e-5 per
//! component.
//! Exponents 257 to 512 stay within 2^-8.
//!
//! # Determinism
//! Everything after the `f32` conversion of the inputs is integer arithmetic: the same
//! inputs give the same bits on every target.

use crate::number::scalar::Scalar;
use core::ops::{Add, AddAssign, Div, DivAssign, Mul, MulAssign, Neg, Sub, SubAssign};
use fixed::types::I12F20;

pub(crate) mod wide;

// The backend's part of the sealed contract: its constants and exact helpers.
impl crate::number::scalar::sealed::Sealed for crate::number::Fx {
    const LIMIT: crate::number::Fx = crate::number::Fx::from_bits(2047 << 20);
    const DEAR_PRODUCTS: bool = true;
    const MAGNIFIER: crate::number::Fx = crate::number::Fx::from_bits(1024 << 20);
    #[inline]
    fn ratio_over_pi(n: u32, k: u32) -> crate::number::Fx {
        crate::number::Fx::ratio_over_pi(n, k)
    }
    #[inline]
    fn finite(self) -> bool {
        true
    }
    #[inline(always)]
    fn normalized(
        x: crate::number::Fx,
        y: crate::number::Fx,
        z: crate::number::Fx,
    ) -> Option<([crate::number::Fx; 3], InvLength)> {
        crate::number::Fx::normalized_with_inverse_length(x, y, z)
    }
    #[inline(always)]
    fn normalized_or_zero(
        x: crate::number::Fx,
        y: crate::number::Fx,
        z: crate::number::Fx,
    ) -> ([crate::number::Fx; 3], InvLength, bool) {
        match crate::number::Fx::normalized_with_inverse_length(x, y, z) {
            Some((v, inv)) => (v, inv, true),
            None => ([crate::number::Fx::ZERO; 3], InvLength::ZERO, false),
        }
    }
    #[inline]
    fn at_an_end(self) -> bool {
        self == crate::number::Fx::MAX || self == crate::number::Fx::MIN
    }
    type Pow2 = u32;
    fn mul_split(self, rhs: crate::number::Fx) -> (crate::number::Fx, u32) {
        crate::number::fixed_point::mul_split(self, rhs)
    }
    fn mul_inv_length_split(
        self,
        inv: crate::number::fixed_point::InvLength,
    ) -> (crate::number::Fx, u32) {
        crate::number::fixed_point::mul_inv_length_split(self, inv)
    }
    fn inv_length_times_pow2(
        inv: crate::number::fixed_point::InvLength,
        k: i32,
    ) -> crate::number::fixed_point::InvLength {
        inv.times_pow2(k)
    }
    #[inline]
    fn pow2_product(a: u32, b: u32) -> u32 {
        // Never near overflow: a `mul_split` gives at most 12, a `mul_inv_length_split` 36,
        // and no power is a sum of more than three of them. So a plain add (a saturating one
        // is a compare and a branch more on the Cortex-M0, at every colour product).
        debug_assert!(a < 1 << 16 && b < 1 << 16);
        a.wrapping_add(b)
    }
    #[inline]
    fn times_pow2(self, s: u32) -> crate::number::Fx {
        crate::number::fixed_point::times_pow2(self, s)
    }
    #[inline(always)]
    fn mul_near_unit(self, rhs: crate::number::Fx) -> crate::number::Fx {
        let (a, b) = (self.to_bits(), rhs.to_bits());
        crate::number::Fx::from_bits(crate::number::fixed_point::wide::mul_q20_near_unit(a, b))
    }
    #[inline(always)]
    fn mul_unit_interval(self, rhs: crate::number::Fx) -> crate::number::Fx {
        let (a, b) = (self.to_bits(), rhs.to_bits());
        crate::number::Fx::from_bits(crate::number::fixed_point::wide::mul_q20_unit_interval(
            a, b,
        ))
    }
    fn srgb_decoded(code: u8) -> crate::number::Fx {
        let bits = crate::number::scalar::SRGB_DECODED_Q20.get(code as usize);
        crate::number::Fx::from_bits(bits.copied().unwrap_or(0))
    }
    #[cfg(feature = "area-lights")]
    const THETA_OVER_SINE: [crate::number::Fx; 9] = {
        let c = crate::number::scalar::THETA_OVER_SINE;
        let mut out = [crate::number::Fx::from_bits(0); 9];
        let mut i = 0;
        while i < 9 {
            out[i] = crate::number::fixed_point::fx_const(c[i]);
            i += 1;
        }
        out
    };
    #[cfg(feature = "area-lights")]
    const SMALL_EDGE: [crate::number::Fx; 4] = {
        let c = crate::number::scalar::SMALL_EDGE;
        let fx = crate::number::fixed_point::fx_const;
        [fx(c[0]), fx(c[1]), fx(c[2]), fx(c[3])]
    };
    #[cfg(feature = "area-lights")]
    const PI: crate::number::Fx = crate::number::fixed_point::fx_const(core::f64::consts::PI);
    #[cfg(feature = "area-lights")]
    fn exactly_negative(
        dot: crate::number::Fx,
        a: crate::number::Vec3<crate::number::Fx>,
        b: crate::number::Vec3<crate::number::Fx>,
    ) -> bool {
        // The exact sum is in [dot, dot + 3 units): decided by `dot` but for -3..=-1.
        let bits = dot.to_bits();
        if !(-3..0).contains(&bits) {
            return bits < 0;
        }
        // The exact products (below 2^52 in bits: a coordinate below 2^31 times a unit
        // component at most about 2^20).
        exact_dot(a, b) < 0
    }

    #[cfg(feature = "area-lights")]
    fn dot_rounded(
        a: crate::number::Vec3<crate::number::Fx>,
        b: crate::number::Vec3<crate::number::Fx>,
    ) -> crate::number::Fx {
        crate::number::Fx::from_bits(crate::number::fixed_point::wide::round_shift(
            exact_dot(a, b),
            20,
        ))
    }
}

/// `a . b` in bits times 2^20, exact but where it saturates: three products below 2^62 in
/// magnitude each (operands below 2^31 bits), summed saturating, so that a sum past i64 is
/// past 2^62, far beyond the range, and keeps its sign (`exactly_negative`, `dot_rounded`).
#[cfg(feature = "area-lights")]
fn exact_dot(
    a: crate::number::Vec3<crate::number::Fx>,
    b: crate::number::Vec3<crate::number::Fx>,
) -> i64 {
    let p = |x: crate::number::Fx, y: crate::number::Fx| {
        crate::number::fixed_point::wide::mul_i32(x.to_bits(), y.to_bits())
    };
    p(a.x, b.x)
        .saturating_add(p(a.y, b.y))
        .saturating_add(p(a.z, b.z))
}

// `inline` hints on the small arithmetic only (+, −, ×, negation, clamps, bit conversions),
// so that a build without LTO inlines it across crates; on ARMv6-M the product behind `×`
// stays a call (`wide`). The routines (inverse square roots, lengths, the conversion from
// f32) have none: hinting them cost the Cortex-M0 much flash. The policy, and what was
// measured, is in docs/ARCHITECTURE.md.

/// A saturating Q12.20 fixed-point number: 12 integer bits (with sign), 20 fractional bits.
///
/// `+`, `-`, `*` and unary `-` saturate at [`Fx::MIN`] and [`Fx::MAX`] instead of wrapping or
/// panicking. The value is `bits / 2^20`.
///
/// ```
/// use lightcore::{Fx, Scalar};
/// let a = Fx::from_f32(1.5);
/// assert_eq!((a * a).to_f32(), 2.25);
/// assert_eq!(Fx::MAX + Fx::ONE, Fx::MAX); // saturates, never wraps
/// assert_eq!(Fx::from_f32(f32::NAN), Fx::ZERO);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Fx(pub I12F20);

impl Fx {
    /// The largest value, 2048 − 2^-20.
    pub const MAX: Fx = Fx(I12F20::MAX);
    /// The smallest value, −2048.
    pub const MIN: Fx = Fx(I12F20::MIN);
    /// The number of fractional bits, 20.
    pub const FRAC_BITS: u32 = 20;

    /// The value with the given raw bits: `bits / 2^20`.
    ///
    /// ```
    /// assert_eq!(lightcore::Fx::from_bits(1 << 20), lightcore::Fx::from_f32(1.0));
    /// # use lightcore::Scalar;
    /// ```
    #[inline]
    #[must_use]
    pub const fn from_bits(bits: i32) -> Fx {
        Fx(I12F20::from_bits(bits))
    }

    /// `value` rounded to the nearest Q12.20 number (ties away from zero), saturated at the
    /// ends of the range; NaN gives 0. A `const fn`: in a constant or a `static` it is
    /// evaluated at compile time, so no float is linked
    /// ([`Scalar::from_f32`] is the same function).
    ///
    /// ```
    /// use lightcore::Fx;
    /// const HALF: Fx = Fx::from_f32(0.5);
    /// assert_eq!(HALF.to_bits(), 1 << 19);
    /// assert_eq!(Fx::from_f32(f32::NAN), Fx::from_bits(0));
    /// ```
    #[must_use]
    pub const fn from_f32(value: f32) -> Fx {
        // From the bits, in integers: on a core without an FPU a float product, subtraction,
        // comparisons and conversions would each link a soft-float routine. The value is
        // `m · 2^(e − 150)` with a 24-bit `m`, so its Q12.20 bits are `m · 2^(e − 130)`,
        // rounded half away from zero and saturated (NaN is 0, as `as` casts give it).
        let bits = value.to_bits();
        let negative = bits >> 31 == 1;
        let exponent = ((bits >> 23) & 0xFF) as i32;
        let m = (bits & 0x7F_FFFF) | 0x80_0000;
        let magnitude: u32 = if exponent == 0xFF && bits & 0x7F_FFFF != 0 {
            0 // NaN
        } else if exponent >= 138 {
            u32::MAX // at least 2^31 · 2^20 in Q12.20, or infinite: saturated below
        } else if exponent >= 130 {
            m << (exponent - 130)
        } else if exponent >= 106 {
            // A right shift by 1..=24; the bit below the last one kept rounds.
            let r = 130 - exponent;
            (m >> r) + ((m >> (r - 1)) & 1)
        } else {
            0 // below 2^-21 (subnormals and 0 too): rounds to 0
        };
        let bits = if negative {
            if magnitude >= 1 << 31 {
                i32::MIN
            } else {
                -(magnitude as i32)
            }
        } else if magnitude > i32::MAX as u32 {
            i32::MAX
        } else {
            magnitude as i32
        };
        Fx::from_bits(bits)
    }

    /// [`Scalar::inv_length`], as a `const fn` (the same function).
    ///
    /// In block floating point: the components' magnitudes shifted together until the
    /// largest has its top bit at bit 30, so that their squares' upper words (a 32-bit sum)
    /// carry the length to 2^-26 and its normalisation is a choice of two shifts (the three
    /// exact 64-bit squares and the normalisation of their sum cost a Cortex-M0 37 instructions
    /// more an inverse length, 2026-12-24). Within 2^-23 relative, tested.
    pub(crate) const fn inverse_length(x: Fx, y: Fx, z: Fx) -> Option<InvLength> {
        Fx::inverse_length_inline(x, y, z)
    }

    /// [`Fx::inverse_length`], inlined where a normalisation takes it.
    #[inline(always)]
    const fn inverse_length_inline(x: Fx, y: Fx, z: Fx) -> Option<InvLength> {
        let (ax, ay, az) = (
            x.to_bits().unsigned_abs(),
            y.to_bits().unsigned_abs(),
            z.to_bits().unsigned_abs(),
        );
        let largest = ax | ay | az; // the largest magnitude's top bit
        // |v| ≥ 2^-11 (the smallest distance is accepted, as in f32) ⟺ Σ bits² ≥ 2^18; below
        // 2^9 the squares are exact in 32 bits, above it the length is at least 2^9 bits.
        if largest < 1 << 9 && ax * ax + ay * ay + az * az < 1 << 18 {
            return None;
        }
        // v' = v · 2^(e − 1): the largest magnitude in [2^30, 2^31) (`a << e` fits u32 for every
        // component, with the largest's top bit at bit 31; halved where that is 2^31).
        let e = wide::leading_zeros_u32(largest);
        const fn scaled(a: u32, e: u32) -> u32 {
            (a << e) >> 1
        }
        // ⌊a'² / 2^32⌋ to a unit or two, from 16-bit halves: h² + 2hl / 2^16 (l² < 2^32).
        const fn square(a: u32) -> u32 {
            let (h, l) = (a >> 16, a & 0xFFFF);
            h * h + ((h * l) >> 15)
        }
        let (sx, sy, sz) = (scaled(ax, e), scaled(ay, e), scaled(az, e));
        // In [2^28, 3 · 2^30): a'² of the largest is at least 2^60.
        let a = square(sx) + square(sy) + square(sz);
        // m = a · 4^k in [2^30, 2^32), k = 1 or 0; |v| in bits is 2^(32 − e − k) sqrt(m / 2^30).
        let k = if a < 1 << 30 { 1 } else { 0 };
        let y = inv_sqrt_normalised(a << (2 * k));
        // x · (1/|v|) in bits = x_bits · y · 2^(e + k − 42) (y in Q2.30).
        Some(InvLength {
            mantissa: y,
            shift: 42 - e - k,
        })
    }

    /// [`Scalar::mul_inv_length`], as a `const fn` (the same function).
    pub(crate) const fn times_inv_length(self, inv: InvLength) -> Fx {
        let (x, y, s) = (self.to_bits(), inv.mantissa as i32, inv.shift);
        // round(x · y / 2^s) = round((x · 2^p) · y / 2^(s + p)), from the high word where
        // x · 2^p fits 32 bits: always for a component of the vector normalised (|x| < 2^(s − 9)
        // there); else from the whole product.
        let p = high_word_scale(s);
        if p < 32 && (x << p) >> p == x {
            return rounded_from_high_word(x, p, s, inv.mantissa);
        }
        // |x_bits| < 2^31 and y < 2^31, so the product fits i64; shift is 1..=63.
        let product = wide::mul_i32(x, y);
        Fx::from_bits(wide::round_shift(product, s))
    }

    /// `v / |v|` for `v = (x, y, z)`, or `None` below the smallest distance:
    /// [`Vec3::normalize_with_inv_length`](crate::Vec3::normalize_with_inv_length) as a
    /// `const fn` (the same bits).
    pub(crate) const fn normalized(x: Fx, y: Fx, z: Fx) -> Option<[Fx; 3]> {
        match Fx::normalized_with_inverse_length(x, y, z) {
            Some((v, _)) => Some(v),
            None => None,
        }
    }

    /// `(v / |v|, 1/|v|)`, or `None` below the smallest distance: each component the bits of
    /// [`times_inv_length`](Self::times_inv_length), in one routine. A component of the
    /// vector itself always takes that function's high-word path (`|x| < 2^(s − 9)`, so
    /// `x · 2^(33 − s)` fits 32 bits), so its test and the call per component are left out
    /// (on the Cortex-M0 they were about a third of a normalisation).
    #[inline(never)]
    pub(crate) const fn normalized_with_inverse_length(
        x: Fx,
        y: Fx,
        z: Fx,
    ) -> Option<([Fx; 3], InvLength)> {
        let inv = match Fx::inverse_length_inline(x, y, z) {
            Some(inv) => inv,
            None => return None,
        };
        // s is 18..=42 (the largest component at least 2^8 bits, as |v| ≥ 2^-11), so p is
        // 0..=15 and t 1..=10.
        let (p, s, y_bits) = (high_word_scale(inv.shift), inv.shift, inv.mantissa);
        Some((
            [
                rounded_from_high_word(x.to_bits(), p, s, y_bits),
                rounded_from_high_word(y.to_bits(), p, s, y_bits),
                rounded_from_high_word(z.to_bits(), p, s, y_bits),
            ],
            inv,
        ))
    }

    /// [`Scalar::recip`], as a `const fn` (the same function): `1/x` truncated toward zero
    /// as `fixed`'s `checked_div` gives it (tested), `None` for 0 or beyond the range.
    ///
    /// By long division, one quotient bit per step, in 32-bit integers: a 64-bit `/` is a
    /// 1.4 KB routine on cores without a divider, for a function only constructors call.
    pub(crate) const fn reciprocal(self) -> Option<Fx> {
        let bits = self.to_bits();
        let d = bits.unsigned_abs();
        // 2^40 / d ≥ 2^31 below 513: beyond the range, but for −2^31 itself at d = 512.
        if d < 512 || (d == 512 && bits > 0) {
            return None;
        }
        if d == 512 {
            return Some(Fx::MIN);
        }
        // 2^40 is a 1 and 40 zeros: the remainder 1 (below d) and 40 steps. The quotient is
        // below 2^31.
        let (q, _) = wide::long_division(0, 1, d, 40);
        let q = q as i32;
        Some(Fx::from_bits(if bits < 0 { -q } else { q }))
    }

    /// `n / (2^k · π)` rounded to nearest, in integers (no float, no division), for `n` up
    /// to 8192 (larger `n` count as 8192) and `k` up to 20: the BRDFs' inverse lobe solid
    /// angles.
    pub(crate) const fn ratio_over_pi(n: u32, k: u32) -> Fx {
        // 2^52/π, rounded: 1/π with 52 bits, so that n/(2^k π) keeps every bit of Q12.20.
        const INV_PI_Q52: u64 = (4_503_599_627_370_496.0 / core::f64::consts::PI + 0.5) as u64;
        // 8192 · 2^52/π < 2^64: the product cannot overflow.
        let n = if n > 8192 { 8192 } else { n };
        let k = if k > 20 { 20 } else { k };
        let q52 = (n as u64) * INV_PI_Q52;
        let shift = 32 + k;
        let bits = (q52 + (1 << (shift - 1))) >> shift;
        if bits > i32::MAX as u64 {
            Fx::MAX
        } else {
            Fx::from_bits(bits as i32)
        }
    }

    /// The raw bits: `value · 2^20`.
    ///
    /// ```
    /// use lightcore::{Fx, Scalar};
    /// assert_eq!(Fx::from_f32(0.5).to_bits(), 1 << 19);
    /// ```
    #[inline]
    #[must_use]
    pub const fn to_bits(self) -> i32 {
        self.0.to_bits()
    }
}

impl Add for Fx {
    type Output = Fx;
    #[inline]
    fn add(self, rhs: Fx) -> Fx {
        Fx(self.0.saturating_add(rhs.0))
    }
}

impl Sub for Fx {
    type Output = Fx;
    #[inline]
    fn sub(self, rhs: Fx) -> Fx {
        Fx(self.0.saturating_sub(rhs.0))
    }
}

impl Mul for Fx {
    type Output = Fx;
    /// Rounded down to the 2^-20 grid, saturated at the ends of the range.
    #[inline]
    fn mul(self, rhs: Fx) -> Fx {
        // `fixed`'s `saturating_mul` gives the same bits (tested), but through a plain 64-bit
        // product, which is a call to `__aeabi_lmul` on a Cortex-M0 ([`wide`]).
        Fx::from_bits(wide::mul_q20(self.to_bits(), rhs.to_bits()))
    }
}

impl Div for Fx {
    type Output = Fx;
    /// `self / rhs`, truncated toward zero (as `fixed`'s division), saturated at the ends of
    /// the range; never panics: `x / 0` is [`Fx::MAX`] for `x > 0`, [`Fx::MIN`] for `x < 0`
    /// and 0 for `x = 0`. A 64-bit division (a routine on cores without a divider); the
    /// shading never divides.
    ///
    /// ```
    /// use lightcore::{Fx, Scalar};
    /// let three = Fx::from_f32(3.0);
    /// assert_eq!(three / Fx::from_f32(2.0), Fx::from_f32(1.5));
    /// assert_eq!(three / Fx::ZERO, Fx::MAX);
    /// let mut x = Fx::ONE;
    /// x /= Fx::from_f32(4.0);
    /// assert_eq!(x, Fx::from_f32(0.25));
    /// ```
    fn div(self, rhs: Fx) -> Fx {
        let (a, b) = (self.to_bits() as i64, rhs.to_bits() as i64);
        if b == 0 {
            return match a {
                0 => Fx::ZERO,
                a if a > 0 => Fx::MAX,
                _ => Fx::MIN,
            };
        }
        let q = (a << 20) / b;
        Fx::from_bits(q.clamp(i32::MIN as i64, i32::MAX as i64) as i32)
    }
}

impl DivAssign for Fx {
    /// `self = self / rhs` (see [`Div`](#impl-Div-for-Fx)).
    #[inline]
    fn div_assign(&mut self, rhs: Fx) {
        *self = *self / rhs;
    }
}

impl core::fmt::Display for Fx {
    /// The exact decimal value, as `fixed` prints it (`1.5`, `-0.25`).
    ///
    /// ```
    /// use lightcore::{Fx, Scalar};
    /// assert_eq!(format!("{}", Fx::from_f32(-2.5)), "-2.5");
    /// ```
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        core::fmt::Display::fmt(&self.0, f)
    }
}

impl AddAssign for Fx {
    /// `self = self + rhs`, saturating.
    ///
    /// ```
    /// use lightcore::{Fx, Scalar};
    /// let mut a = Fx::ONE;
    /// a += Fx::HALF;
    /// a -= Fx::ONE;
    /// a *= Fx::ONE + Fx::ONE;
    /// assert_eq!(a, Fx::ONE);
    /// ```
    #[inline]
    fn add_assign(&mut self, rhs: Fx) {
        *self = *self + rhs;
    }
}

impl SubAssign for Fx {
    /// `self = self − rhs`, saturating.
    #[inline]
    fn sub_assign(&mut self, rhs: Fx) {
        *self = *self - rhs;
    }
}

impl MulAssign for Fx {
    /// `self = self · rhs`, rounded down to the 2^-20 grid, saturating.
    #[inline]
    fn mul_assign(&mut self, rhs: Fx) {
        *self = *self * rhs;
    }
}

impl From<I12F20> for Fx {
    /// `fixed`'s Q12.20 type as lightcore's: the same bits.
    ///
    /// ```
    /// use fixed::types::I12F20;
    /// use lightcore::Fx;
    /// let x = Fx::from(I12F20::from_num(3) / 4);
    /// assert_eq!(I12F20::from(x), I12F20::from_num(0.75));
    /// ```
    #[inline]
    fn from(v: I12F20) -> Fx {
        Fx(v)
    }
}

impl From<Fx> for I12F20 {
    /// lightcore's Q12.20 as `fixed`'s type: the same bits.
    #[inline]
    fn from(v: Fx) -> I12F20 {
        v.0
    }
}

impl Neg for Fx {
    type Output = Fx;
    #[inline]
    fn neg(self) -> Fx {
        Fx(self.0.saturating_neg())
    }
}

/// `v` rounded to the nearest Q12.20 number, at compile time (for constants within range).
#[cfg(feature = "area-lights")]
pub(crate) const fn fx_const(v: f64) -> Fx {
    let scaled = v * 1_048_576.0;
    let rounded = if scaled >= 0.0 {
        scaled + 0.5
    } else {
        scaled - 0.5
    };
    Fx::from_bits(rounded as i32)
}

/// Seeds for `1/sqrt(m)`, m in [1, 4), indexed by the top seven bits of m in Q2.30 (32..=127),
/// each the value at the middle of its interval in Q0.16: at most 0.8% off.
const INV_SQRT_SEED: [u16; 96] = inv_sqrt_seeds();

const fn inv_sqrt_seeds() -> [u16; 96] {
    // 1/sqrt(m) at m = (i + 32.5) / 32, by Newton's method in f64: const fn has no sqrt.
    let mut table = [0u16; 96];
    let mut i = 0;
    while i < 96 {
        let m = (i as f64 + 32.5) / 32.0;
        let mut y = 1.0 / m; // below 1/sqrt(m) for m > 1, so Newton converges from below
        let mut k = 0;
        while k < 40 {
            y = y * (1.5 - 0.5 * m * y * y);
            k += 1;
        }
        // Below 1 for every m > 1 here, so below 2^16.
        table[i] = (y * 65536.0 + 0.5) as u16;
        i += 1;
    }
    table
}

/// An inverse length `1/|v|` at full precision: `mantissa · 2^(-shift)` in Q12.20 units
/// per unit of the scaled value, i.e. `x · (1/|v|)` has bits `(x_bits · mantissa) >> shift`.
///
/// A plain Q12.20 `1/|v|` would keep only 11 significant bits at a distance of 500; this
/// keeps 30 at every distance. Made by [`Scalar::inv_length`], used by
/// [`Scalar::mul_inv_length`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct InvLength {
    mantissa: u32,
    shift: u32,
}

impl InvLength {
    /// Zero: anything scaled by it is 0.
    const ZERO: InvLength = InvLength {
        mantissa: 0,
        shift: 42,
    };

    /// `self · 2^k`: the same mantissa, the shift `k` smaller (kept in 1..=63, where
    /// [`Scalar::mul_inv_length`]'s rounding shift is defined).
    pub(crate) const fn times_pow2(self, k: i32) -> InvLength {
        let shift = self.shift as i32 - k;
        InvLength {
            mantissa: self.mantissa,
            shift: if shift < 1 {
                1
            } else if shift > 63 {
                63
            } else {
                shift as u32
            },
        }
    }

    /// The value as a (rounded, saturated) Q12.20 number.
    ///
    /// ```
    /// use lightcore::{Fx, Scalar};
    /// let inv = Fx::inv_length(Fx::from_f32(3.0), Fx::from_f32(4.0), Fx::ZERO).unwrap();
    /// assert_eq!(inv.to_fx(), Fx::from_f32(0.2));
    /// ```
    #[inline]
    #[must_use]
    pub fn to_fx(self) -> Fx {
        Fx::ONE.mul_inv_length(self)
    }
}

/// `1 / sqrt(a)` for `a` a squared length in Q26.38, as a mantissa y in Q2.30 of `1/sqrt(m)`
/// and the even normalising shift k: the inverse length in Q12.20 is `y · 2^(k − 22)`.
/// Within 2^-23 relative (2^-23.3 measured, tested).
const fn inv_sqrt_q38(a: u64) -> (u64, u32) {
    // Normalise a by an even shift into m = a' / 2^62 in [1, 4); 1/sqrt(a) = 2^(k-31)/sqrt(m).
    let k = wide::leading_zeros(a) / 2;
    let m = wide::upper_after_shift(a, 2 * k); // Q2.30, in [2^30, 2^32)
    (inv_sqrt_normalised(m) as u64, k)
}

/// `1/sqrt(m)` in Q2.30 for `m` in Q2.30 in [1, 4) (`m` in [2^30, 2^32)).
///
/// Two Newton steps `y ← y (3 − m y²) / 2` from a 96-entry seed (0.8%), every product 32 × 32 →
/// 32 bits (one `muls` on a Cortex-M0, where a 64-bit product is a routine): the first in 16
/// bits (to about 2.5e-4), the second with `y` in 16 bits, so that `y²` is exact, and `m y²`
/// from three 16 × 16-bit partial products. Within 2^-23 relative.
// Inlined in both users: a call of its own cost the Cortex-M0 18 instructions a normalisation.
#[inline(always)]
const fn inv_sqrt_normalised(m: u32) -> u32 {
    let index = ((m >> 25) as usize).saturating_sub(32);
    // The guard is never false for m ≥ 2^30 (the top bits of m are 32..=127); it also proves
    // the index in range, so that no bounds check (and no panic) is compiled.
    let s = if index < INV_SQRT_SEED.len() {
        INV_SQRT_SEED[index] as u32
    } else {
        1 << 15
    }; // Q0.16
    // Step 1, in 16 bits: y1 = s (3 − m s²) / 2.
    let s2 = s * s; // Q0.32, exact: s < 2^16
    let ms2 = (m >> 16) * (s2 >> 16); // Q2.14 × Q0.16 = Q2.30, about 2^30
    let f = (3u32 << 30).wrapping_sub(ms2); // 3 − m s², Q2.30, about 2^31
    let y1 = (s * (f >> 16) + (1 << 14)) >> 15; // Q0.16 × Q2.14 = Q2.30, halved to Q0.16
    // Newton ends below 1/sqrt(m) ≤ 1, the rounding at most a unit above: kept below 2^16, so
    // that y1² fits 32 bits.
    let y1 = if y1 > 0xFFFF { 0xFFFF } else { y1 };
    // Step 2: y2 = y1 (3 − m y1²) / 2 = y1 + y1 r / 2, r = 1 − m y1².
    let s = y1 * y1; // Q0.32, exact
    let (mh, ml, sh, sl) = (m >> 16, m & 0xFFFF, s >> 16, s & 0xFFFF);
    // (m s) >> 32 from three partial products (the dropped ml·sl is below one unit): Q2.30.
    let p = mh * sh + ((mh * sl) >> 16) + ((ml * sh) >> 16);
    let r = (1i32 << 30).wrapping_sub(p as i32) >> 4; // 1 − m y1², Q?.26, |r| < 2^15
    ((y1 << 14) as i32).wrapping_add((y1 as i32 * r) >> 13) as u32 // Q2.30
}

/// `1/sqrt(a)` for `a > 2^16` in Q26.38, as the inverse length `mul_inv_length` applies:
/// `x · (1/sqrt a)` has bits `x_bits · y · 2^(k − 22) / 2^20 = (x_bits · y) >> (42 − k)`.
const fn inverse_root(a: u64) -> InvLength {
    let (y, k) = inv_sqrt_q38(a);
    InvLength {
        mantissa: y as u32,
        shift: 42 - k,
    }
}

/// `p = 33 − s` (0 for `s ≥ 33`): the scale by `2^p` that puts the rounding bit of
/// `x · y / 2^s` in the product's high word ([`rounded_from_high_word`]).
#[inline(always)]
const fn high_word_scale(s: u32) -> u32 {
    33u32.saturating_sub(s)
}

/// `round(x · y / 2^s)` from the high word `h` of `(x · 2^p) · y`, for `p` from
/// [`high_word_scale`] with `x · 2^p` within 32 bits: `s + p ≥ 33` puts the rounding bit in
/// `h`, so the result is `(h + 2^(t − 1)) >> t` for `t = s + p − 32`, a 32-bit shift with no
/// saturation (`|h| < 2^30`).
#[inline(always)]
const fn rounded_from_high_word(x: i32, p: u32, s: u32, y: u32) -> Fx {
    let t = s + p - 32;
    let h = wide::mul_high(x << p, y);
    Fx::from_bits((h >> (t - 1)).wrapping_add(1) >> 1)
}

/// `a · b = v · 2^s` ([`Sealed::mul_split`](crate::number::scalar::sealed::Sealed::mul_split)),
/// for non-negative operands (a negative one counts as 0): the product where it fits, else 31
/// significant bits and the shift. The exact product's two words are made once and the shift
/// read from the high word (a signed product was a call of the saturating product and, beyond
/// the range, a second exact one).
pub(crate) fn mul_split(a: Fx, b: Fx) -> (Fx, u32) {
    let non_negative = |v: Fx| v.max0().to_bits() as u32;
    let (high, low) = wide::mul_u31_words(non_negative(a), non_negative(b));
    // The product fits the range (is below 2^51) exactly when the high word is below 2^19.
    if high < 1 << 19 {
        return (Fx::from_bits(((high << 12) | (low >> 20)) as i32), 0);
    }
    // 64 − lz(p) significant bits, 51 of them kept.
    let s = 13 - wide::leading_zeros_u32(high);
    let p = ((high as u64) << 32 | low as u64) as i64;
    (Fx::from_bits(wide::round_shift(p, 20 + s)), s)
}

/// `x · inv = v · 2^s`: [`Scalar::mul_inv_length`] below 32, else 25 significant bits
/// (`v` in [16, 32]), so that `v²` fits.
pub(crate) fn mul_inv_length_split(x: Fx, inv: InvLength) -> (Fx, u32) {
    const LIMIT: i32 = 32 << 20;
    let v = x.mul_inv_length(inv);
    if v.to_bits() < LIMIT && v.to_bits() > -LIMIT {
        return (v, 0);
    }
    let p = wide::mul_i32(x.to_bits(), inv.mantissa as i32);
    let total = significant_bits(p).saturating_sub(25).max(inv.shift);
    (
        Fx::from_bits(wide::round_shift(p, total)),
        total - inv.shift,
    )
}

/// `x · 2^s`, saturated.
#[inline(always)]
pub(crate) fn times_pow2(x: Fx, s: u32) -> Fx {
    // Most colour products have no power of two: that test inline, the shift a routine. Inlined
    // whole at every colour product, it was a sixth of `LightSet::shade`'s flash on the Cortex-M0.
    if s == 0 { x } else { saturating_shift(x, s) }
}

/// [`times_pow2`] for `s > 0`.
#[inline(never)]
fn saturating_shift(x: Fx, s: u32) -> Fx {
    let bits = x.to_bits();
    let limit = i32::MAX.checked_shr(s).unwrap_or(0);
    if bits > limit {
        Fx::MAX
    } else if bits < -limit {
        Fx::MIN
    } else {
        Fx::from_bits(bits << (s & 31))
    }
}

/// How many bits `|p|` needs (for negative `p`, those of `!p`).
fn significant_bits(p: i64) -> u32 {
    let magnitude = if p < 0 { !p } else { p } as u64;
    64 - wide::leading_zeros(magnitude)
}

impl Scalar for Fx {
    const ZERO: Self = Fx(I12F20::ZERO);
    const ONE: Self = Fx(I12F20::ONE);
    const HALF: Self = Fx::from_bits(1 << 19);
    const MAX_VALUE: f32 = 2047.0;
    const MIN_DISTANCE: f32 = 1.0 / 2048.0;

    fn from_f32(value: f32) -> Self {
        Fx::from_f32(value)
    }

    #[inline]
    fn to_f32(self) -> f32 {
        self.0.to_num::<f32>()
    }

    /// Exact: every Q12.20 number is an `f64`.
    #[inline]
    fn to_f64(self) -> f64 {
        self.0.to_num::<f64>()
    }

    #[inline]
    fn clamp01(self) -> Self {
        Fx(self.0.clamp(I12F20::ZERO, I12F20::ONE))
    }

    #[inline]
    fn max0(self) -> Self {
        Fx(self.0.max(I12F20::ZERO))
    }

    type InvLength = InvLength;

    fn inv_length(x: Self, y: Self, z: Self) -> Option<InvLength> {
        Fx::inverse_length(x, y, z)
    }

    fn length(x: Self, y: Self, z: Self) -> Self {
        // The squares in Q24.40, exact: each is below 2^62, so three add without overflow.
        let sq = |v: Fx| wide::mul_i32(v.to_bits(), v.to_bits()) as u64;
        let a = sq(x) + sq(y) + sq(z);
        if a == 0 {
            return Fx::ZERO;
        }
        // With m = a · 2^(2k) / 2^62 in [1, 4) (`inv_sqrt_q38` normalises any u64 alike),
        // sqrt(a) = sqrt(m) · 2^(31 − k), and sqrt(m) = m · (1/sqrt(m)); |v| in Q12.20 is
        // sqrt(a) for a in Q24.40.
        let (y, k) = inv_sqrt_q38(a);
        let m = wide::upper_after_shift(a, 2 * k); // Q2.30
        let root = wide::mul_u32(m, y as u32) >> 30; // sqrt(m) in Q2.30, below 2^32
        // |v| bits = root · 2^(1 − k), rounded to nearest.
        match k {
            2.. => Fx::from_bits(wide::round_shift(root as i64, k - 1)),
            1 => Fx::from_bits(root.min(i32::MAX as u64) as i32),
            _ => Fx::MAX, // |v| ≥ 2^11 · sqrt(m): beyond the range
        }
    }

    fn inv_length_or_zero(x: Self, y: Self, z: Self) -> (InvLength, bool) {
        match Self::inv_length(x, y, z) {
            Some(inv) => (inv, true),
            None => (InvLength::ZERO, false),
        }
    }

    fn mul_inv_length(self, inv: InvLength) -> Self {
        self.times_inv_length(inv)
    }

    fn inv_sqrt(self) -> Option<InvLength> {
        let bits = self.to_bits();
        if bits <= 0 {
            return None;
        }
        // Q12.20 to Q26.38 is a shift by 18; a ≥ 2^18 and a < 2^49, so the shift is 20..=35.
        Some(inverse_root((bits as u64) << 18))
    }

    fn recip(self) -> Option<Self> {
        self.reciprocal()
    }

    #[inline]
    fn unit_q24(self) -> u32 {
        (self.clamp01().to_bits() as u32) << 4
    }

    #[inline]
    fn sanitize(self) -> Self {
        self.max0()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    use crate::number::xorshift;

    /// `exactly_negative` is the sign of the exact `a . b` for a coordinate vector `a` and a
    /// unit `b`, near the plane (where the rounded sum is within a few units of 0) and away
    /// from it, and the rounded sum it is given is never above the exact one.
    #[cfg(feature = "area-lights")]
    #[test]
    fn exactly_negative_is_the_exact_sign() {
        use crate::number::Vec3;
        use crate::number::scalar::sealed::Sealed;
        let mut next = xorshift(0x1234_5678_9ABC_DEF1u64);
        let mut near = 0;
        for _ in 0..200_000 {
            let r = next();
            let unit = Vec3::new(
                Fx::from_bits((r as i32) >> 11),
                Fx::from_bits(((r >> 21) as i32) >> 11),
                Fx::from_bits(((r >> 42) as i32) >> 11),
            )
            .normalize_or_zero();
            let r2 = next();
            // Offsets anywhere, and two times in three a few units from the plane through 0.
            let shift = [1, 20, 26][(r2 % 3) as usize];
            let c = |k: u32| Fx::from_bits(((r2 >> k) as i32) >> shift);
            let a = Vec3::new(c(2), c(23), c(44));
            let dot = a.dot(unit);
            let exact: i64 = [(a.x, unit.x), (a.y, unit.y), (a.z, unit.z)]
                .iter()
                .map(|(x, y)| x.to_bits() as i64 * y.to_bits() as i64)
                .sum();
            assert!(
                (dot.to_bits() as i64) << 20 <= exact || dot == Fx::MIN,
                "{a:?} . {unit:?}"
            );
            near += (-3..0).contains(&dot.to_bits()) as u32;
            assert_eq!(
                Fx::exactly_negative(dot, a, unit),
                exact < 0,
                "{a:?} . {unit:?}"
            );
        }
        assert!(near > 1000, "{near} draws near the plane");
    }

    /// `dot_rounded` is the exact `a . b` rounded to nearest (ties up), for vectors anywhere
    /// in the range and unit ones, saturated beyond it.
    #[cfg(feature = "area-lights")]
    #[test]
    fn dot_rounded_is_the_exact_dot_product_rounded_once() {
        use crate::number::Vec3;
        use crate::number::scalar::sealed::Sealed;
        let mut next = xorshift(0x0DD0_7A11_5EED_0001u64);
        for i in 0..200_000 {
            let r = next();
            let shift = [0, 8, 11, 20][(i % 4) as usize];
            let c = |k: u32, r: u64| Fx::from_bits(((r >> k) as i32) >> shift);
            let a = Vec3::new(c(0, r), c(21, r), c(42, r));
            let r2 = next();
            let b = if i % 2 == 0 {
                Vec3::new(c(1, r2), c(22, r2), c(43, r2)).normalize_or_zero()
            } else {
                Vec3::new(c(1, r2), c(22, r2), c(43, r2))
            };
            let exact: i128 = [(a.x, b.x), (a.y, b.y), (a.z, b.z)]
                .iter()
                .map(|(x, y)| x.to_bits() as i128 * y.to_bits() as i128)
                .sum();
            let nearest = (exact + (1 << 19)) >> 20;
            let want = nearest.clamp(i32::MIN as i128, i32::MAX as i128) as i32;
            let got = Fx::dot_rounded(a, b);
            assert_eq!(got.to_bits(), want, "{a:?} . {b:?}");
            if (i32::MIN as i128..=i32::MAX as i128).contains(&nearest) {
                // Within half a unit, where the plain dot product is up to three below.
                assert!(((got.to_bits() as i128) << 20) - exact <= 1 << 19);
                assert!(exact - ((got.to_bits() as i128) << 20) <= 1 << 19);
            }
        }
    }

    /// `times_inv_length`'s high-word path gives the bits of the exact product's rounding
    /// shift, for every shift and both signs: components of vectors of every length with
    /// their own inverse length, and any value with any mantissa.
    #[test]
    fn times_inv_length_is_the_rounded_exact_product() {
        let exact = |x: Fx, inv: InvLength| {
            let p = x.to_bits() as i64 * inv.mantissa as i64;
            let s = inv.shift;
            let r = (p + (1i64 << (s - 1))) >> s;
            Fx::from_bits(r.clamp(i32::MIN as i64, i32::MAX as i64) as i32)
        };
        let mut next = xorshift(0x2545_F491_4F6C_DD1Du64);
        for i in 0..400_000u32 {
            let r = next();
            let v = |s: u64| Fx::from_bits((s as i32) >> ((s >> 59) as u32 + i % 5).min(31));
            let (x, y, z) = (v(r), v(r >> 21), v(r.rotate_left(17)));
            if let Some(inv) = Fx::inverse_length(x, y, z) {
                for c in [x, y, z] {
                    assert_eq!(c.times_inv_length(inv), exact(c, inv), "{c:?} {inv:?}");
                }
            }
            let inv = InvLength {
                mantissa: (next() as u32) >> 1,
                shift: 1 + (next() % 63) as u32,
            };
            let c = Fx::from_bits(next() as i32 >> (i % 32));
            assert_eq!(c.times_inv_length(inv), exact(c, inv), "{c:?} {inv:?}");
        }
        // Halfway cases of both signs.
        for s in 1..=63u32 {
            for x in [1, -1, 3, -3, i32::MAX, i32::MIN, 1 << 20, -(1 << 20)] {
                let inv = InvLength {
                    mantissa: 1 << 30,
                    shift: s,
                };
                let c = Fx::from_bits(x);
                assert_eq!(c.times_inv_length(inv), exact(c, inv), "{x} {s}");
            }
        }
    }

    #[test]
    fn length_is_within_a_step_over_the_range() {
        let mut next = xorshift(0x9E37_79B9_7F4A_7C15u64);
        for i in 0..20000 {
            let state = next();
            let v = |s: u64| Fx::from_bits((s as i32) >> ((s >> 59) as u32 + i % 3).min(31));
            let (x, y, z) = (v(state), v(state >> 21), v(state.rotate_left(17)));
            let exact = (x.to_f64().powi(2) + y.to_f64().powi(2) + z.to_f64().powi(2)).sqrt();
            let got = Fx::length(x, y, z).to_f64();
            let want = exact.min(Fx::MAX.to_f64());
            let step = 2f64.powi(-20);
            assert!(
                (got - want).abs() <= step + want * 2f64.powi(-21),
                "|{x:?}, {y:?}, {z:?}| = {got}, want {want}"
            );
        }
        assert_eq!(Fx::length(Fx::ZERO, Fx::ZERO, Fx::ZERO), Fx::ZERO);
        assert_eq!(Fx::length(Fx::MIN, Fx::MIN, Fx::MIN), Fx::MAX);
        assert_eq!(
            Fx::length(Fx::from_bits(1), Fx::ZERO, Fx::ZERO),
            Fx::from_bits(1)
        );
    }

    #[test]
    fn quotients_are_fixed_s() {
        let mut next = xorshift(0x2545_F491_4F6C_DD1Du64);
        for _ in 0..20000 {
            let state = next();
            let a = (state as i32) >> (state >> 59);
            let b = ((state >> 32) as i32) >> ((state >> 27) & 31);
            if b == 0 {
                continue;
            }
            let ours = (Fx::from_bits(a) / Fx::from_bits(b)).0;
            let theirs = I12F20::from_bits(a).saturating_div(I12F20::from_bits(b));
            assert_eq!(ours, theirs, "{a} / {b}");
        }
        assert_eq!(Fx::MIN / -Fx::ONE, Fx::MAX);
        assert_eq!(-Fx::ONE / Fx::ZERO, Fx::MIN);
        assert_eq!(Fx::ZERO / Fx::ZERO, Fx::ZERO);
    }

    /// The float form `from_f32` had: scale, truncate, round half away from zero, saturate.
    fn from_f32_by_float(value: f32) -> Fx {
        let scaled = value * 1_048_576.0;
        let whole = scaled as i64;
        let rest = scaled - whole as f32;
        let rounded = if rest >= 0.5 {
            whole.saturating_add(1)
        } else if rest <= -0.5 {
            whole.saturating_sub(1)
        } else {
            whole
        };
        Fx::from_bits(rounded.clamp(i32::MIN as i64, i32::MAX as i64) as i32)
    }

    #[test]
    fn from_f32_by_the_bits_is_the_float_form() {
        // Every 997th bit pattern (all exponents, signs and NaNs on the way), the infinities,
        // and every pattern near the exponents where the form changes.
        let strided = (0..=u32::MAX / 997)
            .map(|i| i * 997)
            .chain([0x7F80_0000, 0xFF80_0000]);
        let edges = [0u32, 105, 106, 107, 129, 130, 131, 137, 138, 139, 254, 255]
            .into_iter()
            .flat_map(|e| (0..4096u32).map(move |m| e << 23 | m | (m & 0xF) << 19))
            .flat_map(|b| [b, b | 1 << 31, b | 0x7F_F000]);
        for b in strided.chain(edges) {
            let v = f32::from_bits(b);
            assert_eq!(Fx::from_f32(v), from_f32_by_float(v), "{v:e} ({b:#x})");
        }
        for v in [
            0.5 / 1_048_576.0,
            -0.5 / 1_048_576.0,
            2048.0,
            -2048.0,
            2_047.999_9,
        ] {
            assert_eq!(Fx::from_f32(v), from_f32_by_float(v), "{v:e}");
        }
    }

    #[test]
    fn reciprocals_are_the_64_bit_quotients_at_every_edge() {
        let by_division = |bits: i32| {
            let q = (1i64 << 40) / bits as i64;
            i32::try_from(q).ok().map(Fx::from_bits)
        };
        let edges = (-1100..1100)
            .chain(i32::MIN..i32::MIN + 1100)
            .chain(i32::MAX - 1100..=i32::MAX)
            .chain((0..31).flat_map(|k| [(1i32 << k) - 1, 1 << k, (1 << k) + 1, -(1 << k)]));
        for bits in edges.filter(|&b| b != 0) {
            assert_eq!(
                Fx::from_bits(bits).reciprocal(),
                by_division(bits),
                "1/{bits}"
            );
        }
        assert_eq!(Fx::ZERO.reciprocal(), None);
    }

    #[test]
    fn reciprocals_are_fixed_s_quotients() {
        let mut next = xorshift(0x2545_F491_4F6C_DD1Du64);
        for i in 0..20000 {
            let state = next();
            let bits = ((state as i32) >> (state >> 59)).wrapping_add(i % 3 - 1);
            let ours = Fx::from_bits(bits).reciprocal().map(|v| v.0);
            let theirs = I12F20::ONE.checked_div(I12F20::from_bits(bits));
            assert_eq!(ours, theirs, "1/{bits}");
        }
    }

    #[test]
    fn ratios_over_pi_are_within_half_a_step() {
        for n in [1u32, 2, 3, 31, 257, 1025, 1026, 8192] {
            for k in [0u32, 1, 3] {
                let d = (1u32 << k) as f64;
                let exact = n as f64 / (d * core::f64::consts::PI);
                let exact = exact.min(Fx::MAX.to_f64());
                let got = Fx::ratio_over_pi(n, k).to_f64();
                assert!(
                    (got - exact).abs() <= 0.5 / 1_048_576.0 + 1e-12,
                    "{n}/({d}π)"
                );
            }
        }
    }

    #[test]
    fn products_round_as_fixed_does() {
        let mut next = xorshift(0x2545_F491_4F6C_DD1Du64);
        let mut values = std::vec![0, 1, -1, i32::MAX, i32::MIN, 1 << 20, -(1 << 20), 0xFFFFF];
        for _ in 0..3000 {
            let state = next();
            values.push((state as i32) >> (state >> 59));
        }
        for &a in &values {
            for &b in values.iter().step_by(3) {
                let ours = Fx::from_bits(a) * Fx::from_bits(b);
                let theirs = I12F20::from_bits(a).saturating_mul(I12F20::from_bits(b));
                assert_eq!(ours.0, theirs, "{a} * {b}");
            }
        }
    }

    /// `mul_split` gives the product's bits where it fits and 31 significant bits with the
    /// shift beyond; `times_pow2` applies the shift with one saturation.
    #[test]
    fn split_products_keep_their_value_beyond_the_range() {
        let values = [0.0, 1e-6, 0.3, 1.0, 45.5, 100.0, 1000.0, 2047.0];
        for a in values {
            for b in values {
                let (fa, fb) = (Fx::from_f32(a), Fx::from_f32(b));
                let (v, s) = mul_split(fa, fb);
                let exact = fa.to_f64() * fb.to_f64();
                if s == 0 {
                    assert!(exact < 2048.0, "{a} · {b}");
                    assert_eq!(v, fa * fb, "{a} · {b}");
                } else {
                    let got = v.to_f64() * (s as f64).exp2();
                    assert!(
                        (got - exact).abs() <= exact * 2f64.powi(-30),
                        "{a} · {b}: {got}"
                    );
                    assert!(v.to_f64() >= 1024.0 && v.to_f64() < 2048.0);
                    assert_eq!(times_pow2(v, s), Fx::MAX);
                }
            }
        }
        assert_eq!(times_pow2(Fx::from_f32(3.0), 2), Fx::from_f32(12.0));
        assert_eq!(times_pow2(Fx::from_f32(3.0), 40), Fx::MAX);
        assert_eq!(times_pow2(Fx::from_f32(-3.0), 40), Fx::MIN);
        assert_eq!(times_pow2(Fx::ZERO, 40), Fx::ZERO);
    }

    /// The split product of signed operands (as `mul_split` was): the saturating product
    /// where it fits, else the exact one's 31 significant bits and the shift.
    fn signed_split(a: Fx, b: Fx) -> (Fx, u32) {
        let v = a * b;
        if v != Fx::MAX && v != Fx::MIN {
            return (v, 0);
        }
        let p = a.to_bits() as i64 * b.to_bits() as i64;
        let s = significant_bits(p).saturating_sub(51);
        if s == 0 {
            return (v, 0);
        }
        (Fx::from_bits(wide::round_shift(p, 20 + s)), s)
    }

    /// The split product of non-negative operands gives the bits of the signed one, at the
    /// range's edge (the product at and around 2048) and over random magnitudes.
    #[test]
    fn non_negative_split_products_are_the_signed_ones() {
        let mut next = crate::number::xorshift(0x2545_F491_4F6C_DD1D);
        let edges = [
            0,
            1,
            0x7FF,
            0x800,
            0xFFFF,
            0x1_0000,
            1 << 20,
            i32::MAX - 1,
            i32::MAX,
        ];
        let root = (1u64 << 51).isqrt() as i32; // a · a about 2^51: the edge of the range
        let near = (-3..=3).map(|d| root + d);
        let random = (0..20000).map(|_| {
            let r = next();
            (((r as u32) >> 1) >> (r >> 59)) as i32
        });
        let values: std::vec::Vec<i32> = edges.into_iter().chain(near).chain(random).collect();
        for (i, &a) in values.iter().enumerate() {
            for &b in values.iter().skip(i % 7).step_by(97).chain(&edges) {
                let (fa, fb) = (Fx::from_bits(a), Fx::from_bits(b));
                assert_eq!(mul_split(fa, fb), signed_split(fa, fb), "{a:#x} · {b:#x}");
            }
        }
        // A negative operand counts as 0 (no split product has one; this is the defined answer).
        let (one, minus) = (Fx::ONE, Fx::from_f32(-3.0));
        assert_eq!(mul_split(minus, one), (Fx::ZERO, 0));
        assert_eq!(mul_split(Fx::MAX, Fx::MIN), (Fx::ZERO, 0));
    }

    /// `g · (1/d)` beyond 32 keeps 25 significant bits and a shift: `g = 2047` at the
    /// smallest distance is 2^22. Within 2^-18 relative: the inverse length of a vector only
    /// 517 units of 2^-20 long is measured to about 2^-19 here.
    #[test]
    fn split_ratios_keep_their_value_beyond_the_range() {
        for (g, d) in [
            (1.0, 1.0),
            (10.0, 0.5),
            (100.0, 1.0),
            (2047.0, 1.01 / 2048.0),
            (5.0, 0.01),
        ] {
            let d = Fx::from_f32(d);
            let inv = Fx::inv_length(d, Fx::ZERO, Fx::ZERO).unwrap();
            let g = Fx::from_f32(g);
            let (v, s) = mul_inv_length_split(g, inv);
            let exact = g.to_f64() / d.to_f64();
            let got = v.to_f64() * (s as f64).exp2();
            assert!(
                (got - exact).abs() <= exact * 2f64.powi(-18),
                "{g:?}/{d:?}: {got} vs {exact}"
            );
            if exact < 32.0 {
                assert_eq!((v, s), (g.mul_inv_length(inv), 0));
            } else {
                assert!(v.to_f64() >= 16.0 && v.to_f64() <= 32.0);
            }
        }
    }

    #[test]
    fn inverse_lengths_are_accurate_and_refused_below_the_smallest_distance() {
        // 1/|v| within 2^-23 relative (the inverse root's 2^-23.3 and the 32-bit sum of the
        // squares' upper words, 2^-26), over magnitudes from the smallest distance to the end
        // of the range in every direction, i32::MIN included.
        let check = |bits: [i32; 3]| {
            let exact = bits.iter().map(|&b| (b as f64).powi(2)).sum::<f64>().sqrt();
            let v = bits.map(Fx::from_bits);
            match Fx::inverse_length(v[0], v[1], v[2]) {
                // Σ bits² ≥ 2^18 ⟺ |v| ≥ 2^-11, exactly.
                None => assert!(exact * exact < (1u64 << 18) as f64, "{bits:?} refused"),
                Some(inv) => {
                    assert!(exact * exact >= (1u64 << 18) as f64, "{bits:?} accepted");
                    // x · inv has bits x_bits · mantissa / 2^shift = x_bits · 2^20 / |v|_bits.
                    let got = inv.mantissa as f64 / 2f64.powi(inv.shift as i32);
                    let want = 2f64.powi(20) / exact;
                    assert!(
                        (got - want).abs() <= want * 2f64.powi(-23),
                        "{bits:?}: {got} for {want}"
                    );
                }
            }
        };
        vectors(0x9E37_79B9_7F4A_7C15u64, 200_000).for_each(check);
    }

    /// `count` vectors as bits, the largest component's magnitude below 2^0 to 2^32 (the whole
    /// range) and the others any below it; then the smallest distance itself and a unit below
    /// it, and the ends of the range.
    fn vectors(seed: u64, count: usize) -> impl Iterator<Item = [i32; 3]> {
        let mut next = xorshift(seed);
        let random = (0..count).map(move |_| {
            let top = (next() % 33) as u32;
            let mut c = || {
                let r = next();
                let m = if top == 32 {
                    r as u32
                } else {
                    (r >> 1) as u32 % (1u32 << top).max(1)
                };
                if r & 1 == 0 {
                    m as i32
                } else {
                    (m as i32).wrapping_neg()
                }
            };
            [c(), c(), c()]
        });
        random.chain([
            [512, 0, 0],
            [511, 0, 0],
            [0, -512, 0],
            [295, 296, 296],
            [296, 296, 296],
            [i32::MIN, 0, 0],
            [i32::MIN, i32::MIN, i32::MIN],
            [i32::MAX, i32::MIN, i32::MAX],
            [i32::MAX, i32::MAX, i32::MAX],
            [1 << 20, -(1 << 20), 1],
            [1, 0, 0],
            [0, 0, 0],
        ])
    }

    #[test]
    fn a_vector_normalised_in_one_routine_has_the_bits_of_its_products() {
        // Each component as `times_inv_length` gives it, over every magnitude of the largest
        // component (from below the smallest distance to the end of the range, i32::MIN
        // included) and the others any below it.
        let check = |bits: [i32; 3]| {
            let [x, y, z] = bits.map(Fx::from_bits);
            let want = Fx::inverse_length(x, y, z)
                .map(|inv| ([x, y, z].map(|c| c.times_inv_length(inv)), inv));
            assert_eq!(
                Fx::normalized_with_inverse_length(x, y, z),
                want,
                "{bits:?}"
            );
        };
        vectors(0x2545_F491_4F6C_DD1Du64, 300_000).for_each(check);
    }

    #[test]
    fn an_inverse_length_doubled_is_that_of_the_vector_made_whole() {
        // The inverse length of v · 2^k, times 2^k, is v's own: the same mantissa (the
        // squared length normalises to the same m), the shift k larger; and back.
        for bits in [
            [512, 0, 0],
            [300, -400, 77],
            [1, 2, 3],
            [-600, 600, 600],
            [70_000, 5, 0],
        ] {
            for k in 0..=10u32 {
                let v = bits.map(Fx::from_bits);
                let scaled = bits.map(|b| Fx::from_bits(b << k));
                let whole = Fx::inverse_length(v[0], v[1], v[2]);
                let scaled_inv = Fx::inverse_length(scaled[0], scaled[1], scaled[2]);
                let made = scaled_inv.map(|i| i.times_pow2(k as i32));
                if let Some(w) = whole {
                    assert_eq!(made, Some(w), "{bits:?} · 2^{k}");
                    // And back: v's, halved k times, is that of v · 2^k.
                    assert_eq!(
                        Some(w.times_pow2(-(k as i32))),
                        scaled_inv,
                        "{bits:?} · 2^{k}"
                    );
                }
            }
        }
    }

    #[test]
    fn inv_sqrt_is_accurate_over_the_range() {
        let mut a: u64 = (1 << 16) + 1;
        let mut worst = 0f64;
        while a < u64::MAX / 3 {
            let exact = (2f64.powi(39) / (a as f64).sqrt()).round();
            if exact >= 2f64.powi(31) {
                a = a + a / 7919 + 1;
                continue;
            }
            let (y, k) = inv_sqrt_q38(a);
            let got = (y as f64 * 2f64.powi(k as i32 - 22)).round();
            let rel = (got - exact).abs() / exact;
            if exact > 1e7 {
                worst = worst.max(rel);
            }
            assert!(
                (got - exact).abs() <= 1.0 + exact * 2f64.powi(-21),
                "a={a} got={got} exact={exact}"
            );
            a = a + a / 7919 + 1;
        }
        std::println!("worst relative error: {worst:e} (2^{:.1})", worst.log2());
    }
}
