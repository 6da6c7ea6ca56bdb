//! The documented domain as proptest strategies: the inputs the bounds are asserted over.
//!
//! | quantity | range |
//! | --- | --- |
//! | shaded point x | each coordinate in [-100, 100] |
//! | distance \|p − x\| | log-uniform in [`MIN_DISTANCE`, `MAX_DISTANCE`] |
//! | light colour l | each component in [0, 10] |
//! | target distance g | log-uniform in [0.1, 100], lowered where needed so that |
//! | | `l · (g/\|p − x\|)^beta` ≤ [`MAX_INTENSITY`] |
//! | c_in − c_out | at least [`MIN_CONE_WIDTH`] (c_out in [-0.9, 0.98]) |
//! | material colours | each component in [0, 1] |
//! | specular exponent | 1 to [`MAX_EXPONENT`] |
//! | unit vectors | uniform on the sphere, rounded to f32 |

use crate::params::{HemisphereParams, LightParams, MaterialParams, SpecularParams};
use proptest::prelude::*;

/// A proptest configuration of `cases` cases drawn from a fixed seed: the test command meets
/// the same cases on every run and every machine, so a failure in CI is one a local run
/// reproduces (proptest's default seed is random per run; the long runs, `differential-report`
/// and the fuzz targets, draw fresh cases). `PROPTEST_RNG_SEED` still overrides it.
pub fn seeded(cases: u32) -> proptest::test_runner::Config {
    use proptest::test_runner::{Config, RngSeed};
    let config = Config::default();
    let rng_seed = match config.rng_seed {
        RngSeed::Random => RngSeed::Fixed(0x6c69_6768_7463_6f72),
        chosen => chosen,
    };
    Config {
        cases,
        rng_seed,
        ..config
    }
}

/// Largest light reaching a point before any cone, `l · (g / |p − x|)^beta`, per channel.
/// With at most 8 lights and materials up to 1, sums stay below fixed point's 2047.
pub const MAX_INTENSITY: f64 = 100.0;
/// Smallest light distance of the domain.
pub const MIN_DISTANCE: f64 = 0.1;
/// Largest light distance of the domain.
pub const MAX_DISTANCE: f64 = 500.0;
/// Narrowest cone of the domain: `c_in − c_out`.
pub const MIN_CONE_WIDTH: f32 = 0.01;
/// Largest specular exponent of the domain.
pub const MAX_EXPONENT: u16 = 256;

/// The light models, for naming cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Model {
    /// Directional.
    Directional,
    /// Point, with the given beta.
    Point(u8),
    /// Spot on a point light.
    Spot,
    /// Spot on a directional light.
    DirectionalSpot,
    /// Cosine.
    Cosine,
}

impl Model {
    /// Every model, with each beta of the point light.
    pub const ALL: [Model; 7] = [
        Model::Directional,
        Model::Point(0),
        Model::Point(1),
        Model::Point(2),
        Model::Spot,
        Model::DirectionalSpot,
        Model::Cosine,
    ];

    /// A short name.
    pub fn name(self) -> &'static str {
        match self {
            Model::Directional => "directional",
            Model::Point(0) => "point beta=0",
            Model::Point(1) => "point beta=1",
            Model::Point(_) => "point beta=2",
            Model::Spot => "spot",
            Model::DirectionalSpot => "directional spot",
            Model::Cosine => "cosine",
        }
    }
}

/// The BRDFs, for naming cases.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BrdfKind {
    /// Lambert.
    Lambert,
    /// Phong.
    Phong,
    /// Blinn.
    Blinn,
}

impl BrdfKind {
    /// Every BRDF.
    pub const ALL: [BrdfKind; 3] = [BrdfKind::Lambert, BrdfKind::Phong, BrdfKind::Blinn];

    /// A short name.
    pub fn name(self) -> &'static str {
        match self {
            BrdfKind::Lambert => "Lambert",
            BrdfKind::Phong => "Phong",
            BrdfKind::Blinn => "Blinn",
        }
    }
}

fn to_f32(v: [f64; 3]) -> [f32; 3] {
    [v[0] as f32, v[1] as f32, v[2] as f32]
}

/// A unit vector in f64, uniform on the sphere (Archimedes: z uniform, azimuth uniform; no
/// rejection, so long runs never run out of draws).
pub fn unit64() -> impl Strategy<Value = [f64; 3]> {
    (-1.0f64..=1.0, 0.0f64..std::f64::consts::TAU).prop_map(|(z, phi)| {
        let r = (1.0 - z * z).max(0.0).sqrt();
        [r * phi.cos(), r * phi.sin(), z]
    })
}

/// A unit vector rounded to f32.
pub fn unit() -> impl Strategy<Value = [f32; 3]> {
    unit64().prop_map(to_f32)
}

/// A number log-uniform in [lo, hi].
pub fn log_uniform(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo.ln()..hi.ln()).prop_map(f64::exp)
}

/// A colour with components from 0 to `max`.
pub fn color(max: f32) -> impl Strategy<Value = [f32; 3]> {
    [0.0..=max, 0.0..=max, 0.0..=max]
}

