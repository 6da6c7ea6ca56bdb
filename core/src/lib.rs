//! # lightcore
//!
//! The classic real-time light models and BRDFs, summed over a set of lights as in the
//! scan-line form of the rendering equation,
//!
//! ```text
//! L(x, wr) = Le + La * ma + Σ_l L(l, lx) * fr(x, lx, wr)
//! ```
//!
//! in `f32` and in fixed point, with no allocation and no panics, for microcontrollers,
//! WebAssembly and the host alike.
//!
//! | light model (file) | `lx` | `L(l, lx)` |
//! | --- | --- | --- |
//! | [`DirectionalLight`] (`directional.rs`) | `d` | `l` |
//! | [`PointLight`] (`point.rs`) | `(p − x)/\|p − x\|` | `l · (g/\|p − x\|)^beta` |
//! | [`SpotLight`] (`spot.rs`) | `(p − x)/\|p − x\|` | `l · (g/\|p − x\|)^beta · clamp((lx . d − c_out)/(c_in − c_out))` |
//! | [`DirectionalSpotLight`] (`directional_spot.rs`) | `d` | `l · clamp(((p − x)/\|p − x\| . d − c_out)/(c_in − c_out))` |
//! | [`CosineLight`] (`cosine.rs`) | `(p − x)/\|p − x\|` | `l · clamp(lx . d)` |
//!
//! The area lights integrate over their surface, `∫ Le · fr(x, lx, wr) dω`, which no single
//! `lx` gives ([`LightModel::reflected`]); each has a radiance `Le` that makes it, from afar,
//! the point light of colour `l` and target distance `g`:
//!
//! | area light (file) | diffuse (Lambert) | specular (Phong, Blinn) |
//! | --- | --- | --- |
//! | [`SphereLight`] (`sphere.rs`) | exact above the horizon, UE4's wrap where it cuts the sphere | representative point, normalised |
//! | [`DiskLight`] (`disk.rs`) | exact vector irradiance; the wrap of the sphere with the same one at the horizon | representative point, normalised |
//! | [`QuadLight`] (`quad.rs`) | Lambert's polygon formula, clipped to the horizon: exact | representative point, normalised |
//!
//! | BRDF (file) | `fr` |
//! | --- | --- |
//! | [`Lambert`] (`lambert.rs`) | `md · clamp(lx . n)` |
//! | [`Phong`] (`phong.rs`) | `ms · clamp(wr . r)^gamma`, `r = 2 (lx . n) n − lx` |
//! | [`Blinn`] (`blinn.rs`) | `ms · clamp(n . h)^gamma`, `h = (lx + wr)/\|lx + wr\|` |
//!
//! Every light direction points **toward** the light; spot lights take the direction they
//! shine in (or a target) and store the axis the formula needs.
//!
//! ```
//! use lightcore::{Cone, Decay, Encoding, Fx, LightSet, Material, PointLight, Scalar, SpotLight, SurfacePoint};
//!
//! fn scene<S: lightcore::Scalar>() -> Result<(LightSet<S, 4>, Material<S>), lightcore::Error> {
//!     let mut lights = LightSet::new();
//!     lights.push(PointLight::new([0.0, 3.0, 1.0], [2.0, 2.0, 2.0], Decay::inverse_squared(2.0)?)?)?;
//!     lights.push(SpotLight::aimed_at([2.0, 4.0, 0.0], [0.0; 3], [1.0, 0.8, 0.5],
//!         Cone::new(0.95, 0.85)?, Decay::CONSTANT)?)?;
//!     let material = Material::lambert([0.6, 0.6, 0.6])?.with_blinn([0.4; 3], 32)?;
//!     Ok((lights, material))
//! }
//!
//! // The same scene in both backends.
//! let (lights, material) = scene::<f32>().unwrap();
//! let c = lights.shade(&material, &SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 0.6, 0.8]));
//!
//! let (lights_fx, material_fx) = scene::<Fx>().unwrap();
//! let c_fx = lights_fx.shade(&material_fx, &SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 0.6, 0.8]));
//!
//! assert!((c.r - c_fx.r.to_f64() as f32).abs() < 1.0 / 512.0);
//! assert_eq!(c.to_rgb8(Encoding::Srgb), c_fx.to_rgb8(Encoding::Srgb));
//! ```
//!
//! ## Backends
//! Each formula is written once, generic over [`Scalar`]:
//! - `f32` ([`float`]): for cores with an FPU, the host and wasm.
//! - [`Fx`] ([`fixed_point`]): saturating Q12.20 for cores without an FPU or divider; the same
//!   bits on every target. Its domain (coordinates, distances, colours) is in [`fixed_point`].
//!
//! What does not depend on the shaded point is computed when a light is built (unit
//! directions, `1/(c_in − c_out)`), so the per-point work is one inverse square root per
//! positional light (plus one for Blinn's half vector) and no division. The area lights take
//! more (a sphere about five inverse square roots, a quad with its clipping up to a dozen)
//! and no division either: their reciprocals come from [`Scalar::inv_sqrt`]. To shade many points
//! with one material, [`Shader`] also computes the colour products `l * md`, `l * ms` and the
//! constant `Le + La * ma` once. The decay is computed per point as `(g · (1/|p − x|))^beta`
//! rather than from a precomputed `g^beta`: in fixed point `g^beta` overflows for `g > 45` and
//! `(1/d)^2` loses its bits far from the light, while the inverse length is there anyway.
//!
//! ## Accuracy
//! Measured against the f64 formulas by `lightcore-host-tests`, which asserts, absolute for
//! values up to 1 and relative above (for the area lights, against the f64 form of their
//! approximations; how close those come to the integral is on each area light's page):
//! - `f32`: within 1e-5, plus `4 · 2^-24 · A` where the formula amplifies the rounding of a
//!   cosine by `A` (a strong light in a narrow cone, a high specular exponent);
//! - `Fx`: within 2^-9, plus `4 · 2^-20 · A`, for `c_in − c_out ≥ 0.01` and exponents up to 256;
//!   the plain 2^-9 holds for every BRDF and for every light up to strength 1;
//! - encoded to 8 bits, `Fx` equals the f64 result in at least 99% of cases and is never more
//!   than one code away.
//!
//! The backends' pages ([`float`], [`fixed_point`]) give the domains and the details; docs/ACCURACY.md
//! gives the measured figures.
//!
//! ## Errors and edges
//! Constructors refuse bad parameters with an [`Error`] that names the [`Parameter`] and the
//! [`Reason`]. Shading accepts anything and returns a finite, non-negative colour
//! ([`shade_with`] lists the edge cases).
//!
//! ## Features
//! - `area-lights` (default): [`SphereLight`], [`DiskLight`] and [`QuadLight`]. A light set of
//!   [`Light`]s then links their code, used or not (BENCHMARKS.md gives the flash it takes); a
//!   set of [`PunctualLight`]s, or of one model ([`SceneLight`]), links none of it.
//! - `std`: the f32 inverse square root from std's `f32::sqrt` (the CPU's square root
//!   instruction, vectorised in [`Shader::shade_batch`]), for hosts and wasm32 programs that
//!   have std: faster there, and within the same bounds. Not for a `no_std` binary (firmware,
//!   a wasm module with its own panic handler); fixed point is unchanged.
//! - `defmt`: `defmt::Format` on every public type.
//! - `glam`: conversions between [`Vec3`] and `glam::Vec3`.
//! - `rgb`: `Rgb::to_rgb8_pixel`, giving the `rgb` crate's `RGB8` that `smart-leds` takes.
//! - `embedded-graphics`: `From` conversions to embedded-graphics' `Rgb565`, `Bgr565` and
//!   `Rgb888` (sRGB-encoded).
#![cfg_attr(not(test), no_std)]
// docs.rs (nightly) marks what each feature adds.
#![cfg_attr(docsrs, feature(doc_cfg))]
// `RUSTFLAGS="--cfg lightcore_float_math"` on a nightly compiler: the f32 inverse square root
// from the hardware square root (see `float`). A cfg, not a feature, so that
// `--all-features` stays buildable on stable.
#![cfg_attr(lightcore_float_math, feature(core_float_math))]
#![forbid(unsafe_code)]
#![warn(missing_docs)]

