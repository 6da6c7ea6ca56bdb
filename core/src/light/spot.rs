//! The spot light model built on the point light: a projector at `p` lighting a cone.

use crate::error::{Error, Parameter};
use crate::light::point::Positional;
use crate::light::{Cone, Decay, Illumination, LightModel, RangeWindow};
use crate::number::Fx;
use crate::number::input::{ColorInput, VectorInput};
use crate::number::input::{aim_between, attempt, fx_color, fx_direction, fx_point};
use crate::number::input::{color, direction, point};
use crate::number::{Rgb, Scalar, Vec3};

/// A spot's position and its axis `d`, which points from the lit area back toward the spot
/// (minus the aim), as the lecture's `cos a = lx . d` needs.
pub(crate) fn position_and_axis<S: Scalar>(
    position: impl VectorInput<S>,
    aim: impl VectorInput<S>,
) -> Result<(Vec3<S>, Vec3<S>), Error> {
    Ok((point(position, Parameter::Position)?, axis(aim)?))
}

/// The axis `d = −aim/|aim|` of a light shining in the direction `aim` (`set_aim`).
pub(crate) fn axis<S: Scalar>(aim: impl VectorInput<S>) -> Result<Vec3<S>, Error> {
    let aim: Vec3<S> = direction(aim, Parameter::Aim)?;
    Ok(-aim)
}

/// [`position_and_axis`] at compile time, in fixed point, from `f32` values (`new_const`).
pub(crate) const fn fx_position_and_axis(
    position: [f32; 3],
    aim: [f32; 3],
) -> Result<(Vec3<Fx>, Vec3<Fx>), Error> {
    let position = attempt!(fx_point(position, Parameter::Position));
    let aim = attempt!(fx_direction(aim, Parameter::Aim));
    Ok((position, aim.negated()))
}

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
/// [`Scalar::MIN_DISTANCE`] receive [`Illumination::NONE`].
///
/// ```
/// use lightcore::{Cone, Decay, LightModel, SpotLight, Vec3};
/// // A spot 4 units up, shining straight down.
/// let cone = Cone::new(0.95, 0.85).unwrap();
/// let spot = SpotLight::<f32>::new([0.0, 4.0, 0.0], [0.0, -1.0, 0.0], [1.0; 3], cone, Decay::CONSTANT).unwrap();
/// assert_eq!(spot.illuminate(Vec3::new(0.0, 0.0, 0.0)).intensity.r, 1.0); // on the axis
/// assert_eq!(spot.illuminate(Vec3::new(4.0, 0.0, 0.0)).intensity.r, 0.0); // 45°: outside
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SpotLight<S: Scalar> {
    position: Vec3<S>,
    axis: Vec3<S>,
    color: Rgb<S>,
    cone: Cone<S>,
    decay: Decay<S>,
    window: Option<RangeWindow<S>>,
}

impl<S: Scalar> SpotLight<S> {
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
    pub fn new(
        position: impl VectorInput<S>,
        aim: impl VectorInput<S>,
        color_l: impl ColorInput<S>,
        cone: Cone<S>,
        decay: Decay<S>,
    ) -> Result<Self, Error> {
        let (position, axis) = position_and_axis(position, aim)?;
        Ok(SpotLight {
            position,
            axis,
            color: color(color_l, Parameter::LightColor)?,
            cone,
            decay,
            window: None,
        })
    }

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
    pub fn aimed_at<V: VectorInput<S>>(
        position: V,
        target: V,
        color_l: impl ColorInput<S>,
        cone: Cone<S>,
        decay: Decay<S>,
    ) -> Result<Self, Error> {
        Self::new(position, position.aim_at(target)?, color_l, cone, decay)
    }
}

impl SpotLight<Fx> {
    /// [`SpotLight::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`SpotLight::new`].
    ///
    /// ```
    /// use lightcore::{unwrap_const, Cone, Decay, Fx, SpotLight};
    /// const CONE: Cone<Fx> = unwrap_const!(Cone::new_const(0.9, 0.8));
    /// const SPOT: SpotLight<Fx> = unwrap_const!(SpotLight::new_const([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3], CONE, Decay::CONSTANT));
    /// assert_eq!(SPOT, SpotLight::new([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [2.0; 3], CONE, Decay::CONSTANT).unwrap());
    /// ```
    pub const fn new_const(
        position: [f32; 3],
        aim: [f32; 3],
        color_l: [f32; 3],
        cone: Cone<Fx>,
        decay: Decay<Fx>,
    ) -> Result<Self, Error> {
        let (position, axis) = attempt!(fx_position_and_axis(position, aim));
        Ok(SpotLight {
            position,
            axis,
            color: attempt!(fx_color(color_l, Parameter::LightColor)),
            cone,
            decay,
            window: None,
        })
    }

    /// [`SpotLight::aimed_at`] as a `const fn`, in fixed point, from `f32` values (compile time
    /// in a `const` or `static`; the same checks and bits).
    pub const fn aimed_at_const(
        position: [f32; 3],
        target: [f32; 3],
        color_l: [f32; 3],
        cone: Cone<Fx>,
        decay: Decay<Fx>,
    ) -> Result<Self, Error> {
        let aim = attempt!(aim_between(position, target));
        Self::new_const(position, aim, color_l, cone, decay)
    }
}

impl<S: Scalar> SpotLight<S> {
    /// `k · clamp((lx . d − c_out)/(c_in − c_out))`.
    #[inline(always)]
    fn shaped_by(&self, k: S, direction: Vec3<S>) -> S {
        k * self.cone.factor(direction.dot(self.axis))
    }
}

crate::light::light_fields!(
    SpotLight,
    "lightcore::SpotLight::new([0.0, 2.0, 0.0], [0.0, -1.0, 0.0], [0.5; 3], lightcore::Cone::new(0.9, 0.8).unwrap(), lightcore::Decay::inverse_linear(2.0).unwrap()).unwrap()",
    position axis color cone decay range
);

impl<S: Scalar> LightModel<S> for SpotLight<S> {
    /// `lx = (p − x)/|p − x|`, `L = l · (g/|p − x|)^beta · clamp((lx . d − c_out)/(c_in − c_out))` (times the range
    /// window, if any).
    fn illuminate(&self, x: Vec3<S>) -> Illumination<S> {
        Illumination::from_factor(self.color, self.toward(x))
    }
}
