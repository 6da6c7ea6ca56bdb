//! Output for real devices: 8-bit colour (linear, sRGB, gamma 2.2) and RGB565.
//!
//! Every encoder clamps to [0, 1], then rounds to the nearest code. The transfer curves are
//! tables of the 255 thresholds between codes (generated from the f64 curves at build time):
//! encoding counts the thresholds at or below the value, no floats, no `powf`. For
//! fixed-point input the result is **exactly** `round(255 · encode(v))` of the f64 curve; for
//! `f32` input, values within 2^-24 of a threshold may land on the lower code.

use crate::number::{Rgb, Scalar};

/// A transfer curve as its 255 thresholds (`thresholds[k]`, the smallest Q0.24 key of code
/// `k + 1`; then `PAD` that no key reaches, so that the bucketed search's loads need no bounds
/// checks, with which the simd128 module was slower) and, to find a key's place without a
/// chain of eight dependent loads, `B` buckets: each octave `[2^e, 2^(e+1))` of keys from
/// `e = low_octave` on, cut into 32, with the code of each bucket's first key. No bucket holds
/// more than `STEPS` thresholds, nor do the keys below the first bucket (build.rs checks).
/// On cores without a count-leading-zeros instruction, which search the thresholds instead,
/// each is three bytes: its low 16 bits and its high 8 (every key is below 2^24), 765 bytes
/// of flash a curve rather than 1020.
pub(crate) struct Curve<const B: usize> {
    #[cfg(any(not(lightcore_no_clz), test))]
    thresholds: [u32; 255 + PAD],
    #[cfg(any(lightcore_no_clz, test))]
    low_halves: [u16; 255],
    #[cfg(any(lightcore_no_clz, test))]
    high_bytes: [u8; 255],
    #[cfg(any(not(lightcore_no_clz), test))]
    low_octave: u32,
    #[cfg(any(not(lightcore_no_clz), test))]
    first_codes: [u8; B],
}

// `SRGB_THRESHOLDS`, `GAMMA22_THRESHOLDS`, `STEPS` (the most thresholds in one bucket) and
// `PAD` (where the buckets are used).
include!(concat!(env!("OUT_DIR"), "/encode_tables.rs"));

/// `thresholds` followed by `PAD` keys no key reaches.
#[cfg(any(not(lightcore_no_clz), test))]
const fn padded(thresholds: [u32; 255]) -> [u32; 255 + PAD] {
    let mut out = [u32::MAX; 255 + PAD];
    let mut i = 0;
    while i < 255 {
        out[i] = thresholds[i];
        i += 1;
    }
    out
}

impl<const B: usize> Curve<B> {
    /// How many thresholds `key` reaches: its code. A binary search on cores without a
    /// count-leading-zeros instruction (ARMv6-M, ARMv8-M Baseline, RISC-V without Zbb: there
    /// it would be a routine, and the buckets' table costs flash); elsewhere the bucket's first
    /// code plus the thresholds passed within it, whose loads do not wait on each other. The
    /// same code for every key (tested, all 2^24 + 1 of them).
    #[inline]
    fn code(&self, key: u32) -> u8 {
        #[cfg(lightcore_no_clz)]
        {
            self.searched(key)
        }
        #[cfg(not(lightcore_no_clz))]
        {
            self.bucketed(key)
        }
    }

    /// How many of the 255 thresholds (`2^8 − 1`, sorted) are at most `key`: eight halvings,
    /// each adding its step where the last threshold it passes is at most `key`.
    #[cfg(any(lightcore_no_clz, test))]
    fn searched(&self, key: u32) -> u8 {
        let mut passed = 0usize;
        let mut step = 128;
        while step > 0 {
            if self.threshold(passed + step - 1) <= key {
                passed += step;
            }
            step >>= 1;
        }
        passed as u8
    }

