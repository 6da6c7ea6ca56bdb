//! The number type every formula is written over.
//!
//! Each light model and BRDF is written once, generic over [`Scalar`]; the two backends are the
//! implementations of this trait: [`f32`] (see [`crate::number::float`]) and [`Fx`](crate::Fx)
//! (see [`crate::number::fixed_point`]).

use core::fmt::Debug;
use core::ops::{Add, Mul, Neg, Sub};

/// `θ / sin θ ≈ Σ c_k y^k` for `y = cos θ` in [0, 1], degree 8, fitted by Lawson's iteration
/// (minimax) on 2000 Chebyshev nodes: within 9.1e-8 on [0, 1] (checked in f64 on 20001
/// points by a test in `area`). The value at `y = 0` is π/2, at `y = 1` it is 1.
#[cfg(feature = "area-lights")]
pub(crate) const THETA_OVER_SINE: [f64; 9] = [
    1.5707962366815906,
    -0.9999841149857538,
    0.7849352050395223,
    -0.6614010102941991,
    0.5582459168044958,
    -0.4271768852621806,
    0.25632364508139205,
    -0.09986716331676955,
    0.01812825995416266,
];

/// `(θ / sin θ − 1) / t ≈ c_0 + c_1 t + c_2 t² + c_3 t³` for `t = sin²(θ/2)`: the first terms
/// of the series of `asin(x) / (x sqrt(1 − x²))` in `x² = t` (`2^(2n) (n!)² / (2n+1)!`). Used
/// where `t ≤ 1/64` (an edge within 14.4°): the next term, `256/693 t⁴`, is then below 2^-21
/// of the rectangle's `|Φ|`.
#[cfg(feature = "area-lights")]
pub(crate) const SMALL_EDGE: [f64; 4] = [2.0 / 3.0, 8.0 / 15.0, 16.0 / 35.0, 128.0 / 315.0];

// `Rgb::from_srgb8`'s tables, generated at build time from the f64 curve.
include!(concat!(env!("OUT_DIR"), "/srgb_decoded.rs"));

pub(crate) mod sealed {
    /// Seals [`Scalar`](super::Scalar), and carries the constants the formulas need in each
    /// backend's own representation, evaluated at compile time (a conversion per shaded
    /// point would be a soft-float call on a core without an FPU).
    pub trait Sealed: Sized {
        #[cfg(feature = "area-lights")]
        /// `θ / sin θ` as a polynomial in `cos θ` on [0, 1] ([`super::THETA_OVER_SINE`]).
        const THETA_OVER_SINE: [Self; 9];
        #[cfg(feature = "area-lights")]
        /// `(θ / sin θ − 1) / sin²(θ/2)` for small `θ` ([`super::SMALL_EDGE`]).
        const SMALL_EDGE: [Self; 4];
        #[cfg(feature = "area-lights")]
        /// π.
        const PI: Self;
        #[cfg(feature = "area-lights")]
        /// Whether `a . b < 0`, given `dot = a.dot(b)`, for `b` a unit vector: which side of
        /// an area light's plane a point is on. Exact in `Fx`: the sum of three products each
        /// rounded down is up to three units below the exact one, which put points just behind
        /// a plane in front of it (and lit them with the whole light); so where `dot` is within
        /// three units below 0, the exact products decide.
        fn exactly_negative(
            dot: Self,
            a: crate::number::Vec3<Self>,
            b: crate::number::Vec3<Self>,
        ) -> bool;

        #[cfg(feature = "area-lights")]
        /// `a . b` rounded once, to nearest: in `Fx` from the exact products summed in 64
        /// bits, where `a.dot(b)` rounds each of its three products down (up to three units
        /// below the exact sum). For an area light's `n . Φ`, which near the horizon is a
        /// few units of the grid: there that bias was most of the error. In `f32` the dot
        /// product (each product rounded to nearest already).
        fn dot_rounded(a: crate::number::Vec3<Self>, b: crate::number::Vec3<Self>) -> Self;

        /// A power of two a value is to be multiplied by, `2^s`, so that a product of
        /// colours and a decay can exceed the backend's range until the last product, which
        /// alone saturates: `()` in f32 (its range is wide enough), `u32` in fixed point.
        type Pow2: Copy + core::fmt::Debug + PartialEq + Default;

        /// `self · rhs` as `(v, s)` with `self · rhs = v · 2^s`, for non-negative operands
        /// (colours, and the quad light's radiance times a length: every split product):
        /// the product itself where it fits the range (in `Fx` the same bits as `*`), else
        /// `v` in [1024, 2048) rounded to nearest. In `Fx` a negative operand counts as 0,
        /// which made the product cheaper than a signed one: a point light with Blinn took
        /// the Cortex-M0 138 instructions fewer (1590 to 1452, 2026-12-24).
        fn mul_split(self, rhs: Self) -> (Self, Self::Pow2);

