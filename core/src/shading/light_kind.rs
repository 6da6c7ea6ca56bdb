//! The kinds of light a [`LightSet`](crate::LightSet) holds: [`Light`], any of the eight
//! models, [`PunctualLight`], any of the five punctual ones, or one model alone; and the
//! per-point factors every shading path computes from them.

#[cfg(feature = "area-lights")]
use crate::area::{DiskLight, QuadLight, SphereLight};
use crate::brdf::{Material, Specular, SurfacePoint};
use crate::light::Factors;
use crate::light::{
    CosineLight, DirectionalLight, DirectionalSpotLight, Illumination, LightModel, PointLight,
    SpotLight,
};
use crate::number::{ColorProduct, Rgb, Scalar, Vec3};
use crate::shading::kernel::{Batch, Dispatch, Incidence, material_colors};
use core::convert::Infallible;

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
        $name:ident($area:ty) {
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

            type Area = $area;

            #[inline(always)]
            fn incidence(&self, point: &SurfacePoint<S>, specular: &Specular<S>) -> Incidence<S, $area> {
                match self {
                    $($(#[cfg(feature = $feature)])? $name::$variant(l) => l.incidence(point, specular).widen(),)*
                }
            }

            // One loop per light model, chosen once per light: each loop is then the model's
            // own code, which the compiler keeps tight (a match per pixel would not be).
            fn accumulate(&self, batch: Batch<'_, '_, S>) {
                match self {
                    $($(#[cfg(feature = $feature)])? $name::$variant(l) => l.accumulate(batch),)*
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
    Light(Factors<S>) {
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
    PunctualLight(Infallible) {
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
