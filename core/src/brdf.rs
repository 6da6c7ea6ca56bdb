//! [`Brdf`]: how a surface reflects the light that reaches it.

use crate::{Rgb, Scalar, Vec3};

/// The largest specular exponent `gamma` a [`Phong`](crate::Phong) or
/// [`Blinn`](crate::Blinn) BRDF accepts.
pub const MAX_EXPONENT: u16 = 1024;

/// A BRDF `fr(x, lx, wr)`, with the cosine term included (CONVENTIONS.md).
///
/// `lx` is the unit direction toward the light, `n` the unit surface normal and `wr` the unit
/// direction toward the viewer. Implemented by [`Lambert`](crate::Lambert),
/// [`Phong`](crate::Phong), [`Blinn`](crate::Blinn) and [`Material`](crate::Material); it is
/// the point of extension for BRDFs of your own.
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
pub trait Brdf<S: Scalar> {
    /// `fr(x, lx, wr)` for light arriving from `lx` at a surface with normal `n`, seen from `wr`.
    fn reflectance(&self, lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> Rgb<S>;
}

/// Checks a specular exponent.
pub(crate) fn exponent(gamma: u16) -> Result<u16, crate::Error> {
    if gamma == 0 || gamma > MAX_EXPONENT {
        return Err(crate::error::err(
            crate::Parameter::Exponent,
            crate::Reason::ExponentOutOfRange,
        ));
    }
    Ok(gamma)
}
