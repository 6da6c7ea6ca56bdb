//! [`LedOutput`]: shaded colours to 8-bit PWM codes for an LED strip, as FastLED does it:
//! linear codes, global brightness, colour correction, a power budget and temporal dithering.

use crate::number::{Rgb, Scalar};

/// Half a code in Q16: where each LED's carried error starts, so that the codes of `n` frames
/// average to the light asked for within `1/(2n)` of a code.
const HALF_CODE: u16 = 1 << 15;

/// The output stage for `N` LEDs: linear light (what shading gives) to 8-bit PWM codes, in
/// integers only.
///
/// - **Linear PWM.** A WS2812's (or any PWM LED's) light is linear in its duty cycle, and
///   shading gives linear light, so the code is `255 · v`: no gamma curve. (Gamma tables of LED
///   libraries run the other way, to linearise colours given as perceptual codes: use
///   [`Rgb::from_srgb8`] for those.)
/// - **Brightness and colour correction**: `code = 255 · v · (b + 1)/256 · (c + 1)/256` per
///   channel, `b` the brightness and `c` the channel's correction (255: full).
/// - **A power budget**: with the current each channel of one LED draws at code 255 and a budget
///   for the strip, a frame that would draw more is scaled down uniformly to fit it (one integer
///   division per frame).
/// - **Temporal dithering**: the part of a code below 1 is carried to the next frame, per LED and
///   channel, so that dim light does not band: over `n` frames the codes average to the light
///   within `1/(2n)` of a code (plus 1/256 of a code, the resolution the stage computes in).
///
/// ```
/// use lightcore::{Fx, LedOutput, Rgb, Scalar};
/// let mut strip = LedOutput::<2>::new().with_brightness(127);
/// let frame = [Rgb::new(Fx::ONE, Fx::HALF, Fx::ZERO), Rgb::new(Fx::ZERO, Fx::ZERO, Fx::ONE)];
/// let mut codes = [[0u8; 3]; 2];
/// assert_eq!(strip.write(&frame, &mut codes), 2);
/// assert_eq!(codes[0], [128, 64, 0]); // half brightness: 255 · 1/2 and 255 · 1/4, dithered
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct LedOutput<const N: usize> {
    brightness: u8,
    correction: [u8; 3],
    milliamps: [u16; 3],
    budget: u32,
    carried: [[u16; 3]; N],
}

impl<const N: usize> Default for LedOutput<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> LedOutput<N> {
    /// Full brightness, no correction, no power budget, each LED's dither at half a code.
    ///
    /// ```
    /// static STRIP: lightcore::LedOutput<60> = lightcore::LedOutput::new();
    /// ```
    #[must_use]
    pub const fn new() -> Self {
        LedOutput {
            brightness: 255,
            correction: [255; 3],
            milliamps: [0; 3],
            budget: 0,
            carried: [[HALF_CODE; 3]; N],
        }
    }

    /// The global brightness, `b` in `(b + 1)/256`: 255 is full, 127 half.
    ///
    /// ```
    /// let dim = lightcore::LedOutput::<1>::new().with_brightness(63); // a quarter
    /// ```
    #[must_use]
    pub const fn with_brightness(mut self, brightness: u8) -> Self {
        self.brightness = brightness;
        self
    }

    /// Colour correction per channel, `c` in `(c + 1)/256` (255: none), for LEDs whose
    /// channels differ in strength. FastLED's "typical LED strip" correction is
    /// `[255, 176, 240]`.
    ///
    /// ```
    /// let strip = lightcore::LedOutput::<60>::new().with_correction([255, 176, 240]);
    /// ```
    #[must_use]
    pub const fn with_correction(mut self, correction: [u8; 3]) -> Self {
        self.correction = correction;
        self
    }

