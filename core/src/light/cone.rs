//! [`Cone`]: the dimming of spot lights between their inner and outer cones.

use crate::error::{Error, Parameter, Reason, err};
use crate::number::Fx;
use crate::number::Scalar;
use crate::number::input::{NumberInput, attempt, fx_cosine};

/// The cone dimming of a spot light: `clamp((cos a − c_out) / (c_in − c_out))`.
///
/// `c_in` and `c_out` are the cosines of the inner and outer half-angles (`c_in > c_out`);
/// `cos a = v . d` is the cosine between the direction toward the spot and its axis. The
/// light is full inside the inner cone, absent outside the outer one, and falls linearly in
/// between. `k = 1 / (c_in − c_out)` is computed once, here, so shading needs no division:
/// the factor is `clamp((cos a − c_out) · k)`, a subtraction and a multiplication.
///
/// ```
/// use lightcore::Cone;
/// let cone = Cone::<f32>::new(0.9, 0.8).unwrap();
/// assert_eq!(cone.factor(0.95), 1.0); // inside the inner cone
/// assert!((cone.factor(0.85) - 0.5).abs() < 1e-5); // half-way
/// assert_eq!(cone.factor(0.5), 0.0); // outside the outer cone
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Cone<S> {
    inner_cosine: S,
    outer_cosine: S,
    scale: S,
}

impl<S: Scalar> Cone<S> {
    /// The cone with inner cosine `c_in` and outer cosine `c_out`.
    ///
    /// Refused: either not finite or outside [-1, 1]; `c_in <= c_out`; `c_in − c_out` so
    /// small that `1 / (c_in − c_out)` does not fit the backend (fixed point: below 1/2047).
    ///
    /// ```
    /// use lightcore::{Cone, Parameter, Reason};
    /// assert!(Cone::<f32>::new(1.0, 0.0).is_ok()); // the cosine light's cone
    /// let e = Cone::<f32>::new(0.8, 0.8).unwrap_err();
    /// assert_eq!((e.parameter, e.reason), (Parameter::InnerCosine, Reason::NotAboveOuterCosine));
    /// ```
    pub fn new<N: NumberInput<S>>(inner_cosine: N, outer_cosine: N) -> Result<Self, Error> {
        let c_in = inner_cosine.cosine(Parameter::InnerCosine)?;
        let c_out = outer_cosine.cosine(Parameter::OuterCosine)?;
        if inner_cosine.not_above(outer_cosine) {
            return Err(err(Parameter::InnerCosine, Reason::NotAboveOuterCosine));
        }
        // Distinct in f32 but equal in the backend: too narrow for it.
        if c_in <= c_out {
            return Err(err(Parameter::InnerCosine, Reason::ConeTooNarrow));
        }
        let scale = (c_in - c_out)
            .recip()
            .filter(|k| *k <= S::LIMIT)
            .ok_or(err(Parameter::InnerCosine, Reason::ConeTooNarrow))?;
        Ok(Cone {
            inner_cosine: c_in,
            outer_cosine: c_out,
            scale,
        })
    }

    /// The cone between the half-angles `inner` and `outer`, in radians, from the axis:
    /// `c_in = cos inner`, `c_out = cos outer`. glTF's `innerConeAngle` and `outerConeAngle`
    /// are these angles; three.js's `SpotLight` has `outer = angle` and
    /// `inner = angle · (1 − penumbra)` (its falloff between them is smoothstep, not linear).
    ///
    /// Refused: an angle not finite or outside [0, π] ([`Reason::NotAHalfAngle`], naming
    /// [`Parameter::InnerAngle`] or [`Parameter::OuterAngle`]); then as [`Cone::new`] on the
    /// cosines (`inner` must be the smaller angle). The cosine is a polynomial in `f32`
    /// within 2e-7 of the true one (degrees are reduced exactly, so 90 gives 0); for a
    /// constant cone in fixed point,
    /// [`Cone::from_half_angles_const`] computes it at compile time.
    ///
    /// ```
    /// use lightcore::Cone;
    /// let cone = Cone::<f32>::from_half_angles(0.25, 0.5).unwrap();
    /// assert!((cone.inner_cosine() - 0.25f32.cos()).abs() < 3e-7);
    /// assert_eq!(Cone::<f32>::from_half_angles_degrees(0.0, 90.0).unwrap(), Cone::new(1.0, 0.0).unwrap());
    /// ```
    pub fn from_half_angles(inner: f32, outer: f32) -> Result<Self, Error> {
        let c_in = cosine_of_half_angle(inner, Parameter::InnerAngle)?;
        let c_out = cosine_of_half_angle(outer, Parameter::OuterAngle)?;
        Cone::new(c_in, c_out)
    }

