//! What the constructors take: `f32` values, checked and converted to the backend, or the
//! backend's own values ([`Vec3`], [`Rgb`], [`Fx`]), checked in the backend's arithmetic.
//! On a core without a float unit the `f32` checks, `target − position` and the scaling of
//! directions work on the bits in integers ([`FLOAT_FORMS`]), and [`Fx::from_f32`] does
//! everywhere, so that such firmware builds fixed-point lights from `f32` values with no soft
//! float linked (the size probe's, checked with `llvm-nm`).
//!
//! The same checks, and the same [`Error`]s, whichever form is given: an `f32` input is first
//! checked for being finite and within [`Scalar::MAX_VALUE`] (which a backend value always
//! is, in fixed point), then converted; everything after that is the backend's arithmetic.
//! A value given in `f32` and the same value given as `Fx` make the same light, but for
//! directions, whose `f32` form is scaled to a largest component of 1 before it is rounded.

use crate::error::{Error, Parameter, Reason, err};
use crate::number::fixed_point::wide;
use crate::number::{Fx, Rgb, Scalar, Vec3};

mod sealed {
    /// Seals the input traits: the checks rely on what the backends are.
    pub trait Sealed {}
    impl Sealed for [f32; 3] {}
    impl Sealed for f32 {}
    impl<S: crate::number::Scalar> Sealed for crate::number::Vec3<S> {}
    impl<S: crate::number::Scalar> Sealed for crate::number::Rgb<S> {}
    impl Sealed for crate::number::Fx {}
}

/// A point or direction a constructor takes: `[f32; 3]` or the backend's [`Vec3<S>`].
///
/// ```
/// use lightcore::{Decay, Fx, PointLight, Rgb, Vec3};
/// let from_f32 = PointLight::<Fx>::new([0.0, 2.0, 0.0], [1.0; 3], Decay::CONSTANT).unwrap();
/// let two = Fx::from_bits(2 << 20);
/// let native = PointLight::new(Vec3::new(Fx::ZERO, two, Fx::ZERO), Rgb::new(Fx::ONE, Fx::ONE, Fx::ONE), Decay::CONSTANT).unwrap();
/// assert_eq!(from_f32, native);
/// # use lightcore::Scalar;
/// ```
pub trait VectorInput<S: Scalar>: sealed::Sealed + Copy {
    /// A point: finite, each component within ±[`Scalar::MAX_VALUE`].
    fn point(self, parameter: Parameter) -> Result<Vec3<S>, Error>;

    /// A unit direction from a finite vector of non-zero length (normalised in the backend).
    fn direction(self, parameter: Parameter) -> Result<Vec3<S>, Error>;

    /// The direction from `self` toward the point `target` (for `aimed_at`): `target` finite
    /// and not `self`.
    fn aim_at(self, target: Self) -> Result<Self, Error>;
}

/// A colour a constructor takes: `[f32; 3]` or the backend's [`Rgb<S>`].
pub trait ColorInput<S: Scalar>: sealed::Sealed + Copy {
    /// A colour: finite, non-negative, each component at most [`Scalar::MAX_VALUE`].
    fn color(self, parameter: Parameter) -> Result<Rgb<S>, Error>;
}

/// A number a constructor takes: `f32`, or in fixed point [`Fx`] too.
pub trait NumberInput<S: Scalar>: sealed::Sealed + Copy {
    /// A finite number within ±[`Scalar::MAX_VALUE`].
    fn number(self, parameter: Parameter) -> Result<S, Error>;

    /// A number that must be positive: as [`number`](Self::number), then `NotPositive` for
    /// `<= 0` in the input's own type (an `f32` that rounds to 0 in fixed point is checked
    /// by what uses it).
    fn positive(self, parameter: Parameter) -> Result<S, Error>;

    /// A cosine: finite and within [-1, 1] (`NotACosine`), in the input's own type.
    fn cosine(self, parameter: Parameter) -> Result<S, Error>;

    /// Whether `self <= other`, in the input's own type.
    fn not_above(self, other: Self) -> bool;
}

/// Refuses a backend value beyond ±`MAX_VALUE` or not finite.
fn backend_number<S: Scalar>(v: S, parameter: Parameter) -> Result<S, Error> {
    if !v.finite() {
        return Err(err(parameter, Reason::NotFinite));
    }
    if v > S::LIMIT || v < -S::LIMIT {
        return Err(err(parameter, Reason::OutOfRange));
    }
    Ok(v)
}

