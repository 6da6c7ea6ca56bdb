//! [`LightModel`]: what every light model computes, and [`Illumination`], its output.

pub(crate) mod ambient;
pub(crate) mod cone;
pub(crate) mod cosine;
pub(crate) mod decay;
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
pub use directional::DirectionalLight;
pub use directional_spot::DirectionalSpotLight;
pub use hemisphere::HemisphereAmbient;
pub use point::PointLight;
pub use range_window::RangeWindow;
pub use spot::SpotLight;

/// The accessors and setters the light models share, declared once: `light_fields!(Model,
/// "an f32 example", field ...)` writes them for `Model`, each with its doc and an example on
/// the example light, which has `p` (or `c`) at (0, 2, 0), an aim straight down, `l = 0.5`, a
/// cone (0.9, 0.8), `beta = 1`, `g = 2` and `R = 0.5`. The setters check as the constructors do
/// and leave the light unchanged when they refuse.
macro_rules! light_fields {
    ($model:ident, $example:literal, $($field:ident)*) => {
        $(crate::light::light_fields!(@$field $model $example);)*
    };
    // A getter: its doc and what its example asserts.
    (@get $model:ident $example:literal $name:ident: $ty:ty, $doc:literal, $check:expr) => {
        impl<S: crate::number::Scalar> $model<S> {
            #[doc = $doc]
            ///
            /// ```
            #[doc = concat!("let l: lightcore::", stringify!($model), "<f32> = ", $example, ";")]
            #[doc = concat!("assert_eq!(", $check, ");")]
            /// ```
            #[must_use]
            pub fn $name(&self) -> $ty {
                self.$name
            }
        }
    };
    // A setter: `$field` from the checked `$arg`, its example's call and the parameter a
    // refused value names.
    (@set $model:ident $example:literal $setter:ident($arg:ident: $input:ident) $field:ident = $value:expr, $param:ident,
        $doc:literal, $call:literal, $check:expr, $refused:literal) => {
        impl<S: crate::number::Scalar> $model<S> {
            #[doc = concat!($doc, " (refused as in [`", stringify!($model), "::new`]).")]
            ///
            /// ```
            #[doc = concat!("let mut l: lightcore::", stringify!($model), "<f32> = ", $example, ";")]
            #[doc = concat!("l.", stringify!($setter), "(", $call, ").unwrap();")]
            #[doc = concat!("assert_eq!(", $check, ");")]
            #[doc = concat!("assert_eq!(l.", stringify!($setter), "(", $refused, ").unwrap_err().parameter, lightcore::Parameter::", stringify!($param), ");")]
            /// ```
            pub fn $setter(
                &mut self,
                $arg: impl crate::number::$input<S>,
            ) -> Result<(), crate::error::Error> {
                self.$field = $value;
                Ok(())
            }
        }
    };
    (@position $model:ident $example:literal) => {
        crate::light::light_fields!(@point $model $example position set_position,
            "`p`, the light's position.", "Moves the light to `position`");
    };
    (@center $model:ident $example:literal) => {
        crate::light::light_fields!(@point $model $example center set_center,
            "`c`, the centre.", "Moves the light's centre to `center`");
    };
    // A point of the light (its position or centre), at (0, 2, 0) in the example.
    (@point $model:ident $example:literal $field:ident $setter:ident, $doc:literal, $moves:literal) => {
        crate::light::light_fields!(@get $model $example $field: crate::number::Vec3<S>,
            $doc, concat!("l.", stringify!($field), "(), lightcore::Vec3::new(0.0, 2.0, 0.0)"));
        crate::light::light_fields!(@set $model $example $setter($field: VectorInput)
            $field = crate::number::input::point($field, crate::error::Parameter::Position)?, Position,
            $moves, "[1.0, 4.0, 0.0]",
            concat!("l.", stringify!($field), "(), lightcore::Vec3::new(1.0, 4.0, 0.0)"), "[f32::NAN; 3]");
    };
    (@axis $model:ident $example:literal) => {
        crate::light::light_fields!(@get $model $example axis: crate::number::Vec3<S>,
            "`d`, the unit axis pointing from the lit area back toward the light (minus the aim).",
            "l.axis(), lightcore::Vec3::new(0.0, 1.0, 0.0)");
        crate::light::light_fields!(@set $model $example set_aim(aim: VectorInput)
            axis = crate::light::spot::axis(aim)?, Aim,
            "Aims the light in the direction `aim`, of any length", "[2.0, 0.0, 0.0]",
            "l.axis(), lightcore::Vec3::new(-1.0, 0.0, 0.0)", "[0.0; 3]");
    };
    (@color $model:ident $example:literal) => {
        crate::light::light_fields!(@get $model $example color: crate::number::Rgb<S>,
            "`l`, the light's colour.", "l.color(), lightcore::Rgb::new(0.5, 0.5, 0.5)");
        crate::light::light_fields!(@set $model $example set_color(color_l: ColorInput)
            color = crate::number::input::color(color_l, crate::error::Parameter::LightColor)?, LightColor,
            "Recolours the light", "[0.0, 1.0, 0.0]",
            "l.color(), lightcore::Rgb::new(0.0, 1.0, 0.0)", "[-1.0; 3]");
    };
    // A point or spot light's range window, and what `Positional` reads of the light (its
    // `shaped` is the model's own `shaped_by`).
    (@range $model:ident $example:literal) => {
        impl<S: crate::number::Scalar> $model<S> {
        /// The same light with range `r`: its intensity is multiplied by the [`RangeWindow`]
        /// `(clamp(1 − (|p − x|/r)^4))^2`, so it gives nothing from `|p − x| = r` on.
        ///
        /// Refused as [`RangeWindow::new`].
        ///
        /// ```
        /// use lightcore::{LightModel, Vec3};
        #[doc = concat!("let l: lightcore::", stringify!($model), "<f32> = ", $example, ";")]
        /// let ranged = l.with_range(1.0).unwrap();
        /// assert_eq!(ranged.illuminate(Vec3::new(0.0, 0.5, 0.0)).intensity.r, 0.0); // 1.5 away
        /// // Half the range away: l (g/d)^beta = 0.5 · 4, times (1 − 1/16)².
        /// let near = ranged.illuminate(Vec3::new(0.0, 1.5, 0.0)).intensity.r;
        /// assert!((near - 2.0 * (15.0f32 / 16.0).powi(2)).abs() < 1e-6);
        /// ```
        pub fn with_range(
            self,
            r: impl crate::number::NumberInput<S>,
        ) -> Result<Self, crate::error::Error> {
            Ok($model {
                window: Some(crate::light::RangeWindow::new(r)?),
                ..self
            })
        }

        /// The same light with the window `window` (for glTF's, [`RangeWindow::gltf`]).
        ///
        /// ```
        #[doc = concat!("let l: lightcore::", stringify!($model), "<f32> = ", $example, ";")]
        /// let gltf = l.with_window(lightcore::RangeWindow::gltf(10.0).unwrap());
        /// assert!(!gltf.range_window().unwrap().is_squared());
        /// ```
        #[must_use]
        pub fn with_window(self, window: crate::light::RangeWindow<S>) -> Self {
            $model {
                window: Some(window),
                ..self
            }
        }

        /// The range window, if the light has one.
        ///
        /// ```
        #[doc = concat!("let l: lightcore::", stringify!($model), "<f32> = ", $example, ";")]
        /// assert!(l.range_window().is_none());
        /// assert_eq!(l.with_range(5.0).unwrap().range_window().unwrap().range(), 5.0);
        /// ```
        #[must_use]
        pub fn range_window(&self) -> Option<crate::light::RangeWindow<S>> {
            self.window
        }
    }

    impl $model<crate::number::Fx> {
        #[doc = concat!("[`", stringify!($model), "::with_range`] as a `const fn`, in fixed point, from `f32` values: in a `const` or `static` it runs at compile time, so no float is linked for it, and [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The same checks and the same bits as [`", stringify!($model), "::with_range`].")]
        pub const fn with_range_const(self, r: f32) -> Result<Self, crate::error::Error> {
            Ok($model {
                window: Some(crate::number::input::attempt!(crate::light::RangeWindow::new_const(r))),
                ..self
            })
        }
    }

    impl<S: crate::number::Scalar> crate::light::point::Positional<S> for $model<S> {
        #[inline(always)]
        fn position(&self) -> crate::number::Vec3<S> {
            self.position
        }
        #[inline(always)]
        fn decay(&self) -> crate::light::Decay<S> {
            self.decay
        }
        #[inline(always)]
        fn window(&self) -> Option<&crate::light::RangeWindow<S>> {
            self.window.as_ref()
        }
        #[inline(always)]
        fn shaped(&self, k: S, direction: crate::number::Vec3<S>) -> S {
            self.shaped_by(k, direction)
        }
    }
    };
    (@cone $model:ident $example:literal) => {
        crate::light::light_fields!(@get $model $example cone: crate::light::Cone<S>,
            "The cone.", "(l.cone().inner_cosine(), l.cone().outer_cosine()), (0.9, 0.8)");
    };
    (@decay $model:ident $example:literal) => {
        crate::light::light_fields!(@get $model $example decay: crate::light::Decay<S>,
            "The decay.", "l.decay().beta(), 1");
    };
    (@radius $model:ident $example:literal) => {
        crate::light::light_fields!(@get $model $example radius: S, "`R`, the radius.", "l.radius(), 0.5");
    };
    (@target_distance $model:ident $example:literal) => {
        crate::light::light_fields!(@get $model $example target_distance: S,
            "`g`, the target distance.", "l.target_distance(), 2.0");
    };
}
pub(crate) use light_fields;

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