fn point() -> impl Strategy<Value = [f32; 3]> {
    [-100.0f32..=100.0, -100.0f32..=100.0, -100.0f32..=100.0]
}

/// `(c_in, c_out)` with `c_in − c_out ≥ MIN_CONE_WIDTH`.
pub fn cone() -> impl Strategy<Value = (f32, f32)> {
    (-0.9f32..=0.98, 0.0f32..=1.0).prop_map(|(c_out, t)| {
        let room = 1.0 - c_out - MIN_CONE_WIDTH;
        let c_in = (c_out + MIN_CONE_WIDTH + t * room).min(1.0);
        (c_in, c_out)
    })
}

/// `g`, lowered where needed so that the light reaching `x` before any cone,
/// `l · (g / |p − x|)^beta`, is at most `max_intensity` in every channel.
fn cap_target_distance(
    x: [f32; 3],
    p: [f32; 3],
    color: [f32; 3],
    beta: u8,
    g: f32,
    max_intensity: f64,
) -> f32 {
    if beta == 0 {
        return g;
    }
    let d = ((p[0] as f64 - x[0] as f64).powi(2)
        + (p[1] as f64 - x[1] as f64).powi(2)
        + (p[2] as f64 - x[2] as f64).powi(2))
    .sqrt();
    let l = color.iter().fold(1e-3f32, |a, &b| a.max(b)) as f64;
    let g_max = d * (max_intensity / l).powf(1.0 / beta as f64) * 0.999;
    (g as f64).min(g_max) as f32
}

/// A position at a domain distance from `x`, and the unit vector from x toward it.
fn position_near(x: [f32; 3]) -> impl Strategy<Value = [f32; 3]> {
    (unit64(), log_uniform(MIN_DISTANCE, MAX_DISTANCE)).prop_map(move |(u, d)| {
        [
            (x[0] as f64 + u[0] * d) as f32,
            (x[1] as f64 + u[1] * d) as f32,
            (x[2] as f64 + u[2] * d) as f32,
        ]
    })
}

/// An aim that points from `p` roughly toward `x`, spread so that points fall inside,
/// across and outside the cones.
fn aim_near(p: [f32; 3], x: [f32; 3]) -> impl Strategy<Value = [f32; 3]> {
    (unit64(), 0.0f64..1.5).prop_map(move |(w, spread)| {
        let v = [
            (x[0] - p[0]) as f64,
            (x[1] - p[1]) as f64,
            (x[2] - p[2]) as f64,
        ];
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-9);
        to_f32([
            v[0] / l + spread * w[0],
            v[1] / l + spread * w[1],
            v[2] / l + spread * w[2],
        ])
    })
}

/// A light of the given model and a shaded point `x`, within the domain.
pub fn light_case(model: Model) -> BoxedStrategy<(LightParams, [f32; 3])> {
    light_case_with(model, MAX_INTENSITY)
}

/// As [`light_case`], with lights reaching at most `max_intensity` before any cone (and light
/// colours up to it).
pub fn light_case_with(model: Model, max_intensity: f64) -> BoxedStrategy<(LightParams, [f32; 3])> {
    point()
        .prop_flat_map(move |x| (light_near_with(model, x, max_intensity), Just(x)))
        .boxed()
}

/// A light of the given model placed at a domain distance from `x`, aimed near it.
pub fn light_near(model: Model, x: [f32; 3]) -> BoxedStrategy<LightParams> {
    light_near_with(model, x, MAX_INTENSITY)
}

fn light_near_with(model: Model, x: [f32; 3], max_intensity: f64) -> BoxedStrategy<LightParams> {
    let g = || log_uniform(0.1, 100.0).prop_map(|g| g as f32);
    let color = move |_: f32| color(max_intensity.min(10.0) as f32);
    match model {
        Model::Directional => (unit(), color(0.0))
            .prop_map(|(toward, color)| LightParams::Directional { toward, color })
            .boxed(),
        Model::Point(beta) => (position_near(x), color(0.0), g())
            .prop_map(move |(position, color, g)| LightParams::Point {
                position,
                color,
                beta,
                g: cap_target_distance(x, position, color, beta, g, max_intensity),
                range: None,
            })
            .boxed(),
        Model::Spot => (position_near(x), color(0.0), cone(), 0u8..=2, g())
            .prop_flat_map(move |(position, color, (c_in, c_out), beta, g)| {
                aim_near(position, x).prop_map(move |aim| LightParams::Spot {
                    position,
                    aim,
                    color,
                    c_in,
                    c_out,
                    beta,
                    g: cap_target_distance(x, position, color, beta, g, max_intensity),
                    range: None,
                })
            })
            .boxed(),
        Model::DirectionalSpot => (position_near(x), color(0.0), cone())
            .prop_flat_map(move |(position, color, (c_in, c_out))| {
                aim_near(position, x).prop_map(move |aim| LightParams::DirectionalSpot {
                    position,
                    aim,
                    color,
                    c_in,
                    c_out,
                })
            })
            .boxed(),
        Model::Cosine => (position_near(x), color(0.0))
            .prop_flat_map(move |(position, color)| {
                aim_near(position, x).prop_map(move |aim| LightParams::Cosine {
                    position,
                    aim,
                    color,
                })
            })
            .boxed(),
    }
}