// `std`: only for `f32::sqrt` (the f32 inverse square root, see `float`).
#[cfg(all(feature = "std", not(test)))]
extern crate std;

/// The crate README's example (crates.io shows it), compiled and run as a doc test. (The
/// repository's README is tested by `lightcore-host-tests`: the package holds only this one.)
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;

/// The names most programs use, to import at once: `use lightcore::prelude::*;`.
///
/// ```
/// use lightcore::prelude::*;
/// let set = LightSet::<f32, 1>::new();
/// assert!(set.is_empty());
/// ```
pub mod prelude {
    pub use crate::{
        Ambient, Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, Encoding, Error,
        Fx, LedOutput, Light, LightModel, LightSet, Material, PointLight, PunctualLight,
        RangeWindow, Rgb, Scalar, Shader, SpotLight, SurfacePoint, SurfacePoints, Vec3,
        unwrap_const,
    };
    #[cfg(feature = "area-lights")]
    pub use crate::{DiskLight, QuadLight, SphereLight};
}

// The layers, each using only those above it in this list.
#[cfg(feature = "area-lights")]
pub(crate) mod area;
pub(crate) mod brdf;
pub(crate) mod error;
pub(crate) mod light;
pub(crate) mod number;
pub(crate) mod output;
pub(crate) mod shading;

