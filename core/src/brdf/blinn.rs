//! The Blinn specular BRDF.

use crate::brdf::exponent;
use crate::brdf::Brdf;
use crate::error::{Error, Parameter};
use crate::number::input::color;
use crate::number::input::ColorInput;
use crate::number::input::{attempt, fx_color};
use crate::number::Fx;
use crate::number::{powi, Rgb, Scalar, Vec3};

/// Blinn specular reflection: `fr = ms · clamp(n . h)^gamma` with
/// `h = (lx + wr) / |lx + wr|`, the half vector.
///
/// Cheaper than Phong's reflection for a fixed viewer and closer to measured highlights.
/// Costs one inverse square root (for `h`). When `|lx + wr|` is below the backend's
/// [`Scalar::MIN_DISTANCE`] (light exactly opposite the viewer), `h` is undefined and the
/// term is 0. As in the course there is no `lx . n` factor.
///
/// Accuracy of the power: see [`powi`].
///
/// ```
/// use lightcore::{Blinn, Brdf, Vec3};
/// let b = Blinn::<f32>::new([1.0; 3], 32).unwrap();
/// let n = Vec3::new(0.0, 1.0, 0.0);
/// let lx = Vec3::new(0.6, 0.8, 0.0);
/// let wr = Vec3::new(-0.6, 0.8, 0.0); // h = n
/// assert!((b.reflectance(lx, n, wr).g - 1.0).abs() < 1e-5);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Blinn<S> {
    color: Rgb<S>,
    exponent: u16,
    /// `1/Ω_lobe`, for the area lights' normalisation.
    inverse_lobe: S,
}

impl<S: Scalar> Blinn<S> {
    /// A Blinn BRDF with specular colour `ms` and exponent `gamma`.
    ///
    /// Refused: a colour component not finite, negative or too large; `gamma` outside
    /// 1..=[`MAX_EXPONENT`](crate::MAX_EXPONENT).
    ///
    /// ```
    /// use lightcore::{Blinn, Reason};
    /// assert_eq!(Blinn::<f32>::new([1.0; 3], 2000).unwrap_err().reason, Reason::ExponentOutOfRange);
    /// ```
    pub fn new(ms: impl ColorInput<S>, gamma: u16) -> Result<Self, Error> {
        let gamma = exponent(gamma)?;
        Ok(Blinn {
            color: color(ms, Parameter::SpecularColor)?,
            exponent: gamma,
            inverse_lobe: S::ratio_over_pi(gamma as u32 + 2, 3),
        })
    }

    /// `ms`.
    ///
    /// ```
    /// assert_eq!(lightcore::Blinn::<f32>::new([0.5; 3], 4).unwrap().color().r, 0.5);
    /// ```
    pub fn color(&self) -> Rgb<S> {
        self.color
    }

    /// `gamma`.
    ///
    /// ```
    /// assert_eq!(lightcore::Blinn::<f32>::new([0.5; 3], 4).unwrap().exponent(), 4);
    /// ```
    pub fn exponent(&self) -> u16 {
        self.exponent
    }

    /// `1/Ω_lobe = (gamma + 2) / (8π)`, the inverse of the lobe's solid angle:
    /// `∫ clamp(n . h)^gamma dω ≈ 8π/(gamma + 2)` over the directions `lx` (seen from the normal; the half vector moves at half the angle of `lx`, so the lobe is four times as wide in solid angle as Phong's; seen from `wr` it is `n . wr` times that, which the area lights take into account). The area lights divide their
    /// highlight by `1 + Ω/Ω_lobe` for a light of solid angle `Ω`.
    ///
    /// ```
    /// let s = lightcore::Blinn::<f32>::new([1.0; 3], 30).unwrap();
    /// assert!((s.inverse_lobe_solid_angle() - (30.0 + 2.0) / (8.0 * core::f32::consts::PI)).abs() < 1e-6);
    /// ```
    pub fn inverse_lobe_solid_angle(&self) -> S {
        self.inverse_lobe
    }

    /// The half vector `h = (lx + wr) / |lx + wr|`, or zero when it is undefined.
    ///
    /// ```
    /// use lightcore::{Blinn, Vec3};
    /// let h = Blinn::<f32>::half_vector(Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// assert!((h.x - 0.5f32.sqrt()).abs() < 1e-6);
    /// ```
    pub fn half_vector(lx: Vec3<S>, wr: Vec3<S>) -> Vec3<S> {
        (lx + wr).normalize_or_zero()
    }

    /// The scalar part `clamp(n . h)^gamma`, so that `fr = ms · factor`.
    ///
    /// ```
    /// use lightcore::{Blinn, Vec3};
    /// let b = Blinn::<f32>::new([1.0; 3], 2).unwrap();
    /// let up = Vec3::new(0.0, 1.0, 0.0);
    /// assert_eq!(b.factor(up, up, up), 1.0);
    /// ```
    pub fn factor(&self, lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> S {
        powi(Self::cosine(lx, n, wr), self.exponent)
    }

    /// `clamp(n . h)`, the cosine the exponent is applied to (0 where `h` is undefined).
    ///
    /// ```
    /// use lightcore::{Blinn, Vec3};
    /// let up = Vec3::new(0.0f32, 1.0, 0.0);
    /// assert_eq!(Blinn::cosine(up, up, up), 1.0);
    /// ```
    #[inline(always)]
    pub fn cosine(lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> S {
        n.dot(Self::half_vector(lx, wr)).clamp01()
    }
}

impl Blinn<Fx> {
    /// [`Blinn::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`Blinn::new`].
    pub const fn new_const(ms: [f32; 3], gamma: u16) -> Result<Self, Error> {
        let gamma = attempt!(exponent(gamma));
        Ok(Blinn {
            color: attempt!(fx_color(ms, Parameter::SpecularColor)),
            exponent: gamma,
            inverse_lobe: Fx::ratio_over_pi(gamma as u32 + 2, 3),
        })
    }
}

impl<S: Scalar> Brdf<S> for Blinn<S> {
    /// `ms · clamp(n . h)^gamma`.
    fn reflectance(&self, lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> Rgb<S> {
        self.color.scale(self.factor(lx, n, wr))
    }
}