        /// `self · inv` as `(v, s)` with `self · inv = v · 2^s`: the same bits as
        /// [`mul_inv_length`](super::Scalar::mul_inv_length) below 32, else `v` in [16, 32].
        /// So the square of `v` fits in fixed point.
        fn mul_inv_length_split(self, inv: Self::InvLength) -> (Self, Self::Pow2)
        where
            Self: super::Scalar;

        /// `inv · 2^k` (exact), for `k` from −24 to 24: the inverse length of a vector `2^k`
        /// times shorter than the one `inv` is of (for `k > 0`, of a length doubled `k` times
        /// made whole again; for `k < 0`, of a length doubled `−k` times).
        fn inv_length_times_pow2(inv: Self::InvLength, k: i32) -> Self::InvLength
        where
            Self: super::Scalar;

        /// `2^a · 2^b`.
        fn pow2_product(a: Self::Pow2, b: Self::Pow2) -> Self::Pow2;

        /// `self · 2^s`, saturated; `self` for `s = 0`.
        fn times_pow2(self, s: Self::Pow2) -> Self;

        /// `self · rhs`, the same bits as `*`, for operands usually within 1 (the powers of a
        /// cosine in `powi`). In fixed point on a core without a long multiply, the product's
        /// two-multiply path for such operands is inlined there rather than called (the call
        /// cost about as much as the product).
        fn mul_near_unit(self, rhs: Self) -> Self;

        /// `self · rhs`, the same bits as `*`, for operands in [0, 1] (clamped cosines and
        /// their powers): in fixed point on a core without a long multiply, the product's
        /// two-multiply path with no test of the operands (a wrong product beyond it).
        fn mul_unit_interval(self, rhs: Self) -> Self;

        /// The linear value of the sRGB code `code`, from a table written at build time.
        fn srgb_decoded(code: u8) -> Self;

        /// [`Scalar::MAX_VALUE`](super::Scalar::MAX_VALUE) in the backend, so that a
        /// constructor given the backend's own numbers checks them without float.
        const LIMIT: Self;

        /// 1024: what lengths too short for a direction are magnified by before one is taken
        /// (exact in both backends): the quad's frame where all its lengths are below 2^-9, a
        /// sphere's or disk's offset within the smallest distance of its centre.
        const MAGNIFIER: Self;

        /// `n / (2^k · π)` (the BRDFs' inverse lobe solid angles), in fixed point with
        /// integers only.
        fn ratio_over_pi(n: u32, k: u32) -> Self;

        /// Whether a product costs more than a test of its operands: in fixed point it is a
        /// routine (ARMv6-M) or a long multiply with saturation; in f32 one instruction where
        /// there is an FPU, a routine where there is none. Where true, `Ambient::times_plus` leaves out the three products of
        /// a black ambient light, which `LightSet::shade` would make at every point (its only
        /// use; BENCHMARKS.md, "What bounds them", has the instructions either way).
        const DEAR_PRODUCTS: bool;

        /// `(v / |v|, 1/|v|)`, or `None` where [`inv_length`](super::Scalar::inv_length)
        /// is: the bits of each component times the inverse length
        /// ([`mul_inv_length`](super::Scalar::mul_inv_length)). In fixed point one routine for
        /// the three, whose products need no test of their range (a component of the vector
        /// never leaves it).
        #[inline(always)]
        fn normalized(x: Self, y: Self, z: Self) -> Option<([Self; 3], Self::InvLength)>
        where
            Self: super::Scalar,
        {
            let inv = Self::inv_length(x, y, z)?;
            // Written out: through `[x, y, z].map` the Cortex-M4F's f32 lost its inlining.
            let v = [
                x.mul_inv_length(inv),
                y.mul_inv_length(inv),
                z.mul_inv_length(inv),
            ];
            Some((v, inv))
        }

        /// [`normalized`](Self::normalized) as `(zeros, a zero inverse length, false)` where
        /// that gives `None`, the same bits where it gives a value: in f32 without a branch,
        /// so that loops over points vectorise.
        #[inline(always)]
        fn normalized_or_zero(x: Self, y: Self, z: Self) -> ([Self; 3], Self::InvLength, bool)
        where
            Self: super::Scalar,
        {
            let (inv, ok) = Self::inv_length_or_zero(x, y, z);
            let v = [
                x.mul_inv_length(inv),
                y.mul_inv_length(inv),
                z.mul_inv_length(inv),
            ];
            // A select: a refused length may be infinite, and ∞ · 0 is NaN.
            (if ok { v } else { [Self::ZERO; 3] }, inv, ok)
        }

        /// Whether the value is finite (always in fixed point).
        fn finite(self) -> bool;

