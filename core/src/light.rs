//! [`Light`], any of the eight light models, and [`LightSet`], the scene's lights.

use crate::color::ColorProduct;
use crate::error::{color, err, Error, Parameter, Reason};
use crate::light_model::Toward;
use crate::point::Positional;
use crate::range_window::Reach;
use crate::{
    Ambient, CosineLight, DirectionalLight, DirectionalSpotLight, HemisphereAmbient, Illumination,
    Lambert, LightModel, Material, PointLight, Rgb, Scalar, Specular, SpotLight, SurfacePoint,
    Vec3,
};
#[cfg(feature = "area-lights")]
use crate::{DiskLight, QuadLight, SphereLight};

/// One light of any of the eight models: five punctual, three area lights (those with the
/// default feature `area-lights`). Non-exhaustive, so that the feature stays additive.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Light<S: Scalar> {
    /// [`DirectionalLight`].
    Directional(DirectionalLight<S>),
    /// [`PointLight`].
    Point(PointLight<S>),
    /// [`SpotLight`], on a point light.
    Spot(SpotLight<S>),
    /// [`DirectionalSpotLight`], on a directional light.
    DirectionalSpot(DirectionalSpotLight<S>),
    /// [`CosineLight`].
    Cosine(CosineLight<S>),
    /// [`SphereLight`], an area light (feature `area-lights`).
    #[cfg(feature = "area-lights")]
    Sphere(SphereLight<S>),
    /// [`DiskLight`], an area light (feature `area-lights`).
    #[cfg(feature = "area-lights")]
    Disk(DiskLight<S>),
    /// [`QuadLight`], an area light (feature `area-lights`).
    #[cfg(feature = "area-lights")]
    Quad(QuadLight<S>),
}

impl<S: Scalar> Light<S> {
    /// `l`, the light's colour.
    ///
    /// ```
    /// use lightcore::{DirectionalLight, Light};
    /// let l: Light<f32> = DirectionalLight::new([0.0, 1.0, 0.0], [0.5; 3]).unwrap().into();
    /// assert_eq!(l.color().r, 0.5);
    /// ```
    pub fn color(&self) -> Rgb<S> {
        match self {
            Light::Directional(l) => l.color(),
            Light::Point(l) => l.color(),
            Light::Spot(l) => l.color(),
            Light::DirectionalSpot(l) => l.color(),
            Light::Cosine(l) => l.color(),
            #[cfg(feature = "area-lights")]
            Light::Sphere(l) => l.color(),
            #[cfg(feature = "area-lights")]
            Light::Disk(l) => l.color(),
            #[cfg(feature = "area-lights")]
            Light::Quad(l) => l.color(),
        }
    }

    /// What the light gives at `point` as two numbers, `L(l, lx) * fr = l * md · diffuse +
    /// l * ms · specular`: every model here gives its colour times one number for the
    /// diffuse and one for the specular part, which lets [`Shader`](crate::Shader) use colour
    /// products computed in advance. A punctual light gives `diffuse = k · clamp(lx . n)`,
    /// `specular = k · specular factor` from its `(lx, k)`; an area light its own. Both are 0
    /// where the light gives nothing, `specular` also without a specular BRDF.
    #[inline(always)]
    pub(crate) fn factors(&self, point: &SurfacePoint<S>, specular: &Specular<S>) -> Factors<S> {
        let toward = match self {
            // k = 1: no product by it (in fixed point a product is a routine on some cores).
            Light::Directional(l) => return unit_punctual(l.direction(), point, specular),
            Light::Point(l) => Positional::toward(l, point.position),
            Light::Spot(l) => Positional::toward(l, point.position),
            Light::DirectionalSpot(l) => l.toward(point.position),
            Light::Cosine(l) => l.toward(point.position),
            #[cfg(feature = "area-lights")]
            Light::Sphere(l) => return Factors::from_area(l.factors(point, specular)),
            #[cfg(feature = "area-lights")]
            Light::Disk(l) => return Factors::from_area(l.factors(point, specular)),
            #[cfg(feature = "area-lights")]
            Light::Quad(l) => return Factors::from_area(l.factors(point, specular)),
        };
        punctual(toward, point, specular)
    }
}

