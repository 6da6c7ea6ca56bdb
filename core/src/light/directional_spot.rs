//! The spot light model built on the directional light: a cone of parallel rays.

use crate::light::{Cone, Toward};
use crate::number::{Rgb, Scalar, Vec3};

crate::light::declare_light! {
    /// A spot light on a directional light: rays parallel to its axis, confined to a cone
    /// from `p`.
    ///
    /// `lx = d`, `L(l, lx) = l · clamp((((p − x) / |p − x|) . d − c_out) / (c_in − c_out))`.
    ///
    /// The lecture notes it looks like the point-based [`SpotLight`](crate::SpotLight) without decay when the
    /// outer cone is narrow, and it is cheaper to light with: `lx` is the same for every point.
    /// As with [`SpotLight`](crate::SpotLight), give the `aim` (or a target); the light stores `d = −aim/|aim|`.
    /// Points nearer to `p` than [`Scalar::MIN_DISTANCE`] receive [`Illumination::NONE`](crate::Illumination::NONE).
    ///
    /// ```
    /// use lightcore::{Cone, DirectionalSpotLight, LightModel, Vec3};
    /// let cone = Cone::new(0.95, 0.85).unwrap();
    /// let s = DirectionalSpotLight::<f32>::aimed_at([0.0, 4.0, 0.0], [0.0; 3], [1.0; 3], cone).unwrap();
    /// let lit = s.illuminate(Vec3::new(0.5, 0.0, 0.0));
    /// assert_eq!(lit.direction, Vec3::new(0.0, 1.0, 0.0)); // always d
    /// assert_eq!(lit.intensity.r, 1.0);
    /// ```
    DirectionalSpotLight<S> {
        position: Vec3 = point(position, Position),
        axis: Vec3 = axis(aim),
        color: Rgb = color(color_l, LightColor),
        cone: Cone = given(cone),
    }
    new {
        /// A directional spot at `position` shining in the direction `aim`.
        ///
        /// Refused as [`SpotLight::new`](crate::SpotLight::new).
        ///
        /// ```
        /// use lightcore::{Cone, DirectionalSpotLight, Vec3};
        /// let s = DirectionalSpotLight::<f32>::new([0.0; 3], [2.0, 0.0, 0.0], [1.0; 3], Cone::new(0.9, 0.8).unwrap()).unwrap();
        /// assert_eq!(s.axis(), Vec3::new(-1.0, 0.0, 0.0));
        /// ```
    }
    aimed_at {
        /// A directional spot at `position` aimed at the point `target`.
        ///
        /// ```
        /// use lightcore::{Cone, DirectionalSpotLight, Vec3};
        /// let s = DirectionalSpotLight::<f32>::aimed_at([0.0, 0.0, 5.0], [0.0; 3], [1.0; 3], Cone::new(0.9, 0.8).unwrap()).unwrap();
        /// assert_eq!(s.axis(), Vec3::new(0.0, 0.0, 1.0));
        /// ```
    }
    new_const {
        /// ```
        /// use lightcore::{unwrap_const, Cone, DirectionalSpotLight, Fx};
        /// const CONE: Cone<Fx> = unwrap_const!(Cone::new_const(0.9, 0.8));
        /// const L: DirectionalSpotLight<Fx> = unwrap_const!(DirectionalSpotLight::new_const([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3], CONE));
        /// assert_eq!(L, DirectionalSpotLight::new([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3], CONE).unwrap());
        /// ```
    }
    fields "lightcore::DirectionalSpotLight::new([0.0, 2.0, 0.0], [0.0, -1.0, 0.0], [0.5; 3], lightcore::Cone::new(0.9, 0.8).unwrap()).unwrap()":
        position axis color cone;
    illuminate {
        /// `lx = d`, `L = l · clamp(((p − x)/|p − x|) . d − c_out) / (c_in − c_out))`.
    }
}

impl<S: Scalar> DirectionalSpotLight<S> {
    /// `lx = d` and the cone factor that scales `l`.
    #[inline(always)]
    pub(crate) fn toward(&self, x: Vec3<S>) -> Toward<S> {
        let (toward_spot, _, lit) = (self.position - x).normalize_or_zero_with_inv_length();
        let factor = self.cone.factor(toward_spot.dot(self.axis));
        Toward::new(self.axis, if lit { factor } else { S::ZERO }, lit)
    }
}
