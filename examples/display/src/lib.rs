//! A lit sphere drawn into any embedded-graphics `DrawTarget` in RGB565, the colour format of
//! small TFT displays (ST7789, ILI9341, ...), shaded by lightcore in either backend.
//!
//! The sphere fills the target, seen orthographically; a warm point light circles it and a
//! cool directional light fills from the left. Lambert + Blinn. Each pixel goes to RGB565
//! through lightcore's `embedded-graphics` feature, sRGB-encoded and ordered-dithered
//! ([`lightcore::Rgb::dithered_rgb565`]).
//!
//! ```
//! use embedded_graphics_core::{pixelcolor::Rgb565, prelude::*};
//! # struct Screen([Rgb565; 32 * 32]);
//! # impl OriginDimensions for Screen { fn size(&self) -> Size { Size::new(32, 32) } }
//! # impl DrawTarget for Screen {
//! #     type Color = Rgb565;
//! #     type Error = core::convert::Infallible;
//! #     fn draw_iter<I: IntoIterator<Item = Pixel<Rgb565>>>(&mut self, pixels: I) -> Result<(), Self::Error> {
//! #         for Pixel(p, c) in pixels { self.0[(p.y * 32 + p.x) as usize] = c; }
//! #         Ok(())
//! #     }
//! # }
//! let mut screen = Screen([Rgb565::BLACK; 32 * 32]);
//! lightcore_display::draw_sphere::<lightcore::Fx, _>(&mut screen, 0).unwrap();
//! assert_ne!(screen.0[16 * 32 + 16], Rgb565::BLACK); // the middle is lit
//! ```
#![no_std]
#![forbid(unsafe_code)]

use embedded_graphics_core::pixelcolor::Rgb565;
use embedded_graphics_core::pixelcolor::raw::RawU16;
use embedded_graphics_core::prelude::*;
use lightcore::{Decay, DirectionalLight, LightSet, Material, PointLight, Scalar, SurfacePoint};

/// Frames in one turn of the light.
pub const FRAMES: u32 = 64;

/// The scene of frame `t`: the point light at angle `t / FRAMES` of a turn.
fn scene<S: Scalar>(t: u32) -> Option<(LightSet<S, 2>, Material<S>)> {
    // A 16-step turn by table: no trigonometry needed on the target.
    const RING: [(f32, f32); 16] = [
        (1.0, 0.0),
        (0.924, 0.383),
        (0.707, 0.707),
        (0.383, 0.924),
        (0.0, 1.0),
        (-0.383, 0.924),
        (-0.707, 0.707),
        (-0.924, 0.383),
        (-1.0, 0.0),
        (-0.924, -0.383),
        (-0.707, -0.707),
        (-0.383, -0.924),
        (0.0, -1.0),
        (0.383, -0.924),
        (0.707, -0.707),
        (0.924, -0.383),
    ];
    let (c, s) = RING[((t * 16 / FRAMES) % 16) as usize];
    let mut set = LightSet::new();
    let warm = PointLight::new(
        [2.0 * c, 1.2, 1.5 + s],
        [1.6, 1.3, 1.0],
        Decay::inverse_squared(2.2).ok()?,
    )
    .ok()?;
    set.push(warm).ok()?;
    set.push(DirectionalLight::new([-1.0, 0.2, 0.4], [0.1, 0.15, 0.3]).ok()?)
        .ok()?;
    set.set_ambient([0.02, 0.02, 0.03]).ok()?;
    let m = Material::lambert([0.8, 0.25, 0.2])
        .ok()?
        .with_blinn([0.6; 3], 48)
        .ok()?
        .with_ambient([1.0; 3])
        .ok()?;
    Some((set, m))
}

/// Draws frame `t` of the lit sphere over the whole target, background black.
///
/// Each pixel is shaded once: `x` on the unit sphere, `n = x`, the viewer straight ahead.
pub fn draw_sphere<S: Scalar, D: DrawTarget<Color = Rgb565>>(
    target: &mut D,
    t: u32,
) -> Result<(), D::Error> {
    let size = target.bounding_box().size;
    let Some((lights, material)) = scene::<S>(t) else {
        return Ok(());
    };
    let (w, h) = (size.width.max(1), size.height.max(1));
    let radius = w.min(h) as f32 * 0.5;
    let pixels = (0..h)
        .flat_map(move |j| (0..w).map(move |i| (i, j)))
        .map(|(i, j)| {
            let u = (i as f32 + 0.5 - w as f32 * 0.5) / radius;
            let v = (h as f32 * 0.5 - j as f32 - 0.5) / radius;
            let r2 = u * u + v * v;
            let colour = if r2 < 1.0 {
                // z = sqrt(1 − r²) by two Newton steps from a linear guess: no libm needed.
                let a = 1.0 - r2;
                let mut z = 0.5 + 0.5 * a;
                z = 0.5 * (z + a / z);
                z = 0.5 * (z + a / z);
                let n = [u, v, z];
                let p = SurfacePoint::<S>::from_f32(n, n, [0.0, 0.0, 1.0]);
                // sRGB, ordered-dithered: no bands in the falloff.
                lights
                    .shade(&material, &p)
                    .dithered_rgb565(Point::new(i as i32, j as i32))
            } else {
                Rgb565::BLACK
            };
            Pixel(Point::new(i as i32, j as i32), colour)
        });
    target.draw_iter(pixels)
}

/// A `DrawTarget` that keeps no pixels, only a checksum of what is drawn on it (in drawing
/// order): lets a firmware and the host compare frames bit for bit without a framebuffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Checksum {
    size: Size,
    /// The checksum so far.
    pub value: u32,
}

impl Checksum {
    /// A checksum target of the given size.
    pub fn new(width: u32, height: u32) -> Self {
        Checksum {
            size: Size::new(width, height),
            value: 0,
        }
    }
}

impl OriginDimensions for Checksum {
    fn size(&self) -> Size {
        self.size
    }
}

impl DrawTarget for Checksum {
    type Color = Rgb565;
    type Error = core::convert::Infallible;
    fn draw_iter<I: IntoIterator<Item = Pixel<Rgb565>>>(
        &mut self,
        pixels: I,
    ) -> Result<(), Self::Error> {
        for Pixel(_, c) in pixels {
            self.value = self.value.rotate_left(1) ^ RawU16::from(c).into_inner() as u32;
        }
        Ok(())
    }
}

/// The checksum of frames 0, 16, 32 and 48 drawn `width × height` in backend `S`: what the
/// display firmware prints, and what the host's `sphere-png` example prints.
pub fn frames_checksum<S: Scalar>(width: u32, height: u32) -> u32 {
    let mut sum = Checksum::new(width, height);
    for t in [0, 16, 32, 48] {
        let _ = draw_sphere::<S, _>(&mut sum, t);
    }
    sum.value
}
