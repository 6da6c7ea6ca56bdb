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

/// What Phong and Blinn share, declared once: `specular_lobe!(Model, n, k, "formula", "lobe")`
/// writes the constructors (`new`, `new_const`), the accessors, `factor = clamp(c)^gamma` of
/// the model's own `cosine`, and [`Brdf`] for a struct of fields `color`, `exponent` and
/// `inverse_lobe`, whose lobe's inverse solid angle is `(gamma + n) / (2^k π)`.
macro_rules! specular_lobe {
    ($model:ident, $n:literal, $k:literal, $cosine:literal, $lobe:literal) => {
        impl<S: crate::number::Scalar> $model<S> {
            #[doc = concat!("A ", stringify!($model), " BRDF with specular colour `ms` and exponent `gamma`.")]
            ///
            /// Refused: a colour component not finite, negative or too large; `gamma` outside
            /// 1..=[`MAX_EXPONENT`](crate::MAX_EXPONENT).
            ///
            /// ```
            /// use lightcore::{Parameter, Reason};
            #[doc = concat!("let e = lightcore::", stringify!($model), "::<f32>::new([1.0; 3], 2000).unwrap_err();")]
            /// assert_eq!((e.parameter, e.reason), (Parameter::Exponent, Reason::ExponentOutOfRange));
            /// ```
            pub fn new(
                ms: impl crate::number::ColorInput<S>,
                gamma: u16,
            ) -> Result<Self, crate::error::Error> {
                let gamma = crate::brdf::exponent(gamma)?;
                Ok($model {
                    color: crate::number::input::color(ms, crate::error::Parameter::SpecularColor)?,
                    exponent: gamma,
                    inverse_lobe: S::ratio_over_pi(gamma as u32 + $n, $k),
                })
            }

            /// `ms`.
            ///
            /// ```
            #[doc = concat!("assert_eq!(lightcore::", stringify!($model), "::<f32>::new([0.5; 3], 4).unwrap().color().r, 0.5);")]
            /// ```
            #[must_use]
            pub fn color(&self) -> crate::number::Rgb<S> {
                self.color
            }

            /// `gamma`.
            ///
            /// ```
            #[doc = concat!("assert_eq!(lightcore::", stringify!($model), "::<f32>::new([0.5; 3], 4).unwrap().exponent(), 4);")]
            /// ```
            #[must_use]
            pub fn exponent(&self) -> u16 {
                self.exponent
            }

            #[doc = concat!("`1/Ω_lobe = (gamma + ", $n, ") / (2^", $k, " π)`, the inverse of the lobe's solid angle: ", $lobe, ". The area lights divide their highlight by `1 + Ω/Ω_lobe` for a light of solid angle `Ω`.")]
            ///
            /// ```
            #[doc = concat!("let s = lightcore::", stringify!($model), "::<f32>::new([1.0; 3], 30).unwrap();")]
            #[doc = concat!("let lobe = (30.0 + ", $n, ".0) / (2f32.powi(", $k, ") * core::f32::consts::PI);")]
            /// assert!((s.inverse_lobe_solid_angle() - lobe).abs() < 1e-6);
            /// ```
            #[must_use]
            pub fn inverse_lobe_solid_angle(&self) -> S {
                self.inverse_lobe
            }

            #[doc = concat!("The scalar part `", $cosine, "^gamma`, so that `fr = ms · factor`.")]
            ///
            /// ```
            /// use lightcore::Vec3;
            #[doc = concat!("let s = lightcore::", stringify!($model), "::<f32>::new([1.0; 3], 2).unwrap();")]
            /// let up = Vec3::new(0.0, 1.0, 0.0);
            /// assert_eq!(s.factor(up, up, up), 1.0);
            /// ```
            #[must_use]
            pub fn factor(
                &self,
                lx: crate::number::Vec3<S>,
                n: crate::number::Vec3<S>,
                wr: crate::number::Vec3<S>,
            ) -> S {
                crate::number::powi(Self::cosine(lx, n, wr), self.exponent)
            }
        }

        impl $model<crate::number::Fx> {
            #[doc = concat!("[`", stringify!($model), "::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or `static` it runs at compile time, so no float is linked for it, and [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The same checks and the same bits as [`", stringify!($model), "::new`].")]
            pub const fn new_const(ms: [f32; 3], gamma: u16) -> Result<Self, crate::error::Error> {
                use crate::number::input::{attempt, fx_color};
                let gamma = attempt!(crate::brdf::exponent(gamma));
                Ok($model {
                    color: attempt!(fx_color(ms, crate::error::Parameter::SpecularColor)),
                    exponent: gamma,
                    inverse_lobe: crate::number::Fx::ratio_over_pi(gamma as u32 + $n, $k),
                })
            }
        }

        impl<S: crate::number::Scalar> crate::brdf::Brdf<S> for $model<S> {
            #[doc = concat!("`ms · ", $cosine, "^gamma`.")]
            fn reflectance(
                &self,
                lx: crate::number::Vec3<S>,
                n: crate::number::Vec3<S>,
                wr: crate::number::Vec3<S>,
            ) -> crate::number::Rgb<S> {
                self.color.scale(self.factor(lx, n, wr))
            }
        }
    };
}
use specular_lobe;

use crate::number::{Rgb, Scalar, Vec3};

/// The largest specular exponent `gamma` a [`Phong`] or
/// [`Blinn`] BRDF accepts.
pub const MAX_EXPONENT: u16 = 1024;

/// A BRDF `fr(x, lx, wr)`, with the cosine term included (CONVENTIONS.md).
///
/// `lx` is the unit direction toward the light, `n` the unit surface normal and `wr` the unit
/// direction toward the viewer. Implemented by [`Lambert`],
/// [`Phong`], [`Blinn`] and [`Material`].
///
/// The shading paths ([`LightSet::shade`](crate::LightSet::shade), [`Shader`](crate::Shader),
/// [`shade_with`](crate::shade_with)) take a [`Material`], whose colour
/// products they compute in advance; a BRDF of your own is shaded over any lights by
/// [`shade_with_brdf`](crate::shade_with_brdf), which has an example of one.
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
pub(crate) const fn exponent(gamma: u16) -> Result<u16, crate::error::Error> {
    if gamma == 0 || gamma > MAX_EXPONENT {
        return Err(crate::error::err(
            crate::error::Parameter::Exponent,
            crate::error::Reason::ExponentOutOfRange,
        ));
    }
    Ok(gamma)
}