    /// [`Cone::from_half_angles`] with the angles in degrees.
    ///
    /// ```
    /// use lightcore::{Cone, Parameter, Reason};
    /// let e = Cone::<f32>::from_half_angles_degrees(10.0, 200.0).unwrap_err();
    /// assert_eq!((e.parameter, e.reason), (Parameter::OuterAngle, Reason::NotAHalfAngle));
    /// ```
    pub fn from_half_angles_degrees(inner: f32, outer: f32) -> Result<Self, Error> {
        let c_in = cosine_of_half_angle_degrees(inner, Parameter::InnerAngle)?;
        let c_out = cosine_of_half_angle_degrees(outer, Parameter::OuterAngle)?;
        Cone::new(c_in, c_out)
    }

    /// `c_in`.
    ///
    /// ```
    /// assert_eq!(lightcore::Cone::<f32>::new(0.9, 0.5).unwrap().inner_cosine(), 0.9);
    /// ```
    pub fn inner_cosine(&self) -> S {
        self.inner_cosine
    }

    /// `c_out`.
    ///
    /// ```
    /// assert_eq!(lightcore::Cone::<f32>::new(0.9, 0.5).unwrap().outer_cosine(), 0.5);
    /// ```
    pub fn outer_cosine(&self) -> S {
        self.outer_cosine
    }

    /// `clamp((cos_a − c_out) / (c_in − c_out))`, computed as `clamp((cos_a − c_out) · k)`.
    ///
    /// ```
    /// assert_eq!(lightcore::Cone::<f32>::new(1.0, 0.0).unwrap().factor(0.25), 0.25);
    /// ```
    pub fn factor(&self, cos_a: S) -> S {
        ((cos_a - self.outer_cosine) * self.scale).clamp01()
    }
}

impl Cone<Fx> {
    /// [`Cone::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`Cone::new`].
    ///
    /// ```
    /// use lightcore::{unwrap_const, Cone, Fx};
    /// const NARROW: Cone<Fx> = unwrap_const!(Cone::new_const(0.95, 0.9));
    /// assert_eq!(NARROW, Cone::new(0.95, 0.9).unwrap());
    /// ```
    pub const fn new_const(inner_cosine: f32, outer_cosine: f32) -> Result<Self, Error> {
        let c_in = attempt!(fx_cosine(inner_cosine, Parameter::InnerCosine));
        let c_out = attempt!(fx_cosine(outer_cosine, Parameter::OuterCosine));
        if crate::number::input::at_most(inner_cosine, outer_cosine) {
            return Err(err(Parameter::InnerCosine, Reason::NotAboveOuterCosine));
        }
        // Both within [-1, 1]: the difference of the bits is exact.
        let width = c_in.to_bits() - c_out.to_bits();
        if width <= 0 {
            return Err(err(Parameter::InnerCosine, Reason::ConeTooNarrow));
        }
        let scale = match Fx::from_bits(width).reciprocal() {
            Some(k)
                if k.to_bits()
                    <= <Fx as crate::number::scalar::sealed::Sealed>::LIMIT.to_bits() =>
            {
                k
            }
            _ => return Err(err(Parameter::InnerCosine, Reason::ConeTooNarrow)),
        };
        Ok(Cone {
            inner_cosine: c_in,
            outer_cosine: c_out,
            scale,
        })
    }

    /// [`Cone::from_half_angles`] as a `const fn`, in fixed point: in a `const` or `static`
    /// the cosines are computed at compile time, so no float is linked for them. The same
    /// checks and bits.
    ///
    /// ```
    /// use lightcore::{unwrap_const, Cone, Fx};
    /// const SPOT_CONE: Cone<Fx> = unwrap_const!(Cone::from_half_angles_degrees_const(20.0, 30.0));
    /// assert_eq!(SPOT_CONE, Cone::from_half_angles_degrees(20.0, 30.0).unwrap());
    /// ```
    pub const fn from_half_angles_const(inner: f32, outer: f32) -> Result<Self, Error> {
        let c_in = attempt!(cosine_of_half_angle(inner, Parameter::InnerAngle));
        let c_out = attempt!(cosine_of_half_angle(outer, Parameter::OuterAngle));
        Cone::new_const(c_in, c_out)
    }

    /// [`Cone::from_half_angles_degrees`] as a `const fn`, in fixed point.
    pub const fn from_half_angles_degrees_const(inner: f32, outer: f32) -> Result<Self, Error> {
        let c_in = attempt!(cosine_of_half_angle_degrees(inner, Parameter::InnerAngle));
        let c_out = attempt!(cosine_of_half_angle_degrees(outer, Parameter::OuterAngle));
        Cone::new_const(c_in, c_out)
    }
}

