//! [`Material`]: a diffuse and a specular BRDF, emission and an ambient colour.

use crate::brdf::{Blinn, Brdf, Lambert, Phong};
use crate::error::{Error, Parameter};
use crate::number::Fx;
use crate::number::input::ColorInput;
use crate::number::input::color;
use crate::number::input::{attempt, fx_color};
use crate::number::scalar::powi_of_cosine;
use crate::number::{Rgb, Scalar, Vec3};

/// The specular part of a [`Material`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Specular<S> {
    /// No specular reflection.
    None,
    /// [`Phong`] specular.
    Phong(Phong<S>),
    /// [`Blinn`] specular.
    Blinn(Blinn<S>),
}

impl<S: Scalar> Specular<S> {
    /// `ms`, black for [`Specular::None`].
    ///
    /// ```
    /// use lightcore::{Phong, Specular};
    /// assert_eq!(Specular::Phong(Phong::<f32>::new([0.5; 3], 8).unwrap()).color().g, 0.5);
    /// ```
    pub fn color(&self) -> Rgb<S> {
        match self {
            Specular::None => Rgb::BLACK,
            Specular::Phong(p) => p.color(),
            Specular::Blinn(b) => b.color(),
        }
    }

    /// `1/Ω_lobe`, the inverse solid angle of the specular lobe
    /// ([`Phong::inverse_lobe_solid_angle`], [`Blinn::inverse_lobe_solid_angle`]); 0 for
    /// [`Specular::None`].
    ///
    /// ```
    /// assert_eq!(lightcore::Specular::<f32>::None.inverse_lobe_solid_angle(), 0.0);
    /// ```
    pub fn inverse_lobe_solid_angle(&self) -> S {
        match self {
            Specular::None => S::ZERO,
            Specular::Phong(p) => p.inverse_lobe_solid_angle(),
            Specular::Blinn(b) => b.inverse_lobe_solid_angle(),
        }
    }

