//! The spot light model built on the directional light: a cone of parallel rays.

use crate::error::{Error, Parameter};
use crate::light::Toward;
use crate::light::spot::{fx_position_and_axis, position_and_axis};
use crate::light::{Cone, Illumination, LightModel};
use crate::number::Fx;
use crate::number::input::color;
use crate::number::input::{ColorInput, VectorInput};
use crate::number::input::{aim_between, attempt, fx_color};
use crate::number::{Rgb, Scalar, Vec3};

/// A spot light on a directional light: rays parallel to its axis, confined to a cone
/// from `p`.
///
/// `lx = d`, `L(l, lx) = l · clamp((((p − x) / |p − x|) . d − c_out) / (c_in − c_out))`.
///
/// The lecture notes it looks like the point-based [`SpotLight`](crate::SpotLight) without decay when the
/// outer cone is narrow, and it is cheaper to light with: `lx` is the same for every point.
/// As with [`SpotLight`](crate::SpotLight), give the `aim` (or a target); the light stores `d = −aim/|aim|`.
/// Points nearer to `p` than [`Scalar::MIN_DISTANCE`] receive [`Illumination::NONE`].
///
/// ```
/// use lightcore::{Cone, DirectionalSpotLight, LightModel, Vec3};
/// let cone = Cone::new(0.95, 0.85).unwrap();
/// let s = DirectionalSpotLight::<f32>::aimed_at([0.0, 4.0, 0.0], [0.0; 3], [1.0; 3], cone).unwrap();
/// let lit = s.illuminate(Vec3::new(0.5, 0.0, 0.0));
/// assert_eq!(lit.direction, Vec3::new(0.0, 1.0, 0.0)); // always d
/// assert_eq!(lit.intensity.r, 1.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct DirectionalSpotLight<S> {
    position: Vec3<S>,
    axis: Vec3<S>,
    color: Rgb<S>,
    cone: Cone<S>,
}

impl<S: Scalar> DirectionalSpotLight<S> {
    /// A directional spot at `position` shining in the direction `aim`.
    ///
    /// Refused as [`SpotLight::new`](crate::SpotLight::new).
    ///
    /// ```
    /// use lightcore::{Cone, DirectionalSpotLight, Vec3};
    /// let s = DirectionalSpotLight::<f32>::new([0.0; 3], [2.0, 0.0, 0.0], [1.0; 3], Cone::new(0.9, 0.8).unwrap()).unwrap();
    /// assert_eq!(s.axis(), Vec3::new(-1.0, 0.0, 0.0));
    /// ```
    pub fn new(
        position: impl VectorInput<S>,
        aim: impl VectorInput<S>,
        color_l: impl ColorInput<S>,
        cone: Cone<S>,
    ) -> Result<Self, Error> {
        let (position, axis) = position_and_axis(position, aim)?;
        Ok(DirectionalSpotLight {
            position,
            axis,
            color: color(color_l, Parameter::LightColor)?,
            cone,
        })
    }

    /// A directional spot at `position` aimed at the point `target`.
    ///
    /// ```
    /// use lightcore::{Cone, DirectionalSpotLight, Vec3};
    /// let s = DirectionalSpotLight::<f32>::aimed_at([0.0, 0.0, 5.0], [0.0; 3], [1.0; 3], Cone::new(0.9, 0.8).unwrap()).unwrap();
    /// assert_eq!(s.axis(), Vec3::new(0.0, 0.0, 1.0));
    /// ```
    pub fn aimed_at<V: VectorInput<S>>(
        position: V,
        target: V,
        color_l: impl ColorInput<S>,
        cone: Cone<S>,
    ) -> Result<Self, Error> {
        Self::new(position, position.aim_at(target)?, color_l, cone)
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

impl DirectionalSpotLight<Fx> {
    /// [`DirectionalSpotLight::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`DirectionalSpotLight::new`].
    ///
    /// ```
    /// use lightcore::{unwrap_const, Cone, DirectionalSpotLight, Fx};
    /// const CONE: Cone<Fx> = unwrap_const!(Cone::new_const(0.9, 0.8));
    /// const L: DirectionalSpotLight<Fx> = unwrap_const!(DirectionalSpotLight::new_const([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3], CONE));
    /// assert_eq!(L, DirectionalSpotLight::new([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3], CONE).unwrap());
    /// ```
    pub const fn new_const(
        position: [f32; 3],
        aim: [f32; 3],
        color_l: [f32; 3],
        cone: Cone<Fx>,
    ) -> Result<Self, Error> {
        let (position, axis) = attempt!(fx_position_and_axis(position, aim));
        Ok(DirectionalSpotLight {
            position,
            axis,
            color: attempt!(fx_color(color_l, Parameter::LightColor)),
            cone,
        })
    }

    /// [`DirectionalSpotLight::aimed_at`] as a `const fn`, in fixed point, from `f32` values (compile time
    /// in a `const` or `static`; the same checks and bits).
    pub const fn aimed_at_const(
        position: [f32; 3],
        target: [f32; 3],
        color_l: [f32; 3],
        cone: Cone<Fx>,
    ) -> Result<Self, Error> {
        let aim = attempt!(aim_between(position, target));
        Self::new_const(position, aim, color_l, cone)
    }
}

crate::light::light_fields!(
    DirectionalSpotLight,
    "lightcore::DirectionalSpotLight::new([0.0, 2.0, 0.0], [0.0, -1.0, 0.0], [0.5; 3], lightcore::Cone::new(0.9, 0.8).unwrap()).unwrap()",
    position axis color cone
);

impl<S: Scalar> LightModel<S> for DirectionalSpotLight<S> {
    /// `lx = d`, `L = l · clamp(((p − x)/|p − x|) . d − c_out) / (c_in − c_out))`.
    fn illuminate(&self, x: Vec3<S>) -> Illumination<S> {
        Illumination::from_factor(self.color, self.toward(x))
    }
}
