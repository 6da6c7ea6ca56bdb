//! The cosine light model: a spot whose inner cone is zero and outer cone a hemisphere.

use crate::light::Toward;
use crate::number::{Rgb, Scalar, Vec3};

crate::light::declare_light! {
    /// The "cosine" light: the spot light with `c_in = 1`, `c_out = 0` and `beta = 0`.
    ///
    /// `lx = (p − x) / |p − x|`, `L(l, lx) = l · clamp(lx . d)`.
    ///
    /// Full on its axis, fading with the cosine of the angle to it, dark behind the light.
    /// Give the `aim` (or a target); the light stores `d = −aim/|aim|`. Points nearer to `p` than
    /// [`Scalar::MIN_DISTANCE`] receive [`Illumination::NONE`](crate::Illumination::NONE).
    ///
    /// ```
    /// use lightcore::{CosineLight, LightModel, Vec3};
    /// let c = CosineLight::<f32>::new([0.0, 1.0, 0.0], [0.0, -1.0, 0.0], [1.0; 3]).unwrap();
    /// assert_eq!(c.illuminate(Vec3::ZERO).intensity.r, 1.0); // on the axis
    /// let side = c.illuminate(Vec3::new(1.0, 0.0, 0.0)).intensity.r; // 45° off the axis
    /// assert!((side - 0.5f32.sqrt()).abs() < 1e-6);
    /// ```
    CosineLight<S> {
        position: Vec3 = point(position, Position),
        axis: Vec3 = axis(aim),
        color: Rgb = color(color_l, LightColor),
    }
    new {
        /// A cosine light at `position` shining in the direction `aim`.
        ///
        /// Refused as [`SpotLight::new`](crate::SpotLight::new).
        ///
        /// ```
        /// use lightcore::{CosineLight, Vec3};
        /// let c = CosineLight::<f32>::new([0.0; 3], [0.0, 0.0, 1.0], [1.0; 3]).unwrap();
        /// assert_eq!(c.axis(), Vec3::new(0.0, 0.0, -1.0));
        /// ```
    }
    aimed_at {
        /// A cosine light at `position` aimed at the point `target`.
        ///
        /// ```
        /// use lightcore::{CosineLight, Vec3};
        /// let c = CosineLight::<f32>::aimed_at([0.0, 2.0, 0.0], [0.0; 3], [1.0; 3]).unwrap();
        /// assert_eq!(c.axis(), Vec3::new(0.0, 1.0, 0.0));
        /// ```
    }
    new_const {
        /// ```
        /// use lightcore::{unwrap_const, CosineLight, Fx};
        /// const L: CosineLight<Fx> = unwrap_const!(CosineLight::new_const([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3]));
        /// assert_eq!(L, CosineLight::new([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3]).unwrap());
        /// ```
    }
    fields "lightcore::CosineLight::new([0.0, 2.0, 0.0], [0.0, -1.0, 0.0], [0.5; 3]).unwrap()":
        position axis color;
    illuminate {
        /// `lx = (p − x)/|p − x|`, `L = l · clamp(lx . d)`.
    }
}

impl<S: Scalar> CosineLight<S> {
    /// `lx` and the factor `clamp(lx . d)` that scales `l`.
    #[inline(always)]
    pub(crate) fn toward(&self, x: Vec3<S>) -> Toward<S> {
        // A point at the light gets a zero direction, so a zero factor.
        let (direction, _, lit) = (self.position - x).normalize_or_zero_with_inv_length();
        Toward::new(direction, direction.dot(self.axis).clamp01(), lit)
    }
}