// The checks of `f32` inputs, as `const fn`s over the backend's `MAX_VALUE` (`max`), so that
// the constructors that run at compile time (`new_const`, fixed point) check exactly as the
// others do.

/// Whether the comparisons, subtraction and division of `f32` inputs are float operations,
/// or integer arithmetic on the bits ([`bits`]), with the same results (tested on the host,
/// where both forms are compiled). The integer forms where there is no float unit, and each
/// float operation would be a call into soft float, which fixed-point firmware should not
/// link: ARM without the hard-float ABI (Cortex-M0, M0+, M3, or an M4 built for soft float)
/// and RISC-V without F. Elsewhere the float instructions are the smaller code: with the
/// integer forms the small wasm module was 16474 bytes (over its 16 KiB; 15982 without) and
/// the Cortex-M4F size probe 600 bytes larger.
const FLOAT_FORMS: bool = !cfg!(any(
    all(target_arch = "arm", not(target_abi = "eabihf")),
    all(
        any(target_arch = "riscv32", target_arch = "riscv64"),
        not(target_feature = "f")
    ),
));

/// `|v|`'s bits: ordered as `|v|` is, NaN above infinity.
const fn magnitude(v: f32) -> u32 {
    v.to_bits() & 0x7FFF_FFFF
}

/// `v.is_finite()`.
const fn finite(v: f32) -> bool {
    if FLOAT_FORMS {
        v.is_finite()
    } else {
        bits::finite(v)
    }
}

/// `v < 0.0`.
const fn below_zero(v: f32) -> bool {
    if FLOAT_FORMS {
        v < 0.0
    } else {
        bits::below_zero(v)
    }
}

/// `a <= b`, for `a` and `b` not NaN.
pub(crate) const fn at_most(a: f32, b: f32) -> bool {
    if FLOAT_FORMS {
        a <= b
    } else {
        bits::at_most(a, b)
    }
}

/// `v` if finite and within ±`max`.
pub(crate) const fn checked_number(v: f32, max: f32, parameter: Parameter) -> Result<f32, Error> {
    if !finite(v) {
        return Err(err(parameter, Reason::NotFinite));
    }
    if magnitude(v) > max.to_bits() {
        return Err(err(parameter, Reason::OutOfRange));
    }
    Ok(v)
}

/// `v` if finite, within `max` and positive.
pub(crate) const fn checked_positive(v: f32, max: f32, parameter: Parameter) -> Result<f32, Error> {
    match checked_number(v, max, parameter) {
        Ok(v) if at_most(v, 0.0) => Err(err(parameter, Reason::NotPositive)),
        other => other,
    }
}

/// `v` if finite and within [-1, 1].
pub(crate) const fn checked_cosine(v: f32, parameter: Parameter) -> Result<f32, Error> {
    if !finite(v) {
        return Err(err(parameter, Reason::NotFinite));
    }
    if magnitude(v) > 1.0f32.to_bits() {
        return Err(err(parameter, Reason::NotACosine));
    }
    Ok(v)
}

/// What [`checked_triple`] checks three `f32`s as: a point (or vector), or a colour.
#[derive(Clone, Copy)]
pub(crate) enum Triple {
    /// Each component finite and within ±`max`.
    Point,
    /// Each component finite, non-negative and at most `max`.
    Color,
}

/// `v` if each component is finite, for a [`Triple::Color`] not below zero, and within ±`max`
/// (for a non-negative component its magnitude is itself), refused in that order.
#[inline(always)]
pub(crate) const fn checked_triple(
    v: [f32; 3],
    max: f32,
    parameter: Parameter,
    triple: Triple,
) -> Result<[f32; 3], Error> {
    let mut i = 0;
    while i < 3 {
        let reason = if !finite(v[i]) {
            Reason::NotFinite
        } else if matches!(triple, Triple::Color) && below_zero(v[i]) {
            Reason::Negative
        } else if magnitude(v[i]) > max.to_bits() {
            Reason::OutOfRange
        } else {
            i += 1;
            continue;
        };
        return Err(err(parameter, reason));
    }
    Ok(v)
}