        /// Whether a sum or difference may have saturated: at an end of the range (never in
        /// f32, whose inputs are limited far below its range).
        fn at_an_end(self) -> bool;
    }
}

/// A number type lightcore can shade with: `f32` or the fixed-point [`Fx`](crate::Fx).
///
/// The operators never panic. On `f32` they are IEEE arithmetic; on `Fx` they saturate at the
/// ends of the range instead of wrapping. The trait is sealed: the shading code relies on the
/// domain limits below, which are proved for these two types only.
pub trait Scalar:
    sealed::Sealed
    + Copy
    + Default
    + Debug
    + PartialEq
    + PartialOrd
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Neg<Output = Self>
{
    /// 0.
    const ZERO: Self;
    /// 1.
    const ONE: Self;
    /// 0.5 (exact in both backends; a constant, so the per-point path converts no float).
    const HALF: Self;
    /// The largest colour component, target distance or light-set-wide value a constructor
    /// accepts for this backend (`f32`: 2^20; `Fx`: 2047).
    const MAX_VALUE: f32;
    /// The smallest distance |p - x| at which a positional light still lights x
    /// (`f32`: 2^-20; `Fx`: 2^-11). Closer points receive nothing from that light.
    const MIN_DISTANCE: f32;

    /// Converts from `f32`, rounding to nearest and saturating at the ends of the range
    /// (`f32`: the infinities become ±`f32::MAX`; `Fx`: beyond ±2048); NaN becomes 0. So the
    /// result is always finite. Never panics.
    ///
    /// ```
    /// use lightcore::{Fx, Scalar};
    /// assert_eq!(f32::from_f32(f32::NAN), 0.0);
    /// assert_eq!(f32::from_f32(f32::NEG_INFINITY), -f32::MAX);
    /// assert_eq!(Fx::from_f32(f32::NAN), Fx::ZERO);
    /// assert_eq!(Fx::from_f32(1e9), Fx::from_bits(i32::MAX)); // just below 2048
    /// ```
    fn from_f32(value: f32) -> Self;

    /// Converts to `f32` (exact for `Fx` values whose magnitude is below 16).
    fn to_f32(self) -> f32;

    /// Converts to `f64`, exactly. For checking results; shading never calls it.
    fn to_f64(self) -> f64;

    /// `clamp(y)` of CONVENTIONS.md: 0 below 0, y on [0, 1], 1 above 1. NaN gives 0.
    #[must_use]
    fn clamp01(self) -> Self;

    /// `max(y, 0)`, with NaN giving 0.
    #[must_use]
    fn max0(self) -> Self;

    /// An inverse length `1/|v|`, held at the backend's full precision: `f32` itself, or
    /// for `Fx` a 30-bit mantissa and a shift ([`fixed_point::InvLength`](crate::number::fixed_point::InvLength)),
    /// so that a direction far from the light keeps all its bits.
    #[cfg(not(feature = "defmt"))]
    type InvLength: Copy + Debug + PartialEq;
    /// See above.
    #[cfg(feature = "defmt")]
    type InvLength: Copy + Debug + PartialEq + defmt::Format;

    /// `1 / sqrt(x² + y² + z²)`, or `None` when the length is below [`Self::MIN_DISTANCE`]
    /// or not finite. This is the one inverse square root of the per-point path.
    ///
    /// Accuracy: `f32`, within 1.25 ulp (micromath's 3.5% seed, two Newton steps and a
    /// residual correction); `Fx`, within 2^-23 relative (a 96-entry seed table and two
    /// Newton steps, every product 32 × 32 → 32 bits).
    fn inv_length(x: Self, y: Self, z: Self) -> Option<Self::InvLength>;

    /// [`Self::inv_length`] without the `Option`: `(1/|v|, true)`, or `(0, false)` where that
    /// gives `None` (a zero inverse length, so that anything scaled by it is 0). Written
    /// without a branch in `f32`, so that a loop over many points that calls it can
    /// vectorise; the same bits as [`Self::inv_length`] where that gives a value.
    fn inv_length_or_zero(x: Self, y: Self, z: Self) -> (Self::InvLength, bool);

    /// `|v| = sqrt(x² + y² + z²)` for any `v`, also shorter than [`Self::MIN_DISTANCE`] (0 for
    /// the zero vector; saturated where it does not fit; NaN gives 0). For magnitudes, such as
    /// an area light's solid angle far away, where a direction is not needed.
    ///
    /// Accuracy: `f32`, a few ulp (above `1e-19`, below which the squares underflow);
    /// `Fx`, within one step of 2^-20 plus 2^-22 relative (the squares are exact in 64 bits).
    ///
    /// ```
    /// use lightcore::{Fx, Scalar};
    /// assert_eq!(f32::length(3.0, 4.0, 0.0), 5.0);
    /// let tiny = Fx::from_bits(300); // 2.9e-4: below MIN_DISTANCE, still measured
    /// assert_eq!(Fx::length(tiny, Fx::ZERO, Fx::ZERO), tiny);
    /// ```
    fn length(x: Self, y: Self, z: Self) -> Self;

    /// `self · inv`: a value scaled by an inverse length, rounded once (to nearest for `Fx`,
    /// saturated).
    #[must_use]
    fn mul_inv_length(self, inv: Self::InvLength) -> Self;

    /// `1 / sqrt(self)` for a positive `self`, as an inverse length; `None` for `self` not
    /// positive and finite (`f32`: below `f32::MIN_POSITIVE`; `Fx`: zero or negative).
    ///
    /// The area lights take their square roots (`|v| = v² · (1/sqrt(v²))`) and their
    /// per-point reciprocals (`1/v = (1/sqrt(v))²`) from it, so they need no division either.
    /// Accuracy as [`Self::inv_length`].
    fn inv_sqrt(self) -> Option<Self::InvLength>;

    /// `1 / self`, or `None` when the result is not finite or does not fit. Only constructors
    /// call it, so the per-point path needs no division.
    fn recip(self) -> Option<Self>;

    /// The value clamped to [0, 1] as an unsigned fixed-point number with 24 fractional bits
    /// (rounded down; exact for `Fx`). The output encoders look this key up in their tables.
    fn unit_q24(self) -> u32;

    /// Makes a shaded colour component finite and non-negative: NaN gives 0, values above
    /// the type's largest finite value give that value. The identity on `Fx`.
    #[must_use]
    fn sanitize(self) -> Self;
}

