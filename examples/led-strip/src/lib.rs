//! A spot light sweeping along a 60-LED strip: the frames, shaded with lightcore's fixed-point
//! backend (no FPU needed), gamma-corrected, written through `smart_leds_trait::SmartLedsWrite`.
//!
//! The strip lies along x, one LED every 1/60 of a unit, facing up (+y). A spot 0.25 above it
//! swings back and forth; a dim cosine light fills from one end.
//!
//! ```
//! let frame = lightcore_led_strip::frame(0);
//! assert_eq!(frame.len(), lightcore_led_strip::LEDS);
//! ```
#![no_std]
#![forbid(unsafe_code)]

use lightcore::rgb::RGB8;
use lightcore::{
    Cone, CosineLight, Decay, Encoding, Fx, LightSet, Material, SpotLight, SurfacePoint,
};
use smart_leds_trait::SmartLedsWrite;

/// LEDs on the strip.
pub const LEDS: usize = 60;
/// Frames in one back-and-forth sweep.
pub const FRAMES: u32 = 120;

/// Where the spot is in frame `t`: a triangle wave from one end of the strip to the other.
fn spot_x(t: u32) -> f32 {
    let phase = (t % FRAMES) as f32 / FRAMES as f32 * 2.0;
    let tri = if phase < 1.0 { phase } else { 2.0 - phase };
    0.05 + 0.9 * tri
}

/// The lights of frame `t`, or `None` if a constructor refused (it does not, for these values).
fn lights(t: u32) -> Option<LightSet<Fx, 2>> {
    let x = spot_x(t);
    let mut set = LightSet::new();
    let cone = Cone::new(0.97, 0.8).ok()?;
    set.push(
        SpotLight::aimed_at(
            [x, 0.25, 0.0],
            [x, 0.0, 0.0],
            [1.2, 0.55, 0.15],
            cone,
            Decay::inverse_squared(0.25).ok()?,
        )
        .ok()?,
    )
    .ok()?;
    set.push(CosineLight::aimed_at([-0.2, 0.3, 0.0], [0.3, 0.0, 0.0], [0.05, 0.12, 0.3]).ok()?)
        .ok()?;
    Some(set)
}

/// The 60 colours of frame `t`, gamma-corrected for WS2812 LEDs.
pub fn frame(t: u32) -> [RGB8; LEDS] {
    let mut out = [RGB8::default(); LEDS];
    let (Some(set), Ok(matte)) = (lights(t), Material::<Fx>::lambert([1.0, 1.0, 1.0])) else {
        return out;
    };
    for (i, led) in out.iter_mut().enumerate() {
        let x = (i as f32 + 0.5) / LEDS as f32;
        let p = SurfacePoint::from_f32([x, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
        *led = set.shade(&matte, &p).to_rgb8_pixel(Encoding::Gamma22);
    }
    out
}

/// Shows frame `t` on a strip through any `smart-leds` driver (ws2812-pio, ws2812-spi, ...).
pub fn show<W>(strip: &mut W, t: u32) -> Result<(), W::Error>
where
    W: SmartLedsWrite<Color = RGB8>,
{
    strip.write(frame(t))
}
