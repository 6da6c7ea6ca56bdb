//! Proves lightcore against an independent f64 implementation of CONVENTIONS.md.
//!
//! - [`reference`]: the f64 formulas, written from CONVENTIONS.md, sharing no code with lightcore.
//! - [`params`]: light and material parameters as users write them; the boundary types.
//! - [`domain`]: the documented input domain, as proptest strategies.
//! - [`measure`]: one case through both, and the error measure of the bounds.
//! - [`golden`]: the golden cases, the fixture of fixed-point bits every target reproduces.
//! - [`scene_json`]: a light as a scene file (and the fixture) writes it, read as [`params`].
//!
//! The bounds asserted by the tests in `tests/` are the constants below; `cargo run -p
//! lightcore-host-tests --release --bin error-report` prints the measured figures README quotes.

/// The repository README's example, compiled and run as a doc test (lightcore's own doc
/// tests hold the crate README's: the published package has only that one).
#[cfg(doctest)]
#[doc = include_str!("../../README.md")]
pub struct ReadmeDoctests;

/// docs/FIRMWARE.md's examples (the scene made at compile time), compiled and run.
#[cfg(doctest)]
#[doc = include_str!("../../docs/FIRMWARE.md")]
pub struct FirmwareDocDoctests;

pub mod accepted;
pub mod area;
pub mod domain;
pub mod golden;
pub mod measure;
/// Light and material parameters: the `lightcore-params` crate (no_std, shared with the firmware).
pub use lightcore_params as params;
pub mod reference;
pub mod scene_json;

use measure::Bound;

/// The f32 bound: `|f32 − f64| ≤ 1e-5 · max(1, |f64|) + 4 · 2^-24 · A`.
///
/// 1e-5 is the bound asked for; the second term is what f32 cannot avoid where the formula
/// amplifies the rounding of a cosine (a narrow cone under a strong light, a high specular
/// exponent): `A` is [`reference::amplification`], and 4 · 2^-24 is four roundings of a
/// cosine. Wherever `A ≤ 40` the bound is within 2e-5; it is the plain 1e-5 where `A = 0`
/// (directional and point lights, Lambert).
pub const F32_BOUND: Bound = Bound {
    base: 1e-5,
    per_unit: 4.0 / 16_777_216.0,
};

/// The f32 bound over the whole accepted domain ([`measure::contract_share`]):
/// `1e-5 · max(1, |f64|) + 6 · 2^-24 · (A + H)`.
///
/// Six roundings of a cosine rather than [`F32_BOUND`]'s four: near its peak Phong's cosine
/// `wr . (2 (lx . n) n − lx)` carries the rounding of `lx` (its length within about 1.3
/// units of 1), of `lx . n`, of the three products and differences of the mirror vector and
/// of the last dot product, about five units at worst. A cosine light with Phong of exponent
/// 326 used 4.8 (found by a seeded run of `differential-report` with `std`, 2026-12-24:
/// `exactness::a_phong_highlight_in_f32_keeps_the_whole_domain_bound`), 1.05 times a bound
/// of four.
pub const F32_WHOLE_DOMAIN: Bound = Bound {
    base: 1e-5,
    per_unit: 6.0 / 16_777_216.0,
};

/// The fixed-point bound: `|fixed − f64| ≤ 2^-9 · max(1, |f64|) + 4 · 2^-20 · A`, over the
/// domain (cones with `c_in − c_out ≥ 0.01`, exponents up to 256).
///
/// 2^-9 is the bound asked for. A cosine in Q12.20 carries a few 2^-20 of rounding (and the
/// inputs' own quantisation), which a strong light in a narrow cone multiplies by `A`: a
/// light of 100 in a cone of width 0.02 has `A = 5000`. Wherever `A ≤ 100` (for example a
/// light of strength up to 1 in any cone of the domain) the bound is within 2^-9 + 4e-4.
pub const FX_BOUND: Bound = Bound {
    base: 1.0 / 512.0,
    per_unit: 4.0 / 1_048_576.0,
};

/// The fixed-point bound over the whole accepted domain ([`measure::contract_share`]):
/// `2^-9 · max(1, |f64|) + 6 · 2^-20 · (A + Q + H)`.
///
/// Six units of 2^-20 per unit of amplification rather than [`FX_BOUND`]'s four: with
/// exponents to 1024, `clamp(c)^gamma` by repeated squaring rounds each of its ten squarings
/// down by up to a unit, and each is magnified by the squarings after it: up to `2 · gamma`
/// units in all, beside the cosine's own four. (The 1 million cases of the long run use up to
/// 4.5 units.)
pub const FX_WHOLE_DOMAIN: Bound = Bound {
    base: 1.0 / 512.0,
    per_unit: 6.0 / 1_048_576.0,
};

/// The plain bounds, without the amplification allowance: the bounds asked for, asserted
/// where the formula does not amplify a cosine's rounding (or only a little).
pub const F32_PLAIN: Bound = Bound {
    base: 1e-5,
    per_unit: 0.0,
};

/// See [`F32_PLAIN`].
pub const FX_PLAIN: Bound = Bound {
    base: 1.0 / 512.0,
    per_unit: 0.0,
};