/// `v` scaled to a largest component of 1 (in f32, exact for the comparison), so that a
/// direction given in any units normalises without overflow or loss in fixed point; refused
/// if not finite or zero.
pub(crate) const fn scaled_direction(v: [f32; 3], parameter: Parameter) -> Result<[f32; 3], Error> {
    if !(finite(v[0]) && finite(v[1]) && finite(v[2])) {
        return Err(err(parameter, Reason::NotFinite));
    }
    // The largest magnitude by the bits (not `f32::max`, a call to `fmaxf` on some targets).
    let (a, b, c) = (magnitude(v[0]), magnitude(v[1]), magnitude(v[2]));
    let largest = if a > b { a } else { b };
    let largest = if c > largest { c } else { largest };
    if largest == 0 {
        return Err(err(parameter, Reason::ZeroLength));
    }
    let largest = f32::from_bits(largest);
    Ok([
        quotient(v[0], largest),
        quotient(v[1], largest),
        quotient(v[2], largest),
    ])
}

/// `a / b`, for `|a| <= b` and `b > 0`, both finite.
const fn quotient(a: f32, b: f32) -> f32 {
    if FLOAT_FORMS {
        a / b
    } else {
        bits::quotient(a, b)
    }
}

/// `a − b`, for a finite `a`.
const fn difference(a: f32, b: f32) -> f32 {
    if FLOAT_FORMS {
        a - b
    } else {
        bits::difference(a, b)
    }
}

/// The integer forms: arithmetic on the bits of `f32` values, with the results of the float
/// operations (tested against them on the host, where both forms are compiled).
mod bits {
    use super::{magnitude, wide};

    /// `v.is_finite()`.
    pub(super) const fn finite(v: f32) -> bool {
        magnitude(v) < 0x7F80_0000
    }

    /// `v < 0.0` (−0 is not below 0). The sign bit and a test for −0 (the bits 2^31): the same
    /// test by `magnitude(v) != 0` is one LLVM turns back into a float comparison.
    pub(super) const fn below_zero(v: f32) -> bool {
        (v.to_bits() as i32) < 0 && v.to_bits() != 1 << 31
    }

    /// `a <= b` for `a` and `b` not NaN: ordered by the bits' magnitude, flipped for negatives.
    pub(super) const fn at_most(a: f32, b: f32) -> bool {
        const fn key(v: f32) -> i64 {
            if v.to_bits() >> 31 == 1 {
                -(magnitude(v) as i64)
            } else {
                v.to_bits() as i64
            }
        }
        key(a) <= key(b)
    }

    /// `a / b` for `|a| <= b` and `b > 0`, both finite, with the bits of `f32` division (rounded to
    /// nearest, ties to even, subnormal results too), by long division.
    pub(super) const fn quotient(a: f32, b: f32) -> f32 {
        /// `v`'s magnitude as `significand · 2^exponent`, the significand in [2^23, 2^24).
        const fn unpack(v: u32) -> (u32, i32) {
            let (field, fraction) = ((v >> 23) as i32, v & 0x7F_FFFF);
            if field == 0 {
                // Subnormal: shifted up to a leading bit at 23.
                let shift = wide::leading_zeros_u32(fraction) as i32 - 8;
                (fraction << shift, -149 - shift)
            } else {
                (fraction | 0x80_0000, field - 150)
            }
        }
        let sign = a.to_bits() & 1 << 31;
        if magnitude(a) == 0 {
            return f32::from_bits(sign);
        }
        let (mut sa, mut ea) = unpack(magnitude(a));
        let (sb, eb) = unpack(magnitude(b));
        if sa < sb {
            sa <<= 1;
            ea -= 1;
        }
        // sa / sb in [1, 2) to 26 bits (the leading 1, then 25 steps), and whether anything is
        // left below them.
        let (q, rem) = wide::long_division(1, sa - sb, sb, 25);
        // The quotient is q · 2^(e − 25); the biased exponent of a normal result is e + 127.
        let e = ea - eb;
        // Bits dropped: two below the 24 kept for a normal result, more for a subnormal one.
        let dropped = if e + 127 >= 1 { 2 } else { -(e + 124) };
        if dropped > 27 {
            return f32::from_bits(sign); // below half the smallest subnormal
        }
        let kept = q >> dropped;
        let half = 1u32 << (dropped - 1);
        let below = q & ((half << 1) - 1);
        let up = below > half || (below == half && (rem != 0 || kept & 1 == 1));
        let kept = kept + up as u32;
        let bits = if e + 127 >= 1 {
            // kept in [2^23, 2^24]: a carry to 2^24 is the next exponent's 1.
            (((e + 127) as u32) << 23) + kept - 0x80_0000
        } else {
            kept // a subnormal's fraction; a carry to 2^23 is the smallest normal's bits
        };
        f32::from_bits(sign | bits)
    }