/// A punctual light model: at `x`, the direction `lx`, the factor `k` of `L(l, lx) = l · k`,
/// and whether `x` is lit at all (`k` is 0 where not). Written with selects rather than
/// branches, so that the batch loops over points vectorise.
pub(crate) trait Punctual<S: Scalar>: Copy {
    /// `lx`, `k` and whether `x` is lit.
    fn toward(&self, x: Vec3<S>) -> Toward<S>;
}

impl<S: Scalar> Punctual<S> for DirectionalLight<S> {
    #[inline(always)]
    fn toward(&self, _x: Vec3<S>) -> Toward<S> {
        Toward::new(self.direction(), S::ONE, true)
    }
}

macro_rules! punctual_forwards {
    ($($model:ident),*) => {$(
        impl<S: Scalar> Punctual<S> for $model<S> {
            #[inline(always)]
            fn toward(&self, x: Vec3<S>) -> Toward<S> {
                $model::toward(self, x)
            }
        }
    )*};
}
punctual_forwards!(DirectionalSpotLight, CosineLight);

impl<S: Scalar> Punctual<S> for PointLight<S> {
    #[inline(always)]
    fn toward(&self, x: Vec3<S>) -> Toward<S> {
        Positional::toward(self, x)
    }
}

impl<S: Scalar> Punctual<S> for SpotLight<S> {
    #[inline(always)]
    fn toward(&self, x: Vec3<S>) -> Toward<S> {
        Positional::toward(self, x)
    }
}

/// A point or spot light with its reach as a type (`R`: [`Everywhere`] or a [`RangeWindow`]),
/// for the batch loops: [`Punctual::toward`] then has no run-time test of the window.
#[derive(Clone, Copy)]
pub(crate) struct Within<L, R>(pub(crate) L, pub(crate) R);

impl<S: Scalar, R: Reach<S>> Punctual<S> for Within<PointLight<S>, R> {
    #[inline(always)]
    fn toward(&self, x: Vec3<S>) -> Toward<S> {
        Positional::toward_within(&self.0, x, &self.1)
    }
}

impl<S: Scalar, R: Reach<S>> Punctual<S> for Within<SpotLight<S>, R> {
    #[inline(always)]
    fn toward(&self, x: Vec3<S>) -> Toward<S> {
        Positional::toward_within(&self.0, x, &self.1)
    }
}

/// What one light gives at one point: `L(l, lx) * fr(x, lx, wr) = (l * md · diffuse + l * ms ·
/// specular) · 2^pow2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Factors<S: Scalar> {
    /// `k · clamp(lx . n)` for a punctual light.
    pub(crate) diffuse: S,
    /// `k · specular factor` for a punctual light; 0 without a specular BRDF.
    pub(crate) specular: S,
    /// The power of two of the light's factor ([`Toward`]), 1 but for a point or spot light
    /// much nearer than `g` in fixed point.
    pub(crate) pow2: S::Pow2,
}

impl<S: Scalar> Factors<S> {
    /// An area light's `(kd, ks)`, `None` where it gives nothing.
    #[cfg(feature = "area-lights")]
    #[inline(always)]
    fn from_area(f: Option<(S, Option<S>, S::Pow2)>) -> Self {
        match f {
            Some((diffuse, specular, pow2)) => Factors {
                diffuse,
                specular: specular.unwrap_or(S::ZERO),
                pow2,
            },
            None => Factors {
                diffuse: S::ZERO,
                specular: S::ZERO,
                pow2: S::Pow2::default(),
            },
        }
    }
}

/// A punctual light's factors from its `(lx, k)`: `diffuse = k · clamp(lx . n)`,
/// `specular = k · clamp(c)^gamma` with `c` the specular BRDF's cosine.
#[inline(always)]
pub(crate) fn punctual<S: Scalar>(
    toward: Toward<S>,
    point: &SurfacePoint<S>,
    specular: &Specular<S>,
) -> Factors<S> {
    let (lx, k) = (toward.direction, toward.factor);
    let (n, wr) = (point.normal, point.view);
    Factors {
        diffuse: k * Lambert::cosine(lx, n),
        specular: match specular {
            Specular::None => S::ZERO,
            s => k * s.factor(lx, n, wr),
        },
        pow2: toward.pow2,
    }
}