    /// Threshold `i` from its three bytes (beyond the table, above every key).
    #[cfg(any(lightcore_no_clz, test))]
    #[inline(always)]
    fn threshold(&self, i: usize) -> u32 {
        match (self.low_halves.get(i), self.high_bytes.get(i)) {
            (Some(&low), Some(&high)) => u32::from(high) << 16 | u32::from(low),
            _ => u32::MAX,
        }
    }

    /// 32 buckets an octave, so that three thresholds are looked at, not five as with 16:
    /// the encoding is most of the web package's time in its simd128 module (BENCHMARKS.md,
    /// "What bounds them"). The keys past either end stay branches: in a shaded image they
    /// come in runs (black, or saturated), and as selects both modules were slower.
    #[cfg(any(not(lightcore_no_clz), test))]
    #[inline(always)]
    fn bucketed(&self, key: u32) -> u8 {
        if key >= 1 << 24 {
            return 255; // 1.0 and above: past every threshold
        }
        let first = if key >> self.low_octave == 0 {
            0 // below the first bucket
        } else {
            // The octave, at least `low_octave` ≥ 5; its 32nds from the five bits below its
            // top one.
            let e = 31 - key.leading_zeros();
            let bucket = ((e - self.low_octave) << 5 | (key >> (e - 5)) & 31) as usize;
            self.first_codes.get(bucket).copied().unwrap_or(255) as usize
        };
        let passed = (0..STEPS)
            .map(|j| {
                let t = self.thresholds.get(first + j).copied().unwrap_or(u32::MAX);
                usize::from(t <= key)
            })
            .sum::<usize>();
        (first + passed) as u8
    }
}

/// How linear light becomes an 8-bit code.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub enum Encoding {
    /// `round(255 · clamp(v))`: for LEDs. A PWM LED's light (a WS2812's) is linear in its duty
    /// cycle, and shading gives linear light, so this is the right code for a strip; dim light
    /// bands in 8 bits, which [`LedOutput`](crate::LedOutput)'s dithering across frames mends.
    Linear,
    /// The sRGB transfer curve (IEC 61966-2-1): for displays and PNG files.
    Srgb,
    /// `round(255 · clamp(v)^(1/2.2))`: an encoding curve, for a display that expects gamma 2.2
    /// input; not for LED PWM, which is linear (0.5 would light it at 73%).
    Gamma22,
}

impl Encoding {
    /// The 8-bit code of one linear component.
    ///
    /// ```
    /// use lightcore::{Encoding, Fx, Scalar};
    /// assert_eq!(Encoding::Linear.encode(0.5f32), 128);
    /// assert_eq!(Encoding::Srgb.encode(0.5f32), 188);
    /// assert_eq!(Encoding::Gamma22.encode(Fx::from_f32(0.5)), 186);
    /// assert_eq!(Encoding::Srgb.encode(7.0f32), 255); // clamped
    /// ```
    pub fn encode<S: Scalar>(self, v: S) -> u8 {
        let key = v.unit_q24();
        match self {
            // (key · 255 + 2^23) >> 24 rounds 255 · v to nearest, exactly, in integers.
            Encoding::Linear => ((key as u64 * 255 + (1 << 23)) >> 24) as u8,
            Encoding::Srgb => SRGB_THRESHOLDS.code(key),
            Encoding::Gamma22 => GAMMA22_THRESHOLDS.code(key),
        }
    }
}

/// Reduces an 8-bit code to `bits` bits by rounding: `(c · (2^bits − 1) + 127) / 255`.
fn reduce(c: u8, bits: u32) -> u16 {
    let max = (1u16 << bits) - 1;
    (c as u16 * max + 127) / 255
}

impl<S: Scalar> Rgb<S> {
    /// A colour given as sRGB codes (a designer's `#FF8000` is `[255, 128, 0]`), decoded to
    /// the linear light lightcore works in, from a table written at build time (IEC 61966-2-1;
    /// no float at run time in fixed point): 0 is 0, 255 is 1, 128 is 0.2158.
    ///
    /// ```
    /// use lightcore::{Encoding, Fx, Rgb, Scalar};
    /// let orange = Rgb::<Fx>::from_srgb8([255, 128, 0]);
    /// assert_eq!(orange.r, Fx::ONE);
    /// assert!((orange.g.to_f32() - 0.2158605).abs() < 1e-6);
    /// assert_eq!(orange.to_rgb8(Encoding::Srgb), [255, 128, 0]); // and back
    /// ```
    #[must_use]
    pub fn from_srgb8(codes: [u8; 3]) -> Self {
        let [r, g, b] = codes.map(S::srgb_decoded);
        Rgb::new(r, g, b)
    }

