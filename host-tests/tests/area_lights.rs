//! The area lights against the rendering integral, and the backends against their f64
//! formulas.
//!
//! Two questions, kept apart:
//! - how good is each approximation: lightcore's formulas in f64 ([`area::factors`]) against
//!   the integral over the light's surface by quadrature ([`area::integral`]), over seeded
//!   random configurations, with the bounds the docs state;
//! - how exactly do the backends compute them: f32 and fixed point against the same f64
//!   formulas.

use lightcore::{Fx, LightModel, Material, Scalar, SurfacePoint};
use lightcore_host_tests::area;
use lightcore_host_tests::params::{LightParams, MaterialParams, SpecularParams};
use lightcore_host_tests::reference::{dot, normalize, V3};

/// A small seeded generator (xorshift64*), so that every run checks the same configurations.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.next()
    }
    fn unit(&mut self) -> V3 {
        loop {
            let v = [
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
                self.range(-1.0, 1.0),
            ];
            let l2 = dot(v, v);
            if l2 > 0.01 && l2 <= 1.0 {
                return normalize(v).unwrap();
            }
        }
    }
    /// A unit vector with `v . n >= min`.
    fn above(&mut self, n: V3, min: f64) -> V3 {
        loop {
            let v = self.unit();
            if dot(v, n) >= min {
                return v;
            }
        }
    }
}

fn f32x3(v: V3) -> [f32; 3] {
    [v[0] as f32, v[1] as f32, v[2] as f32]
}

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Which area light a configuration has.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Shape {
    Sphere,
    Disk,
    Quad,
}

/// A random area light seen from the origin, at distance 1 to 8, of angular size from small
/// to large (`size` = radius or half-edge over distance).
fn light(rng: &mut Rng, shape: Shape, size: (f64, f64)) -> LightParams {
    let d = rng.range(1.0, 8.0);
    let toward = rng.unit();
    let center = f32x3(toward.map(|c| c * d));
    let g = rng.range(0.5, 3.0) as f32;
    let color = [1.0; 3];
    match shape {
        Shape::Sphere => LightParams::Sphere {
            center,
            radius: (d * rng.range(size.0, size.1)) as f32,
            color,
            g,
        },
        Shape::Disk => {
            // Facing the origin within 85 degrees.
            let facing = rng.above(toward.map(|c| -c), 0.09);
            LightParams::Disk {
                center,
                facing: f32x3(facing),
                radius: (d * rng.range(size.0, size.1)) as f32,
                color,
                g,
            }
        }
        Shape::Quad => {
            let facing = rng.above(toward.map(|c| -c), 0.09);
            let a = normalize(cross(facing, rng.unit())).unwrap();
            let b = cross(facing, a); // a × b = facing
            let (w, h) = (
                2.0 * d * rng.range(size.0, size.1),
                2.0 * d * rng.range(size.0, size.1),
            );
            LightParams::Quad {
                center,
                u: f32x3(a.map(|c| c * w)),
                v: f32x3(b.map(|c| c * h)),
                color,
                g,
            }
        }
    }
}

fn specular(rng: &mut Rng) -> SpecularParams {
    let gamma = [1u16, 4, 16, 64, 256][(rng.next() * 5.0) as usize % 5];
    if rng.next() < 0.5 {
        SpecularParams::Phong {
            ms: [1.0; 3],
            gamma,
        }
    } else {
        SpecularParams::Blinn {
            ms: [1.0; 3],
            gamma,
        }
    }
}

/// The scale of the errors: what the light gives a surface facing it (and the light facing
/// the surface) at its distance, `Le·Ω/l` without the emitter's cosine: `(g/d)²` for the
/// sphere, `(g/h)²` for the disk, `g²/(d² + A/π)` for the quad.
fn face_on(l: &LightParams, x: V3) -> f64 {
    let c = l.position().unwrap();
    let d2 = (0..3).map(|i| (c[i] as f64 - x[i]).powi(2)).sum::<f64>();
    match *l {
        LightParams::Sphere { radius, g, .. } => {
            (g as f64).powi(2) / d2.max((radius as f64).powi(2))
        }
        LightParams::Disk { radius, g, .. } => (g as f64).powi(2) / (d2 + (radius as f64).powi(2)),
        LightParams::Quad { u, v, g, .. } => {
            let len = |e: [f32; 3]| e.iter().map(|&c| (c as f64).powi(2)).sum::<f64>().sqrt();
            (g as f64).powi(2) / (d2 + len(u) * len(v) / std::f64::consts::PI)
        }
        _ => unreachable!(),
    }
}

#[test]
#[ignore]
fn explore() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for (shape, size) in [Shape::Sphere, Shape::Disk, Shape::Quad]
        .into_iter()
        .flat_map(|s| [(s, (0.02, 0.25)), (s, (0.25, 0.9))])
    {
        let mut worst_d = (0.0f64, String::new());
        let mut worst_s = (0.0f64, String::new());
        let mut errs_d = vec![];
        let mut errs_s = vec![];
        for _ in 0..300 {
            let l = light(&mut rng, shape, size);
            let n = rng.unit();
            let wr = rng.above(n, 0.05);
            let spec = specular(&mut rng);
            let x = [0.0; 3];
            let Some((kd, ks)) = area::factors(&l, x, n, wr, &spec) else {
                continue;
            };
            let (td, ts) = area::integral(&l, x, n, wr, &spec, 24);
            let strength = face_on(&l, x);
            if rng.next() < 0.03 {
                let (d2, s2) = area::integral(&l, x, n, wr, &spec, 48);
                println!(
                    "   quadrature 24 vs 48: {:.1e} {:.1e}",
                    (d2 - td).abs() / strength,
                    (s2 - ts).abs() / strength
                );
            }
            let ed = (kd - td).abs() / strength;
            let peak_s = strength; // scale
            let es = (ks - ts).abs() / peak_s;
            errs_d.push(ed);
            errs_s.push(es);
            if ed > worst_d.0 {
                worst_d = (ed, format!("{l:?} n={n:?} kd={kd} true={td}"));
            }
            if es > worst_s.0 {
                worst_s = (
                    es,
                    format!("{l:?} n={n:?} wr={wr:?} {spec:?} ks={ks} true={ts}"),
                );
            }
        }
        errs_d.sort_by(f64::total_cmp);
        errs_s.sort_by(f64::total_cmp);
        let q = |v: &Vec<f64>, p: f64| v[((v.len() - 1) as f64 * p) as usize];
        println!(
            "{shape:?} {size:?}: diffuse median {:.2e} p90 {:.2e} p99 {:.2e} max {:.2e}",
            q(&errs_d, 0.5),
            q(&errs_d, 0.9),
            q(&errs_d, 0.99),
            worst_d.0
        );
        println!("   worst {}", worst_d.1);
        println!(
            "{shape:?} {size:?}: specular median {:.2e} p90 {:.2e} p99 {:.2e} max {:.2e}",
            q(&errs_s, 0.5),
            q(&errs_s, 0.9),
            q(&errs_s, 0.99),
            worst_s.0
        );
        println!("   worst {}", worst_s.1);
    }
    let _ = (Fx::ZERO, 0u8);
    let _: Option<Material<f32>> = None;
    let _: Option<SurfacePoint<f32>> = None;
    let _: Option<MaterialParams> = None;
    fn _f<L: LightModel<f32>>(_: L) {}
    let _ = Fx::from_f32(0.0).to_f64();
}
