//! [`Brdf`]: how a surface reflects the light that reaches it.

pub(crate) mod blinn;
pub(crate) mod lambert;
pub(crate) mod material;
pub(crate) mod phong;
pub(crate) mod surface_point;

pub use blinn::Blinn;
pub use lambert::Lambert;
pub use material::{Material, Specular};
pub use phong::Phong;
pub use surface_point::SurfacePoint;

use crate::number::{Rgb, Scalar, Vec3};

/// The largest specular exponent `gamma` a [`Phong`](crate::Phong) or
/// [`Blinn`](crate::Blinn) BRDF accepts.
pub const MAX_EXPONENT: u16 = 1024;

/// A BRDF `fr(x, lx, wr)`, with the cosine term included (CONVENTIONS.md).
///
/// `lx` is the unit direction toward the light, `n` the unit surface normal and `wr` the unit
/// direction toward the viewer. Implemented by [`Lambert`](crate::Lambert),
/// [`Phong`](crate::Phong), [`Blinn`](crate::Blinn) and [`Material`](crate::Material).
///
/// The shading paths ([`LightSet::shade`](crate::LightSet::shade), [`Shader`](crate::Shader),
/// [`shade_with`](crate::shade_with)) take a [`Material`](crate::Material), whose colour
/// products they compute in advance; a BRDF of your own is shaded with the lights'
/// [`illuminate`](crate::LightModel::illuminate), the sum written out (second example).
///
/// Every implementation here accepts any input and returns a finite, non-negative colour,
/// also for zero or non-unit vectors (each formula's docs say what it gives then).
///
/// ```
/// use lightcore::{Brdf, Lambert, Vec3};
/// let chalk = Lambert::<f32>::new([0.8, 0.8, 0.8]).unwrap();
/// let up = Vec3::new(0.0, 1.0, 0.0);
/// assert_eq!(chalk.reflectance(up, up, up).r, 0.8);
/// ```
///
/// A BRDF of your own: Lambert wrapped around the terminator (`(cos + w)/(1 + w)`, a soft
/// look for cloth), shaded over a light set:
///
/// ```
/// use lightcore::{Brdf, DirectionalLight, LightModel, LightSet, Rgb, Scalar, Vec3};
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
/// let (x, n, wr) = (Vec3::ZERO, Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
/// let mut c = Rgb::BLACK;
/// for light in lights.lights() {
///     let lit = light.illuminate(x);
///     c = c + lit.intensity * cloth.reflectance(lit.direction, n, wr);
/// }
/// assert!((c.g - 0.2).abs() < 1e-6); // lit from the side: (0 + 0.5)/1.5 · 0.6
/// ```
pub trait Brdf<S: Scalar> {
    /// `fr(x, lx, wr)` for light arriving from `lx` at a surface with normal `n`, seen from `wr`.
    fn reflectance(&self, lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> Rgb<S>;
}

/// Checks a specular exponent.
pub(crate) const fn exponent(gamma: u16) -> Result<u16, crate::error::Error> {
    if gamma == 0 || gamma > MAX_EXPONENT {
        return Err(crate::error::err(
            crate::error::Parameter::Exponent,
            crate::error::Reason::ExponentOutOfRange,
        ));
    }
    Ok(gamma)
}