#[cfg(feature = "area-lights")]
pub use area::{DiskLight, QuadLight, SphereLight};
pub use brdf::{Blinn, Brdf, Lambert, MAX_EXPONENT, Material, Phong, Specular, SurfacePoint};
pub use error::{Error, Parameter, Reason};
pub use light::{
    Ambient, Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, HemisphereAmbient,
    Illumination, LightModel, PointLight, RangeWindow, SpotLight,
};
pub use number::{
    ColorInput, Fx, NumberInput, Rgb, Scalar, Vec3, VectorInput, fixed_point, float, powi,
};
pub use output::{Encoding, LedOutput};
pub use shading::{
    Light, LightSet, PunctualLight, SceneLight, Shader, SurfacePoints, shade_with, shade_with_brdf,
};

/// The `rgb` crate (feature `rgb`), whose `RGB8` [`Rgb::to_rgb8_pixel`] returns: re-exported so
/// that a firmware names the same version lightcore uses.
#[cfg(feature = "rgb")]
pub use rgb;

/// The value of a `Result` from a `new_const` constructor, in a `const` or `static`: a
/// refused parameter stops the build with the parameter's name (at run time it would panic,
/// so use it in constants only).
///
/// ```
/// use lightcore::{unwrap_const, DirectionalLight, Fx};
/// const SUN: DirectionalLight<Fx> = unwrap_const!(DirectionalLight::new_const([0.0, 1.0, 0.0], [1.0; 3]));
/// ```
///
/// ```compile_fail
/// use lightcore::{unwrap_const, DirectionalLight, Fx};
/// // error: evaluation of constant value failed: "l (light colour)"
/// const DARK: DirectionalLight<Fx> = unwrap_const!(DirectionalLight::new_const([0.0, 1.0, 0.0], [-1.0; 3]));
/// ```
#[macro_export]
macro_rules! unwrap_const {
    ($result:expr) => {
        match $result {
            Ok(value) => value,
            Err(error) => panic!("{}", error.parameter.name()),
        }
    };
}
