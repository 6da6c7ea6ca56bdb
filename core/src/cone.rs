//! [`Cone`]: the dimming of spot lights between their inner and outer cones.

use crate::error::{err, Error, Parameter, Reason};
use crate::input::{attempt, fx_cosine, NumberInput};
use crate::Fx;
use crate::Scalar;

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
        if inner_cosine <= outer_cosine {
            return Err(err(Parameter::InnerCosine, Reason::NotAboveOuterCosine));
        }
        // Both within [-1, 1]: the difference of the bits is exact.
        let width = c_in.to_bits() - c_out.to_bits();
        if width <= 0 {
            return Err(err(Parameter::InnerCosine, Reason::ConeTooNarrow));
        }
        let scale = match Fx::from_bits(width).reciprocal() {
            Some(k) if k.to_bits() <= <Fx as crate::scalar::sealed::Sealed>::LIMIT.to_bits() => k,
            _ => return Err(err(Parameter::InnerCosine, Reason::ConeTooNarrow)),
        };
        Ok(Cone {
            inner_cosine: c_in,
            outer_cosine: c_out,
            scale,
        })
    }
}
