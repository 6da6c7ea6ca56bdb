//! [`Rgb`], the linear colour every light and material carries.

use crate::number::scalar::Scalar;
use core::ops::{Add, Mul};

/// A linear RGB colour: light intensities, material colours and shaded results.
///
/// Components are non-negative and may exceed 1 (HDR); they are clamped only when encoded for
/// output ([`Rgb::to_rgb8`], [`Rgb::to_rgb565`]). `a * b` is the component-wise product of
/// CONVENTIONS.md.
///
/// ```
/// use lightcore::Rgb;
/// let light = Rgb::new(2.0f32, 1.0, 0.5);
/// let diffuse = Rgb::new(0.5f32, 0.5, 0.5);
/// assert_eq!(light * diffuse, Rgb::new(1.0, 0.5, 0.25));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Rgb<S> {
    /// Red.
    pub r: S,
    /// Green.
    pub g: S,
    /// Blue.
    pub b: S,
}

impl<S: Scalar> Rgb<S> {
    /// Black, `(0, 0, 0)`.
    pub const BLACK: Self = Rgb {
        r: S::ZERO,
        g: S::ZERO,
        b: S::ZERO,
    };

    /// `(r, g, b)`.
    ///
    /// ```
    /// assert_eq!(lightcore::Rgb::new(1.0f32, 0.5, 0.0).g, 0.5);
    /// ```
    pub const fn new(r: S, g: S, b: S) -> Self {
        Rgb { r, g, b }
    }

    /// Converts each component with [`Scalar::from_f32`].
    ///
    /// ```
    /// use lightcore::{Fx, Rgb};
    /// let c: Rgb<Fx> = Rgb::from_f32([1.0, 0.5, 0.25]);
    /// assert_eq!(c.to_f32(), [1.0, 0.5, 0.25]);
    /// ```
    #[must_use]
    pub fn from_f32(c: [f32; 3]) -> Self {
        Rgb::new(S::from_f32(c[0]), S::from_f32(c[1]), S::from_f32(c[2]))
    }

    /// The components as `f32`.
    ///
    /// ```
    /// assert_eq!(lightcore::Rgb::new(1.0f32, 2.0, 3.0).to_f32(), [1.0, 2.0, 3.0]);
    /// ```
    pub fn to_f32(self) -> [f32; 3] {
        [self.r.to_f32(), self.g.to_f32(), self.b.to_f32()]
    }

    /// `c * k`: each component times the scalar `k`.
    ///
    /// ```
    /// use lightcore::Rgb;
    /// assert_eq!(Rgb::new(1.0f32, 2.0, 3.0).scale(0.5), Rgb::new(0.5, 1.0, 1.5));
    /// ```
    #[must_use]
    pub fn scale(self, k: S) -> Self {
        Rgb::new(self.r * k, self.g * k, self.b * k)
    }

    /// [`Scalar::sanitize`] on each component: finite and non-negative.
    ///
    /// ```
    /// use lightcore::Rgb;
    /// let c = Rgb::new(f32::NAN, f32::INFINITY, -1.0).sanitize();
    /// assert_eq!(c, Rgb::new(0.0, f32::MAX, 0.0));
    /// ```
    #[must_use]
    pub fn sanitize(self) -> Self {
        Rgb::new(self.r.sanitize(), self.g.sanitize(), self.b.sanitize())
    }

    /// `self · 2^s` per component, saturated once: a light's colour times a factor whose
    /// power of two lies beyond fixed point's range ([`ColorProduct`] has one per component).
    #[inline(always)]
    pub(crate) fn times_pow2(self, s: S::Pow2) -> Self {
        Rgb::new(
            self.r.times_pow2(s),
            self.g.times_pow2(s),
            self.b.times_pow2(s),
        )
    }
}

impl<S: Scalar> Add for Rgb<S> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        Rgb::new(self.r + o.r, self.g + o.g, self.b + o.b)
    }
}

impl<S: Scalar> Mul for Rgb<S> {
    type Output = Self;
    /// The component-wise product `a * b`.
    fn mul(self, o: Self) -> Self {
        Rgb::new(self.r * o.r, self.g * o.g, self.b * o.b)
    }
}

impl<S: Scalar> From<[f32; 3]> for Rgb<S> {
    fn from(c: [f32; 3]) -> Self {
        Rgb::from_f32(c)
    }
}

/// A colour product `a * b` held as `v · 2^s` per component
/// ([`mul_split`](crate::number::scalar::sealed::Sealed::mul_split)): in fixed point `l * md` reaches
/// 2047², so it keeps its value until the last product of the shading, which alone saturates.
/// In f32 it is the product itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorProduct<S: Scalar> {
    value: Rgb<S>,
    pow2: [S::Pow2; 3],
}

impl<S: Scalar> ColorProduct<S> {
    /// `a * b`.
    #[inline(always)]
    pub(crate) fn new(a: Rgb<S>, b: Rgb<S>) -> Self {
        let (r, pr) = a.r.mul_split(b.r);
        let (g, pg) = a.g.mul_split(b.g);
        let (bl, pb) = a.b.mul_split(b.b);
        ColorProduct {
            value: Rgb::new(r, g, bl),
            pow2: [pr, pg, pb],
        }
    }

    /// `(a * b) · k · 2^s`, saturated only here: the same bits as `(a * b).scale(k)` where
    /// nothing exceeds the range.
    #[inline(always)]
    pub(crate) fn times(self, k: S, s: S::Pow2) -> Rgb<S> {
        let [pr, pg, pb] = self.pow2;
        Rgb::new(
            (self.value.r * k).times_pow2(S::pow2_product(pr, s)),
            (self.value.g * k).times_pow2(S::pow2_product(pg, s)),
            (self.value.b * k).times_pow2(S::pow2_product(pb, s)),
        )
    }
}
