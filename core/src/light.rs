//! The kinds of light a [`LightSet`](crate::LightSet) holds: [`Light`], any of the eight
//! models, [`PunctualLight`], any of the five punctual ones, or one model alone; and the
//! per-point factors every shading path computes from them.

use crate::color::ColorProduct;
use crate::light_model::Toward;
use crate::point::Positional;
use crate::range_window::Reach;
use crate::shader::{accumulate_punctual, accumulate_reaching, SurfacePoints};
use crate::{
    Ambient, CosineLight, DirectionalLight, DirectionalSpotLight, Illumination, Lambert,
    LightModel, Material, PointLight, Rgb, Scalar, Specular, SpotLight, SurfacePoint, Vec3,
};
#[cfg(feature = "area-lights")]
use crate::{DiskLight, QuadLight, SphereLight};

/// What the shading paths ask of a light, sealed: only this crate's kinds implement it, so
/// that the per-point factors stay an internal of the one kernel.
pub(crate) mod dispatch {
    use super::Factors;
    use crate::color::ColorProduct;
    use crate::shader::SurfacePoints;
    use crate::{Rgb, Scalar, Specular, SurfacePoint};

    /// One implementation per light model; the enums forward by `match`.
    pub trait Dispatch<S: Scalar>: Copy {
        /// `l`, the light's colour.
        fn light_color(&self) -> Rgb<S>;
        /// The light's `(diffuse, specular)` factors at `point` ([`Factors`]).
        fn factors_at(&self, point: &SurfacePoint<S>, specular: &Specular<S>) -> Factors<S>;
        /// Adds the light's `l*md · diffuse + l*ms · specular` to the first `n` outputs, in
        /// the order of `shade_point`, with the batch loop of its model.
        #[allow(clippy::too_many_arguments)]
        fn accumulate(
            &self,
            points: &SurfacePoints<'_, S>,
            n: usize,
            out: [&mut [S]; 3],
            lmd: ColorProduct<S>,
            lms: ColorProduct<S>,
            specular: &Specular<S>,
        );
    }
}
use dispatch::Dispatch;

/// A kind of light that a [`LightSet`](crate::LightSet) holds: [`Light`] (any of the eight
/// models, the default), [`PunctualLight`] (any of the five punctual models) or one model
/// alone, such as [`PointLight`].
///
/// A set links the code of the models its kind can hold and no other: a
/// `LightSet<Fx, 4, PunctualLight<Fx>>` has no area-light code in the firmware, whatever
/// features are on, and a `LightSet<Fx, 4, PointLight<Fx>>` only the point light's. Sealed:
/// lights of your own implement [`LightModel`] and shade with [`shade_with`](crate::shade_with).
///
/// ```
/// use lightcore::{Decay, LightSet, Material, PointLight, PunctualLight, SurfacePoint, Vec3};
/// let bulb = PointLight::<f32>::new([0.0, 2.0, 0.0], [4.0; 3], Decay::inverse_squared(1.0).unwrap()).unwrap();
/// let mut any = LightSet::<f32, 2>::new(); // LightSet<f32, 2, Light<f32>>
/// let mut punctual = LightSet::<f32, 2, PunctualLight<f32>>::new();
/// let mut points_only = LightSet::<f32, 2, PointLight<f32>>::new();
/// any.push(bulb).unwrap();
/// punctual.push(bulb).unwrap();
/// points_only.push(bulb).unwrap();
/// let m = Material::lambert([0.5; 3]).unwrap();
/// let up = Vec3::new(0.0, 1.0, 0.0);
/// let x = SurfacePoint::new(Vec3::ZERO, up, up);
/// assert_eq!(any.shade(&m, &x), punctual.shade(&m, &x)); // one kernel: the same bits
/// assert_eq!(any.shade(&m, &x), points_only.shade(&m, &x));
/// ```
pub trait SceneLight<S: Scalar>: LightModel<S> + Dispatch<S> + core::fmt::Debug {}

impl<S: Scalar, T: LightModel<S> + Dispatch<S> + core::fmt::Debug> SceneLight<S> for T {}

