//! [`LightModel`]: what every light model computes, and [`Illumination`], its output.

use crate::{Brdf, Material, Rgb, Scalar, SurfacePoint, Vec3};

/// A light model's output at a point `x`: the lecture's pair `(lx, L(l, lx))`.
///
/// `direction` is the unit vector from `x` toward the light; `intensity` is the RGB light
/// reaching `x`. [`Illumination::NONE`] (zero direction, zero intensity) is what a point
/// receives from a positional light it coincides with.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Illumination<S> {
    /// `lx`: unit vector toward the light.
    pub direction: Vec3<S>,
    /// `L(l, lx)`: the light's colour and intensity at the point.
    pub intensity: Rgb<S>,
}

impl<S: Scalar> Illumination<S> {
    /// No light: zero direction and zero intensity.
    pub const NONE: Self = Illumination {
        direction: Vec3::ZERO,
        intensity: Rgb::BLACK,
    };

    /// The illumination of a light of colour `l` whose model gave a direction, a scalar
    /// factor and whether the point is lit at all ([`Illumination::NONE`] where not).
    pub(crate) fn from_factor(color: Rgb<S>, (direction, factor, lit): (Vec3<S>, S, bool)) -> Self {
        if lit {
            Illumination {
                direction,
                intensity: color.scale(factor),
            }
        } else {
            Illumination::NONE
        }
    }
}

/// A light model: given the shaded point `x`, the direction toward the light and the light
/// that reaches `x`.
///
/// Implemented by each of the eight models and by [`Light`](crate::Light). It is the point of
/// extension for lights of your own: anything that implements it can be shaded with
/// [`shade_with`](crate::shade_with).
///
/// ```
/// use lightcore::{DirectionalLight, LightModel, Vec3};
/// let sun = DirectionalLight::<f32>::new([0.0, 1.0, 0.0], [1.0, 0.9, 0.8]).unwrap();
/// let lit = sun.illuminate(Vec3::new(5.0, 0.0, -3.0));
/// assert_eq!(lit.direction, Vec3::new(0.0, 1.0, 0.0));
/// assert_eq!(lit.intensity.g, 0.9);
/// ```
pub trait LightModel<S: Scalar> {
    /// The light's direction `lx` and intensity `L(l, lx)` at the point `x`.
    ///
    /// Accepts any `x`: the result is always finite, with a non-negative intensity.
    fn illuminate(&self, x: Vec3<S>) -> Illumination<S>;

    /// The light reflected toward the viewer at `point`: `L(l, lx) * fr(x, lx, wr)`.
    ///
    /// The default computes it from [`illuminate`](Self::illuminate), as for the punctual
    /// lights; the area lights ([`SphereLight`](crate::SphereLight),
    /// [`DiskLight`](crate::DiskLight), [`QuadLight`](crate::QuadLight)) replace it with their
    /// approximation of the integral `∫ Le · fr(x, lx, wr) dω` over the light, which no single
    /// `lx` gives. [`shade_with`](crate::shade_with) sums it over the lights. For the lights
    /// of this crate it accepts any point and returns a finite, non-negative colour.
    ///
    /// ```
    /// use lightcore::{DirectionalLight, LightModel, Material, SurfacePoint};
    /// let sun = DirectionalLight::<f32>::new([0.0, 1.0, 0.0], [2.0; 3]).unwrap();
    /// let chalk = Material::lambert([0.5; 3]).unwrap();
    /// let x = SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
    /// assert_eq!(sun.reflected(&chalk, &x).g, 1.0);
    /// ```
    fn reflected(&self, material: &Material<S>, point: &SurfacePoint<S>) -> Rgb<S> {
        let lit = self.illuminate(point.position);
        lit.intensity * material.reflectance(lit.direction, point.normal, point.view)
    }
}