/// `base^exponent` by repeated squaring: at most 2·16 multiplications, no table, no panic.
///
/// For `base` in [0, 1] the result stays in [0, 1]. Accuracy: each squaring doubles the
/// relative error of its input, so the result carries about `exponent` times the rounding
/// error of one multiplication (`f32`: 2^-24 each; `Fx`: 2^-20 absolute each).
///
/// ```
/// assert_eq!(lightcore::powi(0.5f32, 3), 0.125);
/// assert_eq!(lightcore::powi(0.5f32, 0), 1.0);
/// ```
#[inline(always)]
pub fn powi<S: Scalar>(base: S, exponent: u16) -> S {
    // Powers of a cosine, within 1: their products' fast path inlined (`mul_near_unit`; in
    // dot products too it cost the Cortex-M0 size probe 140 bytes more for 1% fewer
    // instructions).
    power::<S, false>(base, exponent)
}

/// [`powi`] of a clamped cosine (in [0, 1]), the same bits: its products need no test of
/// their operands (`Sealed::mul_unit_interval`).
#[inline(always)]
pub(crate) fn powi_of_cosine<S: Scalar>(cosine: S, exponent: u16) -> S {
    power::<S, true>(cosine, exponent)
}

/// `base^exponent` by repeated squaring, with `Sealed::mul_unit_interval` for a base in
/// [0, 1] (`UNIT_INTERVAL`), else `Sealed::mul_near_unit` (the methods called directly: through
/// a function value they were not inlined).
#[inline(always)]
fn power<S: Scalar, const UNIT_INTERVAL: bool>(base: S, exponent: u16) -> S {
    #[inline(always)]
    fn mul<S: Scalar, const UNIT_INTERVAL: bool>(a: S, b: S) -> S {
        if UNIT_INTERVAL {
            a.mul_unit_interval(b)
        } else {
            a.mul_near_unit(b)
        }
    }
    if exponent == 0 {
        return S::ONE;
    }
    // Squared up to the lowest set bit first, in a loop without a test of the bits: the
    // result starts there as a copy, which is `1 · base^(2^i)` exactly in both backends.
    let mut square = base;
    for _ in 0..exponent.trailing_zeros() {
        square = mul::<S, UNIT_INTERVAL>(square, square);
    }
    let mut result = square;
    let mut e = exponent >> exponent.trailing_zeros() >> 1;
    while e != 0 {
        square = mul::<S, UNIT_INTERVAL>(square, square);
        if e & 1 == 1 {
            result = mul::<S, UNIT_INTERVAL>(result, square);
        }
        e >>= 1;
    }
    result
}

#[cfg(test)]
mod tests {
    use super::{powi, powi_of_cosine};
    use crate::number::Fx;

    /// The power of a clamped cosine is `powi`'s, bit for bit, in both backends, for every
    /// exponent a BRDF accepts.
    #[test]
    fn the_power_of_a_cosine_is_powi() {
        for step in 0..=64u32 {
            let c = step as f32 / 64.0;
            for exponent in 0..=1024u16 {
                assert_eq!(powi_of_cosine(c, exponent), powi(c, exponent));
                let f = Fx::from_f32(c);
                assert_eq!(powi_of_cosine(f, exponent), powi(f, exponent));
            }
        }
    }
}
