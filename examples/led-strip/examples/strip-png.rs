//! Renders the sweep as a PNG on the host: one row of 60 LEDs per frame, each LED 6x2 pixels.
//! `cargo run -p lightcore-led-strip --example strip-png -- docs/led-strip.png`
//!
//! The strip's codes are linear PWM (its light is linear in them); a screen expects sRGB, so
//! each code is shown as the sRGB pixel of the light it gives.

use lightcore::{Encoding, Rgb};
use lightcore_led_strip::{FRAMES, LEDS, frame, output};

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "led-strip.png".into());
    let (sx, sy) = (6usize, 2usize);
    let (w, h) = (LEDS * sx, FRAMES as usize * sy);
    let mut rgb = vec![0u8; w * h * 3];
    let mut strip = output();
    let shown = |code: u8| code as f32 / 255.0;
    for t in 0..FRAMES {
        for (i, code) in frame(&mut strip, t).iter().enumerate() {
            let c = Rgb::new(shown(code.r), shown(code.g), shown(code.b)).to_rgb8(Encoding::Srgb);
            for y in 0..sy {
                for x in 0..sx - 1 {
                    let at = ((t as usize * sy + y) * w + i * sx + x) * 3;
                    rgb[at..at + 3].copy_from_slice(&c);
                }
            }
        }
    }
    let file = std::fs::File::create(&path).expect("create the PNG");
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), w as u32, h as u32);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    let mut writer = enc.write_header().expect("PNG header");
    writer.write_image_data(&rgb).expect("PNG data");
    println!("wrote {path} ({w}x{h}: {FRAMES} frames of {LEDS} LEDs)");
}