    /// The scalar part of the specular BRDF (`fr = ms · factor`), 0 for [`Specular::None`].
    ///
    /// ```
    /// use lightcore::{Specular, Vec3};
    /// let up = Vec3::new(0.0f32, 1.0, 0.0);
    /// assert_eq!(Specular::None.factor(up, up, up), 0.0);
    /// ```
    pub fn factor(&self, lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> S {
        self.factor_inline(lx, n, wr)
    }

    /// [`Specular::factor`], inlined where it is used: where products are cheap (f32 with an
    /// FPU) the kernel's call of it, with its arguments passed through memory, cost more
    /// than the products.
    #[inline(always)]
    pub(crate) fn factor_inline(&self, lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> S {
        // One power for either BRDF, so that its inlined loop is there once.
        let (cosine, exponent) = match self {
            Specular::None => return S::ZERO,
            Specular::Phong(p) => (Phong::cosine(lx, n, wr), p.exponent()),
            Specular::Blinn(b) => (Blinn::cosine(lx, n, wr), b.exponent()),
        };
        // Both cosines are clamped to [0, 1].
        powi_of_cosine(cosine, exponent)
    }
}

/// A surface's material: `fr = f_diffuse + f_specular`, plus the emitted colour `Le` and the
/// ambient colour `ma` of the rendering equation.
///
/// ```
/// use lightcore::{Brdf, Material, Vec3};
/// let plastic = Material::<f32>::lambert([0.8, 0.1, 0.1]).unwrap()
///     .with_blinn([0.5; 3], 32).unwrap()
///     .with_ambient([0.8, 0.1, 0.1]).unwrap();
/// let up = Vec3::new(0.0, 1.0, 0.0);
/// let fr = plastic.reflectance(up, up, up);
/// assert!((fr.r - 1.3).abs() < 1e-6); // 0.8 · 1 + 0.5 · 1^32
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Material<S> {
    diffuse: Option<Lambert<S>>,
    specular: Specular<S>,
    emission: Rgb<S>,
    ambient: Rgb<S>,
}

impl<S: Scalar> Material<S> {
    /// A material from its parts, black emission and black ambient colour.
    ///
    /// ```
    /// use lightcore::{Lambert, Material, Phong, Specular};
    /// let m = Material::<f32>::new(Some(Lambert::new([0.5; 3]).unwrap()), Specular::Phong(Phong::new([1.0; 3], 16).unwrap()));
    /// assert!(m.diffuse().is_some());
    /// ```
    pub fn new(diffuse: Option<Lambert<S>>, specular: Specular<S>) -> Self {
        Material {
            diffuse,
            specular,
            emission: Rgb::BLACK,
            ambient: Rgb::BLACK,
        }
    }

    /// A Lambert material of diffuse colour `md`, with no specular part.
    ///
    /// ```
    /// assert!(lightcore::Material::<f32>::lambert([2.0, 0.0, 0.0]).is_ok());
    /// ```
    pub fn lambert(md: impl ColorInput<S>) -> Result<Self, Error> {
        Ok(Self::new(Some(Lambert::new(md)?), Specular::None))
    }

    /// This material with a [`Phong`] specular part (`ms`, `gamma`), replacing any other.
    ///
    /// ```
    /// let m = lightcore::Material::<f32>::lambert([0.5; 3]).unwrap().with_phong([1.0; 3], 8).unwrap();
    /// assert!(matches!(m.specular(), lightcore::Specular::Phong(_)));
    /// ```
    pub fn with_phong(self, ms: impl ColorInput<S>, gamma: u16) -> Result<Self, Error> {
        Ok(Material {
            specular: Specular::Phong(Phong::new(ms, gamma)?),
            ..self
        })
    }

    /// This material with a [`Blinn`] specular part (`ms`, `gamma`), replacing any other.
    ///
    /// ```
    /// let m = lightcore::Material::<f32>::lambert([0.5; 3]).unwrap().with_blinn([1.0; 3], 8).unwrap();
    /// assert!(matches!(m.specular(), lightcore::Specular::Blinn(_)));
    /// ```
    pub fn with_blinn(self, ms: impl ColorInput<S>, gamma: u16) -> Result<Self, Error> {
        Ok(Material {
            specular: Specular::Blinn(Blinn::new(ms, gamma)?),
            ..self
        })
    }

    /// This material emitting `Le` (added to every shaded point, whatever the lights).
    ///
    /// ```
    /// let m = lightcore::Material::<f32>::lambert([0.0; 3]).unwrap().with_emission([0.0, 1.0, 0.0]).unwrap();
    /// assert_eq!(m.emission().g, 1.0);
    /// ```
    pub fn with_emission(self, le: impl ColorInput<S>) -> Result<Self, Error> {
        Ok(Material {
            emission: color(le, Parameter::Emission)?,
            ..self
        })
    }

    /// This material with ambient colour `ma` (multiplied by the light set's ambient `La`).
    ///
    /// ```
    /// let m = lightcore::Material::<f32>::lambert([0.5; 3]).unwrap().with_ambient([0.5; 3]).unwrap();
    /// assert_eq!(m.ambient().r, 0.5);
    /// ```
    pub fn with_ambient(self, ma: impl ColorInput<S>) -> Result<Self, Error> {
        Ok(Material {
            ambient: color(ma, Parameter::AmbientColor)?,
            ..self
        })
    }

    /// The diffuse part.
    ///
    /// ```
    /// assert!(lightcore::Material::<f32>::lambert([0.5; 3]).unwrap().diffuse().is_some());
    /// ```
    pub fn diffuse(&self) -> Option<Lambert<S>> {
        self.diffuse
    }

    /// The specular part.
    ///
    /// ```
    /// let m = lightcore::Material::<f32>::lambert([0.5; 3]).unwrap();
    /// assert_eq!(m.specular(), lightcore::Specular::None);
    /// ```
    pub fn specular(&self) -> Specular<S> {
        self.specular
    }

    /// The specular part, by reference.
    pub(crate) fn specular_ref(&self) -> &Specular<S> {
        &self.specular
    }

    /// `Le`, the emitted colour.
    ///
    /// ```
    /// assert_eq!(lightcore::Material::<f32>::lambert([0.5; 3]).unwrap().emission().r, 0.0);
    /// ```
    pub fn emission(&self) -> Rgb<S> {
        self.emission
    }

    /// `ma`, the ambient colour.
    ///
    /// ```
    /// assert_eq!(lightcore::Material::<f32>::lambert([0.5; 3]).unwrap().ambient().r, 0.0);
    /// ```
    pub fn ambient(&self) -> Rgb<S> {
        self.ambient
    }
}

impl Material<Fx> {
    /// [`Material::lambert`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`Material::lambert`].
    ///
    /// ```
    /// use lightcore::{unwrap_const, Fx, Material};
    /// const PAINT: Material<Fx> = unwrap_const!(unwrap_const!(Material::lambert_const([0.5; 3])).with_blinn_const([0.3; 3], 32));
    /// assert_eq!(PAINT, Material::lambert([0.5; 3]).unwrap().with_blinn([0.3; 3], 32).unwrap());
    /// ```
    pub const fn lambert_const(md: [f32; 3]) -> Result<Self, Error> {
        Ok(Material {
            diffuse: Some(attempt!(Lambert::new_const(md))),
            specular: Specular::None,
            emission: Rgb::BLACK,
            ambient: Rgb::BLACK,
        })
    }

    /// [`Material::with_phong`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`Material::with_phong`].
    pub const fn with_phong_const(self, ms: [f32; 3], gamma: u16) -> Result<Self, Error> {
        Ok(Material {
            specular: Specular::Phong(attempt!(Phong::new_const(ms, gamma))),
            ..self
        })
    }

    /// [`Material::with_blinn`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`Material::with_blinn`].
    pub const fn with_blinn_const(self, ms: [f32; 3], gamma: u16) -> Result<Self, Error> {
        Ok(Material {
            specular: Specular::Blinn(attempt!(Blinn::new_const(ms, gamma))),
            ..self
        })
    }

    /// [`Material::with_emission`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`Material::with_emission`].
    pub const fn with_emission_const(self, le: [f32; 3]) -> Result<Self, Error> {
        Ok(Material {
            emission: attempt!(fx_color(le, Parameter::Emission)),
            ..self
        })
    }

    /// [`Material::with_ambient`] as a `const fn`, in fixed point, from `f32` values: in a `const` or
    /// `static` it runs at compile time, so no float is linked for it, and
    /// [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The
    /// same checks and the same bits as [`Material::with_ambient`].
    pub const fn with_ambient_const(self, ma: [f32; 3]) -> Result<Self, Error> {
        Ok(Material {
            ambient: attempt!(fx_color(ma, Parameter::AmbientColor)),
            ..self
        })
    }
}

impl<S: Scalar> Brdf<S> for Material<S> {
    /// `f_diffuse + f_specular`.
    fn reflectance(&self, lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> Rgb<S> {
        let diffuse = match &self.diffuse {
            Some(d) => d.reflectance(lx, n, wr),
            None => Rgb::BLACK,
        };
        match self.specular {
            // No specular part: skip its (zero) product rather than compute it.
            Specular::None => diffuse,
            s => diffuse + s.color().scale(s.factor(lx, n, wr)),
        }
    }
}
