//! The rendering equation in its scan-line form.

use crate::{Ambient, LightModel, Material, Rgb, Scalar, Vec3};

/// The point being shaded: position `x`, unit normal `n`, unit direction toward the viewer `wr`.
///
/// ```
/// use lightcore::{SurfacePoint, Vec3};
/// let p = SurfacePoint::new(Vec3::new(0.0f32, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 0.0, 1.0));
/// assert_eq!(p.normal.y, 1.0);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SurfacePoint<S> {
    /// `x`.
    pub position: Vec3<S>,
    /// `n`, the unit surface normal.
    pub normal: Vec3<S>,
    /// `wr`, the unit direction from `x` toward the viewer.
    pub view: Vec3<S>,
}

impl<S: Scalar> SurfacePoint<S> {
    /// The point `x` with normal `n`, seen from the direction `wr`.
    ///
    /// The vectors are taken as given: normalise them first. Shading accepts any value (see
    /// [`shade_with`]).
    ///
    /// ```
    /// use lightcore::{SurfacePoint, Vec3};
    /// let p = SurfacePoint::new(Vec3::<f32>::ZERO, Vec3::new(0.0, 0.0, 1.0), Vec3::new(0.0, 0.0, 1.0));
    /// assert_eq!(p.view.z, 1.0);
    /// ```
    pub const fn new(position: Vec3<S>, normal: Vec3<S>, view: Vec3<S>) -> Self {
        SurfacePoint {
            position,
            normal,
            view,
        }
    }

    /// The point from `f32` components, converted with [`Scalar::from_f32`].
    ///
    /// ```
    /// use lightcore::{Fx, SurfacePoint};
    /// let p = SurfacePoint::<Fx>::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
    /// assert_eq!(p.normal.to_f32(), [0.0, 1.0, 0.0]);
    /// ```
    #[must_use]
    pub fn from_f32(position: [f32; 3], normal: [f32; 3], view: [f32; 3]) -> Self {
        SurfacePoint::new(
            Vec3::from_f32(position),
            Vec3::from_f32(normal),
            Vec3::from_f32(view),
        )
    }
}

impl SurfacePoint<crate::Fx> {
    /// [`SurfacePoint::from_f32`] as a `const fn`, in fixed point: surface points in a `const`
    /// or `static` (an LED strip's LEDs, say) made at compile time, so no float is linked for
    /// them. The same bits.
    ///
    /// ```
    /// use lightcore::{Fx, SurfacePoint};
    /// const LEDS: [SurfacePoint<Fx>; 2] = [
    ///     SurfacePoint::new_const([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
    ///     SurfacePoint::new_const([0.1, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
    /// ];
    /// assert_eq!(LEDS[1], SurfacePoint::from_f32([0.1, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]));
    /// ```
    #[must_use]
    pub const fn new_const(position: [f32; 3], normal: [f32; 3], view: [f32; 3]) -> Self {
        const fn v(c: [f32; 3]) -> Vec3<crate::Fx> {
            use crate::Fx;
            Vec3::new(Fx::from_f32(c[0]), Fx::from_f32(c[1]), Fx::from_f32(c[2]))
        }
        SurfacePoint::new(v(position), v(normal), v(view))
    }
}

/// The rendering equation over any lights:
/// `L(x, wr) = Le + La * ma + Σ_l L(l, lx) * fr(x, lx, wr)`.
///
/// `La` is the ambient light colour, `Le` and `ma` come from the material. Each light gives
/// `(lx, L(l, lx))` through [`LightModel`]; the material gives `fr` through [`Brdf`](crate::Brdf).
///
/// Accepts any input: a point at a light's position (that light contributes nothing), a
/// zero or NaN normal (Lambert and Blinn give 0 for it, Phong uses `r = −lx`), NaN or
/// infinite coordinates in `f32` (the light contributes nothing) and coordinates beyond the
/// fixed-point range (they saturate). The result is always finite and non-negative: `f32`
/// sums are saturated at `f32::MAX` by [`Rgb::sanitize`], fixed-point sums at
/// [`Fx::MAX`](crate::Fx::MAX).
///
/// ```
/// use lightcore::{shade_with, DirectionalLight, Material, Rgb, SurfacePoint, Vec3};
/// let sun = [DirectionalLight::<f32>::new([0.0, 1.0, 0.0], [1.0; 3]).unwrap()];
/// let m = Material::lambert([0.25; 3]).unwrap();
/// let up = Vec3::new(0.0, 1.0, 0.0);
/// let c = shade_with(&sun, Rgb::BLACK, &m, &SurfacePoint::new(Vec3::ZERO, up, up));
/// assert_eq!(c, Rgb::new(0.25, 0.25, 0.25));
/// ```
pub fn shade_with<'a, S, L>(
    lights: impl IntoIterator<Item = &'a L>,
    ambient_light: impl Into<Ambient<S>>,
    material: &Material<S>,
    point: &SurfacePoint<S>,
) -> Rgb<S>
where
    S: Scalar,
    L: LightModel<S> + 'a,
{
    shade_under(
        lights,
        ambient_light.into().at(point.normal),
        material,
        point,
    )
}

/// [`shade_with`] for an ambient light `la` already taken at the point's normal.
#[inline]
pub(crate) fn shade_under<'a, S, L>(
    lights: impl IntoIterator<Item = &'a L>,
    la: Rgb<S>,
    material: &Material<S>,
    point: &SurfacePoint<S>,
) -> Rgb<S>
where
    S: Scalar,
    L: LightModel<S> + 'a,
{
    let mut sum = material.emission() + la * material.ambient();
    for light in lights {
        sum = sum + light.reflected(material, point);
    }
    sum.sanitize()
}
