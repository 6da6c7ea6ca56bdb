//! The cosine light model: a spot whose inner cone is zero and outer cone a hemisphere.

use crate::error::{Error, Parameter};
use crate::light::Toward;
use crate::light::spot::{fx_position_and_axis, position_and_axis};
use crate::light::{Illumination, LightModel};
use crate::number::Fx;
use crate::number::input::color;
use crate::number::input::{ColorInput, VectorInput};
use crate::number::input::{aim_between, attempt, fx_color};
use crate::number::{Rgb, Scalar, Vec3};

/// The "cosine" light: the spot light with `c_in = 1`, `c_out = 0` and `beta = 0`.
///
/// `lx = (p − x) / |p − x|`, `L(l, lx) = l · clamp(lx . d)`.
///
/// Full on its axis, fading with the cosine of the angle to it, dark behind the light.
/// Give the `aim` (or a target); the light stores `d = −aim/|aim|`. Points nearer to `p` than
/// [`Scalar::MIN_DISTANCE`] receive [`Illumination::NONE`].
///
/// ```
/// use lightcore::{CosineLight, LightModel, Vec3};
/// let c = CosineLight::<f32>::new([0.0, 1.0, 0.0], [0.0, -1.0, 0.0], [1.0; 3]).unwrap();
/// assert_eq!(c.illuminate(Vec3::ZERO).intensity.r, 1.0); // on the axis
/// let side = c.illuminate(Vec3::new(1.0, 0.0, 0.0)).intensity.r; // 45° off the axis
/// assert!((side - 0.5f32.sqrt()).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct CosineLight<S> {
    position: Vec3<S>,
    axis: Vec3<S>,
    color: Rgb<S>,
}

impl<S: Scalar> CosineLight<S> {
    /// A cosine light at `position` shining in the direction `aim`.
    ///
    /// Refused as [`SpotLight::new`](crate::SpotLight::new).
    ///
    /// ```
    /// use lightcore::{CosineLight, Vec3};
    /// let c = CosineLight::<f32>::new([0.0; 3], [0.0, 0.0, 1.0], [1.0; 3]).unwrap();
    /// assert_eq!(c.axis(), Vec3::new(0.0, 0.0, -1.0));
    /// ```
    pub fn new(
        position: impl VectorInput<S>,
        aim: impl VectorInput<S>,
        color_l: impl ColorInput<S>,
    ) -> Result<Self, Error> {
        let (position, axis) = position_and_axis(position, aim)?;
        Ok(CosineLight {
            position,
            axis,
            color: color(color_l, Parameter::LightColor)?,
        })
    }

    /// A cosine light at `position` aimed at the point `target`.
    ///
    /// ```
    /// use lightcore::{CosineLight, Vec3};
    /// let c = CosineLight::<f32>::aimed_at([0.0, 2.0, 0.0], [0.0; 3], [1.0; 3]).unwrap();
    /// assert_eq!(c.axis(), Vec3::new(0.0, 1.0, 0.0));
    /// ```
    pub fn aimed_at<V: VectorInput<S>>(
        position: V,
        target: V,
        color_l: impl ColorInput<S>,
    ) -> Result<Self, Error> {
        Self::new(position, position.aim_at(target)?, color_l)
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

impl CosineLight<Fx> {
    /// [`CosineLight::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`CosineLight::new`].
    ///
    /// ```
    /// use lightcore::{unwrap_const, CosineLight, Fx};
    /// const L: CosineLight<Fx> = unwrap_const!(CosineLight::new_const([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3]));
    /// assert_eq!(L, CosineLight::new([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3]).unwrap());
    /// ```
    pub const fn new_const(
        position: [f32; 3],
        aim: [f32; 3],
        color_l: [f32; 3],
    ) -> Result<Self, Error> {
        let (position, axis) = attempt!(fx_position_and_axis(position, aim));
        Ok(CosineLight {
            position,
            axis,
            color: attempt!(fx_color(color_l, Parameter::LightColor)),
        })
    }

    /// [`CosineLight::aimed_at`] as a `const fn`, in fixed point, from `f32` values (compile time
    /// in a `const` or `static`; the same checks and bits).
    pub const fn aimed_at_const(
        position: [f32; 3],
        target: [f32; 3],
        color_l: [f32; 3],
    ) -> Result<Self, Error> {
        let aim = attempt!(aim_between(position, target));
        Self::new_const(position, aim, color_l)
    }
}

crate::light::light_fields!(
    CosineLight,
    "lightcore::CosineLight::new([0.0, 2.0, 0.0], [0.0, -1.0, 0.0], [0.5; 3]).unwrap()",
    position axis color
);

impl<S: Scalar> LightModel<S> for CosineLight<S> {
    /// `lx = (p − x)/|p − x|`, `L = l · clamp(lx . d)`.
    fn illuminate(&self, x: Vec3<S>) -> Illumination<S> {
        Illumination::from_factor(self.color, self.toward(x))
    }
}
