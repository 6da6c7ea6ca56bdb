//! Host throughput, one core: shades per second over a 1024 × 1024 G-buffer with 1, 4 and 8
//! point lights (beta 2) and a Lambert + Blinn (32) material, for lightcore's f32 and
//! fixed-point batch paths (`Shader::shade_batch`) and for a straightforward scalar loop over
//! `glam::Vec3` with std's `sqrt` and `powi`, as a user would write it. Then the same with
//! ranged lights under a hemisphere ambient light, and with area lights (sphere, disk and
//! quad in turn) in place of the point lights.
//!
//! `cargo bench -p lightcore-host-tests --bench throughput` runs them and prints
//! `figure NAME VALUE UNIT` lines; with `-- --test` each runs once (the smoke mode), with
//! `-- --ratios-only` only the ratios run. Built with this package's feature `std`
//! (lightcore's `std`: its f32 square root from std, as a host user builds it), the ratios'
//! names are as the fast-kernel issue writes them; without it they end in `_without_std`.

use criterion::{BenchmarkId, Criterion, Throughput};
use glam::Vec3;
use lightcore::{
    Decay, DiskLight, Fx, Light, LightSet, Material, PointLight, QuadLight, Scalar, Shader,
    SphereLight, SurfacePoints,
};
use std::hint::black_box;
use std::time::Duration;

const SIDE: usize = 1024;
const PIXELS: usize = SIDE * SIDE;

/// A floor seen from above, gently curved so normals and views vary: SoA columns.
fn gbuffer() -> [Vec<f32>; 9] {
    let mut cols: [Vec<f32>; 9] = Default::default();
    for j in 0..SIDE {
        for i in 0..SIDE {
            let (u, v) = (
                i as f32 / SIDE as f32 * 4.0 - 2.0,
                j as f32 / SIDE as f32 * 4.0 - 2.0,
            );
            let n = Vec3::new(-0.1 * u, 1.0, -0.1 * v).normalize();
            let x = Vec3::new(u, 0.05 * (u * u + v * v), v);
            let w = (Vec3::new(0.0, 4.0, 3.0) - x).normalize();
            for (c, val) in cols
                .iter_mut()
                .zip([x.x, x.y, x.z, n.x, n.y, n.z, w.x, w.y, w.z])
            {
                c.push(val);
            }
        }
    }
    cols
}

fn light_positions(count: usize) -> Vec<[f32; 3]> {
    (0..count)
        .map(|k| {
            let a = k as f32 * 0.785;
            [1.5 * a.cos(), 1.0 + 0.2 * k as f32, 1.5 * a.sin()]
        })
        .collect()
}

/// The lights of a benchmark scene.
#[derive(Clone, Copy, PartialEq)]
enum Lights {
    Point,
    Ranged,
    Area,
}

fn scene<S: Scalar>(count: usize, kind: Lights) -> (LightSet<S, 8>, Material<S>) {
    let mut set = LightSet::new();
    let (l, g) = ([0.8, 0.7, 0.6], 1.5);
    for (k, p) in light_positions(count).into_iter().enumerate() {
        let bulb = PointLight::new(p, l, Decay::inverse_squared(g).unwrap()).unwrap();
        // Ranged: each light reaches a part of the G-buffer only, under a sky-and-ground light.
        // Area: a sphere, a disk and a quad in turn, of the same power, facing down.
        let light: Light<S> = match kind {
            Lights::Point => bulb.into(),
            Lights::Ranged => bulb.with_range(2.5).unwrap().into(),
            Lights::Area => match k % 3 {
                0 => SphereLight::new(p, 0.3, l, g).unwrap().into(),
                1 => DiskLight::new(p, [0.0, -1.0, 0.0], 0.3, l, g)
                    .unwrap()
                    .into(),
                _ => QuadLight::new(p, [0.6, 0.0, 0.0], [0.0, 0.0, 0.4], l, g)
                    .unwrap()
                    .into(),
            },
        };
        set.push(light).unwrap();
    }
    if kind == Lights::Ranged {
        set.set_hemisphere_ambient([0.3, 0.4, 0.6], [0.2, 0.15, 0.1], [0.0, 1.0, 0.0])
            .unwrap();
    }
    let m = Material::lambert([0.7; 3])
        .unwrap()
        .with_blinn([0.4; 3], 32)
        .unwrap();
    (set, m)
}

