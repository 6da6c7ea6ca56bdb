//! The Lambert diffuse BRDF.

use crate::brdf::Brdf;
use crate::error::{Error, Parameter};
use crate::number::Fx;
use crate::number::input::ColorInput;
use crate::number::input::color;
use crate::number::input::{attempt, fx_color};
use crate::number::{Rgb, Scalar, Vec3};

/// Lambert diffuse reflection: `fr = md · clamp(lx . n)`.
///
/// Matte surfaces: the light reflected is the same in every direction and falls with the
/// cosine between the light and the normal. With a zero normal the result is black.
///
/// ```
/// use lightcore::{Brdf, Lambert, Vec3};
/// let m = Lambert::<f32>::new([1.0, 0.5, 0.0]).unwrap();
/// let n = Vec3::new(0.0, 1.0, 0.0);
/// let lx = Vec3::new(0.6, 0.8, 0.0);
/// assert!((m.reflectance(lx, n, n).g - 0.4).abs() < 1e-6); // 0.5 · 0.8
/// assert_eq!(m.reflectance(-lx, n, n).g, 0.0); // light from below
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Lambert<S> {
    color: Rgb<S>,
}

impl<S: Scalar> Lambert<S> {
    /// A Lambert BRDF with diffuse colour `md`.
    ///
    /// Refused: a component not finite, negative or above [`Scalar::MAX_VALUE`].
    ///
    /// ```
    /// assert!(lightcore::Lambert::<f32>::new([f32::NAN, 0.0, 0.0]).is_err());
    /// ```
    pub fn new(md: impl ColorInput<S>) -> Result<Self, Error> {
        Ok(Lambert {
            color: color(md, Parameter::DiffuseColor)?,
        })
    }

    /// `md`.
    ///
    /// ```
    /// assert_eq!(lightcore::Lambert::<f32>::new([0.5; 3]).unwrap().color().r, 0.5);
    /// ```
    pub fn color(&self) -> Rgb<S> {
        self.color
    }

    /// The scalar part `clamp(lx . n)`.
    ///
    /// ```
    /// use lightcore::{Lambert, Vec3};
    /// let up = Vec3::new(0.0f32, 1.0, 0.0);
    /// assert_eq!(Lambert::<f32>::cosine(up, up), 1.0);
    /// ```
    pub fn cosine(lx: Vec3<S>, n: Vec3<S>) -> S {
        lx.dot_near_unit(n).clamp01()
    }
}

impl<S: Scalar> Brdf<S> for Lambert<S> {
    /// `md · clamp(lx . n)`.
    fn reflectance(&self, lx: Vec3<S>, n: Vec3<S>, _wr: Vec3<S>) -> Rgb<S> {
        self.color.scale(Self::cosine(lx, n))
    }
}

impl Lambert<Fx> {
    /// [`Lambert::new`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`Lambert::new`].
    pub const fn new_const(md: [f32; 3]) -> Result<Self, Error> {
        Ok(Lambert {
            color: attempt!(fx_color(md, Parameter::DiffuseColor)),
        })
    }
}
