//! Proves lightcore against an independent f64 implementation of CONVENTIONS.md.
//!
//! - [`reference`]: the f64 formulas, written from CONVENTIONS.md, sharing no code with lightcore.
//! - [`params`]: light and material parameters as users write them; the boundary types.
//! - [`domain`]: the documented input domain, as proptest strategies.
//! - [`measure`]: one case through both, and the error measure of the bounds.
//!
//! The bounds asserted by the tests in `tests/` are the constants below; `cargo run -p
//! lightcore-host-tests --release --bin error-report` prints the measured figures README quotes.

pub mod domain;
pub mod measure;
pub mod params;
pub mod reference;

use measure::Bound;

/// The f32 bound: `|f32 − f64| ≤ 1e-5 · max(1, |f64|) + 4 · 2^-24 · A`.
///
/// 1e-5 is the bound asked for; the second term is what f32 cannot avoid where the formula
/// amplifies the rounding of a cosine (a narrow cone under a strong light, a high specular
/// exponent): `A` is [`reference::amplification`], and 4 · 2^-24 is four roundings of a
/// cosine. Wherever `A ≤ 40` the bound is within 2e-5; it is the plain 1e-5 where `A = 0`.
pub const F32_BOUND: Bound = Bound {
    base: 1e-5,
    per_unit: 4.0 / 16_777_216.0,
};

/// The fixed-point bound: 2^-9, absolute up to 1 and relative above, over the whole
/// domain (cones with `c_in − c_out ≥ 0.01`, exponents up to 256).
pub const FX_BOUND: Bound = Bound {
    base: 1.0 / 512.0,
    per_unit: 0.0,
};