/// A BRDF case: a one-part material and `(lx, n, wr)`, unit vectors rounded to f32. Half the
/// cases put the viewer near the mirror direction, where highlights are and errors are largest.
/// Not the light within 2^-6 of opposite the view (`|lx + wr| < 2^-6`, which a grazing light
/// seen from near its mirror reaches): there Blinn's half vector has few bits or none, and
/// the whole-domain contract's half-vector terms `H` and `U` apply
/// ([`crate::reference::half_vector_allowance`], `tests/differential.rs`); these draws are
/// held to the plain bounds. (A CI run drew `|lx + wr| = 2e-4`: fixed point 0 for 0.89.)
pub fn brdf_case(kind: BrdfKind) -> BoxedStrategy<BrdfCase> {
    brdf_case_with(kind, 1, MAX_EXPONENT)
}

/// A material and `(lx, n, wr)`.
pub type BrdfCase = (MaterialParams, [f32; 3], [f32; 3], [f32; 3]);

/// As [`brdf_case`], with exponents from `min_gamma` to `max_gamma`.
pub fn brdf_case_with(kind: BrdfKind, min_gamma: u16, max_gamma: u16) -> BoxedStrategy<BrdfCase> {
    let material = (color(1.0), min_gamma..=max_gamma).prop_map(move |(c, gamma)| {
        let (diffuse, specular) = match kind {
            BrdfKind::Lambert => (Some(c), SpecularParams::None),
            BrdfKind::Phong => (None, SpecularParams::Phong { ms: c, gamma }),
            BrdfKind::Blinn => (None, SpecularParams::Blinn { ms: c, gamma }),
        };
        MaterialParams {
            diffuse,
            specular,
            emission: [0.0; 3],
            ambient: [0.0; 3],
        }
    });
    let vectors = (unit64(), unit64(), unit64(), 0.0f64..0.3, any::<bool>()).prop_map(
        |(lx, n, w, spread, near_mirror)| {
            let wr = if near_mirror {
                let c = lx[0] * n[0] + lx[1] * n[1] + lx[2] * n[2];
                let r = [
                    2.0 * c * n[0] - lx[0] + spread * w[0],
                    2.0 * c * n[1] - lx[1] + spread * w[1],
                    2.0 * c * n[2] - lx[2] + spread * w[2],
                ];
                let l = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt().max(1e-9);
                [r[0] / l, r[1] / l, r[2] / l]
            } else {
                w
            };
            (to_f32(lx), to_f32(n), to_f32(wr))
        },
    );
    (material, vectors)
        .prop_map(|(m, (lx, n, wr))| (m, lx, n, wr))
        .prop_filter(
            "the light within 2^-6 of opposite the view",
            |(_, lx, _, wr)| {
                let s: f64 = (0..3).map(|i| (lx[i] as f64 + wr[i] as f64).powi(2)).sum();
                s >= 2f64.powi(-12)
            },
        )
        .boxed()
}

/// A whole shading case: lights, ambient light, material and surface point.
#[derive(Clone, Debug)]
pub struct ShadeCase {
    /// The lights.
    pub lights: Vec<LightParams>,
    /// `La`.
    pub ambient_light: [f32; 3],
    /// A hemisphere ambient light in place of `La`, or `None`.
    pub hemisphere: Option<HemisphereParams>,
    /// The material.
    pub material: MaterialParams,
    /// `x`.
    pub position: [f32; 3],
    /// `n`.
    pub normal: [f32; 3],
    /// `wr`.
    pub view: [f32; 3],
}

/// A scene of 1 to `max_lights` lights of every model around one point, with a two-part
/// material.
pub fn shade_case(max_lights: usize) -> BoxedStrategy<ShadeCase> {
    let models = proptest::sample::select(Model::ALL.to_vec());
    (
        point(),
        proptest::collection::vec(models, 1..=max_lights),
        color(0.2),
        (color(1.0), color(1.0)),
        1u16..=MAX_EXPONENT,
        0u8..3,
        (unit(), unit()),
    )
        .prop_flat_map(move |(x, models, la, (md, ms), gamma, spec, (n, wr))| {
            let lights: Vec<_> = models.into_iter().map(|m| light_near(m, x)).collect();
            let material = MaterialParams {
                diffuse: Some(md),
                specular: match spec {
                    0 => SpecularParams::None,
                    1 => SpecularParams::Phong { ms, gamma },
                    _ => SpecularParams::Blinn { ms, gamma },
                },
                emission: [0.0; 3],
                ambient: md,
            };
            lights.prop_map(move |lights| ShadeCase {
                lights,
                ambient_light: la,
                hemisphere: None,
                material,
                position: x,
                normal: n,
                view: wr,
            })
        })
        .boxed()
}
