//! [`LightModel`]: what every light model computes, and [`Illumination`], its output.

pub(crate) mod ambient;
pub(crate) mod cone;
pub(crate) mod cosine;
pub(crate) mod decay;
pub(crate) mod declare;
pub(crate) mod directional;
pub(crate) mod directional_spot;
pub(crate) mod hemisphere;
pub(crate) mod point;
pub(crate) mod range_window;
pub(crate) mod spot;

pub use ambient::Ambient;
pub(crate) use ambient::AmbientTerm;
pub use cone::Cone;
pub use cosine::CosineLight;
pub use decay::Decay;
pub(crate) use declare::{declare_light, light_fields};
pub use directional::DirectionalLight;
pub use directional_spot::DirectionalSpotLight;
pub use hemisphere::HemisphereAmbient;
pub use point::PointLight;
pub use range_window::RangeWindow;
pub use spot::SpotLight;

use crate::brdf::{Brdf, Material, SurfacePoint};
use crate::number::{Rgb, Scalar, Vec3};

/// What one light gives at one point: `L(l, lx) * fr(x, lx, wr) = (l * md · diffuse + l * ms ·
/// specular) · 2^pow2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Factors<S: Scalar> {
    /// `k · clamp(lx . n)` for a punctual light, `∫ clamp(lx . n) dω` (over `l`) for an area light.
    pub(crate) diffuse: S,
    /// `k · specular factor` for a punctual light, the highlight for an area light; 0 without
    /// a specular BRDF.
    pub(crate) specular: S,
    /// The power of two of the light's factor ([`Toward`]), 1 but for a point or spot light
    /// much nearer than `g` in fixed point.
    pub(crate) pow2: S::Pow2,
    /// Whether the light reaches the point at all: where not, both factors are 0 and the
    /// light's colour products are not made.
    pub(crate) reaches: bool,
}

impl<S: Scalar> Factors<S> {
    /// Nothing: where a light does not reach.
    #[inline(always)]
    pub(crate) fn none() -> Self {
        Factors {
            diffuse: S::ZERO,
            specular: S::ZERO,
            pow2: S::Pow2::default(),
            reaches: false,
        }
    }
}

/// A light model's output at a point `x`: the lecture's pair `(lx, L(l, lx))`.
///
/// `direction` is the unit vector from `x` toward the light; `intensity` is the RGB light
/// reaching `x`. [`Illumination::NONE`] (zero direction, zero intensity) is what a point
/// receives from a positional light it coincides with.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Illumination<S> {
    /// `lx`: unit vector toward the light.
    pub direction: Vec3<S>,
    /// `L(l, lx)`: the light's colour and intensity at the point.
    pub intensity: Rgb<S>,
}

impl<S: Scalar> Illumination<S> {
    /// No light: zero direction and zero intensity.
    pub const NONE: Self = Illumination {
        direction: Vec3::ZERO,
        intensity: Rgb::BLACK,
    };

    /// The illumination of a light of colour `l` whose model gave `toward`
    /// ([`Illumination::NONE`] where the point is not lit).
    pub(crate) fn from_factor(color: Rgb<S>, toward: Toward<S>) -> Self {
        if toward.lit {
            Illumination {
                direction: toward.direction,
                intensity: color.scale(toward.factor).times_pow2(toward.pow2),
            }
        } else {
            Illumination::NONE
        }
    }
}

/// What a punctual light model gives at a point `x`: the direction `lx` toward the light, the
/// factor `k · 2^pow2` of `L(l, lx) = l · k · 2^pow2`, and whether `x` is lit at all (`k` is 0
/// where not). The power of two is the decay's beyond what fixed point holds (a point much
/// nearer than `g`); it is applied to the last product only, so that a bright light over a dark
/// material is as bright as it should be ([`crate::Decay::factor`]); `()` in f32.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Toward<S: Scalar> {
    /// `lx`.
    pub(crate) direction: Vec3<S>,
    /// `k`: at most 1024 where `pow2` is not 0.
    pub(crate) factor: S,
    /// The power of two of the factor.
    pub(crate) pow2: S::Pow2,
    /// Whether `x` is lit.
    pub(crate) lit: bool,
}

