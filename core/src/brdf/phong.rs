//! The Phong specular BRDF.

use crate::brdf::exponent;
use crate::brdf::Brdf;
use crate::error::{Error, Parameter};
use crate::number::input::color;
use crate::number::input::ColorInput;
use crate::number::input::{attempt, fx_color};
use crate::number::Fx;
use crate::number::{powi, Rgb, Scalar, Vec3};

/// Phong specular reflection: `fr = ms · clamp(wr . r)^gamma` with `r = 2 (lx . n) n − lx`.
///
/// `r` is the mirror reflection of the light direction about the normal; the highlight is
/// brightest when the viewer looks along it, and `gamma` sets how tight it is. As in the
/// course, there is no `lx . n` factor: pair it with [`Lambert`](crate::Lambert) in a
/// [`Material`](crate::Material). With a zero normal, `r = −lx`.
///
/// Accuracy of the power: see [`powi`].
///
/// ```
/// use lightcore::{Brdf, Phong, Vec3};
/// let shiny = Phong::<f32>::new([1.0; 3], 8).unwrap();
/// let n = Vec3::new(0.0, 1.0, 0.0);
/// let lx = Vec3::new(0.6, 0.8, 0.0);
/// let mirror = Vec3::new(-0.6, 0.8, 0.0);
/// assert!((shiny.reflectance(lx, n, mirror).r - 1.0).abs() < 1e-5);
/// assert!(shiny.reflectance(lx, n, n).r < 0.2); // 0.8^8
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Phong<S> {
    color: Rgb<S>,
    exponent: u16,
    /// `1/Ω_lobe`, for the area lights' normalisation.
    inverse_lobe: S,
}

impl<S: Scalar> Phong<S> {
    /// A Phong BRDF with specular colour `ms` and exponent `gamma`.
    ///
    /// Refused: a colour component not finite, negative or too large; `gamma` outside
    /// 1..=[`MAX_EXPONENT`](crate::MAX_EXPONENT).
    ///
    /// ```
    /// use lightcore::{Parameter, Phong};
    /// assert_eq!(Phong::<f32>::new([1.0; 3], 0).unwrap_err().parameter, Parameter::Exponent);
    /// ```
    pub fn new(ms: impl ColorInput<S>, gamma: u16) -> Result<Self, Error> {
        let gamma = exponent(gamma)?;
        Ok(Phong {
            color: color(ms, Parameter::SpecularColor)?,
            exponent: gamma,
            inverse_lobe: S::ratio_over_pi(gamma as u32 + 1, 1),
        })
    }

    /// `ms`.
    ///
    /// ```
    /// assert_eq!(lightcore::Phong::<f32>::new([0.5; 3], 4).unwrap().color().r, 0.5);
    /// ```
    pub fn color(&self) -> Rgb<S> {
        self.color
    }

    /// `gamma`.
    ///
    /// ```
    /// assert_eq!(lightcore::Phong::<f32>::new([0.5; 3], 4).unwrap().exponent(), 4);
    /// ```
    pub fn exponent(&self) -> u16 {
        self.exponent
    }

    /// `1/Ω_lobe = (gamma + 1) / (2π)`, the inverse of the lobe's solid angle:
    /// `∫ clamp(wr . r)^gamma dω = 2π/(gamma + 1)` over the directions `lx` (the lobe about the mirror direction). The area lights divide their
    /// highlight by `1 + Ω/Ω_lobe` for a light of solid angle `Ω`.
    ///
    /// ```
    /// let s = lightcore::Phong::<f32>::new([1.0; 3], 30).unwrap();
    /// assert!((s.inverse_lobe_solid_angle() - (30.0 + 1.0) / (2.0 * core::f32::consts::PI)).abs() < 1e-6);
    /// ```
    pub fn inverse_lobe_solid_angle(&self) -> S {
        self.inverse_lobe
    }

    /// The reflection of `lx` about `n`: `r = 2 (lx . n) n − lx`.
    ///
    /// ```
    /// use lightcore::{Phong, Vec3};
    /// let r = Phong::<f32>::reflect(Vec3::new(0.6, 0.8, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// assert!((r.x + 0.6).abs() < 1e-6 && (r.y - 0.8).abs() < 1e-6);
    /// ```
    pub fn reflect(lx: Vec3<S>, n: Vec3<S>) -> Vec3<S> {
        let c = lx.dot(n);
        n.scale(c + c) - lx
    }

    /// The scalar part `clamp(wr . r)^gamma`, so that `fr = ms · factor`.
    ///
    /// ```
    /// use lightcore::{Phong, Vec3};
    /// let p = Phong::<f32>::new([1.0; 3], 2).unwrap();
    /// let up = Vec3::new(0.0, 1.0, 0.0);
    /// assert_eq!(p.factor(up, up, up), 1.0);
    /// ```
    pub fn factor(&self, lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> S {
        powi(Self::cosine(lx, n, wr), self.exponent)
    }

    /// `clamp(wr . r)`, the cosine the exponent is applied to.
    ///
    /// ```
    /// use lightcore::{Phong, Vec3};
    /// let up = Vec3::new(0.0f32, 1.0, 0.0);
    /// assert_eq!(Phong::cosine(up, up, up), 1.0);
    /// ```
    #[inline(always)]
    pub fn cosine(lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> S {
        wr.dot(Self::reflect(lx, n)).clamp01()
    }
}

impl Phong<Fx> {
    /// [`Phong::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`Phong::new`].
    pub const fn new_const(ms: [f32; 3], gamma: u16) -> Result<Self, Error> {
        let gamma = attempt!(exponent(gamma));
        Ok(Phong {
            color: attempt!(fx_color(ms, Parameter::SpecularColor)),
            exponent: gamma,
            inverse_lobe: Fx::ratio_over_pi(gamma as u32 + 1, 1),
        })
    }
}

impl<S: Scalar> Brdf<S> for Phong<S> {
    /// `ms · clamp(wr . r)^gamma`.
    fn reflectance(&self, lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> Rgb<S> {
        self.color.scale(self.factor(lx, n, wr))
    }
}