/// [`punctual`] for `k = 1`, with the same bits (`1 · y = y` exactly in both backends).
#[inline(always)]
fn unit_punctual<S: Scalar>(
    lx: Vec3<S>,
    point: &SurfacePoint<S>,
    specular: &Specular<S>,
) -> Factors<S> {
    let (n, wr) = (point.normal, point.view);
    Factors {
        diffuse: Lambert::cosine(lx, n),
        specular: specular.factor(lx, n, wr),
        pow2: S::Pow2::default(),
    }
}

/// The rendering equation at one point in the order every shading path adds it, so that
/// they give the same bits: `C + Σ_l (l * md) · diffuse_l + (l * ms) · specular_l`, light by
/// light, the specular term left out without a specular BRDF. `constant` is
/// `Le + La(n) * ma` ([`Ambient::times_plus`]); `products` gives each light with
/// `(l * md, l * ms)`. Each light's term saturates once, at its last product.
#[inline(always)]
pub(crate) fn shade_point<'a, S: Scalar + 'a>(
    products: impl IntoIterator<Item = (&'a Light<S>, (ColorProduct<S>, ColorProduct<S>))>,
    constant: &Ambient<S>,
    specular: &Specular<S>,
    point: &SurfacePoint<S>,
) -> Rgb<S> {
    let mut sum = constant.at(point.normal);
    for (light, (lmd, lms)) in products {
        let f = light.factors(point, specular);
        sum = sum + lmd.times(f.diffuse, f.pow2);
        if !matches!(specular, Specular::None) {
            sum = sum + lms.times(f.specular, f.pow2);
        }
    }
    sum.sanitize()
}

/// `(md, ms)` of a material, black where it has no such part.
pub(crate) fn material_colors<S: Scalar>(material: &Material<S>) -> (Rgb<S>, Rgb<S>) {
    let md = material.diffuse().map_or(Rgb::BLACK, |d| d.color());
    (md, material.specular().color())
}

impl<S: Scalar> LightModel<S> for Light<S> {
    fn illuminate(&self, x: Vec3<S>) -> Illumination<S> {
        match self {
            Light::Directional(l) => l.illuminate(x),
            Light::Point(l) => l.illuminate(x),
            Light::Spot(l) => l.illuminate(x),
            Light::DirectionalSpot(l) => l.illuminate(x),
            Light::Cosine(l) => l.illuminate(x),
            #[cfg(feature = "area-lights")]
            Light::Sphere(l) => l.illuminate(x),
            #[cfg(feature = "area-lights")]
            Light::Disk(l) => l.illuminate(x),
            #[cfg(feature = "area-lights")]
            Light::Quad(l) => l.illuminate(x),
        }
    }

    /// `(l * md) · diffuse + (l * ms) · specular` from the light's factors: the order of
    /// [`LightSet::shade`] and [`Shader`](crate::Shader), so the same bits.
    fn reflected(&self, material: &Material<S>, point: &SurfacePoint<S>) -> Rgb<S> {
        let (md, ms) = material_colors(material);
        let specular = material.specular();
        let f = self.factors(point, &specular);
        let l = self.color();
        let diffuse = ColorProduct::new(l, md).times(f.diffuse, f.pow2);
        match specular {
            Specular::None => diffuse,
            _ => diffuse + ColorProduct::new(l, ms).times(f.specular, f.pow2),
        }
    }
}

macro_rules! light_from {
    ($($variant:ident($model:ident)),*) => {$(
        impl<S: Scalar> From<$model<S>> for Light<S> {
            fn from(l: $model<S>) -> Self {
                Light::$variant(l)
            }
        }
    )*};
}
light_from!(
    Directional(DirectionalLight),
    Point(PointLight),
    Spot(SpotLight),
    DirectionalSpot(DirectionalSpotLight),
    Cosine(CosineLight)
);
#[cfg(feature = "area-lights")]
light_from!(Sphere(SphereLight), Disk(DiskLight), Quad(QuadLight));

/// The lights of a scene, at most `N` of them, and the ambient light colour `La`.
///
/// Fixed capacity on [`heapless::Vec`]: no allocation. Shading sums over the lights in the
/// order they were pushed.
///
/// ```
/// use lightcore::{DirectionalLight, LightSet, Material, SurfacePoint, Vec3};
/// let mut lights = LightSet::<f32, 4>::new();
/// lights.push(DirectionalLight::new([0.0, 1.0, 0.0], [1.0; 3]).unwrap()).unwrap();
/// let chalk = Material::lambert([0.5; 3]).unwrap();
/// let up = Vec3::new(0.0, 1.0, 0.0);
/// let c = lights.shade(&chalk, &SurfacePoint::new(Vec3::ZERO, up, up));
/// assert_eq!(c.r, 0.5);
/// ```
#[derive(Clone, Debug, Default)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct LightSet<S: Scalar, const N: usize> {
    lights: heapless::Vec<Light<S>, N>,
    ambient: Ambient<S>,
}