/// What a user would write with glam: the same formulas, AoS, std's sqrt and powi (glam
/// with its default `std` feature: lightcore's `glam` feature turns on glam's `nostd-libm`,
/// which leaves std's maths in place wherever std is on, as here).
fn glam_loop(lights: &[(Vec3, Vec3)], x: &[Vec3], n: &[Vec3], w: &[Vec3], out: &mut [Vec3]) {
    let (md, ms, g) = (Vec3::splat(0.7), Vec3::splat(0.4), 1.5f32);
    for i in 0..x.len() {
        let mut c = Vec3::ZERO;
        for &(p, l) in lights {
            let v = p - x[i];
            let d = v.length();
            let lx = v / d;
            let decay = (g / d).powi(2);
            let diffuse = lx.dot(n[i]).clamp(0.0, 1.0);
            let h = (lx + w[i]).normalize();
            let spec = n[i].dot(h).clamp(0.0, 1.0).powi(32);
            c += l * decay * (md * diffuse + ms * spec);
        }
        out[i] = c;
    }
}

fn batch<S: Scalar>(c: &mut Criterion, name: &str, cols: &[Vec<f32>; 9], kind: Lights) {
    let cols: Vec<Vec<S>> = cols
        .iter()
        .map(|c| c.iter().map(|&v| S::from_f32(v)).collect())
        .collect();
    let mut group = c.benchmark_group(name);
    group.throughput(Throughput::Elements(PIXELS as u64));
    for count in [1, 4, 8] {
        let (set, m) = scene::<S>(count, kind);
        let shader = Shader::new(&set, &m);
        let points = SurfacePoints {
            positions: [&cols[0], &cols[1], &cols[2]],
            normals: [&cols[3], &cols[4], &cols[5]],
            views: [&cols[6], &cols[7], &cols[8]],
        };
        let (mut r, mut g, mut b) = (
            vec![S::ZERO; PIXELS],
            vec![S::ZERO; PIXELS],
            vec![S::ZERO; PIXELS],
        );
        group.bench_with_input(BenchmarkId::from_parameter(count), &count, |bench, _| {
            bench.iter(|| {
                black_box(shader.shade_batch(black_box(&points), [&mut r, &mut g, &mut b]))
            })
        });
    }
    group.finish();
}

fn glam_scalar(c: &mut Criterion, cols: &[Vec<f32>; 9]) {
    let v3 = |k: usize| -> Vec<Vec3> {
        (0..PIXELS)
            .map(|i| Vec3::new(cols[k][i], cols[k + 1][i], cols[k + 2][i]))
            .collect()
    };
    let (x, n, w) = (v3(0), v3(3), v3(6));
    let mut out = vec![Vec3::ZERO; PIXELS];
    let mut group = c.benchmark_group("glam scalar loop");
    group.throughput(Throughput::Elements(PIXELS as u64));
    for count in [1, 4, 8] {
        let lights: Vec<(Vec3, Vec3)> = light_positions(count)
            .into_iter()
            .map(|p| (Vec3::from_array(p), Vec3::new(0.8, 0.7, 0.6)))
            .collect();
        group.bench_with_input(BenchmarkId::from_parameter(count), &count, |bench, _| {
            bench.iter(|| glam_loop(black_box(&lights), &x, &n, &w, &mut out))
        });
    }
    group.finish();
}

/// The mean time of a finished benchmark, from criterion's estimates, as shades per second.
fn shades_per_second(group: &str, id: usize) -> Option<f64> {
    let dir = std::env::var_os("CARGO_TARGET_DIR").map_or_else(
        || std::path::PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../target")),
        Into::into,
    );
    let path = dir
        .join("criterion")
        .join(group)
        .join(id.to_string())
        .join("new/estimates.json");
    let text = std::fs::read_to_string(path).ok()?;
    let at = text.find("\"mean\"")?;
    let rest = &text[at..];
    let start = rest.find("\"point_estimate\":")? + "\"point_estimate\":".len();
    let end = rest[start..].find([',', '}'])? + start;
    let ns: f64 = rest[start..end].trim().parse().ok()?;
    Some(PIXELS as f64 / (ns * 1e-9))
}

