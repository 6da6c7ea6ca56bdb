//! The spot light model built on the point light: a projector at `p` lighting a cone.

use crate::error::{Error, Parameter};
use crate::light::point::Positional;
use crate::light::{Cone, Decay, Illumination, LightModel, RangeWindow};
use crate::number::input::{aim_between, attempt, fx_color, fx_direction, fx_point};
use crate::number::input::{color, direction, point};
use crate::number::input::{ColorInput, NumberInput, VectorInput};
use crate::number::Fx;
use crate::number::{Rgb, Scalar, Vec3};

/// A spot's position and its axis `d`, which points from the lit area back toward the spot
/// (minus the aim), as the lecture's `cos a = lx . d` needs.
pub(crate) fn position_and_axis<S: Scalar>(
    position: impl VectorInput<S>,
    aim: impl VectorInput<S>,
) -> Result<(Vec3<S>, Vec3<S>), Error> {
    let p = point(position, Parameter::Position)?;
    let aim: Vec3<S> = direction(aim, Parameter::Aim)?;
    Ok((p, -aim))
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

    /// The same spot with range `r`: its intensity is multiplied by the [`RangeWindow`]
    /// `(clamp(1 − (|p − x|/r)^4))^2`, so it gives nothing from `|p − x| = r` on.
    ///
    /// Refused as [`RangeWindow::new`].
    ///
    /// ```
    /// use lightcore::{Cone, Decay, LightModel, SpotLight, Vec3};
    /// let cone = Cone::new(0.95, 0.85).unwrap();
    /// let spot = SpotLight::<f32>::new([0.0, 4.0, 0.0], [0.0, -1.0, 0.0], [1.0; 3], cone, Decay::CONSTANT).unwrap();
    /// assert_eq!(spot.with_range(3.0).unwrap().illuminate(Vec3::ZERO).intensity.r, 0.0);
    /// assert_eq!(spot.with_range(8.0).unwrap().illuminate(Vec3::ZERO).intensity.r, (15.0f32 / 16.0).powi(2));
    /// ```
    pub fn with_range(self, r: impl NumberInput<S>) -> Result<Self, Error> {
        Ok(SpotLight {
            window: Some(RangeWindow::new(r)?),
            ..self
        })
    }

    /// The same light with the window `window` (for glTF's, [`RangeWindow::gltf`]).
    ///
    /// ```
    /// use lightcore::{Decay, PointLight, RangeWindow};
    /// let bulb = PointLight::<f32>::new([0.0; 3], [1.0; 3], Decay::inverse_squared(1.0).unwrap()).unwrap();
    /// let gltf = bulb.with_window(RangeWindow::gltf(10.0).unwrap());
    /// assert!(!gltf.range_window().unwrap().is_squared());
    /// ```
    #[must_use]
    pub fn with_window(self, window: RangeWindow<S>) -> Self {
        SpotLight {
            window: Some(window),
            ..self
        }
    }

    /// The range window, if the spot has one.
    ///
    /// ```
    /// use lightcore::{Cone, Decay, SpotLight};
    /// let cone = Cone::new(0.95, 0.85).unwrap();
    /// let spot = SpotLight::<f32>::new([0.0; 3], [0.0, -1.0, 0.0], [1.0; 3], cone, Decay::CONSTANT).unwrap();
    /// assert!(spot.range_window().is_none());
    /// ```
    pub fn range_window(&self) -> Option<RangeWindow<S>> {
        self.window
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

    /// `p`.
    ///
    /// ```
    /// use lightcore::{Cone, Decay, SpotLight, Vec3};
    /// let s = SpotLight::<f32>::new([1.0, 2.0, 3.0], [0.0, -1.0, 0.0], [1.0; 3], Cone::new(0.9, 0.8).unwrap(), Decay::CONSTANT).unwrap();
    /// assert_eq!(s.position(), Vec3::new(1.0, 2.0, 3.0));
    /// ```
    pub fn position(&self) -> Vec3<S> {
        self.position
    }

    /// `d`, the unit axis pointing from the lit area back toward the spot (minus the aim).
    ///
    /// ```
    /// use lightcore::{Cone, Decay, SpotLight, Vec3};
    /// let s = SpotLight::<f32>::new([0.0; 3], [0.0, -1.0, 0.0], [1.0; 3], Cone::new(0.9, 0.8).unwrap(), Decay::CONSTANT).unwrap();
    /// assert_eq!(s.axis(), Vec3::new(0.0, 1.0, 0.0));
    /// ```
    pub fn axis(&self) -> Vec3<S> {
        self.axis
    }

    /// `l`.
    ///
    /// ```
    /// use lightcore::{Cone, Decay, SpotLight};
    /// let s = SpotLight::<f32>::new([0.0; 3], [0.0, -1.0, 0.0], [0.5; 3], Cone::new(0.9, 0.8).unwrap(), Decay::CONSTANT).unwrap();
    /// assert_eq!(s.color().r, 0.5);
    /// ```
    pub fn color(&self) -> Rgb<S> {
        self.color
    }

    /// The cone.
    ///
    /// ```
    /// use lightcore::{Cone, Decay, SpotLight};
    /// let s = SpotLight::<f32>::new([0.0; 3], [0.0, -1.0, 0.0], [1.0; 3], Cone::new(0.9, 0.8).unwrap(), Decay::CONSTANT).unwrap();
    /// assert_eq!(s.cone().outer_cosine(), 0.8);
    /// ```
    pub fn cone(&self) -> Cone<S> {
        self.cone
    }

    /// The decay.
    ///
    /// ```
    /// use lightcore::{Cone, Decay, SpotLight};
    /// let s = SpotLight::<f32>::new([0.0; 3], [0.0, -1.0, 0.0], [1.0; 3], Cone::new(0.9, 0.8).unwrap(), Decay::CONSTANT).unwrap();
    /// assert_eq!(s.decay().beta(), 0);
    /// ```
    pub fn decay(&self) -> Decay<S> {
        self.decay
    }
}

impl<S: Scalar> SpotLight<S> {
    /// Moves the spot to `position`, keeping its axis (refused as in [`SpotLight::new`]; the
    /// light is then unchanged).
    ///
    /// ```
    /// use lightcore::{Cone, Decay, SpotLight, Vec3};
    /// let mut s = SpotLight::<f32>::new([0.0; 3], [0.0, -1.0, 0.0], [1.0; 3], Cone::new(0.9, 0.8).unwrap(), Decay::CONSTANT).unwrap();
    /// s.set_position([1.0, 4.0, 0.0]).unwrap();
    /// assert_eq!(s.position(), Vec3::new(1.0, 4.0, 0.0));
    /// ```
    pub fn set_position(&mut self, position: impl VectorInput<S>) -> Result<(), Error> {
        self.position = point(position, Parameter::Position)?;
        Ok(())
    }

    /// Aims the spot in the direction `aim` (any length; refused as in [`SpotLight::new`]).
    ///
    /// ```
    /// use lightcore::{Cone, Decay, SpotLight, Vec3};
    /// let mut s = SpotLight::<f32>::new([0.0; 3], [0.0, -1.0, 0.0], [1.0; 3], Cone::new(0.9, 0.8).unwrap(), Decay::CONSTANT).unwrap();
    /// s.set_aim([2.0, 0.0, 0.0]).unwrap();
    /// assert_eq!(s.axis(), Vec3::new(-1.0, 0.0, 0.0));
    /// ```
    pub fn set_aim(&mut self, aim: impl VectorInput<S>) -> Result<(), Error> {
        let aim: Vec3<S> = direction(aim, Parameter::Aim)?;
        self.axis = -aim;
        Ok(())
    }

    /// Recolours the spot (refused as in [`SpotLight::new`]).
    ///
    /// ```
    /// use lightcore::{Cone, Decay, Rgb, SpotLight};
    /// let mut s = SpotLight::<f32>::new([0.0; 3], [0.0, -1.0, 0.0], [1.0; 3], Cone::new(0.9, 0.8).unwrap(), Decay::CONSTANT).unwrap();
    /// s.set_color([0.0, 1.0, 0.0]).unwrap();
    /// assert_eq!(s.color(), Rgb::new(0.0, 1.0, 0.0));
    /// ```
    pub fn set_color(&mut self, color_l: impl ColorInput<S>) -> Result<(), Error> {
        self.color = color(color_l, Parameter::LightColor)?;
        Ok(())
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
        let position = attempt!(fx_point(position, Parameter::Position));
        let aim = attempt!(fx_direction(aim, Parameter::Aim));
        Ok(SpotLight {
            position,
            axis: aim.negated(),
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

    /// [`SpotLight::with_range`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`SpotLight::with_range`].
    pub const fn with_range_const(self, r: f32) -> Result<Self, Error> {
        Ok(SpotLight {
            window: Some(attempt!(RangeWindow::new_const(r))),
            ..self
        })
    }
}

impl<S: Scalar> Positional<S> for SpotLight<S> {
    #[inline(always)]
    fn position(&self) -> Vec3<S> {
        self.position
    }
    #[inline(always)]
    fn decay(&self) -> Decay<S> {
        self.decay
    }
    #[inline(always)]
    fn window(&self) -> Option<&RangeWindow<S>> {
        self.window.as_ref()
    }
    /// `k · clamp((lx . d − c_out)/(c_in − c_out))`.
    #[inline(always)]
    fn shaped(&self, k: S, direction: Vec3<S>) -> S {
        k * self.cone.factor(direction.dot(self.axis))
    }
}

impl<S: Scalar> LightModel<S> for SpotLight<S> {
    /// `lx = (p − x)/|p − x|`, `L = l · (g/|p − x|)^beta · clamp((lx . d − c_out)/(c_in − c_out))` (times the range
    /// window, if any).
    fn illuminate(&self, x: Vec3<S>) -> Illumination<S> {
        Illumination::from_factor(self.color, self.toward(x))
    }
}
