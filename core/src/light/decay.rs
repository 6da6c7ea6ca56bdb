//! [`Decay`]: how a positional light dims with distance, `(g / |p - x|)^beta`.

use crate::error::{Error, Parameter, Reason, err};
use crate::number::Fx;
use crate::number::Scalar;
use crate::number::input::{NumberInput, attempt, fx_positive};

/// The decay factor of point and spot lights: `(g / |p − x|)^beta`.
///
/// `beta` is 0 (constant), 1 (inverse-linear) or 2 (inverse-squared); `g` > 0 is the target
/// distance, where the factor is exactly 1: the light is brighter than `l` nearer than `g`
/// and dimmer beyond it.
///
/// The factor is computed per point as `(g · (1/|p − x|))^beta` from the inverse length the
/// light direction needs anyway: no division, and in fixed point no overflow of `g^beta`.
///
/// ```
/// use lightcore::Decay;
/// let d = Decay::<f32>::new(2, 2.0).unwrap();
/// assert_eq!(d.factor(0.25), 0.25); // distance 4: (2/4)^2
/// assert_eq!(Decay::<f32>::CONSTANT.factor(0.25), 1.0);
/// assert!(Decay::<f32>::new(3, 1.0).is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Decay<S> {
    beta: u8,
    target_distance: S,
}

impl<S: Scalar> Decay<S> {
    /// No decay: `beta = 0`, the factor is 1 at every distance.
    pub const CONSTANT: Self = Decay {
        beta: 0,
        target_distance: S::ONE,
    };

    /// The decay `(g / |p − x|)^beta`.
    ///
    /// Refused: `beta` outside {0, 1, 2}; `g` not finite, `g <= 0`, or above
    /// [`Scalar::MAX_VALUE`] for the backend.
    ///
    /// ```
    /// use lightcore::{Decay, Parameter, Reason};
    /// let e = Decay::<f32>::new(1, 0.0).unwrap_err();
    /// assert_eq!((e.parameter, e.reason), (Parameter::TargetDistance, Reason::NotPositive));
    /// ```
    pub fn new(beta: u8, target_distance: impl NumberInput<S>) -> Result<Self, Error> {
        if beta > 2 {
            return Err(err(Parameter::Beta, Reason::NotADecayExponent));
        }
        let g: S = target_distance.positive(Parameter::TargetDistance)?;
        if g <= S::ZERO {
            return Err(err(Parameter::TargetDistance, Reason::NotPositive));
        }
        Ok(Decay {
            beta,
            target_distance: g,
        })
    }

    /// Inverse-squared decay, the physical one: `(g / |p − x|)^2`.
    ///
    /// ```
    /// assert_eq!(lightcore::Decay::<f32>::inverse_squared(1.0).unwrap().beta(), 2);
    /// ```
    pub fn inverse_squared(target_distance: impl NumberInput<S>) -> Result<Self, Error> {
        Self::new(2, target_distance)
    }

    /// Inverse-linear decay: `g / |p − x|`.
    ///
    /// ```
    /// assert_eq!(lightcore::Decay::<f32>::inverse_linear(1.0).unwrap().beta(), 1);
    /// ```
    pub fn inverse_linear(target_distance: impl NumberInput<S>) -> Result<Self, Error> {
        Self::new(1, target_distance)
    }

    /// `beta`: 0, 1 or 2.
    ///
    /// ```
    /// assert_eq!(lightcore::Decay::<f32>::CONSTANT.beta(), 0);
    /// ```
    pub fn beta(&self) -> u8 {
        self.beta
    }

    /// `g`, the target distance.
    ///
    /// ```
    /// assert_eq!(lightcore::Decay::<f32>::new(1, 3.0).unwrap().target_distance(), 3.0);
    /// ```
    pub const fn target_distance(&self) -> S {
        self.target_distance
    }

    /// `(g · inv_distance)^beta`, where `inv_distance = 1 / |p − x|` (as
    /// [`Scalar::inv_length`] gives it).
    ///
    /// In fixed point the factor saturates at [`Fx::MAX`](crate::Fx::MAX) (points nearer than
    /// `g / 45` with `beta = 2`); the shading itself does not saturate it before it has
    /// multiplied it by the light and material colours.
    ///
    /// ```
    /// let d = lightcore::Decay::<f32>::inverse_linear(3.0).unwrap();
    /// assert_eq!(d.factor(0.5), 1.5);
    /// ```
    pub fn factor(&self, inv_distance: S::InvLength) -> S {
        let (k, s) = self.factor_split(inv_distance);
        k.times_pow2(s)
    }

    /// [`factor`](Self::factor) as `k · 2^s` with `k` at most 1024 where `s` is not 0, so
    /// that the shading can multiply by `k` first and by `2^s` last: in fixed point the factor
    /// reaches 2^44 (`g = 2047` at a distance of 2^-11), far beyond the range.
    #[inline(always)]
    pub(crate) fn factor_split(&self, inv_distance: S::InvLength) -> (S, S::Pow2) {
        let (ratio, s) = self.target_distance.mul_inv_length_split(inv_distance);
        match self.beta {
            0 => (S::ONE, S::Pow2::default()),
            1 => (ratio, s),
            _ => (ratio * ratio, S::pow2_product(s, s)),
        }
    }
}

impl Decay<Fx> {
    /// [`Decay::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`Decay::new`].
    ///
    /// ```
    /// use lightcore::{unwrap_const, Decay, Fx};
    /// const INVERSE_SQUARED: Decay<Fx> = unwrap_const!(Decay::new_const(2, 1.5));
    /// assert_eq!(INVERSE_SQUARED, Decay::new(2, 1.5).unwrap());
    /// ```
    pub const fn new_const(beta: u8, target_distance: f32) -> Result<Self, Error> {
        if beta > 2 {
            return Err(err(Parameter::Beta, Reason::NotADecayExponent));
        }
        let g = attempt!(fx_positive(target_distance, Parameter::TargetDistance));
        if g.to_bits() <= 0 {
            return Err(err(Parameter::TargetDistance, Reason::NotPositive));
        }
        Ok(Decay {
            beta,
            target_distance: g,
        })
    }
}
