//! The point light model: a lamp, a bulb, a candle, shining in all directions from `p`.

use crate::light::Toward;
use crate::light::range_window::{Everywhere, Reach, cull};
use crate::light::{Decay, RangeWindow};
use crate::number::{Rgb, Scalar, Vec3};

crate::light::declare_light! {
    /// A point light at `p` with colour `l` and a [`Decay`].
    ///
    /// `lx = (p − x) / |p − x|`, `L(l, lx) = l · (g / |p − x|)^beta`.
    ///
    /// Per point: one inverse square root (for both `lx` and the decay), no division. A point
    /// nearer to `p` than the backend's [`Scalar::MIN_DISTANCE`] receives
    /// [`Illumination::NONE`](crate::Illumination::NONE): its direction toward the light is undefined.
    ///
    /// ```
    /// use lightcore::{Decay, LightModel, PointLight, Vec3};
    /// let bulb = PointLight::<f32>::new([0.0, 2.0, 0.0], [1.0; 3], Decay::inverse_squared(1.0).unwrap()).unwrap();
    /// let lit = bulb.illuminate(Vec3::new(0.0, 0.0, 0.0));
    /// assert_eq!(lit.direction, Vec3::new(0.0, 1.0, 0.0));
    /// assert!((lit.intensity.r - 0.25).abs() < 1e-6); // (1/2)^2
    /// ```
    PointLight<S: Scalar> {
        position: Vec3 = point(position, Position),
        color: Rgb = color(color_l, LightColor),
        decay: Decay = given(decay),
    }
    window: window,
    new {
        /// A point light at `position` with colour `l` and the given decay.
        ///
        /// Refused: a position component that is not finite or above [`Scalar::MAX_VALUE`] in
        /// magnitude; a colour that is not finite, negative or too large.
        ///
        /// ```
        /// use lightcore::{Decay, Parameter, PointLight, Reason};
        /// let e = PointLight::<f32>::new([0.0; 3], [-1.0, 0.0, 0.0], Decay::CONSTANT).unwrap_err();
        /// assert_eq!((e.parameter, e.reason), (Parameter::LightColor, Reason::Negative));
        /// ```
    }
    new_const {
        /// ```
        /// use lightcore::{unwrap_const, Decay, Fx, PointLight};
        /// const BULB: PointLight<Fx> = unwrap_const!(PointLight::new_const(
        ///     [0.0, 2.0, 0.0],
        ///     [4.0; 3],
        ///     unwrap_const!(Decay::new_const(2, 1.0)),
        /// ));
        /// assert_eq!(BULB, PointLight::new([0.0, 2.0, 0.0], [4.0; 3], Decay::inverse_squared(1.0).unwrap()).unwrap());
        /// ```
    }
    fields "lightcore::PointLight::new([0.0, 2.0, 0.0], [0.5; 3], lightcore::Decay::inverse_linear(2.0).unwrap()).unwrap()":
        position color decay range;
    illuminate {
        /// `lx = (p − x)/|p − x|`, `L = l · (g/|p − x|)^beta` (times the range window, if any).
    }
}

/// A light at a position that dims with distance and may have a range: the point light, and
/// the spot light built on it. Its `toward` is written once, here; each model gives only its
/// shape (a spot's cone).
pub(crate) trait Positional<S: Scalar> {
    /// `p`.
    fn position(&self) -> Vec3<S>;
    /// `(g/|p − x|)^beta`.
    fn decay(&self) -> Decay<S>;
    /// The range window, if any.
    fn window(&self) -> Option<&RangeWindow<S>>;
    /// The decay `k` times the model's shape for the direction `lx` (a point light: `k`).
    fn shaped(&self, k: S, direction: Vec3<S>) -> S;

    /// `lx`, the factor `(g/|p − x|)^beta · shape` (times the range window) that scales `l`,
    /// and whether `x` is lit (the factor is zero where not).
    #[inline(always)]
    fn toward(&self, x: Vec3<S>) -> Toward<S> {
        match self.window() {
            None => self.toward_within(x, &Everywhere),
            // Beyond the range's box there is nothing to compute: no inverse square root on
            // this path (the batch's loops compute it anyway, to stay branch-free).
            Some(w) if !w.reaches(self.position() - x) => Toward::new(Vec3::ZERO, S::ZERO, false),
            Some(w) => self.toward_within(x, w),
        }
    }

    /// [`toward`](Self::toward) with the light's reach given as a type. Selects, not
    /// branches, so that a loop over points vectorises.
    #[inline(always)]
    fn toward_within(&self, x: Vec3<S>, reach: &impl Reach<S>) -> Toward<S> {
        let offset = self.position() - x;
        let (direction, inv_distance, lit) = cull(reach, offset);
        let (decay, pow2) = self.decay().factor_split(inv_distance);
        let factor = reach.apply(self.shaped(decay, direction), offset, direction);
        Toward {
            direction,
            factor: if lit { factor } else { S::ZERO },
            pow2,
            lit,
        }
    }
}

impl<S: Scalar> PointLight<S> {
    /// The point light does not shape its light: `k`.
    #[inline(always)]
    fn shaped_by(&self, k: S, _direction: Vec3<S>) -> S {
        k
    }
}