    /// `a − b` for a finite `a`, with the bits of `f32` subtraction (rounded to nearest, ties to
    /// even; infinite where it overflows, −b where `b` is not finite), by an addition of the
    /// significands.
    pub(super) const fn difference(a: f32, b: f32) -> f32 {
        let minus_b = b.to_bits() ^ 1 << 31;
        if !finite(b) {
            return f32::from_bits(minus_b);
        }
        // a + (−b), the larger magnitude as x.
        let (x, y) = if magnitude(a) >= magnitude(b) {
            (a.to_bits(), minus_b)
        } else {
            (minus_b, a.to_bits())
        };
        /// The significand with three bits below it (guard, round, sticky) and the exponent,
        /// `value = s · 2^(e − 153)`; subnormals have `e = 1` and no leading bit.
        const fn unpack(v: u32) -> (u32, i32) {
            let field = ((v >> 23) & 0xFF) as i32;
            let leading = if field == 0 { 0 } else { 0x80_0000 };
            (
                ((v & 0x7F_FFFF) | leading) << 3,
                if field == 0 { 1 } else { field },
            )
        }
        let sign = x & 1 << 31;
        let ((sx, mut e), (sy, ey)) = (unpack(x), unpack(y));
        if sy == 0 {
            // y is ±0: x, but −0 + −0 is −0 and +0 + −0 is +0.
            return f32::from_bits(if sx == 0 { x & y } else { x });
        }
        // y aligned to x's exponent, what is shifted out kept as the sticky bit.
        let shift = (e - ey) as u32;
        let sy = if shift >= 27 {
            1
        } else {
            (sy >> shift) | ((sy & ((1 << shift) - 1)) != 0) as u32
        };
        let mut s = if (x ^ y) >> 31 == 0 { sx + sy } else { sx - sy };
        if s == 0 {
            return 0.0; // exact cancellation gives +0
        }
        if s >= 1 << 27 {
            s = (s >> 1) | (s & 1);
            e += 1;
        }
        while s < 1 << 26 && e > 1 {
            s <<= 1;
            e -= 1;
        }
        // Round to nearest, ties to even, on the three low bits. A carry to 2^24 is the next
        // exponent's leading bit, and past the largest exponent, infinity.
        let (kept, low) = (s >> 3, s & 7);
        let kept = kept + (low > 4 || (low == 4 && kept & 1 == 1)) as u32;
        let bits = (((e - 1) as u32) << 23) + kept;
        f32::from_bits(
            sign | if bits >= 0x7F80_0000 {
                0x7F80_0000
            } else {
                bits
            },
        )
    }
}

/// `target − position`, refused if `target` is not finite or equals `position`.
pub(crate) const fn aim_between(position: [f32; 3], target: [f32; 3]) -> Result<[f32; 3], Error> {
    if !(finite(target[0]) && finite(target[1]) && finite(target[2])) {
        return Err(err(Parameter::Target, Reason::NotFinite));
    }
    let aim = [
        difference(target[0], position[0]),
        difference(target[1], position[1]),
        difference(target[2], position[2]),
    ];
    // All three ±0 (one test of the bits: the same test one value at a time is one LLVM
    // turns back into float comparisons).
    if (aim[0].to_bits() | aim[1].to_bits() | aim[2].to_bits()) << 1 == 0 {
        return Err(err(Parameter::Target, Reason::TargetAtPosition));
    }
    Ok(aim)
}

/// `?` for the `const fn`s, where the `Try` trait cannot be used.
macro_rules! attempt {
    ($e:expr) => {
        match $e {
            Ok(v) => v,
            Err(e) => return Err(e),
        }
    };
}
pub(crate) use attempt;

// The same checks and conversions into fixed point as `const fn`s: the `new_const`
// constructors, which a `const` or `static` evaluates at compile time.

const FX_MAX: f32 = <Fx as Scalar>::MAX_VALUE;

/// [`VectorInput::point`] of `[f32; 3]` into fixed point.
pub(crate) const fn fx_point(p: [f32; 3], parameter: Parameter) -> Result<Vec3<Fx>, Error> {
    let [x, y, z] = attempt!(fx_triple(p, parameter, Triple::Point));
    Ok(Vec3::new(x, y, z))
}

