//! The Blinn specular BRDF.

use crate::number::{Rgb, Scalar, Vec3};

/// Blinn specular reflection: `fr = ms · clamp(n . h)^gamma` with
/// `h = (lx + wr) / |lx + wr|`, the half vector.
///
/// Cheaper than Phong's reflection for a fixed viewer and closer to measured highlights.
/// Costs one inverse square root (for `h`). When `|lx + wr|` is below the backend's
/// [`Scalar::MIN_DISTANCE`] (light exactly opposite the viewer), `h` is undefined and the
/// term is 0. As in the course there is no `lx . n` factor.
///
/// Accuracy of the power: see [`powi`](crate::powi).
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
    /// The half vector `h = (lx + wr) / |lx + wr|`, or zero when it is undefined.
    ///
    /// ```
    /// use lightcore::{Blinn, Vec3};
    /// let h = Blinn::<f32>::half_vector(Vec3::new(1.0, 0.0, 0.0), Vec3::new(0.0, 1.0, 0.0));
    /// assert!((h.x - 0.5f32.sqrt()).abs() < 1e-6);
    /// ```
    pub fn half_vector(lx: Vec3<S>, wr: Vec3<S>) -> Vec3<S> {
        // The inlined form: a call to `normalize_or_zero` passes `h` through memory.
        (lx + wr).normalize_or_zero_with_inv_length().0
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
        n.dot_near_unit(Self::half_vector(lx, wr)).clamp01()
    }
}

crate::brdf::specular_lobe!(
    Blinn,
    2,
    3,
    "clamp(n . h)",
    "`∫ clamp(n . h)^gamma dω ≈ 8π/(gamma + 2)` over the directions `lx` (seen from the normal; the half vector moves at half the angle of `lx`, so the lobe is four times as wide in solid angle as Phong's; seen from `wr` it is `n . wr` times that, which the area lights take into account)"
);
