//! Numbers: the [`Scalar`] contract and its two backends, `f32` ([`float`]) and fixed point
//! ([`Fx`], [`fixed_point`]); the vectors and colours written over them; and the inputs the
//! constructors accept. The bottom layer: it uses nothing of the crate but [`crate::error`].

pub(crate) mod color;
pub mod fixed_point;
pub mod float;
pub(crate) mod input;
pub(crate) mod scalar;
pub(crate) mod vec3;

pub(crate) use color::ColorProduct;
pub use color::Rgb;
pub use fixed_point::Fx;
pub use input::{ColorInput, NumberInput, VectorInput};
pub use scalar::{Scalar, powi};
pub use vec3::Vec3;

/// A xorshift64 generator starting at `state`, for the tests' reproducible draws of bits:
/// each call steps it, then gives it.
#[cfg(test)]
pub(crate) fn xorshift(mut state: u64) -> impl FnMut() -> u64 {
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    }
}