/// A [`checked_triple`] in fixed point.
const fn fx_triple(v: [f32; 3], parameter: Parameter, triple: Triple) -> Result<[Fx; 3], Error> {
    let v = attempt!(checked_triple(v, FX_MAX, parameter, triple));
    Ok([Fx::from_f32(v[0]), Fx::from_f32(v[1]), Fx::from_f32(v[2])])
}

/// [`VectorInput::direction`] of `[f32; 3]` into fixed point: the same bits.
pub(crate) const fn fx_direction(v: [f32; 3], parameter: Parameter) -> Result<Vec3<Fx>, Error> {
    let v = attempt!(scaled_direction(v, parameter));
    match Fx::normalized(Fx::from_f32(v[0]), Fx::from_f32(v[1]), Fx::from_f32(v[2])) {
        Some([x, y, z]) => Ok(Vec3::new(x, y, z)),
        None => Err(err(parameter, Reason::ZeroLength)),
    }
}

/// [`ColorInput::color`] of `[f32; 3]` into fixed point.
pub(crate) const fn fx_color(c: [f32; 3], parameter: Parameter) -> Result<Rgb<Fx>, Error> {
    let [r, g, b] = attempt!(fx_triple(c, parameter, Triple::Color));
    Ok(Rgb::new(r, g, b))
}

/// [`NumberInput::positive`] of `f32` into fixed point.
pub(crate) const fn fx_positive(v: f32, parameter: Parameter) -> Result<Fx, Error> {
    match checked_positive(v, FX_MAX, parameter) {
        Ok(v) => Ok(Fx::from_f32(v)),
        Err(e) => Err(e),
    }
}

/// [`positive_length`] of `f32` into fixed point: the same checks and bits.
pub(crate) const fn fx_positive_length(
    v: f32,
    parameter: Parameter,
) -> Result<(Fx, <Fx as Scalar>::InvLength), Error> {
    let length = attempt!(fx_positive(v, parameter));
    match Fx::inverse_length(length, Fx::ZERO, Fx::ZERO) {
        Some(inv) => Ok((length, inv)),
        None => Err(err(parameter, Reason::OutOfRange)),
    }
}

/// [`NumberInput::cosine`] of `f32` into fixed point.
pub(crate) const fn fx_cosine(v: f32, parameter: Parameter) -> Result<Fx, Error> {
    match checked_cosine(v, parameter) {
        Ok(v) => Ok(Fx::from_f32(v)),
        Err(e) => Err(e),
    }
}

/// An `f32` checked to be finite and within ±`MAX_VALUE`, converted.
fn f32_number<S: Scalar>(v: f32, parameter: Parameter) -> Result<S, Error> {
    checked_number(v, S::MAX_VALUE, parameter).map(S::from_f32)
}

impl<S: Scalar> NumberInput<S> for f32 {
    fn number(self, parameter: Parameter) -> Result<S, Error> {
        f32_number(self, parameter)
    }

    fn positive(self, parameter: Parameter) -> Result<S, Error> {
        checked_positive(self, S::MAX_VALUE, parameter).map(S::from_f32)
    }

    fn cosine(self, parameter: Parameter) -> Result<S, Error> {
        checked_cosine(self, parameter).map(S::from_f32)
    }

    fn not_above(self, other: f32) -> bool {
        at_most(self, other)
    }
}

impl NumberInput<Fx> for Fx {
    fn number(self, parameter: Parameter) -> Result<Fx, Error> {
        backend_number(self, parameter)
    }

    fn positive(self, parameter: Parameter) -> Result<Fx, Error> {
        let v = backend_number(self, parameter)?;
        if v <= Fx::ZERO {
            return Err(err(parameter, Reason::NotPositive));
        }
        Ok(v)
    }

    fn cosine(self, parameter: Parameter) -> Result<Fx, Error> {
        if self > Fx::ONE || self < -Fx::ONE {
            return Err(err(parameter, Reason::NotACosine));
        }
        Ok(self)
    }

    fn not_above(self, other: Fx) -> bool {
        self <= other
    }
}

impl<S: Scalar> VectorInput<S> for [f32; 3] {
    fn point(self, parameter: Parameter) -> Result<Vec3<S>, Error> {
        checked_triple(self, S::MAX_VALUE, parameter, Triple::Point).map(Vec3::from_f32)
    }

