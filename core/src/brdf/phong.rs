//! The Phong specular BRDF.

use crate::number::{Rgb, Scalar, Vec3};

/// Phong specular reflection: `fr = ms · clamp(wr . r)^gamma` with `r = 2 (lx . n) n − lx`.
///
/// `r` is the mirror reflection of the light direction about the normal; the highlight is
/// brightest when the viewer looks along it, and `gamma` sets how tight it is. As in the
/// course, there is no `lx . n` factor: pair it with [`Lambert`](crate::Lambert) in a
/// [`Material`](crate::Material). With a zero normal, `r = −lx`.
///
/// Accuracy of the power: see [`powi`](crate::powi).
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

    /// `clamp(wr . r)`, the cosine the exponent is applied to.
    ///
    /// ```
    /// use lightcore::{Phong, Vec3};
    /// let up = Vec3::new(0.0f32, 1.0, 0.0);
    /// assert_eq!(Phong::cosine(up, up, up), 1.0);
    /// ```
    #[inline(always)]
    pub fn cosine(lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> S {
        wr.dot_near_unit(Self::reflect(lx, n)).clamp01()
    }
}

crate::brdf::specular_lobe!(
    Phong,
    1,
    1,
    "clamp(wr . r)",
    "`∫ clamp(wr . r)^gamma dω = 2π/(gamma + 1)` over the directions `lx` (the lobe about the mirror direction)"
);