impl<S: Scalar> Toward<S> {
    /// A factor without a power of two.
    #[inline(always)]
    pub(crate) fn new(direction: Vec3<S>, factor: S, lit: bool) -> Self {
        Toward {
            direction,
            factor,
            pow2: S::Pow2::default(),
            lit,
        }
    }
}

/// A light model: given the shaded point `x`, the direction toward the light and the light
/// that reaches `x`.
///
/// Implemented by each of the eight models and by [`Light`](crate::Light). It is the point of
/// extension for lights of your own: anything that implements it can be shaded with
/// [`shade_with`](crate::shade_with).
///
/// ```
/// use lightcore::{DirectionalLight, LightModel, Vec3};
/// let sun = DirectionalLight::<f32>::new([0.0, 1.0, 0.0], [1.0, 0.9, 0.8]).unwrap();
/// let lit = sun.illuminate(Vec3::new(5.0, 0.0, -3.0));
/// assert_eq!(lit.direction, Vec3::new(0.0, 1.0, 0.0));
/// assert_eq!(lit.intensity.g, 0.9);
/// ```
///
/// A light of your own: a sky that is brighter toward the zenith, lighting every point from
/// straight above with `l · (1 + y/100)` at height `y`, generic over the number type like the
/// crate's own (so it shades in fixed point too):
///
/// ```
/// use lightcore::{shade_with, Fx, Illumination, LightModel, Material, Rgb, Scalar, SurfacePoint, Vec3};
///
/// struct ZenithSky<S: Scalar> {
///     color: Rgb<S>,
///     per_unit: S, // 1/100, computed once
/// }
///
/// impl<S: Scalar> LightModel<S> for ZenithSky<S> {
///     fn illuminate(&self, x: Vec3<S>) -> Illumination<S> {
///         let k = (S::ONE + x.y * self.per_unit).max0(); // never negative
///         Illumination { direction: Vec3::new(S::ZERO, S::ONE, S::ZERO), intensity: self.color.scale(k) }
///     }
/// }
///
/// let sky = [ZenithSky::<Fx> { color: Rgb::from_f32([0.5; 3]), per_unit: Fx::from_f32(0.01) }];
/// let m = Material::lambert([1.0; 3]).unwrap();
/// let up = SurfacePoint::from_f32([0.0, 50.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
/// let c = shade_with(&sky, Rgb::BLACK, &m, &up);
/// assert!((c.r.to_f32() - 0.75).abs() < 1e-5); // 0.5 · (1 + 50/100)
/// ```
pub trait LightModel<S: Scalar> {
    /// The light's direction `lx` and intensity `L(l, lx)` at the point `x`.
    ///
    /// Accepts any `x`: the result is always finite, with a non-negative intensity.
    fn illuminate(&self, x: Vec3<S>) -> Illumination<S>;

    /// The light reflected toward the viewer at `point`: `L(l, lx) * fr(x, lx, wr)`.
    ///
    /// The default computes it from [`illuminate`](Self::illuminate), as for the punctual
    /// lights; the area lights ([`SphereLight`](crate::SphereLight),
    /// [`DiskLight`](crate::DiskLight), [`QuadLight`](crate::QuadLight)) replace it with their
    /// approximation of the integral `∫ Le · fr(x, lx, wr) dω` over the light, which no single
    /// `lx` gives. [`shade_with`](crate::shade_with) sums it over the lights. For the lights
    /// of this crate it accepts any point and returns a finite, non-negative colour.
    ///
    /// ```
    /// use lightcore::{DirectionalLight, LightModel, Material, SurfacePoint};
    /// let sun = DirectionalLight::<f32>::new([0.0, 1.0, 0.0], [2.0; 3]).unwrap();
    /// let chalk = Material::lambert([0.5; 3]).unwrap();
    /// let x = SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
    /// assert_eq!(sun.reflected(&chalk, &x).g, 1.0);
    /// ```
    fn reflected(&self, material: &Material<S>, point: &SurfacePoint<S>) -> Rgb<S> {
        let lit = self.illuminate(point.position);
        lit.intensity * material.reflectance(lit.direction, point.normal, point.view)
    }
}