/// The ratios the goals of the fast-kernel issue name, measured in one run with both sides
/// alternating (best of `rounds` each, so that a slow moment of the machine hits both):
/// lightcore's batch over the glam loop, shades per second over shades per second.
fn ratios(cols: &[Vec<f32>; 9], rounds: usize) {
    let v3 = |k: usize| -> Vec<Vec3> {
        (0..PIXELS)
            .map(|i| Vec3::new(cols[k][i], cols[k + 1][i], cols[k + 2][i]))
            .collect()
    };
    let (x, n, w) = (v3(0), v3(3), v3(6));
    let mut glam_out = vec![Vec3::ZERO; PIXELS];
    let cols_fx: Vec<Vec<Fx>> = cols
        .iter()
        .map(|c| c.iter().map(|&v| Fx::from_f32(v)).collect())
        .collect();
    let time = |f: &mut dyn FnMut()| {
        let t = std::time::Instant::now();
        f();
        t.elapsed().as_secs_f64()
    };
    for (count, name) in [(1, "1_light"), (8, "8_lights")] {
        let lights: Vec<(Vec3, Vec3)> = light_positions(count)
            .into_iter()
            .map(|p| (Vec3::from_array(p), Vec3::new(0.8, 0.7, 0.6)))
            .collect();
        let (set, m) = scene::<f32>(count, Lights::Point);
        let shader = Shader::new(&set, &m);
        let points = SurfacePoints {
            positions: [&cols[0], &cols[1], &cols[2]],
            normals: [&cols[3], &cols[4], &cols[5]],
            views: [&cols[6], &cols[7], &cols[8]],
        };
        let (set_fx, m_fx) = scene::<Fx>(count, Lights::Point);
        let shader_fx = Shader::new(&set_fx, &m_fx);
        let points_fx = SurfacePoints {
            positions: [&cols_fx[0], &cols_fx[1], &cols_fx[2]],
            normals: [&cols_fx[3], &cols_fx[4], &cols_fx[5]],
            views: [&cols_fx[6], &cols_fx[7], &cols_fx[8]],
        };
        let mut out = [
            vec![0.0f32; PIXELS],
            vec![0.0f32; PIXELS],
            vec![0.0f32; PIXELS],
        ];
        let mut out_fx = [
            vec![Fx::ZERO; PIXELS],
            vec![Fx::ZERO; PIXELS],
            vec![Fx::ZERO; PIXELS],
        ];
        let (mut glam, mut f32_batch, mut fixed_batch) = (f64::MAX, f64::MAX, f64::MAX);
        for _ in 0..rounds {
            glam = glam.min(time(&mut || {
                glam_loop(black_box(&lights), &x, &n, &w, &mut glam_out)
            }));
            f32_batch = f32_batch.min(time(&mut || {
                let [r, g, b] = &mut out;
                black_box(shader.shade_batch(black_box(&points), [r, g, b]));
            }));
            fixed_batch = fixed_batch.min(time(&mut || {
                let [r, g, b] = &mut out_fx;
                black_box(shader_fx.shade_batch(black_box(&points_fx), [r, g, b]));
            }));
        }
        let std = if cfg!(feature = "std") {
            ""
        } else {
            "_without_std"
        };
        println!(
            "figure host_f32_batch_over_glam_{name}{std} {:.2} times",
            glam / f32_batch
        );
        // Fixed point takes no square root from std: one figure, from the run with it.
        if count == 8 && cfg!(feature = "std") {
            println!(
                "figure host_fixed_batch_over_glam_{name} {:.2} times",
                glam / fixed_batch
            );
        }
    }
}

fn main() {
    let cols = gbuffer();
    // `-- --test` (the smoke mode): one round of each, so the figures are printed there too.
    let smoke = std::env::args().any(|a| a == "--test");
    ratios(&cols, if smoke { 1 } else { 7 });
    if std::env::args().any(|a| a == "--ratios-only") {
        return;
    }
    let mut c = Criterion::default()
        .sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .configure_from_args();
    batch::<f32>(&mut c, "f32 batch", &cols, Lights::Point);
    batch::<Fx>(&mut c, "fixed batch", &cols, Lights::Point);
    batch::<f32>(&mut c, "f32 batch ranged", &cols, Lights::Ranged);
    batch::<Fx>(&mut c, "fixed batch ranged", &cols, Lights::Ranged);
    batch::<f32>(&mut c, "f32 batch area", &cols, Lights::Area);
    batch::<Fx>(&mut c, "fixed batch area", &cols, Lights::Area);
    glam_scalar(&mut c, &cols);
    c.final_summary();
    for (group, key) in [
        ("f32 batch", "f32_batch"),
        ("fixed batch", "fixed_batch"),
        ("glam scalar loop", "glam_scalar"),
        ("f32 batch ranged", "f32_batch_ranged"),
        ("fixed batch ranged", "fixed_batch_ranged"),
        ("f32 batch area", "f32_batch_area"),
        ("fixed batch area", "fixed_batch_area"),
    ] {
        for lights in [1, 4, 8] {
            if let Some(v) = shades_per_second(group, lights) {
                println!("figure host_{key}_{lights}_lights {v:.0} shades/s");
            }
        }
    }
}
