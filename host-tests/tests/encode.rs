//! The output encoders against their f64 definitions.

use lightcore::{Encoding, Fx, Rgb, Scalar};
use lightcore_host_tests::reference::encode;

const ENCODINGS: [Encoding; 3] = [Encoding::Linear, Encoding::Srgb, Encoding::Gamma22];

/// For fixed-point input every encoder is exact: every Q12.20 value from 0 to 1 (step
/// 2^-20, all 1,048,577 of them) encodes to f64's `round(255 · encode(v))`.
#[test]
fn fixed_point_encoding_is_exact_for_every_value_in_0_1() {
    for enc in ENCODINGS {
        for bits in 0..=(1 << 20) {
            let v = Fx::from_bits(bits);
            assert_eq!(
                enc.encode(v),
                encode(enc, v.to_f64()),
                "{enc:?} at {bits}/2^20"
            );
        }
    }
}

/// For f32 input, the encoders agree with f64 except within 2^-24 of a code threshold.
#[test]
fn f32_encoding_matches_f64_away_from_thresholds() {
    for enc in ENCODINGS {
        let mut mismatches = 0;
        for i in 0..=200_000u32 {
            let v = i as f32 / 200_000.0;
            let got = enc.encode(v);
            let want = encode(enc, v as f64);
            if got != want {
                // Must be a threshold within 2^-24 of v.
                let near = encode(enc, v as f64 + 2f64.powi(-24)) != want
                    || encode(enc, v as f64 - 2f64.powi(-24)) != want;
                assert!(
                    near && (got as i32 - want as i32).abs() == 1,
                    "{enc:?} at {v}"
                );
                mismatches += 1;
            }
        }
        assert!(mismatches < 20, "{enc:?}: {mismatches} mismatches");
    }
}

#[test]
fn encoders_clamp_out_of_range_and_nan() {
    for enc in ENCODINGS {
        assert_eq!(enc.encode(-1.0f32), 0);
        assert_eq!(enc.encode(f32::NAN), 0);
        assert_eq!(enc.encode(f32::INFINITY), 255);
        assert_eq!(enc.encode(1.0f32), 255);
        assert_eq!(enc.encode(1000.0f32), 255);
        assert_eq!(enc.encode(Fx::MAX), 255);
        assert_eq!(enc.encode(Fx::MIN), 0);
        assert_eq!(enc.encode(Fx::ONE), 255);
    }
}

#[test]
fn srgb_known_values() {
    // IEC 61966-2-1: linear 0.5 -> 0.7354 -> 188; linear 0.21586 -> 128/255.
    assert_eq!(Encoding::Srgb.encode(0.5f32), 188);
    assert_eq!(Encoding::Srgb.encode(0.215_86f32), 128);
    assert_eq!(Encoding::Srgb.encode(0.0f32), 0);
    // Linear segment: 12.92 · 0.001 · 255 = 3.29 -> 3.
    assert_eq!(Encoding::Srgb.encode(0.001f32), 3);
}

#[test]
fn rgb565_packs_rounded_components() {
    for r in 0..=255u32 {
        let v = r as f32 / 255.0;
        let c = Rgb::new(v, v, v).to_rgb565(Encoding::Linear);
        let c8 = Encoding::Linear.encode(v) as u32;
        let r5 = (c8 * 31 + 127) / 255;
        let g6 = (c8 * 63 + 127) / 255;
        assert_eq!(c as u32, (r5 << 11) | (g6 << 5) | r5);
        // Rounding to nearest: never more than half a step from the 8-bit value.
        assert!((r5 as f64 * 255.0 / 31.0 - c8 as f64).abs() <= 255.0 / 62.0 + 1e-9);
    }
    assert_eq!(Rgb::new(0.0f32, 1.0, 0.0).to_rgb565(Encoding::Srgb), 0x07E0);
    assert_eq!(Rgb::new(0.0f32, 0.0, 1.0).to_rgb565(Encoding::Srgb), 0x001F);
}

#[test]
fn rgb_crate_pixel_for_smart_leds() {
    let px = Rgb::<Fx>::from_f32([1.0, 0.5, 0.0]).to_rgb8_pixel(Encoding::Gamma22);
    assert_eq!(px, rgb::RGB8::new(255, 186, 0));
}

/// `Rgb::from_srgb8` decodes every code as IEC 61966-2-1 does (f64 here), to the nearest
/// value of each backend, and encoding it to sRGB gives the code back, in both backends.
#[test]
fn every_srgb_code_decodes_and_encodes_back() {
    fn check<S: lightcore::Scalar>(unit: f64) {
        for k in 0..=255u8 {
            let e = k as f64 / 255.0;
            let want = if e <= 0.04045 {
                e / 12.92
            } else {
                ((e + 0.055) / 1.055).powf(2.4)
            };
            let c = lightcore::Rgb::<S>::from_srgb8([k, k, k]);
            assert!(
                (c.g.to_f64() - want).abs() <= unit * want.max(1e-30) + unit,
                "code {k}: {:?}",
                c.g
            );
            assert_eq!(
                c.to_rgb8(lightcore::Encoding::Srgb),
                [k; 3],
                "code {k} back"
            );
        }
    }
    check::<f32>(1.0 / 16_777_216.0);
    check::<lightcore::Fx>(1.0 / 2_097_152.0);
}
