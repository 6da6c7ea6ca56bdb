//! A spot light sweeping along a 60-LED strip: the frames, shaded with lightcore's fixed-point
//! backend (no FPU needed), to linear PWM codes through [`LedOutput`] (dithered over frames,
//! within a 1 A power budget), written through `smart_leds_trait::SmartLedsWrite`.
//!
//! The strip lies along x, one LED every 1/60 of a unit, facing up (+y). A spot 0.25 above it
//! swings back and forth; a dim cosine light fills from one end.
//!
//! ```
//! let mut output = lightcore_led_strip::output();
//! let frame = lightcore_led_strip::frame(&mut output, 0);
//! assert_eq!(frame.len(), lightcore_led_strip::LEDS);
//! ```
#![no_std]
#![forbid(unsafe_code)]

use lightcore::rgb::RGB8;
use lightcore::{
    Cone, CosineLight, Decay, Fx, LedOutput, LightSet, Material, Rgb, Scalar, SpotLight,
    SurfacePoint,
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

/// The output stage of this strip: WS2812s draw about 20 mA per channel at full, and the
/// strip is on a 1 A supply (white at full would draw 3.6 A).
#[must_use]
pub const fn output() -> LedOutput<LEDS> {
    LedOutput::new().with_power_budget([20; 3], 1000)
}

/// The 60 PWM codes of frame `t`: linear light to linear codes (a WS2812's light is linear in
/// its duty cycle), dithered across frames by `output`, which carries each LED's remainder.
pub fn frame(output: &mut LedOutput<LEDS>, t: u32) -> [RGB8; LEDS] {
    let mut light = [Rgb::new(Fx::ZERO, Fx::ZERO, Fx::ZERO); LEDS];
    if let (Some(set), Ok(matte)) = (lights(t), Material::<Fx>::lambert([1.0, 1.0, 1.0])) {
        for (i, led) in light.iter_mut().enumerate() {
            let x = (i as f32 + 0.5) / LEDS as f32;
            let p = SurfacePoint::from_f32([x, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
            *led = set.shade(&matte, &p);
        }
    }
    let mut codes = [[0u8; 3]; LEDS];
    output.write(&light, &mut codes);
    codes.map(|[r, g, b]| RGB8::new(r, g, b))
}

/// Shows frame `t` on a strip through any `smart-leds` driver (ws2812-pio, ws2812-spi, ...).
pub fn show<W>(strip: &mut W, output: &mut LedOutput<LEDS>, t: u32) -> Result<(), W::Error>
where
    W: SmartLedsWrite<Color = RGB8>,
{
    strip.write(frame(output, t))
}