    /// A power budget: each channel of one LED draws `milliamps[c]` at code 255 (a WS2812:
    /// about 20 mA each), and the strip may draw at most `budget` mA in all (up to 2^20, a
    /// kiloampere); a frame that would draw more is scaled down to the budget (each code then
    /// within the dithering's half a code of it, which averages out over frames). 0 is none.
    ///
    /// ```
    /// // 60 LEDs on a 1 A supply: white at full would be 3.6 A.
    /// let strip = lightcore::LedOutput::<60>::new().with_power_budget([20; 3], 1000);
    /// ```
    #[must_use]
    pub const fn with_power_budget(mut self, milliamps: [u16; 3], budget: u32) -> Self {
        self.milliamps = milliamps;
        self.budget = if budget > 1 << 20 { 1 << 20 } else { budget };
        self
    }

    /// The brightness.
    #[must_use]
    pub const fn brightness(&self) -> u8 {
        self.brightness
    }

    /// Sets the brightness between frames.
    pub fn set_brightness(&mut self, brightness: u8) {
        self.brightness = brightness;
    }

    /// One frame: the codes of `min(colours.len(), out.len(), N)` LEDs into `out`, returning
    /// that count. Each colour is clamped to [0, 1] first (the strip cannot be brighter than its
    /// full code). Deterministic: the same frames give the same codes on every target.
    pub fn write<S: Scalar>(&mut self, colours: &[Rgb<S>], out: &mut [[u8; 3]]) -> usize {
        let n = colours.len().min(out.len()).min(N);
        let scale = |c: usize| {
            let b = self.brightness as u32 + 1;
            let k = self.correction.get(c).copied().unwrap_or(255) as u32 + 1;
            b * k // Q16: 65536 is 1
        };
        let mut scales = [scale(0), scale(1), scale(2)];
        // (Indexing by channel below goes through `get`: no bounds check can panic.)
        if self.budget > 0 {
            // The current the frame would draw, in mA · 2^16 · 255 (one LED's channel at a code
            // of 255 · 2^16 draws milliamps): summed in 64 bits, scaled once.
            let mut drawn = 0u64;
            for colour in colours.iter().take(n) {
                for (c, v) in channels(colour).into_iter().enumerate() {
                    let code = target(v, scales.get(c).copied().unwrap_or(0)) as u64; // Q16 codes
                    let ma = self.milliamps.get(c).copied().unwrap_or(0) as u64;
                    drawn = drawn.saturating_add(code * ma);
                }
            }
            let allowed = self.budget as u64 * 255 * 65536;
            if drawn > allowed {
                // factor = allowed / drawn in Q16, below 1 (allowed < 2^44: no overflow;
                // `checked_div`: drawn > allowed is not 0, and no panic path is linked).
                let factor = (allowed << 16).checked_div(drawn).unwrap_or(0);
                for s in scales.iter_mut() {
                    *s = ((*s as u64 * factor) >> 16) as u32;
                }
            }
        }
        for ((colour, code), carried) in colours
            .iter()
            .zip(out.iter_mut())
            .zip(&mut self.carried)
            .take(n)
        {
            for (c, v) in channels(colour).into_iter().enumerate() {
                let (Some(code), Some(carried)) = (code.get_mut(c), carried.get_mut(c)) else {
                    continue;
                };
                let scale = scales.get(c).copied().unwrap_or(0);
                let total = target(v, scale) + *carried as u32;
                let whole = (total >> 16).min(255);
                *code = whole as u8;
                *carried = if whole == 255 {
                    HALF_CODE // full: nothing to carry
                } else {
                    (total - (whole << 16)) as u16
                };
            }
        }
        n
    }
}

/// A colour's channels, clamped to [0, 1], in Q24.
fn channels<S: Scalar>(c: &Rgb<S>) -> [u32; 3] {
    [c.r.unit_q24(), c.g.unit_q24(), c.b.unit_q24()]
}

