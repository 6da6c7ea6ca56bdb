//! The directional light model: a distant source such as the sun.

use crate::error::{Error, Parameter};
use crate::light::{Illumination, LightModel};
use crate::number::Fx;
use crate::number::input::{ColorInput, VectorInput};
use crate::number::input::{attempt, fx_color, fx_direction};
use crate::number::input::{color, direction};
use crate::number::{Rgb, Scalar, Vec3};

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
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct DirectionalLight<S> {
    direction: Vec3<S>,
    color: Rgb<S>,
}

impl<S: Scalar> DirectionalLight<S> {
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
    pub fn new(
        toward_light: impl VectorInput<S>,
        color_l: impl ColorInput<S>,
    ) -> Result<Self, Error> {
        Ok(DirectionalLight {
            direction: direction(toward_light, Parameter::Direction)?,
            color: color(color_l, Parameter::LightColor)?,
        })
    }

    /// `d`, the unit direction toward the light.
    ///
    /// ```
    /// use lightcore::{DirectionalLight, Vec3};
    /// let l = DirectionalLight::<f32>::new([0.0, 0.0, 2.0], [1.0; 3]).unwrap();
    /// assert_eq!(l.direction(), Vec3::new(0.0, 0.0, 1.0));
    /// ```
    pub fn direction(&self) -> Vec3<S> {
        self.direction
    }
}

impl<S: Scalar> DirectionalLight<S> {
    /// Turns the light to come from `toward_light` (any length; refused as in
    /// [`DirectionalLight::new`]; the light is then unchanged).
    ///
    /// ```
    /// use lightcore::{DirectionalLight, Vec3};
    /// let mut sun = DirectionalLight::<f32>::new([0.0, 1.0, 0.0], [1.0; 3]).unwrap();
    /// sun.set_direction([3.0, 0.0, 0.0]).unwrap();
    /// assert_eq!(sun.direction(), Vec3::new(1.0, 0.0, 0.0));
    /// ```
    pub fn set_direction(&mut self, toward_light: impl VectorInput<S>) -> Result<(), Error> {
        self.direction = direction(toward_light, Parameter::Direction)?;
        Ok(())
    }
}

impl DirectionalLight<Fx> {
    /// [`DirectionalLight::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so the firmware links no float for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`DirectionalLight::new`].
    ///
    /// ```
    /// use lightcore::{unwrap_const, DirectionalLight, Fx};
    /// const SUN: DirectionalLight<Fx> = unwrap_const!(DirectionalLight::new_const([0.0, 2.0, 0.0], [1.0; 3]));
    /// assert_eq!(SUN, DirectionalLight::new([0.0, 2.0, 0.0], [1.0; 3]).unwrap());
    /// ```
    pub const fn new_const(toward_light: [f32; 3], color_l: [f32; 3]) -> Result<Self, Error> {
        Ok(DirectionalLight {
            direction: attempt!(fx_direction(toward_light, Parameter::Direction)),
            color: attempt!(fx_color(color_l, Parameter::LightColor)),
        })
    }
}

crate::light::light_fields!(
    DirectionalLight,
    "lightcore::DirectionalLight::new([0.0, 1.0, 0.0], [0.5; 3]).unwrap()",
    color
);

impl<S: Scalar> LightModel<S> for DirectionalLight<S> {
    /// `lx = d`, `L = l`, whatever `x`.
    fn illuminate(&self, _x: Vec3<S>) -> Illumination<S> {
        Illumination {
            direction: self.direction,
            intensity: self.color,
        }
    }
}
