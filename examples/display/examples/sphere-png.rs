//! Draws the lit sphere into an in-memory RGB565 framebuffer on the host and saves it as PNG,
//! the same code a display firmware runs. Prints the checksum the firmware prints.
//! `cargo run -p lightcore-display --example sphere-png -- docs/display.png`

use embedded_graphics_core::pixelcolor::{Rgb565, raw::RawU16};
use embedded_graphics_core::prelude::*;

struct Framebuffer {
    width: u32,
    pixels: Vec<u16>,
}

impl OriginDimensions for Framebuffer {
    fn size(&self) -> Size {
        Size::new(self.width, self.pixels.len() as u32 / self.width)
    }
}

impl DrawTarget for Framebuffer {
    type Color = Rgb565;
    type Error = core::convert::Infallible;
    fn draw_iter<I: IntoIterator<Item = Pixel<Rgb565>>>(
        &mut self,
        pixels: I,
    ) -> Result<(), Self::Error> {
        for Pixel(p, c) in pixels {
            let i = (p.y as u32 * self.width + p.x as u32) as usize;
            self.pixels[i] = RawU16::from(c).into_inner();
        }
        Ok(())
    }
}

fn main() {
    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "display.png".into());
    let (w, h) = (64u32, 64u32);
    let frames = [0, 16, 32, 48];
    let mut rgb = vec![0u8; (w * frames.len() as u32 * h * 3) as usize];
    for (k, &t) in frames.iter().enumerate() {
        let mut fb = Framebuffer {
            width: w,
            pixels: vec![0; (w * h) as usize],
        };
        lightcore_display::draw_sphere::<lightcore::Fx, _>(&mut fb, t).unwrap();
        for (i, &px) in fb.pixels.iter().enumerate() {
            let (x, y) = (i as u32 % w + k as u32 * w, i as u32 / w);
            let at = ((y * w * frames.len() as u32 + x) * 3) as usize;
            // RGB565 back to 8 bits per channel, as the display shows it.
            let (r, g, b) = ((px >> 11) & 31, (px >> 5) & 63, px & 31);
            rgb[at..at + 3].copy_from_slice(&[
                (r * 255 / 31) as u8,
                (g * 255 / 63) as u8,
                (b * 255 / 31) as u8,
            ]);
        }
    }
    let file = std::fs::File::create(&path).expect("create the PNG");
    let mut enc = png::Encoder::new(std::io::BufWriter::new(file), w * frames.len() as u32, h);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.write_header()
        .expect("PNG header")
        .write_image_data(&rgb)
        .expect("PNG data");
    let checksum = lightcore_display::frames_checksum::<lightcore::Fx>(w, h);
    println!("wrote {path}");
    println!("display checksum ({w}x{h}, frames {frames:?}, fixed point): {checksum}");
}
