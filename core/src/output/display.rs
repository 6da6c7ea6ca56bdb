//! Colours for `embedded-graphics` displays (feature `embedded-graphics`): `From` conversions
//! of a shaded colour to [`Rgb565`], [`Bgr565`] and [`Rgb888`], sRGB-encoded, as a display
//! shows them (for a dithered RGB565 see [`Rgb::to_rgb565_dithered`]).
//!
//! ```
//! use embedded_graphics_core::pixelcolor::{Rgb565, Rgb888, RgbColor};
//! use lightcore::{Fx, Rgb, Scalar};
//! let white = Rgb::new(Fx::ONE, Fx::ONE, Fx::ONE);
//! assert_eq!(Rgb565::from(white), Rgb565::WHITE);
//! assert_eq!(Rgb888::from(Rgb::new(0.5f32, 0.0, 2.0)), Rgb888::new(188, 0, 255)); // sRGB, clamped
//! ```

use crate::number::{Rgb, Scalar};
use crate::output::Encoding;
use embedded_graphics_core::geometry::Point;
use embedded_graphics_core::pixelcolor::raw::RawU16;
use embedded_graphics_core::pixelcolor::{Bgr565, Rgb565, Rgb888};

impl<S: Scalar> From<Rgb<S>> for Rgb565 {
    /// [`Rgb::to_rgb565`] with [`Encoding::Srgb`].
    fn from(c: Rgb<S>) -> Rgb565 {
        Rgb565::from(RawU16::new(c.to_rgb565(Encoding::Srgb)))
    }
}

impl<S: Scalar> From<Rgb<S>> for Bgr565 {
    /// [`Rgb::to_rgb565`] with [`Encoding::Srgb`], blue in the high bits.
    fn from(c: Rgb<S>) -> Bgr565 {
        Bgr565::from(Rgb565::from(c))
    }
}

impl<S: Scalar> From<Rgb<S>> for Rgb888 {
    /// [`Rgb::to_rgb8`] with [`Encoding::Srgb`].
    fn from(c: Rgb<S>) -> Rgb888 {
        let [r, g, b] = c.to_rgb8(Encoding::Srgb);
        Rgb888::new(r, g, b)
    }
}

impl<S: Scalar> Rgb<S> {
    /// The colour of the pixel at `at` as an sRGB [`Rgb565`], ordered-dithered
    /// ([`Rgb::to_rgb565_dithered`]): gradients without RGB565's bands.
    ///
    /// ```
    /// use embedded_graphics_core::{geometry::Point, pixelcolor::{Rgb565, RgbColor}};
    /// use lightcore::Rgb;
    /// assert_eq!(Rgb::new(1.0f32, 1.0, 1.0).dithered_rgb565(Point::new(5, -3)), Rgb565::WHITE);
    /// ```
    #[must_use]
    pub fn dithered_rgb565(self, at: Point) -> Rgb565 {
        // Two's complement: negative coordinates continue the 4 × 4 pattern.
        let (x, y) = (at.x as u32, at.y as u32);
        Rgb565::from(RawU16::new(self.to_rgb565_dithered(Encoding::Srgb, x, y)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use embedded_graphics_core::pixelcolor::RgbColor;
    use embedded_graphics_core::pixelcolor::raw::RawData;

    #[test]
    fn conversions_keep_each_channel_in_its_place() {
        let c = Rgb::new(1.0f32, 0.2, 0.0);
        let [r, g, _] = c.to_rgb8(Encoding::Srgb);
        let rgb565 = Rgb565::from(c);
        let bgr565 = Bgr565::from(c);
        assert_eq!((rgb565.r(), rgb565.g(), rgb565.b()), (31, rgb565.g(), 0));
        assert_eq!(
            (bgr565.r(), bgr565.g(), bgr565.b()),
            (rgb565.r(), rgb565.g(), rgb565.b())
        );
        assert_eq!(Rgb888::from(c), Rgb888::new(r, g, 0));
        assert_eq!(
            RawU16::from(rgb565).into_inner(),
            c.to_rgb565(Encoding::Srgb)
        );
    }
}