impl<S: Scalar, const N: usize> LightSet<S, N> {
    /// An empty light set with black ambient light. A `const fn`, so an empty set can be a
    /// `static` (filled at start-up with `push`).
    ///
    /// ```
    /// assert!(lightcore::LightSet::<f32, 8>::new().is_empty());
    /// static EMPTY: lightcore::LightSet<lightcore::Fx, 4> = lightcore::LightSet::new();
    /// assert_eq!(EMPTY.len(), 0);
    /// ```
    #[must_use]
    pub const fn new() -> Self {
        LightSet {
            lights: heapless::Vec::new(),
            ambient: Ambient::Constant(Rgb::BLACK),
        }
    }

    /// Sets the ambient light colour `La` (multiplied by each material's `ma`).
    ///
    /// Refused: a component not finite, negative or above [`Scalar::MAX_VALUE`].
    ///
    /// ```
    /// use lightcore::{Ambient, LightSet, Rgb};
    /// let mut set = LightSet::<f32, 1>::new();
    /// set.set_ambient([0.1; 3]).unwrap();
    /// assert_eq!(set.ambient(), Ambient::Constant(Rgb::new(0.1, 0.1, 0.1)));
    /// ```
    pub fn set_ambient(&mut self, la: [f32; 3]) -> Result<(), Error> {
        self.ambient = Ambient::Constant(color(la, Parameter::AmbientLight)?);
        Ok(())
    }

    /// Sets a [`HemisphereAmbient`] light instead of the constant `La`: `sky` above, `ground`
    /// below, blended by `0.5 · (n . up) + 0.5` (and multiplied by each material's `ma`).
    ///
    /// Refused as [`HemisphereAmbient::new`]; the previous ambient light is then kept.
    ///
    /// ```
    /// use lightcore::{LightSet, Material, Rgb, SurfacePoint};
    /// let mut set = LightSet::<f32, 1>::new();
    /// set.set_hemisphere_ambient([0.5, 0.7, 1.0], [0.1, 0.1, 0.0], [0.0, 1.0, 0.0]).unwrap();
    /// let m = Material::lambert([0.0; 3]).unwrap().with_ambient([1.0; 3]).unwrap();
    /// let up = SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
    /// assert_eq!(set.shade(&m, &up), Rgb::new(0.5, 0.7, 1.0));
    /// ```
    pub fn set_hemisphere_ambient(
        &mut self,
        sky: [f32; 3],
        ground: [f32; 3],
        up: [f32; 3],
    ) -> Result<(), Error> {
        self.ambient = Ambient::Hemisphere(HemisphereAmbient::new(sky, ground, up)?);
        Ok(())
    }

    /// The ambient light: `Ambient::Constant(La)` (black unless set) or a hemisphere.
    ///
    /// ```
    /// use lightcore::{Ambient, LightSet, Rgb};
    /// assert_eq!(LightSet::<f32, 1>::new().ambient(), Ambient::Constant(Rgb::BLACK));
    /// ```
    pub fn ambient(&self) -> Ambient<S> {
        self.ambient
    }