    /// The colour as three 8-bit codes `[r, g, b]`.
    ///
    /// ```
    /// use lightcore::{Encoding, Rgb};
    /// assert_eq!(Rgb::new(1.0f32, 0.5, -1.0).to_rgb8(Encoding::Linear), [255, 128, 0]);
    /// ```
    pub fn to_rgb8(self, encoding: Encoding) -> [u8; 3] {
        [
            encoding.encode(self.r),
            encoding.encode(self.g),
            encoding.encode(self.b),
        ]
    }

    /// The colour as RGB565 (`rrrrrggg gggbbbbb`), the 16-bit format of small TFT displays.
    ///
    /// Each component is encoded to 8 bits first, then rounded to 5 or 6 bits as
    /// `(c · 31 + 127) / 255` (or `· 63`).
    ///
    /// ```
    /// use lightcore::{Encoding, Rgb};
    /// assert_eq!(Rgb::new(1.0f32, 1.0, 1.0).to_rgb565(Encoding::Srgb), 0xFFFF);
    /// assert_eq!(Rgb::new(1.0f32, 0.0, 0.0).to_rgb565(Encoding::Srgb), 0xF800);
    /// ```
    pub fn to_rgb565(self, encoding: Encoding) -> u16 {
        let [r, g, b] = self.to_rgb8(encoding);
        (reduce(r, 5) << 11) | (reduce(g, 6) << 5) | reduce(b, 5)
    }

    /// [`to_rgb565`](Self::to_rgb565) with an ordered (Bayer 4 × 4) dither for the pixel at
    /// `(x, y)`: each 8-bit code `c` becomes `floor((c · (2^bits − 1) + (2t + 1) · 255/32) / 255)`
    /// with `t` the pixel's threshold (0 to 15), so that over each 4 × 4 tile the codes average
    /// `c · (2^bits − 1)/255` within 1/16 of a step: a smooth gradient instead of RGB565's
    /// bands. Integers only.
    ///
    /// ```
    /// use lightcore::{Encoding, Rgb};
    /// let grey = Rgb::new(0.2f32, 0.2, 0.2);
    /// let tile: Vec<u16> = (0..16).map(|i| grey.to_rgb565_dithered(Encoding::Srgb, i % 4, i / 4)).collect();
    /// let red = |p: &u16| (p >> 11) as f32;
    /// let mean = tile.iter().map(red).sum::<f32>() / 16.0;
    /// let exact = grey.to_rgb8(Encoding::Srgb)[0] as f32 * 31.0 / 255.0;
    /// assert!((mean - exact).abs() <= 1.0 / 16.0 + 1e-6); // undithered: off by up to 1/2
    /// assert_eq!(Rgb::new(1.0f32, 1.0, 1.0).to_rgb565_dithered(Encoding::Srgb, 3, 3), 0xFFFF);
    /// ```
    pub fn to_rgb565_dithered(self, encoding: Encoding, x: u32, y: u32) -> u16 {
        const BAYER: [[u8; 4]; 4] = [[0, 8, 2, 10], [12, 4, 14, 6], [3, 11, 1, 9], [15, 7, 13, 5]];
        let t = BAYER[(y & 3) as usize][(x & 3) as usize] as u32;
        let offset = (2 * t + 1) * 255; // (2t + 1) · 255/32, in units of 1/32
        let dither = |c: u8, bits: u32| {
            let max = (1u32 << bits) - 1;
            // At c = 255 this is max + (2t + 1)/32 < max + 1: never beyond the top code.
            ((c as u32 * max * 32 + offset) / (255 * 32)) as u16
        };
        let [r, g, b] = self.to_rgb8(encoding);
        (dither(r, 5) << 11) | (dither(g, 6) << 5) | dither(b, 5)
    }