/// `cos θ` for a half-angle `θ` in radians, in [0, π]; refused outside or not finite.
const fn cosine_of_half_angle(theta: f32, parameter: Parameter) -> Result<f32, Error> {
    use core::f32::consts::{FRAC_PI_2, FRAC_PI_4, PI};
    if !theta.is_finite() || theta < 0.0 || theta > PI {
        return Err(err(parameter, Reason::NotAHalfAngle));
    }
    let (x, sign) = if theta > FRAC_PI_2 {
        (PI - theta, -1.0)
    } else {
        (theta, 1.0)
    };
    Ok(sign
        * if x > FRAC_PI_4 {
            sin_series(FRAC_PI_2 - x)
        } else {
            cos_series(x)
        })
}

/// `cos θ` for a half-angle `θ` in degrees, in [0, 180]; refused outside or not finite. The
/// angle is reduced in degrees (exactly), so that 90 gives 0 and 60 gives 0.5 within an ulp.
const fn cosine_of_half_angle_degrees(theta: f32, parameter: Parameter) -> Result<f32, Error> {
    const RADIANS: f32 = core::f32::consts::PI / 180.0;
    if !theta.is_finite() || theta < 0.0 || theta > 180.0 {
        return Err(err(parameter, Reason::NotAHalfAngle));
    }
    let (d, sign) = if theta > 90.0 {
        (180.0 - theta, -1.0)
    } else {
        (theta, 1.0)
    };
    Ok(sign
        * if d > 45.0 {
            sin_series((90.0 - d) * RADIANS)
        } else {
            cos_series(d * RADIANS)
        })
}

/// `cos x` for `x` in [0, π/4]: the Taylor series to `x^16` (its remainder there is below
/// 1e-17), by Horner. A `const fn`, so that a constant cone costs nothing at run time.
const fn cos_series(x: f32) -> f32 {
    let x2 = x * x;
    // 1 − x²/2! + x⁴/4! − ...: sum ← 1 − x² · sum / ((2k − 1) · 2k), from k = 8 down.
    let mut sum = 0.0f32;
    let mut k = 8;
    while k > 0 {
        sum = 1.0 - x2 * sum / ((2 * k - 1) * (2 * k)) as f32;
        k -= 1;
    }
    sum
}

/// `sin x` for `x` in [0, π/4]: the Taylor series to `x^17`, by Horner.
const fn sin_series(x: f32) -> f32 {
    let x2 = x * x;
    // x (1 − x²/3! + x⁴/5! − ...): sum ← 1 − x² · sum / (2k · (2k + 1)), from k = 8 down.
    let mut sum = 0.0f32;
    let mut k = 8;
    while k > 0 {
        sum = 1.0 - x2 * sum / ((2 * k) * (2 * k + 1)) as f32;
        k -= 1;
    }
    x * sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cosine_is_within_2e_7_over_every_half_angle() {
        let p = Parameter::InnerAngle;
        let (mut worst, mut worst_degrees) = (0f64, 0f64);
        for i in 0..=100_000 {
            let x = core::f32::consts::PI * i as f32 / 100_000.0;
            let c = cosine_of_half_angle(x, p).unwrap();
            worst = worst.max((c as f64 - (x as f64).cos()).abs());
            let d = 180.0 * i as f32 / 100_000.0;
            let c = cosine_of_half_angle_degrees(d, p).unwrap();
            worst_degrees = worst_degrees.max((c as f64 - (d as f64).to_radians().cos()).abs());
        }
        assert!(
            worst <= 2e-7 && worst_degrees <= 2e-7,
            "{worst:e} {worst_degrees:e}"
        );
        assert_eq!(cosine_of_half_angle(0.0, p), Ok(1.0));
        assert_eq!(cosine_of_half_angle(core::f32::consts::PI, p), Ok(-1.0));
        assert_eq!(cosine_of_half_angle_degrees(90.0, p), Ok(0.0));
        assert_eq!(cosine_of_half_angle_degrees(180.0, p), Ok(-1.0));
        assert!((cosine_of_half_angle_degrees(60.0, p).unwrap() - 0.5).abs() <= 6e-8);
    }

    #[test]
    fn angles_outside_a_half_turn_are_refused() {
        for (a, b, p) in [
            (-0.1, 0.5, Parameter::InnerAngle),
            (0.1, 3.2, Parameter::OuterAngle),
            (f32::NAN, 0.5, Parameter::InnerAngle),
        ] {
            let e = Cone::<f32>::from_half_angles(a, b).unwrap_err();
            assert_eq!((e.parameter, e.reason), (p, Reason::NotAHalfAngle));
            assert_eq!(Cone::<Fx>::from_half_angles_const(a, b).unwrap_err(), e);
        }
        let e = Cone::<f32>::from_half_angles(0.5, 0.2).unwrap_err();
        assert_eq!(e.reason, Reason::NotAboveOuterCosine);
    }
}
