//! The rendering equation in its scan-line form: [`shade_with`] over any lights, and the
//! light set, the shader and their one kernel.

pub(crate) mod kernel;
pub(crate) mod light_kind;
pub(crate) mod light_set;
pub(crate) mod shader;

pub use kernel::SurfacePoints;
pub use light_kind::{Light, PunctualLight, SceneLight};
pub use light_set::LightSet;
pub use shader::Shader;

use crate::brdf::{Brdf, Material, SurfacePoint};
use crate::light::{Ambient, LightModel};
use crate::number::{Rgb, Scalar};

/// The rendering equation over any lights:
/// `L(x, wr) = Le + La * ma + Σ_l L(l, lx) * fr(x, lx, wr)`.
///
/// `La` is the ambient light colour, `Le` and `ma` come from the material. Each light gives
/// `(lx, L(l, lx))` through [`LightModel`]; the material gives `fr` through [`Brdf`].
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
    let la = ambient_light.into().at(point.normal);
    let mut sum = material.emission() + la * material.ambient();
    for light in lights {
        sum = sum + light.reflected(material, point);
    }
    sum.sanitize()
}

/// The lights' part of the rendering equation with a BRDF of your own:
/// `Σ_l L(l, lx) * fr(x, lx, wr)`, each light's `(lx, L(l, lx))` from its
/// [`illuminate`](LightModel::illuminate) (an area light's is the light seen as a point
/// light: its representative direction, not its integral). Emission and ambient light are
/// the BRDF's own business, so they are left to the caller. Finite and non-negative, as
/// [`shade_with`], if the BRDF's values are.
///
/// A BRDF of your own: Lambert wrapped around the terminator (`(cos + w)/(1 + w)`, a soft
/// look for cloth):
///
/// ```
/// use lightcore::{shade_with_brdf, Brdf, DirectionalLight, LightSet, Rgb, Scalar, SurfacePoint, Vec3};
///
/// struct Wrapped<S: Scalar> { color: Rgb<S>, wrap: S, inverse: S } // inverse = 1/(1 + w)
///
/// impl<S: Scalar> Brdf<S> for Wrapped<S> {
///     fn reflectance(&self, lx: Vec3<S>, n: Vec3<S>, _wr: Vec3<S>) -> Rgb<S> {
///         self.color.scale(((lx.dot(n) + self.wrap) * self.inverse).clamp01())
///     }
/// }
///
/// let mut lights = LightSet::<f32, 1>::new();
/// lights.push(DirectionalLight::new([1.0, 0.0, 0.0], [1.0; 3]).unwrap()).unwrap();
/// let cloth = Wrapped { color: Rgb::new(0.6, 0.6, 0.6), wrap: 0.5, inverse: 1.0 / 1.5 };
/// let up = Vec3::new(0.0, 1.0, 0.0);
/// let c = shade_with_brdf(lights.lights(), &cloth, &SurfacePoint::new(Vec3::ZERO, up, up));
/// assert!((c.g - 0.2).abs() < 1e-6); // lit from the side: (0 + 0.5)/1.5 · 0.6
/// ```
#[must_use]
pub fn shade_with_brdf<'a, S, L>(
    lights: impl IntoIterator<Item = &'a L>,
    brdf: &impl Brdf<S>,
    point: &SurfacePoint<S>,
) -> Rgb<S>
where
    S: Scalar,
    L: LightModel<S> + 'a,
{
    let mut sum = Rgb::BLACK;
    for light in lights {
        let lit = light.illuminate(point.position);
        sum = sum + lit.intensity * brdf.reflectance(lit.direction, point.normal, point.view);
    }
    sum.sanitize()
}