    /// Scaled to a largest component of 1 first (in f32, exact for the comparison), then
    /// normalised: a direction given in any units normalises without overflow or loss.
    fn direction(self, parameter: Parameter) -> Result<Vec3<S>, Error> {
        Vec3::<S>::from_f32(scaled_direction(self, parameter)?)
            .normalize_with_inv_length()
            .map(|(d, _)| d)
            .ok_or(err(parameter, Reason::ZeroLength))
    }

    fn aim_at(self, target: [f32; 3]) -> Result<[f32; 3], Error> {
        aim_between(self, target)
    }
}

impl<S: Scalar> VectorInput<S> for Vec3<S> {
    fn point(self, parameter: Parameter) -> Result<Vec3<S>, Error> {
        Ok(Vec3::new(
            backend_number(self.x, parameter)?,
            backend_number(self.y, parameter)?,
            backend_number(self.z, parameter)?,
        ))
    }

    /// Normalised as it is: the backend's inverse length keeps its precision at any length.
    fn direction(self, parameter: Parameter) -> Result<Vec3<S>, Error> {
        if !(self.x.finite() && self.y.finite() && self.z.finite()) {
            return Err(err(parameter, Reason::NotFinite));
        }
        self.normalize_with_inv_length()
            .map(|(d, _)| d)
            .ok_or(err(parameter, Reason::ZeroLength))
    }

    /// The difference `target − self`; where it would saturate in fixed point (points more
    /// than 2048 apart), half of each, which has the same direction.
    fn aim_at(self, target: Vec3<S>) -> Result<Vec3<S>, Error> {
        if !(target.x.finite() && target.y.finite() && target.z.finite()) {
            return Err(err(Parameter::Target, Reason::NotFinite));
        }
        let aim = target - self;
        let aim = if aim.x.at_an_end() || aim.y.at_an_end() || aim.z.at_an_end() {
            target.scale(S::HALF) - self.scale(S::HALF)
        } else {
            aim
        };
        if aim == Vec3::ZERO {
            return Err(err(Parameter::Target, Reason::TargetAtPosition));
        }
        Ok(aim)
    }
}

impl<S: Scalar> ColorInput<S> for [f32; 3] {
    fn color(self, parameter: Parameter) -> Result<Rgb<S>, Error> {
        checked_triple(self, S::MAX_VALUE, parameter, Triple::Color).map(Rgb::from_f32)
    }
}

impl<S: Scalar> ColorInput<S> for Rgb<S> {
    fn color(self, parameter: Parameter) -> Result<Rgb<S>, Error> {
        for v in [self.r, self.g, self.b] {
            if !v.finite() {
                return Err(err(parameter, Reason::NotFinite));
            }
            if v < S::ZERO {
                return Err(err(parameter, Reason::Negative));
            }
            if v > S::LIMIT {
                return Err(err(parameter, Reason::OutOfRange));
            }
        }
        Ok(self)
    }
}

/// A length that must be positive: the value and `1/value` as an inverse length (full
/// precision in fixed point at any length). Refused: not finite, `NotFinite`; `<= 0`,
/// `NotPositive`; above [`Scalar::MAX_VALUE`] or below [`Scalar::MIN_DISTANCE`], `OutOfRange`.
pub(crate) fn positive_length<S: Scalar>(
    v: impl NumberInput<S>,
    parameter: Parameter,
) -> Result<(S, S::InvLength), Error> {
    let length: S = v.positive(parameter)?;
    let inv = S::inv_length(length, S::ZERO, S::ZERO).ok_or(err(parameter, Reason::OutOfRange))?;
    Ok((length, inv))
}

/// A finite point within ±`S::MAX_VALUE` per component ([`VectorInput::point`]).
pub(crate) fn point<S: Scalar>(
    v: impl VectorInput<S>,
    parameter: Parameter,
) -> Result<Vec3<S>, Error> {
    v.point(parameter)
}

/// A finite direction of non-zero length, normalised in the backend's arithmetic
/// ([`VectorInput::direction`]).
pub(crate) fn direction<S: Scalar>(
    v: impl VectorInput<S>,
    parameter: Parameter,
) -> Result<Vec3<S>, Error> {
    v.direction(parameter)
}