    /// The colour as the `rgb` crate's `RGB8`, which `smart-leds` drivers take.
    ///
    /// ```
    /// use lightcore::{Encoding, Rgb};
    /// let px = Rgb::new(1.0f32, 0.0, 0.0).to_rgb8_pixel(Encoding::Gamma22);
    /// assert_eq!((px.r, px.g, px.b), (255, 0, 0));
    /// ```
    #[cfg(feature = "rgb")]
    pub fn to_rgb8_pixel(self, encoding: Encoding) -> rgb::RGB8 {
        let [r, g, b] = self.to_rgb8(encoding);
        rgb::RGB8::new(r, g, b)
    }
}

#[cfg(test)]
mod tests {
    use super::{Curve, GAMMA22_THRESHOLDS, SRGB_THRESHOLDS};
    use crate::number::{Fx, Rgb, Scalar};
    use crate::output::Encoding;

    /// The buckets give the binary search's code for every key, both curves.
    #[test]
    fn the_buckets_give_every_key_the_searched_code() {
        fn check<const B: usize>(curve: &Curve<B>) {
            for key in 0..=1u32 << 24 {
                assert_eq!(curve.bucketed(key), curve.searched(key), "key {key}");
            }
            assert_eq!(curve.bucketed(u32::MAX), 255);
            assert_eq!(curve.searched(u32::MAX), 255);
        }
        check(&SRGB_THRESHOLDS);
        check(&GAMMA22_THRESHOLDS);
    }

    /// The three-byte thresholds of the search are the 32-bit ones of the buckets, and the
    /// search counts what `partition_point` counts, at each threshold and on either side.
    #[test]
    fn the_compact_thresholds_are_the_full_ones() {
        fn check<const B: usize>(curve: &Curve<B>) {
            let full = &curve.thresholds[..255];
            for (i, &t) in full.iter().enumerate() {
                assert_eq!(curve.threshold(i), t, "threshold {i}");
                for key in [t.saturating_sub(1), t, t + 1] {
                    let count = full.partition_point(|&u| u <= key);
                    assert_eq!(curve.searched(key) as usize, count, "key {key}");
                }
            }
            assert_eq!(curve.threshold(255), u32::MAX);
        }
        check(&SRGB_THRESHOLDS);
        check(&GAMMA22_THRESHOLDS);
    }

    /// Over every 4 × 4 tile the dithered codes average the exact fraction `c · max / 255` of
    /// the 8-bit code within 1/16 of a step, for every code, and never pass the top code.
    #[test]
    fn the_dither_averages_to_the_code_over_each_tile() {
        for c in 0..=255u8 {
            let v = Rgb::<Fx>::from_srgb8([c, c, c]);
            assert_eq!(v.to_rgb8(Encoding::Srgb), [c, c, c]);
            let (mut r, mut g) = (0u32, 0u32);
            for i in 0..16 {
                let p = v.to_rgb565_dithered(Encoding::Srgb, i % 4 + 8, i / 4 + 4);
                r += (p >> 11) as u32;
                g += ((p >> 5) & 63) as u32;
                assert_eq!(p >> 11, (p & 31), "red and blue alike");
            }
            let exact = |max: f64| c as f64 * max / 255.0;
            assert!(
                (r as f64 / 16.0 - exact(31.0)).abs() <= 1.0 / 16.0 + 1e-9,
                "code {c}"
            );
            assert!(
                (g as f64 / 16.0 - exact(63.0)).abs() <= 1.0 / 16.0 + 1e-9,
                "code {c}"
            );
        }
        assert_eq!(
            Rgb::new(Fx::ONE, Fx::ONE, Fx::ONE).to_rgb565_dithered(Encoding::Srgb, 3, 1),
            0xFFFF
        );
    }
}
