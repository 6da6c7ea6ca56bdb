//! `lightcore`: the host preview. Renders scenes to PNG in f64, f32 and fixed point, side by
//! side with a heat map of where fixed point loses precision, and shades points on demand.

use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use lightcore_preview::gallery;
use lightcore_preview::image::{self, Image, LABEL_HEIGHT};
use lightcore_preview::render::{Backend, Hit, Shading, material_of, to_srgb8, trace};
use lightcore_preview::scene::{self, Scene, SceneError};
use std::io::{IsTerminal, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

#[derive(Parser)]
#[command(
    name = "lightcore",
    version,
    about = "Preview lightcore's shading on the host before flashing anything"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render a scene (or, with none, the gallery of every light model and BRDF) to a PNG.
    Render {
        /// The scene file (JSON); without it, the built-in gallery.
        scene: Option<PathBuf>,
        /// The PNG to write (written whole or not at all).
        #[arg(short, long)]
        output: PathBuf,
        /// Which backend shades; `all` puts f64, f32 and fixed side by side with a heat map of
        /// |fixed − f64|.
        #[arg(long, default_value = "fixed")]
        backend: BackendChoice,
        /// Size of each panel, WIDTHxHEIGHT [default: 320x240 for a scene, 240x180 per
        /// gallery panel].
        #[arg(long, value_parser = parse_size)]
        size: Option<(u32, u32)>,
    },
    /// Shade points from a JSON file and print each colour as linear RGB, one JSON object a line.
    Shade {
        /// The scene file (JSON): its lights and material are used.
        scene: PathBuf,
        /// A JSON array of points: `[{"x": [..], "n": [..], "wr": [..]}, ...]`; `-` reads it
        /// from standard input.
        #[arg(long)]
        points: PathBuf,
        /// Which backend shades (as for `render`, fixed point unless asked).
        #[arg(long, default_value = "fixed")]
        backend: Backend,
    },
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
enum BackendChoice {
    F64,
    F32,
    Fixed,
    All,
}

fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{s}`: expected WIDTHxHEIGHT, such as 320x240"))?;
    let parse = |v: &str| -> Result<u32, String> {
        let n: u32 = v
            .trim()
            .parse()
            .map_err(|_| format!("`{s}`: `{v}` is not a whole number"))?;
        if (8..=4096).contains(&n) {
            Ok(n)
        } else {
            Err(format!("`{s}`: each side must be 8 to 4096 pixels"))
        }
    };
    Ok((parse(w)?, parse(h)?))
}

/// A failure and its exit code: 2 for a bad input file, 1 for anything else.
struct Failure {
    code: u8,
    message: String,
}

fn bad_file(path: &Path, e: impl std::fmt::Display) -> Failure {
    Failure {
        code: 2,
        message: format!("{}: {e}", path.display()),
    }
}

/// The largest scene file read, in bytes: a scene is a few lights and surfaces.
const MAX_SCENE_BYTES: u64 = 16 << 20;

fn read_scene(path: &Path) -> Result<Scene, Failure> {
    use std::io::Read;
    let mut text = String::new();
    // At most one byte more than the limit is read, so a huge file is refused unread.
    std::fs::File::open(path)
        .and_then(|f| f.take(MAX_SCENE_BYTES + 1).read_to_string(&mut text))
        .map_err(|e| bad_file(path, e))?;
    if text.len() as u64 > MAX_SCENE_BYTES {
        return Err(bad_file(
            path,
            format!("a scene file may be at most {MAX_SCENE_BYTES} bytes (16 MiB)"),
        ));
    }
    scene::from_json(&text).map_err(|e: SceneError| bad_file(path, e))
}

/// Progress over `total` rows: hidden at first, shown on a terminal once the work has taken a
/// second, never shown when stderr is not a terminal.
struct Progress {
    bar: ProgressBar,
    start: Instant,
    shown: bool,
}

impl Progress {
    fn new(total: u64) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        bar.set_style(
            ProgressStyle::with_template("{spinner} rendering {bar:40} {percent}% ({eta} left)")
                .expect("valid template"),
        );
        Progress {
            bar,
            start: Instant::now(),
            shown: false,
        }
    }

    fn tick(&mut self) {
        self.bar.inc(1);
        if !self.shown
            && self.start.elapsed() > Duration::from_secs(1)
            && std::io::stderr().is_terminal()
        {
            self.bar.set_draw_target(ProgressDrawTarget::stderr());
            self.shown = true;
        }
    }

    fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// Shades every traced pixel in one backend: the linear colours (None: background).
fn shade_all(
    scene: &Scene,
    backend: Backend,
    hits: &[Option<Hit>],
    width: u32,
    progress: &mut Progress,
) -> Vec<Option<[f64; 3]>> {
    let shading = Shading::new(scene, backend);
    let mut out = Vec::with_capacity(hits.len());
    for (i, hit) in hits.iter().enumerate() {
        out.push(hit.map(|h| shading.shade(material_of(&h), h.x, h.n, h.wr)));
        if (i + 1) % width as usize == 0 {
            progress.tick();
        }
    }
    out
}

const BACKGROUND: [u8; 3] = [40, 44, 52];

fn to_image(backend: Backend, colours: &[Option<[f64; 3]>], width: u32, height: u32) -> Image {
    Image {
        width,
        height,
        pixels: colours
            .iter()
            .map(|c| c.map_or(BACKGROUND, |c| to_srgb8(backend, c)))
            .collect(),
    }
}

/// The heat map of `max_channel |fixed − f64|`, scaled so that white is the largest error
/// (rounded up to a power of two); returns the image and that scale.
fn heat_map(
    fixed: &[Option<[f64; 3]>],
    reference: &[Option<[f64; 3]>],
    width: u32,
    height: u32,
) -> (Image, f64) {
    let errors: Vec<Option<f64>> = fixed
        .iter()
        .zip(reference)
        .map(|(a, b)| match (a, b) {
            (Some(a), Some(b)) => Some((0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)),
            _ => None,
        })
        .collect();
    let largest = errors.iter().flatten().fold(0.0f64, |a, &b| a.max(b));
    let white = if largest > 0.0 {
        2f64.powi(largest.log2().ceil() as i32)
    } else {
        2f64.powi(-20)
    };
    let pixels = errors
        .iter()
        .map(|e| match e {
            None => [0, 0, 0],
            Some(e) => {
                // Black → red → yellow → white.
                let t = (e / white).clamp(0.0, 1.0) * 3.0;
                let ch = |v: f64| (v.clamp(0.0, 1.0) * 255.0).round() as u8;
                [ch(t), ch(t - 1.0), ch(t - 2.0)]
            }
        })
        .collect();
    (
        Image {
            width,
            height,
            pixels,
        },
        white,
    )
}

/// A scene rendered as one labelled panel per backend (with a heat map for `all`), in a row.
fn render_row(
    scene: &Scene,
    title: &str,
    choice: BackendChoice,
    width: u32,
    height: u32,
    progress: &mut Progress,
) -> (Image, Option<f64>) {
    let hits = trace(scene, width, height);
    let single = |b: Backend| match choice {
        BackendChoice::F64 => b == Backend::F64,
        BackendChoice::F32 => b == Backend::F32,
        BackendChoice::Fixed => b == Backend::Fixed,
        BackendChoice::All => true,
    };
    let mut panels = Vec::new();
    let mut colours = std::collections::HashMap::new();
    for b in [Backend::F64, Backend::F32, Backend::Fixed] {
        if single(b) {
            let c = shade_all(scene, b, &hits, width, progress);
            let label = if title.is_empty() {
                b.name().to_string()
            } else {
                format!("{title} ({})", b.name())
            };
            panels.push(to_image(b, &c, width, height).labelled(&label));
            colours.insert(b.name(), c);
        }
    }
    let mut scale = None;
    if choice == BackendChoice::All {
        let (map, white) = heat_map(&colours["fixed"], &colours["f64"], width, height);
        panels.push(map.labelled(&format!("|fixed-f64|, white={white:.1e}")));
        scale = Some(white);
    }
    let mut row = Image::new(
        width * panels.len() as u32,
        height + LABEL_HEIGHT,
        BACKGROUND,
    );
    for (i, p) in panels.iter().enumerate() {
        row.blit(p, i as u32 * width, 0);
    }
    (row, scale)
}

fn render(
    scene: Option<&Path>,
    output: &Path,
    choice: BackendChoice,
    size: Option<(u32, u32)>,
) -> Result<(), Failure> {
    // Before the render: a missing directory or an output that is not a regular file is
    // found now, not after the work; and the scene is never written over.
    let refuse = |message: String| Failure { code: 1, message };
    image::check_output(output).map_err(|e| refuse(format!("{}: {e}", output.display())))?;
    if let Some(scene) = scene {
        let same = match (std::fs::canonicalize(scene), std::fs::canonicalize(output)) {
            (Ok(a), Ok(b)) => a == b,
            _ => false,
        };
        if same {
            return Err(refuse(format!(
                "{}: is the scene file itself: not written over",
                output.display()
            )));
        }
    }
    let backends = if choice == BackendChoice::All { 3 } else { 1 };
    let image = match scene {
        Some(path) => {
            let scene = read_scene(path)?;
            let (w, h) = size.unwrap_or((320, 240));
            let mut progress = Progress::new(h as u64 * backends);
            let (row, scale) = render_row(&scene, "", choice, w, h, &mut progress);
            progress.finish();
            if let Some(white) = scale {
                println!(
                    "heat map: white = |fixed - f64| of {white:.3e} (largest error, rounded up to a power of two)"
                );
            }
            row
        }
        None => {
            let (w, h) = size.unwrap_or((240, 180));
            let panels = gallery::panels();
            let mut progress = Progress::new(h as u64 * backends * panels.len() as u64);
            let rows: Vec<(Image, Option<f64>)> = panels
                .iter()
                .map(|(label, scene)| render_row(scene, label, choice, w, h, &mut progress))
                .collect();
            progress.finish();
            // One backend: a grid of five columns; all: one row per panel.
            let columns = if choice == BackendChoice::All { 1 } else { 5 };
            let (cell_w, cell_h) = (rows[0].0.width, rows[0].0.height);
            let grid_rows = rows.len().div_ceil(columns) as u32;
            let mut grid = Image::new(cell_w * columns as u32, cell_h * grid_rows, BACKGROUND);
            for (i, (row, scale)) in rows.iter().enumerate() {
                grid.blit(
                    row,
                    (i % columns) as u32 * cell_w,
                    (i / columns) as u32 * cell_h,
                );
                if let Some(white) = scale {
                    println!(
                        "{}: heat map white = |fixed - f64| of {white:.3e}",
                        panels[i].0
                    );
                }
            }
            grid
        }
    };
    image.save(output).map_err(|e| Failure {
        code: 1,
        message: format!("{}: {e}", output.display()),
    })?;
    println!(
        "wrote {} ({}x{})",
        output.display(),
        image.width,
        image.height
    );
    Ok(())
}

/// One line of `shade`'s output: the point as given (in f32) and its linear colour.
#[derive(serde::Serialize)]
struct ShadeLine {
    x: [f32; 3],
    n: [f32; 3],
    wr: [f32; 3],
    rgb: [f64; 3],
}

/// Shades the points file as it is read (any number of points, in constant memory), one
/// output line per point; a bad point stops it with its path, after the lines of the points
/// before it.
fn shade(scene: &Path, points: &Path, backend: Backend) -> Result<(), Failure> {
    let scene = read_scene(scene)?;
    // `-`: standard input, named so in errors.
    let (reader, points): (Box<dyn std::io::Read>, &Path) = if points == Path::new("-") {
        (
            Box::new(std::io::stdin().lock()),
            Path::new("standard input"),
        )
    } else {
        let file = std::fs::File::open(points).map_err(|e| bad_file(points, e))?;
        (Box::new(file), points)
    };
    let shading = Shading::new(&scene, backend);
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let mut written = Ok(());
    scene::for_each_point(std::io::BufReader::new(reader), |p| {
        let rgb = shading.shade(0, p.x, p.n, p.wr);
        let line = ShadeLine {
            x: p.x,
            n: p.n,
            wr: p.wr,
            rgb,
        };
        let text = serde_json::to_string(&line).expect("numbers serialise");
        if written.is_ok() {
            written = writeln!(out, "{text}");
        }
    })
    .map_err(|e| bad_file(points, e))?;
    written.and_then(|()| out.flush()).map_err(|e| Failure {
        code: 1,
        message: format!("stdout: {e}"),
    })?;
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    image::clean_up_on_signals();
    let result = match &cli.command {
        Command::Render {
            scene,
            output,
            backend,
            size,
        } => render(scene.as_deref(), output, *backend, *size),
        Command::Shade {
            scene,
            points,
            backend,
        } => shade(scene, points, *backend),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("lightcore: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}