/// Declares an enum of light models from one list: the type, its `color`, its dispatch to
/// the models' own code, [`LightModel`] and a `From` per model.
macro_rules! light_kind {
    (
        $(#[$meta:meta])*
        $name:ident {
            $($variant:ident($model:ident) $(if $feature:literal)?, $doc:literal;)*
        }
    ) => {
        $(#[$meta])*
        #[derive(Clone, Copy, Debug, PartialEq)]
        #[non_exhaustive]
        #[cfg_attr(feature = "defmt", derive(defmt::Format))]
        pub enum $name<S: Scalar> {
            $(
                #[doc = $doc]
                $(#[cfg(feature = $feature)])?
                $variant($model<S>),
            )*
        }

        impl<S: Scalar> $name<S> {
            /// `l`, the light's colour.
            ///
            /// ```
            #[doc = concat!("use lightcore::{DirectionalLight, ", stringify!($name), "};")]
            #[doc = concat!("let l: ", stringify!($name), "<f32> = DirectionalLight::new([0.0, 1.0, 0.0], [0.5; 3]).unwrap().into();")]
            /// assert_eq!(l.color().r, 0.5);
            /// ```
            #[must_use]
            pub fn color(&self) -> Rgb<S> {
                match self {
                    $($(#[cfg(feature = $feature)])? $name::$variant(l) => l.color(),)*
                }
            }
        }

        impl<S: Scalar> Dispatch<S> for $name<S> {
            #[inline(always)]
            fn light_color(&self) -> Rgb<S> {
                self.color()
            }

            #[inline(always)]
            fn factors_at(&self, point: &SurfacePoint<S>, specular: &Specular<S>) -> Factors<S> {
                match self {
                    $($(#[cfg(feature = $feature)])? $name::$variant(l) => l.factors_at(point, specular),)*
                }
            }

            // One loop per light model, chosen once per light: each loop is then the model's
            // own code, which the compiler keeps tight (a match per pixel would not be).
            fn accumulate(
                &self,
                points: &SurfacePoints<'_, S>,
                n: usize,
                out: [&mut [S]; 3],
                lmd: ColorProduct<S>,
                lms: ColorProduct<S>,
                specular: &Specular<S>,
            ) {
                match self {
                    $($(#[cfg(feature = $feature)])? $name::$variant(l) => {
                        l.accumulate(points, n, out, lmd, lms, specular)
                    })*
                }
            }
        }

        impl<S: Scalar> LightModel<S> for $name<S> {
            fn illuminate(&self, x: Vec3<S>) -> Illumination<S> {
                match self {
                    $($(#[cfg(feature = $feature)])? $name::$variant(l) => l.illuminate(x),)*
                }
            }

            /// `(l * md) · diffuse + (l * ms) · specular` from the light's factors: the order
            /// of [`LightSet::shade`](crate::LightSet::shade) and [`Shader`](crate::Shader),
            /// so the same bits.
            fn reflected(&self, material: &Material<S>, point: &SurfacePoint<S>) -> Rgb<S> {
                reflected(self, material, point)
            }
        }

        $(
            $(#[cfg(feature = $feature)])?
            impl<S: Scalar> From<$model<S>> for $name<S> {
                fn from(l: $model<S>) -> Self {
                    $name::$variant(l)
                }
            }
        )*
    };
}

light_kind! {
    /// One light of any of the eight models: five punctual, three area lights (those with the
    /// default feature `area-lights`). Non-exhaustive, so that the feature stays additive.
    Light {
        Directional(DirectionalLight), "[`DirectionalLight`].";
        Point(PointLight), "[`PointLight`].";
        Spot(SpotLight), "[`SpotLight`], on a point light.";
        DirectionalSpot(DirectionalSpotLight), "[`DirectionalSpotLight`], on a directional light.";
        Cosine(CosineLight), "[`CosineLight`].";
        Sphere(SphereLight) if "area-lights", "[`SphereLight`], an area light (feature `area-lights`).";
        Disk(DiskLight) if "area-lights", "[`DiskLight`], an area light (feature `area-lights`).";
        Quad(QuadLight) if "area-lights", "[`QuadLight`], an area light (feature `area-lights`).";
    }
}

light_kind! {
    /// One light of any of the five punctual models, for a [`LightSet`](crate::LightSet)
    /// that links no area-light code ([`SceneLight`]). Non-exhaustive, as [`Light`].
    PunctualLight {
        Directional(DirectionalLight), "[`DirectionalLight`].";
        Point(PointLight), "[`PointLight`].";
        Spot(SpotLight), "[`SpotLight`], on a point light.";
        DirectionalSpot(DirectionalSpotLight), "[`DirectionalSpotLight`], on a directional light.";
        Cosine(CosineLight), "[`CosineLight`].";
    }
}

impl<S: Scalar> From<PunctualLight<S>> for Light<S> {
    /// The same light, as any light.
    fn from(l: PunctualLight<S>) -> Self {
        match l {
            PunctualLight::Directional(l) => l.into(),
            PunctualLight::Point(l) => l.into(),
            PunctualLight::Spot(l) => l.into(),
            PunctualLight::DirectionalSpot(l) => l.into(),
            PunctualLight::Cosine(l) => l.into(),
        }
    }
}

impl<S: Scalar> TryFrom<Light<S>> for PunctualLight<S> {
    /// An area light, given back.
    type Error = Light<S>;

    /// The same light if it is punctual.
    ///
    /// ```
    /// use lightcore::{DirectionalLight, Light, PunctualLight};
    /// let sun: Light<f32> = DirectionalLight::new([0.0, 1.0, 0.0], [1.0; 3]).unwrap().into();
    /// assert!(PunctualLight::try_from(sun).is_ok());
    /// ```
    fn try_from(l: Light<S>) -> Result<Self, Light<S>> {
        match l {
            Light::Directional(l) => Ok(l.into()),
            Light::Point(l) => Ok(l.into()),
            Light::Spot(l) => Ok(l.into()),
            Light::DirectionalSpot(l) => Ok(l.into()),
            Light::Cosine(l) => Ok(l.into()),
            #[cfg(feature = "area-lights")]
            other => Err(other),
        }
    }
}

/// `(l * md) · diffuse + (l * ms) · specular` from a light's factors, as every shading path
/// adds them.
fn reflected<S: Scalar>(
    light: &impl Dispatch<S>,
    material: &Material<S>,
    point: &SurfacePoint<S>,
) -> Rgb<S> {
    let (md, ms) = material_colors(material);
    let specular = material.specular();
    let f = light.factors_at(point, &specular);
    let l = light.light_color();
    let diffuse = ColorProduct::new(l, md).times(f.diffuse, f.pow2);
    match specular {
        Specular::None => diffuse,
        _ => diffuse + ColorProduct::new(l, ms).times(f.specular, f.pow2),
    }
}

/// The punctual models without a reach: the batch runs [`accumulate_punctual`] on them.
macro_rules! dispatch_punctual {
    ($($model:ident => $factors:expr),*) => {$(
        impl<S: Scalar> Dispatch<S> for $model<S> {
            #[inline(always)]
            fn light_color(&self) -> Rgb<S> {
                self.color()
            }

            #[inline(always)]
            fn factors_at(&self, point: &SurfacePoint<S>, specular: &Specular<S>) -> Factors<S> {
                #[allow(clippy::redundant_closure_call)]
                ($factors)(self, point, specular)
            }

            fn accumulate(
                &self,
                points: &SurfacePoints<'_, S>,
                n: usize,
                out: [&mut [S]; 3],
                lmd: ColorProduct<S>,
                lms: ColorProduct<S>,
                specular: &Specular<S>,
            ) {
                accumulate_punctual(points, n, out, lmd, lms, specular, self)
            }
        }
    )*};
}
dispatch_punctual!(
    // k = 1: no product by it (in fixed point a product is a routine on some cores).
    DirectionalLight => |l: &DirectionalLight<S>, p: &SurfacePoint<S>, s| unit_punctual(l.direction(), p, s),
    DirectionalSpotLight => |l: &DirectionalSpotLight<S>, p: &SurfacePoint<S>, s| punctual(l.toward(p.position), p, s),
    CosineLight => |l: &CosineLight<S>, p: &SurfacePoint<S>, s| punctual(l.toward(p.position), p, s)
);

/// Point and spot lights: the batch chooses the loop by the light's reach.
macro_rules! dispatch_positional {
    ($($model:ident),*) => {$(
        impl<S: Scalar> Dispatch<S> for $model<S> {
            #[inline(always)]
            fn light_color(&self) -> Rgb<S> {
                self.color()
            }

            #[inline(always)]
            fn factors_at(&self, point: &SurfacePoint<S>, specular: &Specular<S>) -> Factors<S> {
                punctual(Positional::toward(self, point.position), point, specular)
            }

            fn accumulate(
                &self,
                points: &SurfacePoints<'_, S>,
                n: usize,
                out: [&mut [S]; 3],
                lmd: ColorProduct<S>,
                lms: ColorProduct<S>,
                specular: &Specular<S>,
            ) {
                accumulate_reaching(points, n, out, lmd, lms, specular, *self, self.range_window())
            }
        }
    )*};
}
dispatch_positional!(PointLight, SpotLight);

/// The area lights: their own factors, point by point in the batch.
#[cfg(feature = "area-lights")]
macro_rules! dispatch_area {
    ($($model:ident),*) => {$(
        impl<S: Scalar> Dispatch<S> for $model<S> {
            #[inline(always)]
            fn light_color(&self) -> Rgb<S> {
                self.color()
            }

            #[inline(always)]
            fn factors_at(&self, point: &SurfacePoint<S>, specular: &Specular<S>) -> Factors<S> {
                Factors::from_area(self.factors(point, specular))
            }

            fn accumulate(
                &self,
                points: &SurfacePoints<'_, S>,
                n: usize,
                out: [&mut [S]; 3],
                lmd: ColorProduct<S>,
                lms: ColorProduct<S>,
                specular: &Specular<S>,
            ) {
                crate::shader::accumulate(points, n, out, lmd, lms, specular, |p| {
                    self.factors_at(p, specular)
                })
            }
        }
    )*};
}
#[cfg(feature = "area-lights")]
dispatch_area!(SphereLight, DiskLight, QuadLight);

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
pub struct Factors<S: Scalar> {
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
pub(crate) fn shade_point<'a, S: Scalar + 'a, L: Dispatch<S> + 'a>(
    products: impl IntoIterator<Item = (&'a L, (ColorProduct<S>, ColorProduct<S>))>,
    constant: &Ambient<S>,
    specular: &Specular<S>,
    point: &SurfacePoint<S>,
) -> Rgb<S> {
    let mut sum = constant.at(point.normal);
    for (light, (lmd, lms)) in products {
        let f = light.factors_at(point, specular);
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
