//! An RGB image with text labels (embedded-graphics' fonts), written to PNG whole or not at all.

use embedded_graphics::mono_font::{MonoTextStyle, ascii::FONT_6X10};
use embedded_graphics::pixelcolor::Rgb888;
use embedded_graphics::prelude::*;
use embedded_graphics::text::{Baseline, Text};
use std::io::Write;
use std::path::Path;

/// Height of a label strip above a panel, in pixels.
pub const LABEL_HEIGHT: u32 = 14;

/// An 8-bit RGB image.
#[derive(Clone, Debug, PartialEq)]
pub struct Image {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Row-major RGB bytes.
    pub pixels: Vec<[u8; 3]>,
}

impl Image {
    /// A `width × height` image of one colour.
    pub fn new(width: u32, height: u32, fill: [u8; 3]) -> Self {
        Image {
            width,
            height,
            pixels: vec![fill; (width * height) as usize],
        }
    }

    /// The pixel at `(x, y)`.
    pub fn get(&self, x: u32, y: u32) -> [u8; 3] {
        self.pixels[(y * self.width + x) as usize]
    }

    /// Sets the pixel at `(x, y)`; outside the image, nothing.
    pub fn set(&mut self, x: u32, y: u32, c: [u8; 3]) {
        if x < self.width && y < self.height {
            self.pixels[(y * self.width + x) as usize] = c;
        }
    }

    /// Copies `other` with its top-left corner at `(x, y)`.
    pub fn blit(&mut self, other: &Image, x: u32, y: u32) {
        for j in 0..other.height {
            for i in 0..other.width {
                self.set(x + i, y + j, other.get(i, j));
            }
        }
    }

    /// Writes `text` in white with its top-left corner at `(x, y)`.
    pub fn label(&mut self, x: i32, y: i32, text: &str) {
        let style = MonoTextStyle::new(&FONT_6X10, Rgb888::WHITE);
        // Drawing into an Image cannot fail.
        let _ = Text::with_baseline(text, Point::new(x, y), style, Baseline::Top).draw(self);
    }

    /// The image with a label strip of [`LABEL_HEIGHT`] above it.
    pub fn labelled(&self, text: &str) -> Image {
        let mut out = Image::new(self.width, self.height + LABEL_HEIGHT, [24, 24, 24]);
        out.blit(self, 0, LABEL_HEIGHT);
        out.label(3, 2, text);
        out
    }

    /// The PNG encoding.
    pub fn to_png(&self) -> Result<Vec<u8>, png::EncodingError> {
        let mut out = Vec::new();
        let mut encoder = png::Encoder::new(&mut out, self.width, self.height);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        encoder.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        let mut writer = encoder.write_header()?;
        writer.write_image_data(self.pixels.as_flattened())?;
        writer.finish()?;
        Ok(out)
    }

    /// Writes the PNG to `path` whole or not at all: into a temporary file beside it, then
    /// renamed into place, so a failed or interrupted run leaves no truncated image. A new
    /// file gets the usual mode (0666 less the umask), a replaced one keeps its own; `path`
    /// must be a regular file or not exist ([`check_output`]).
    pub fn save(&self, path: &Path) -> std::io::Result<()> {
        let keep = check_output(path)?;
        let bytes = self.to_png().map_err(std::io::Error::other)?;
        let dir = directory_of(path);
        // Created as `File::create` creates files (0666 less the umask), unlike `tempfile`,
        // which makes them 0600; `create_new`, so nothing is ever opened twice.
        let (tmp_path, mut file) = (0u32..)
            .map(|n| dir.join(format!(".lightcore-{}-{n}.png.tmp", std::process::id())))
            .take(100)
            .find_map(|p| {
                let f = std::fs::OpenOptions::new()
                    .write(true)
                    .create_new(true)
                    .open(&p);
                match f {
                    Ok(f) => Some(Ok((p, f))),
                    Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => None,
                    Err(e) => Some(Err(e)),
                }
            })
            .unwrap_or_else(|| Err(std::io::Error::other("no free temporary file name")))?;
        pending(Some(tmp_path.clone()));
        let written = (|| {
            file.write_all(&bytes)?;
            if let Some(permissions) = keep {
                file.set_permissions(permissions)?;
            }
            file.sync_all()?;
            drop(file);
            std::fs::rename(&tmp_path, path)
        })();
        if written.is_err() {
            let _ = std::fs::remove_file(&tmp_path);
        }
        pending(None);
        written
    }
}

/// The temporary file being written, if any: removed by [`clean_up_on_signals`].
static PENDING: std::sync::Mutex<Option<std::path::PathBuf>> = std::sync::Mutex::new(None);

fn pending(path: Option<std::path::PathBuf>) {
    // A poisoned lock only means a panic elsewhere: the path is still right.
    *PENDING.lock().unwrap_or_else(|e| e.into_inner()) = path;
}

/// On SIGINT, SIGTERM, SIGHUP and SIGXFSZ (a write limit, `ulimit -f`), removes the
/// temporary file [`Image::save`] is writing, if any, and exits with status 128 + the signal's
/// number. (With SIGXFSZ caught, the write itself also fails, and `save` removes the file.)
/// SIGKILL cannot be caught: killed by it during the write, `.lightcore-PID-N.png.tmp` is left
/// beside the output (the output itself is never truncated).
pub fn clean_up_on_signals() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM, SIGXFSZ};
    let Ok(mut signals) = signal_hook::iterator::Signals::new([SIGINT, SIGTERM, SIGHUP, SIGXFSZ])
    else {
        return; // without handlers the defaults apply: nothing worse than before
    };
    std::thread::spawn(move || {
        if let Some(signal) = signals.forever().next() {
            let removed = PENDING.lock().unwrap_or_else(|e| e.into_inner()).take();
            let removed = removed.is_some_and(|path| std::fs::remove_file(path).is_ok());
            let note = if removed {
                "; its temporary file is removed"
            } else {
                ""
            };
            eprintln!("lightcore: stopped by signal {signal}{note}");
            std::process::exit(128 + signal);
        }
    });
}

/// The directory a file at `path` is written in.
fn directory_of(path: &Path) -> &Path {
    match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    }
}

/// Checks, before any work, that an image can be written at `path`: its directory exists, and
/// `path` does not exist or is a regular file (never a symbolic link, a device or a
/// directory, which a rename would replace). Gives the permissions of the file it replaces.
pub fn check_output(path: &Path) -> std::io::Result<Option<std::fs::Permissions>> {
    let dir = directory_of(path);
    if !dir.is_dir() {
        return Err(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            format!("the directory {} does not exist", dir.display()),
        ));
    }
    match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_file() => Ok(Some(m.permissions())),
        Ok(_) => Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            "is not a regular file (a link, a device or a directory): not replaced",
        )),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(None),
        Err(e) => Err(e),
    }
}

impl OriginDimensions for Image {
    fn size(&self) -> Size {
        Size::new(self.width, self.height)
    }
}

impl DrawTarget for Image {
    type Color = Rgb888;
    type Error = core::convert::Infallible;

    fn draw_iter<I>(&mut self, pixels: I) -> Result<(), Self::Error>
    where
        I: IntoIterator<Item = Pixel<Self::Color>>,
    {
        for Pixel(p, c) in pixels {
            if p.x >= 0 && p.y >= 0 {
                self.set(p.x as u32, p.y as u32, [c.r(), c.g(), c.b()]);
            }
        }
        Ok(())
    }
}