    /// Adds a light. Refused with [`Reason::Full`] when the set holds `N` lights already;
    /// the set is then unchanged.
    ///
    /// ```
    /// use lightcore::{DirectionalLight, LightSet, Reason};
    /// let sun = DirectionalLight::<f32>::new([0.0, 1.0, 0.0], [1.0; 3]).unwrap();
    /// let mut set = LightSet::<f32, 1>::new();
    /// set.push(sun).unwrap();
    /// assert_eq!(set.push(sun).unwrap_err().reason, Reason::Full);
    /// assert_eq!(set.len(), 1);
    /// ```
    pub fn push(&mut self, light: impl Into<Light<S>>) -> Result<(), Error> {
        self.lights
            .push(light.into())
            .map_err(|_| err(Parameter::LightSet, Reason::Full))
    }

    /// Removes every light; the ambient colour stays.
    ///
    /// ```
    /// let mut set = lightcore::LightSet::<f32, 2>::new();
    /// set.clear();
    /// assert!(set.is_empty());
    /// ```
    pub fn clear(&mut self) {
        self.lights.clear();
    }

    /// The lights, in the order pushed.
    ///
    /// ```
    /// assert!(lightcore::LightSet::<f32, 2>::new().lights().is_empty());
    /// ```
    pub fn lights(&self) -> &[Light<S>] {
        &self.lights
    }

    /// Mutable access to the lights, to move or recolour them between frames.
    ///
    /// ```
    /// let mut set = lightcore::LightSet::<f32, 2>::new();
    /// assert!(set.lights_mut().is_empty());
    /// ```
    pub fn lights_mut(&mut self) -> &mut [Light<S>] {
        &mut self.lights
    }

    /// How many lights the set holds.
    ///
    /// ```
    /// assert_eq!(lightcore::LightSet::<f32, 2>::new().len(), 0);
    /// ```
    pub fn len(&self) -> usize {
        self.lights.len()
    }

    /// Whether the set holds no light.
    ///
    /// ```
    /// assert!(lightcore::LightSet::<f32, 2>::new().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.lights.is_empty()
    }

    /// The rendering equation at one point:
    /// `L(x, wr) = Le + La * ma + Σ_l L(l, lx) * fr(x, lx, wr)`.
    ///
    /// Accepts any input and returns a finite, non-negative colour; see
    /// [`shade_with`](crate::shade_with).
    ///
    /// ```
    /// use lightcore::{Decay, LightSet, Material, PointLight, SurfacePoint, Vec3};
    /// let mut lights = LightSet::<f32, 2>::new();
    /// lights.set_ambient([0.1; 3]).unwrap();
    /// lights.push(PointLight::new([0.0, 2.0, 0.0], [4.0; 3], Decay::inverse_squared(1.0).unwrap()).unwrap()).unwrap();
    /// let m = Material::lambert([0.5; 3]).unwrap().with_ambient([1.0; 3]).unwrap();
    /// let up = Vec3::new(0.0, 1.0, 0.0);
    /// let c = lights.shade(&m, &SurfacePoint::new(Vec3::ZERO, up, up));
    /// assert!((c.r - 0.6).abs() < 1e-6); // 0.1 · 1 + 4 · (1/2)^2 · 0.5
    /// ```
    pub fn shade(&self, material: &Material<S>, point: &SurfacePoint<S>) -> Rgb<S> {
        let (md, ms) = material_colors(material);
        let constant = self
            .ambient
            .times_plus(material.ambient(), material.emission());
        let specular = material.specular();
        let with_specular = !matches!(specular, Specular::None);
        let products = self.lights.iter().map(|l| {
            // Without a specular BRDF, `l * ms` is never used.
            let lms = if with_specular {
                ColorProduct::new(l.color(), ms)
            } else {
                ColorProduct::black()
            };
            (l, (ColorProduct::new(l.color(), md), lms))
        });
        shade_point(products, &constant, &specular, point)
    }
}