/// A colour: finite, non-negative, at most `S::MAX_VALUE` per component
/// ([`ColorInput::color`]).
pub(crate) fn color<S: Scalar>(
    c: impl ColorInput<S>,
    parameter: Parameter,
) -> Result<Rgb<S>, Error> {
    c.color(parameter)
}

#[cfg(test)]
mod tests {
    use super::bits::{at_most, below_zero, difference, finite, quotient};
    use super::magnitude;

    use crate::number::xorshift;

    /// `count` pairs drawn by `pair` from the random words of `seed`.
    fn drawn(seed: u64, count: usize, pair: fn(u64) -> (f32, f32)) -> std::vec::Vec<(f32, f32)> {
        let mut next = xorshift(seed);
        (0..count).map(|_| pair(next())).collect()
    }

    #[test]
    fn differences_in_integers_are_f32_subtraction() {
        let mut pairs = drawn(0x2545_F491_4F6C_DD1Du64, 400_000, |r| {
            let a = f32::from_bits((r as u32 % 0x7F80_0000) | ((r >> 32) as u32 & 1 << 31));
            // b: anything, near a (cancellation, the same exponent), a few steps from a,
            // or small beside it (alignment, sticky bits).
            let b = match (r >> 40) % 5 {
                0 => f32::from_bits((r >> 20) as u32),
                1 => f32::from_bits(
                    a.to_bits()
                        .wrapping_add((r >> 50) as u32 % 9)
                        .wrapping_sub(4),
                ),
                2 => -f32::from_bits(
                    a.to_bits()
                        .wrapping_add((r >> 50) as u32 % 9)
                        .wrapping_sub(4),
                ),
                3 => a * f32::from_bits(0x3F00_0000 | ((r >> 41) as u32 % 0x80_0000)),
                _ => f32::from_bits((a.to_bits() & 0x807F_FFFF) | (((r >> 35) as u32 % 255) << 23)),
            };
            (a, b)
        });
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f32::MAX,
            f32::MIN,
            f32::MIN_POSITIVE,
            1e-45,
            -1e-45,
        ];
        for &a in &specials {
            for b in specials
                .into_iter()
                .chain([f32::INFINITY, f32::NEG_INFINITY, f32::NAN])
            {
                pairs.push((a, b));
            }
        }
        for (a, b) in pairs {
            if !a.is_finite() {
                continue;
            }
            let (ours, theirs) = (difference(a, b), a - b);
            if theirs.is_nan() {
                assert!(ours.is_nan(), "{a:e} − {b:e}: {ours:e}");
            } else {
                assert_eq!(ours.to_bits(), theirs.to_bits(), "{a:e} − {b:e}");
            }
        }
    }

    #[test]
    fn quotients_by_long_division_are_f32_division() {
        let mut pairs = drawn(0x9E37_79B9_7F4A_7C15u64, 300_000, |r| {
            // Any finite b > 0 and any |a| <= b; exponents near each other half the time,
            // so that a and b also share most bits, and subnormals now and then.
            let b = f32::from_bits((r as u32) % 0x7F80_0000).max(f32::from_bits(1));
            let a = match r >> 62 {
                0 => f32::from_bits((r >> 32) as u32 % (b.to_bits() + 1)),
                1 => f32::from_bits(b.to_bits().saturating_sub((r >> 40) as u32 % 64)),
                2 => f32::from_bits((r >> 33) as u32 % 0x80_0000),
                _ => b * f32::from_bits(0x3F00_0000 | ((r >> 41) as u32 % 0x80_0000)),
            };
            let a = if a > b { b } else { a };
            (if r & 1 == 1 { -a } else { a }, b)
        });
        for (a, b) in [
            (1.0, 3.0),
            (-0.0, 1.0),
            (0.0, f32::MIN_POSITIVE),
            (1e-45, f32::MAX),
        ] {
            pairs.push((a, b));
        }
        pairs.extend([(f32::MAX, f32::MAX), (f32::from_bits(1), f32::from_bits(1))]);
        pairs.extend([(f32::from_bits(3), f32::from_bits(0x7F00_0000)), (1.0, 1.5)]);
        // Exact ties, which only subnormal results have: 0.5, 1.5, 2.5 and 3.5 subnormal steps.
        for (bits, b) in [
            (1, 2.0),
            (3, 2.0),
            (5, 2.0),
            (7, 2.0),
            (0x80_0001, 2.0),
            (0x80_0003, 4.0),
        ] {
            pairs.push((f32::from_bits(bits), b));
            pairs.push((-f32::from_bits(bits), b));
        }
        for (a, b) in pairs {
            assert_eq!(quotient(a, b).to_bits(), (a / b).to_bits(), "{a:e} / {b:e}");
        }
    }

    #[test]
    fn comparisons_by_the_bits_are_the_float_ones() {
        // Every 4999th bit pattern, every sign, and the values the checks compare with.
        let mut values: std::vec::Vec<f32> = (0..=u32::MAX / 4999)
            .map(|i| f32::from_bits(i * 4999))
            .collect();
        values.extend([
            0.0,
            -0.0,
            1.0,
            -1.0,
            2047.0,
            -2047.0,
            f32::INFINITY,
            f32::NEG_INFINITY,
        ]);
        values.extend([
            f32::MIN_POSITIVE,
            -f32::MIN_POSITIVE,
            f32::MAX,
            f32::MIN,
            f32::NAN,
        ]);
        values.extend([1.0f32.next_up(), 1.0f32.next_down(), 2047.0f32.next_up()]);
        let ordered: std::vec::Vec<f32> = values.iter().copied().filter(|v| !v.is_nan()).collect();
        for &v in &values {
            assert_eq!(finite(v), v.is_finite(), "{v:e}");
            assert_eq!(
                f32::from_bits(magnitude(v)).to_bits(),
                v.abs().to_bits(),
                "{v:e}"
            );
            if !v.is_nan() {
                assert_eq!(below_zero(v), v < 0.0, "{v:e}");
            }
        }
        // Pairs: about 2000 × 2000 of them, the special values among both.
        let sample: std::vec::Vec<f32> = ordered
            .iter()
            .copied()
            .step_by(431)
            .chain(ordered[ordered.len() - 11..].iter().copied())
            .collect();
        for &a in &sample {
            for &b in &sample {
                assert_eq!(at_most(a, b), a <= b, "{a:e} <= {b:e}");
            }
        }
    }

    use super::*;
    use crate::number::scalar::sealed::Sealed;

    #[test]
    fn the_limit_is_max_value_in_each_backend() {
        assert_eq!(<f32 as Sealed>::LIMIT, f32::MAX_VALUE);
        assert_eq!(<Fx as Sealed>::LIMIT, Fx::from_f32(Fx::MAX_VALUE));
    }

    #[test]
    fn backend_values_are_checked_as_f32_values_are() {
        let p = Parameter::LightColor;
        let fx = |v: f32| Fx::from_f32(v);
        for v in [0.0, 1e-6, 0.5, 1.0, 2047.0, -1.0, 2047.5, 2048.0, -2048.0] {
            let c = [v, 0.25, 1.0];
            let from_f32: Result<Rgb<Fx>, Error> = c.color(p);
            let native = Rgb::new(fx(v), fx(0.25), fx(1.0)).color(p);
            assert_eq!(from_f32, native, "{v}");
            let from_f32: Result<Vec3<Fx>, Error> = c.point(p);
            assert_eq!(
                from_f32,
                Vec3::new(fx(v), fx(0.25), fx(1.0)).point(p),
                "{v}"
            );
            let from_f32: Result<Fx, Error> = v.number(p);
            assert_eq!(from_f32, fx(v).number(p), "{v}");
            let from_f32: Result<Fx, Error> = v.cosine(p);
            assert_eq!(from_f32, fx(v).cosine(p), "{v}");
        }
        let nan: Result<Rgb<f32>, Error> = Rgb::new(f32::NAN, 0.0, 0.0).color(p);
        assert_eq!(nan.unwrap_err().reason, Reason::NotFinite);
    }

    #[test]
    fn aims_far_apart_keep_their_direction() {
        let far = Fx::from_f32(2000.0);
        let a = Vec3::new(-far, Fx::ZERO, Fx::ZERO);
        let b = Vec3::new(far, Fx::ZERO, Fx::ZERO);
        let aim = a.aim_at(b).unwrap();
        let d: Vec3<Fx> = aim.direction(Parameter::Aim).unwrap();
        assert_eq!(d, Vec3::new(Fx::ONE, Fx::ZERO, Fx::ZERO));
        assert_eq!(a.aim_at(a).unwrap_err().reason, Reason::TargetAtPosition);
    }
}
