//! The directional light model: a distant source such as the sun.

use crate::light::{Illumination, LightModel};
use crate::number::{Rgb, Scalar, Vec3};

crate::light::declare_light! {
    /// A directional light: parallel rays of constant colour, everywhere in the scene.
    ///
    /// `lx = d`, `L(l, lx) = l`. The direction `d` points from the scene **toward** the light
    /// (toward the sun, not along its rays); it is normalised when the light is built.
    ///
    /// ```
    /// use lightcore::{DirectionalLight, LightModel, Vec3};
    /// // The sun high in the sky, slightly to the east: d points up toward it.
    /// let sun = DirectionalLight::<f32>::new([1.0, 4.0, 0.0], [1.0, 1.0, 1.0]).unwrap();
    /// let lit = sun.illuminate(Vec3::new(100.0, 0.0, 7.0));
    /// assert!((lit.direction.y - 4.0 / 17f32.sqrt()).abs() < 1e-6);
    /// assert_eq!(lit.intensity.r, 1.0);
    /// ```
    DirectionalLight<S> {
        direction: Vec3 = direction(toward_light, Direction),
        color: Rgb = color(color_l, LightColor),
    }
    new {
        /// A directional light whose rays come from `toward_light` (normalised here) with
        /// colour `l`.
        ///
        /// Refused: a direction that is not finite or has zero length; a colour component that
        /// is not finite, negative, or above [`Scalar::MAX_VALUE`].
        ///
        /// ```
        /// use lightcore::{DirectionalLight, Parameter, Reason};
        /// let e = DirectionalLight::<f32>::new([0.0; 3], [1.0; 3]).unwrap_err();
        /// assert_eq!((e.parameter, e.reason), (Parameter::Direction, Reason::ZeroLength));
        /// ```
    }
    new_const {
        /// ```
        /// use lightcore::{unwrap_const, DirectionalLight, Fx};
        /// const SUN: DirectionalLight<Fx> = unwrap_const!(DirectionalLight::new_const([0.0, 2.0, 0.0], [1.0; 3]));
        /// assert_eq!(SUN, DirectionalLight::new([0.0, 2.0, 0.0], [1.0; 3]).unwrap());
        /// ```
    }
    fields "lightcore::DirectionalLight::new([0.0, 1.0, 0.0], [0.5; 3]).unwrap()":
        direction color;
}

impl<S: Scalar> LightModel<S> for DirectionalLight<S> {
    /// `lx = d`, `L = l`, whatever `x`.
    fn illuminate(&self, _x: Vec3<S>) -> Illumination<S> {
        Illumination {
            direction: self.direction,
            intensity: self.color,
        }
    }
}
