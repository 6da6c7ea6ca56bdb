//! The spot light model built on the point light: a projector at `p` lighting a cone.

use crate::light::point::Positional;
use crate::light::{Cone, Decay};
use crate::number::{Rgb, Scalar, Vec3};

crate::light::declare_light! {
    /// A spot light on a point light: position `p`, colour `l`, [`Decay`] and [`Cone`].
    ///
    /// `lx = (p − x) / |p − x|`,
    /// `L(l, lx) = l · (g / |p − x|)^beta · clamp((lx . d − c_out) / (c_in − c_out))`.
    ///
    /// **The axis sign is handled for you.** Give the direction the spot *shines in* (`aim`),
    /// or the point it is aimed at ([`SpotLight::aimed_at`]); the light stores
    /// `d = −aim / |aim|`, the axis pointing back toward the spot that the formula needs.
    ///
    /// Per point: one inverse square root, no division. Points nearer than
    /// [`Scalar::MIN_DISTANCE`] receive [`Illumination::NONE`](crate::Illumination::NONE).
    ///
    /// ```
    /// use lightcore::{Cone, Decay, LightModel, SpotLight, Vec3};
    /// // A spot 4 units up, shining straight down.
    /// let cone = Cone::new(0.95, 0.85).unwrap();
    /// let spot = SpotLight::<f32>::new([0.0, 4.0, 0.0], [0.0, -1.0, 0.0], [1.0; 3], cone, Decay::CONSTANT).unwrap();
    /// assert_eq!(spot.illuminate(Vec3::new(0.0, 0.0, 0.0)).intensity.r, 1.0); // on the axis
    /// assert_eq!(spot.illuminate(Vec3::new(4.0, 0.0, 0.0)).intensity.r, 0.0); // 45°: outside
    /// ```
    SpotLight<S: Scalar> {
        position: Vec3 = point(position, Position),
        axis: Vec3 = axis(aim),
        color: Rgb = color(color_l, LightColor),
        cone: Cone = given(cone),
        decay: Decay = given(decay),
    }
    window: window,
    new {
        /// A spot at `position` shining in the direction `aim` (normalised here).
        ///
        /// Refused: position or aim not finite, position too large, aim of zero length, colour
        /// not finite, negative or too large.
        ///
        /// ```
        /// use lightcore::{Cone, Decay, SpotLight, Vec3};
        /// let cone = Cone::new(0.9, 0.8).unwrap();
        /// let s = SpotLight::<f32>::new([0.0; 3], [0.0, 0.0, -3.0], [1.0; 3], cone, Decay::CONSTANT).unwrap();
        /// assert_eq!(s.axis(), Vec3::new(0.0, 0.0, 1.0)); // back toward the spot
        /// ```
    }
    aimed_at {
        /// A spot at `position` aimed at the point `target`.
        ///
        /// Refused as [`SpotLight::new`], and when `target` is not finite or equals `position`.
        ///
        /// ```
        /// use lightcore::{Cone, Decay, LightModel, SpotLight, Vec3};
        /// let cone = Cone::new(0.9, 0.8).unwrap();
        /// let s = SpotLight::<f32>::aimed_at([0.0, 3.0, 0.0], [0.0; 3], [1.0; 3], cone, Decay::CONSTANT).unwrap();
        /// assert_eq!(s.illuminate(Vec3::ZERO).intensity.g, 1.0);
        /// ```
    }
    new_const {
        /// ```
        /// use lightcore::{unwrap_const, Cone, Decay, Fx, SpotLight};
        /// const CONE: Cone<Fx> = unwrap_const!(Cone::new_const(0.9, 0.8));
        /// const SPOT: SpotLight<Fx> = unwrap_const!(SpotLight::new_const([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3], CONE, Decay::CONSTANT));
        /// assert_eq!(SPOT, SpotLight::new([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3], CONE, Decay::CONSTANT).unwrap());
        /// ```
    }
    fields "lightcore::SpotLight::new([0.0, 2.0, 0.0], [0.0, -1.0, 0.0], [0.5; 3], lightcore::Cone::new(0.9, 0.8).unwrap(), lightcore::Decay::inverse_linear(2.0).unwrap()).unwrap()":
        position axis color cone decay range;
    illuminate {
        /// `lx = (p − x)/|p − x|`, `L = l · (g/|p − x|)^beta · clamp((lx . d − c_out)/(c_in − c_out))` (times the range
        /// window, if any).
    }
}

impl<S: Scalar> SpotLight<S> {
    /// `k · clamp((lx . d − c_out)/(c_in − c_out))`.
    #[inline(always)]
    fn shaped_by(&self, k: S, direction: Vec3<S>) -> S {
        k * self.cone.factor(direction.dot(self.axis))
    }
}
