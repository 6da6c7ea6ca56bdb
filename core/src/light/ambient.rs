//! [`Ambient`]: the ambient term of the rendering equation, constant or over a hemisphere.

use crate::light::HemisphereAmbient;
use crate::number::{ColorProduct, Rgb, Scalar, Vec3};

/// The ambient light `La` a surface receives: one colour everywhere, as CONVENTIONS.md's
/// `La * ma`, or a [`HemisphereAmbient`] that depends on the normal.
///
/// An [`Rgb`] converts into `Ambient::Constant`, so [`shade_with`](crate::shade_with) takes
/// either.
///
/// ```
/// use lightcore::{Ambient, Rgb, Vec3};
/// let a: Ambient<f32> = Rgb::new(0.1, 0.1, 0.1).into();
/// assert_eq!(a.at(Vec3::new(0.0, -1.0, 0.0)), Rgb::new(0.1, 0.1, 0.1));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Ambient<S> {
    /// `La`, the same from every direction.
    Constant(Rgb<S>),
    /// Sky and ground colours blended by the normal.
    Hemisphere(HemisphereAmbient<S>),
}

impl<S: Scalar> Ambient<S> {
    /// The ambient light at a surface with normal `n`.
    ///
    /// ```
    /// use lightcore::{Ambient, HemisphereAmbient, Rgb, Vec3};
    /// let h = HemisphereAmbient::<f32>::new([1.0; 3], [0.0; 3], [0.0, 1.0, 0.0]).unwrap();
    /// assert_eq!(Ambient::Hemisphere(h).at(Vec3::new(0.0, 1.0, 0.0)), Rgb::new(1.0, 1.0, 1.0));
    /// ```
    pub fn at(&self, n: Vec3<S>) -> Rgb<S> {
        match self {
            Ambient::Constant(la) => *la,
            Ambient::Hemisphere(h) => h.at(n),
        }
    }

    /// `Le + La(n) * ma`: what the shader adds before any light, prepared once per material.
    pub(crate) fn times_plus(&self, ma: Rgb<S>, le: Rgb<S>) -> AmbientTerm<S> {
        match self {
            // No products for no ambient light (the default) where they are dear: `Le + 0 · ma`
            // is `Le` exactly, and `LightSet::shade` makes this term at every point.
            Ambient::Constant(la) if S::DEAR_PRODUCTS && *la == Rgb::BLACK => {
                AmbientTerm::Constant(le)
            }
            Ambient::Constant(la) => AmbientTerm::Constant(le + *la * ma),
            Ambient::Hemisphere(h) => AmbientTerm::Hemisphere {
                up: h.up(),
                emission: le,
                sky: ColorProduct::new(h.sky(), ma),
                ground: ColorProduct::new(h.ground(), ma),
            },
        }
    }
}

/// `Le + La(n) * ma` for one material ([`Ambient::times_plus`]): the first term of every
/// shading path's sum.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub(crate) enum AmbientTerm<S: Scalar> {
    /// `Le + La * ma` (it saturates where `La * ma` does, as the true value is then beyond
    /// the range too).
    Constant(Rgb<S>),
    /// `Le + (sky * ma) · k + (ground * ma) · (1 − k)`, `k` the sky's share at the normal
    /// ([`HemisphereAmbient::sky_share`]): the two products saturate only there, after the
    /// blend. Saturated before it, a sky of 2047 over `ma = 2` gave 1024 in fixed point at a
    /// normal across `up`, not 2047.
    Hemisphere {
        /// `up`.
        up: Vec3<S>,
        /// `Le`.
        emission: Rgb<S>,
        /// `sky * ma`.
        sky: ColorProduct<S>,
        /// `ground * ma`.
        ground: ColorProduct<S>,
    },
}

impl<S: Scalar> AmbientTerm<S> {
    /// The term at a surface with normal `n`.
    #[inline(always)]
    pub(crate) fn at(&self, n: Vec3<S>) -> Rgb<S> {
        match self {
            AmbientTerm::Constant(c) => *c,
            AmbientTerm::Hemisphere {
                up,
                emission,
                sky,
                ground,
            } => {
                let k = HemisphereAmbient::sky_share(n, *up);
                let none = S::Pow2::default();
                *emission + (ground.times(S::ONE - k, none) + sky.times(k, none))
            }
        }
    }
}

impl<S: Scalar> Default for Ambient<S> {
    /// No ambient light.
    fn default() -> Self {
        Ambient::Constant(Rgb::BLACK)
    }
}

impl<S> From<Rgb<S>> for Ambient<S> {
    fn from(la: Rgb<S>) -> Self {
        Ambient::Constant(la)
    }
}

impl Ambient<crate::number::Fx> {
    /// The constant ambient light `La` ([`LightSet::set_ambient`](crate::LightSet::set_ambient))
    /// as a `const fn`, in fixed point, from `f32` values (compile time in a `const` or
    /// `static`; the same checks and bits).
    pub const fn constant_const(la: [f32; 3]) -> Result<Self, crate::error::Error> {
        match crate::number::input::fx_color(la, crate::error::Parameter::AmbientLight) {
            Ok(c) => Ok(Ambient::Constant(c)),
            Err(e) => Err(e),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Ambient, AmbientTerm};
    use crate::number::{Fx, Rgb, Scalar};

    /// The skipped products by 0 give what they would: `Le + 0 · ma` is `Le`, to the bit.
    fn no_ambient_light_is_the_emission<S: Scalar>() {
        let values = [0.0, 1e-6, 0.3, 1.0, 1500.0, 2047.0];
        for &le in &values {
            for &ma in &values {
                let (le, ma) = (Rgb::<S>::from_f32([le; 3]), Rgb::<S>::from_f32([ma; 3]));
                let made = le + Rgb::BLACK * ma;
                assert_eq!(
                    Ambient::Constant(Rgb::BLACK).times_plus(ma, le),
                    AmbientTerm::Constant(made)
                );
            }
        }
    }

    #[test]
    fn no_ambient_light_is_the_emission_in_both_backends() {
        no_ambient_light_is_the_emission::<f32>();
        no_ambient_light_is_the_emission::<Fx>();
    }
}
