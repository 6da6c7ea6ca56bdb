//! Output for real devices: 8-bit codes ([`Encoding`]), an LED strip's stage ([`LedOutput`])
//! and, with the feature `embedded-graphics`, display colours. The top layer: it takes the
//! linear colours shading gives.

#[cfg(feature = "embedded-graphics")]
pub(crate) mod display;
pub(crate) mod encode;
pub(crate) mod led;

pub use encode::Encoding;
pub use led::LedOutput;