/// `255 · v · scale` in Q16 codes, for `v` in Q24 and `scale` in Q16 (at most 1): through
/// Q8 codes, so that every product fits 32 bits.
fn target(v: u32, scale: u32) -> u32 {
    let q8 = ((v >> 8) * 255) >> 8; // at most 255 · 2^8
    (q8 * scale) >> 8
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::Fx;

    fn grey(v: f32) -> Rgb<Fx> {
        let v = Fx::from_f32(v);
        Rgb::new(v, v, v)
    }

    /// A slow dim ramp, dithered over n frames, averages to the linear value within 1/(2n) of
    /// a code, plus the stage's resolution of 1/256 of a code.
    #[test]
    fn dithered_ramp_averages_to_the_linear_value() {
        for n in [4u32, 16, 64] {
            let mut strip = LedOutput::<1>::new();
            let (mut sum, mut want) = (0u32, 0.0f64);
            for t in 0..n {
                // From 1.3 to 2.7 codes: below 3, where 8 bits band.
                let v = (1.3 + 1.4 * t as f64 / n as f64) / 255.0;
                let c = grey(v as f32);
                let mut code = [[0u8; 3]];
                strip.write(&[c], &mut code);
                sum += code[0][1] as u32;
                want += c.g.to_f64() * 255.0;
            }
            let error = (sum as f64 - want).abs() / n as f64;
            assert!(
                error <= 0.5 / n as f64 + 1.0 / 256.0,
                "n {n}: {error} of a code"
            );
        }
    }

    /// Linear codes, no gamma: half the light is code 128 (127.5 rounded, by the half-code start).
    #[test]
    fn codes_are_linear_in_light() {
        let mut strip = LedOutput::<1>::new();
        let mut code = [[0u8; 3]];
        strip.write(&[grey(0.5)], &mut code);
        assert_eq!(code[0], [128; 3]);
        strip.write(&[grey(1.0)], &mut code);
        assert_eq!(code[0], [255; 3]);
        strip.write(&[grey(0.0)], &mut code);
        assert_eq!(code[0], [0; 3]);
        // Brighter than full is full; NaN in f32 is dark.
        let mut strip = LedOutput::<2>::new();
        let mut codes = [[0u8; 3]; 2];
        strip.write(
            &[Rgb::new(5.0f32, f32::NAN, 1.0), Rgb::new(0.0, 0.0, 0.0)],
            &mut codes,
        );
        assert_eq!(codes, [[255, 0, 255], [0, 0, 0]]);
    }

    /// The power budget scales a frame that would draw too much to the budget, and leaves a
    /// frame within it alone.
    #[test]
    fn a_power_budget_scales_the_frame_to_fit() {
        let mut strip = LedOutput::<10>::new().with_power_budget([20; 3], 300);
        let white = [grey(1.0); 10];
        let mut codes = [[0u8; 3]; 10];
        strip.write(&white, &mut codes);
        // 10 LEDs · 3 channels · 20 mA = 600 mA at full: half of it fits (one frame's codes
        // round by the dithering, half a code each at most: 1.2 mA here).
        let drawn = |codes: &[[u8; 3]]| {
            codes
                .iter()
                .flatten()
                .map(|&c| c as f64 * 20.0)
                .sum::<f64>()
                / 255.0
        };
        assert!(
            (295.0..=301.2).contains(&drawn(&codes)),
            "{} mA",
            drawn(&codes)
        );
        // Over frames the dithering averages the rounding out.
        let mut total = drawn(&codes);
        for _ in 1..16 {
            strip.write(&white, &mut codes);
            total += drawn(&codes);
        }
        assert!(
            (295.0..=300.1).contains(&(total / 16.0)),
            "{} mA",
            total / 16.0
        );
        let mut strip = LedOutput::<10>::new().with_power_budget([20; 3], 1000);
        strip.write(&white, &mut codes);
        assert_eq!(codes, [[255; 3]; 10]);
    }

    /// Brightness and colour correction scale each channel by `(x + 1)/256`.
    #[test]
    fn brightness_and_correction_scale_the_codes() {
        let mut strip = LedOutput::<1>::new()
            .with_brightness(127)
            .with_correction([255, 127, 63]);
        let mut code = [[0u8; 3]];
        strip.write(&[grey(1.0)], &mut code);
        assert_eq!(code[0], [128, 64, 32]);
    }
}
