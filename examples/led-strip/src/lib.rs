//! A spot light sweeping along a 60-LED strip: the frames, shaded with lightcore's fixed-point
//! backend (no FPU needed), to linear PWM codes through [`LedOutput`] (dithered over frames,
//! within a 1 A power budget), written through `smart_leds_trait::SmartLedsWrite`.
//!
//! The strip lies along x, one LED every 1/60 of a unit, facing up (+y). A spot 0.25 above it
//! swings back and forth; a dim cosine light fills from one end. The scene, the material and
//! the LEDs' surface points are constants made at compile time, and each frame moves the spot
//! in integers: on a core without an FPU no float is linked (`scripts/firmware.sh` checks the
//! firmware built from this, under QEMU, for soft-float symbols).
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
    Ambient, Cone, CosineLight, Decay, Fx, LedOutput, LightSet, Material, PunctualLight, Rgb,
    Shader, SpotLight, SurfacePoint, Vec3, unwrap_const,
};
use smart_leds_trait::SmartLedsWrite;

/// LEDs on the strip.
pub const LEDS: usize = 60;
/// Frames in one back-and-forth sweep.
pub const FRAMES: u32 = 120;

// The scene is made at compile time (`new_const`): the firmware links no float, although
// the values are written as decimals.

/// The swinging spot as it starts, 0.25 above the first end of the strip, aimed straight
/// down; each frame moves it ([`SpotLight::set_position`]).
const SPOT: SpotLight<Fx> = unwrap_const!(SpotLight::new_const(
    [0.05, 0.25, 0.0],
    [0.0, -1.0, 0.0],
    [1.2, 0.55, 0.15],
    unwrap_const!(Cone::new_const(0.97, 0.8)),
    unwrap_const!(Decay::new_const(2, 0.25)),
));

/// A dim blue fill from beyond one end.
const FILL: CosineLight<Fx> = unwrap_const!(CosineLight::aimed_at_const(
    [-0.2, 0.3, 0.0],
    [0.3, 0.0, 0.0],
    [0.05, 0.12, 0.3]
));

/// A white matte surface.
const MATTE: Material<Fx> = unwrap_const!(Material::lambert_const([1.0; 3]));

/// The LEDs as surface points: along x, one every 1/60 of a unit, facing up and seen from
/// above.
const POINTS: [SurfacePoint<Fx>; LEDS] = {
    const UP: [f32; 3] = [0.0, 1.0, 0.0];
    let mut points = [SurfacePoint::new_const([0.0; 3], UP, UP); LEDS];
    let mut i = 0;
    while i < LEDS {
        let x = (i as f32 + 0.5) / LEDS as f32;
        points[i] = SurfacePoint::new_const([x, 0.0, 0.0], UP, UP);
        i += 1;
    }
    points
};

/// The spot's x in frame `t`: a triangle wave from 0.05 to 0.95 and back, in 60 steps of
/// 0.015 each way, in integers.
fn spot_x(t: u32) -> Fx {
    const START: Fx = Fx::from_f32(0.05);
    const STEP: Fx = Fx::from_f32(0.015);
    let k = (t % FRAMES) as i32;
    let steps = if k < 60 { k } else { 120 - k };
    START + STEP * Fx::from_bits(steps << 20)
}

/// The lights of frame `t`.
fn lights(t: u32) -> LightSet<Fx, 2, PunctualLight<Fx>> {
    let mut spot = SPOT;
    let at = SPOT.position();
    // Within range (x in [0.05, 0.95]): never refused.
    let _ = spot.set_position(Vec3::new(spot_x(t), at.y, at.z));
    LightSet::from_lights(
        [PunctualLight::Spot(spot), PunctualLight::Cosine(FILL)],
        Ambient::Constant(Rgb::BLACK),
    )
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
    let set = lights(t);
    let shader = Shader::new(&set, &MATTE);
    let light = POINTS.map(|p| shader.shade(&p));
    let mut codes = [[0u8; 3]; LEDS];
    output.write(&light, &mut codes);
    codes.map(|[r, g, b]| RGB8::new(r, g, b))
}

/// A checksum of frames `0..frames` (FNV-1a over every code), to compare the firmware's
/// frames with the host's.
#[must_use]
pub fn checksum(frames: u32) -> u32 {
    let mut output = output();
    let mut hash = 0x811C_9DC5u32;
    for t in 0..frames {
        for led in frame(&mut output, t) {
            for byte in [led.r, led.g, led.b] {
                hash = (hash ^ byte as u32).wrapping_mul(0x0100_0193);
            }
        }
    }
    hash
}

/// Shows frame `t` on a strip through any `smart-leds` driver (ws2812-pio, ws2812-spi, ...).
pub fn show<W>(strip: &mut W, output: &mut LedOutput<LEDS>, t: u32) -> Result<(), W::Error>
where
    W: SmartLedsWrite<Color = RGB8>,
{
    strip.write(frame(output, t))
}
