//! [`Ambient`]: the ambient term of the rendering equation, constant or over a hemisphere.

use crate::light::HemisphereAmbient;
use crate::number::{Rgb, Scalar, Vec3};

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

    /// `Le + La(n) * ma` as an `Ambient`: what the shader adds before any light, computed
    /// once per material (the hemisphere's two colours each get `* ma + Le`).
    pub(crate) fn times_plus(&self, ma: Rgb<S>, le: Rgb<S>) -> Self {
        match self {
            Ambient::Constant(la) => Ambient::Constant(le + *la * ma),
            Ambient::Hemisphere(h) => {
                Ambient::Hemisphere(h.with_colors(le + h.sky() * ma, le + h.ground() * ma))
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
