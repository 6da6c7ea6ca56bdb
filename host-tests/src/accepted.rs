//! Everything the constructors accept, as proptest strategies: the whole domain the accuracy
//! contract is promised over, edges included (not [`crate::domain`]'s comfortable part of it).
//!
//! Both backends are compared on the same inputs, so the draws are what fixed point (the
//! narrower backend) accepts:
//!
//! | quantity | drawn from |
//! | --- | --- |
//! | coordinates (points, light positions) | [-1024, 1024] each, edges included |
//! | distance \|p − x\| | log-uniform from [`MIN_DISTANCE`] to 3547, or wherever `p` falls |
//! | colours `l`, `md`, `ms`, `Le`, `ma`, `La`, sky, ground | 0, or log-uniform from 2^-20 to 2047, edges included |
//! | ambient light | black two times in six, a colour two, a hemisphere (any `up`) two |
//! | target distance `g`, range `r` | log-uniform from 2^-11 to 2047, edges included |
//! | cones | any `c_out` in [-1, 1), `c_in − c_out` log-uniform from 1/2047 up |
//! | exponent | 1 to 1024, edges included |
//! | unit vectors | uniform on the sphere; the view near the mirror direction half of the time |
//!
//! Magnitudes are drawn log-uniformly with the edges themselves one draw in five, so each
//! decade of every parameter is tried about as often as every other.

use crate::domain::{ShadeCase, log_uniform, unit64};
use crate::params::{HemisphereParams, LightParams, MaterialParams, SpecularParams};
use proptest::prelude::*;

/// Largest coordinate of the contract.
pub const MAX_COORDINATE: f32 = 1024.0;
/// Smallest light distance drawn: fixed point's `MIN_DISTANCE` (2^-11), a little above.
pub const MIN_DISTANCE: f64 = 1.0 / 2048.0 * 1.001;
/// Largest colour, `g` and range the constructors accept in fixed point.
pub const MAX_VALUE: f64 = 2047.0;
/// Smallest non-zero colour drawn: one unit of Q12.20.
pub const MIN_COLOR: f64 = 1.0 / 1_048_576.0;
/// Smallest `g` and range drawn.
pub const MIN_LENGTH: f64 = 1.0 / 2048.0;
/// Largest exponent the constructors accept.
pub const MAX_EXPONENT: u16 = 1024;

fn f32x3(v: [f64; 3]) -> [f32; 3] {
    v.map(grid)
}

/// `v` on the grid of both backends: a multiple of 2^-20 (what Q12.20 holds) that is also an
/// f32 (below 16 such a multiple has at most 24 significant bits; above, f32's own grid is
/// coarser). So both backends shade the same parameters, and the f64 reference too: what
/// the contract compares is the arithmetic, not the rounding of the inputs to Q12.20 (which
/// the docs state apart).
pub fn grid(v: f64) -> f32 {
    ((v * 1_048_576.0).round() / 1_048_576.0) as f32
}

/// `lo`, `hi`, or log-uniform between them: the edges one draw in five, all on the
/// [`grid`] (the edge [`MIN_DISTANCE`] is not on it: as a sphere's radius it was held 0.1%
/// apart by the two backends, which showed as fixed point missing the contract).
pub fn magnitude(lo: f64, hi: f64) -> impl Strategy<Value = f32> + Clone {
    prop_oneof![
        1 => Just(grid(lo)),
        1 => Just(grid(hi)),
        8 => log_uniform(lo, hi).prop_map(grid),
    ]
}

/// A colour component: 0 one draw in six, else [`magnitude`] from 2^-20 to 2047.
pub fn component() -> impl Strategy<Value = f32> + Clone {
    prop_oneof![1 => Just(0.0f32), 5 => magnitude(MIN_COLOR, MAX_VALUE)]
}

/// A colour of the whole accepted range; a grey one (three equal components) a third of the
/// time, since most scenes have them.
pub fn color() -> impl Strategy<Value = [f32; 3]> + Clone {
    prop_oneof![
        2 => [component(), component(), component()],
        1 => component().prop_map(|c| [c; 3]),
    ]
}

/// A coordinate in [-1024, 1024]: uniform, small (log-uniform to 2^-20 with either sign), or
/// an edge.
pub fn coordinate() -> impl Strategy<Value = f32> + Clone {
    let m = MAX_COORDINATE;
    prop_oneof![
        6 => (-m..=m).prop_map(|v| grid(v as f64)),
        2 => (magnitude(MIN_COLOR, m as f64), any::<bool>()).prop_map(|(v, s)| if s { -v } else { v }),
        1 => prop_oneof![Just(-m), Just(m), Just(0.0f32)],
    ]
}

/// A point with coordinates in [-1024, 1024].
pub fn point() -> impl Strategy<Value = [f32; 3]> + Clone {
    [coordinate(), coordinate(), coordinate()]
}

/// A light position for a shaded point `x`: anywhere, or at a log-uniform distance from
/// [`MIN_DISTANCE`] to 3547 (kept inside the coordinate range, and at least `MIN_DISTANCE`
/// away after rounding to f32).
pub fn position_for(x: [f32; 3]) -> impl Strategy<Value = [f32; 3]> {
    let near = (unit64(), log_uniform(MIN_DISTANCE, 3547.0)).prop_map(move |(u, d)| {
        let m = MAX_COORDINATE as f64;
        let p = [0, 1, 2].map(|i| (x[i] as f64 + u[i] * d).clamp(-m, m));
        f32x3(p)
    });
    prop_oneof![3 => near, 1 => point()].prop_filter("a light at least 2^-11 from x", move |p| {
        let d2: f64 = (0..3).map(|i| (p[i] as f64 - x[i] as f64).powi(2)).sum();
        d2.sqrt() >= MIN_DISTANCE
    })
}

/// `(c_in, c_out)`: any `c_out` in [-1, 1) (the edges included), `c_in − c_out` log-uniform
/// from 1/2047 (a little above, the narrowest fixed point accepts) to the rest of the way to 1.
pub fn cone() -> impl Strategy<Value = (f32, f32)> {
    let c_out = prop_oneof![
        8 => (-1.0f32..0.9995).prop_map(|c| grid(c as f64)),
        1 => Just(-1.0f32),
        1 => Just(grid(0.999)),
    ];
    (c_out, 0.0f64..=1.0).prop_filter_map("room for the narrowest cone", |(c_out, t)| {
        let min = 1.001 / 2047.0;
        let room = 1.0 - c_out as f64;
        if room < 2.0 * min {
            return None;
        }
        // log-uniform width from min to room
        let w = (min.ln() + t * (room.ln() - min.ln())).exp();
        let c_in = grid(c_out as f64 + w).min(1.0);
        (c_in - c_out >= min as f32).then_some((c_in, c_out))
    })
}

/// A direction a spot or cosine light shines in: toward `x`, spread, or anywhere.
fn aim_for(p: [f32; 3], x: [f32; 3]) -> impl Strategy<Value = [f32; 3]> {
    (unit64(), 0.0f64..2.0)
        .prop_map(move |(w, spread)| {
            let v = [0, 1, 2].map(|i| x[i] as f64 - p[i] as f64);
            let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-30);
            f32x3([0, 1, 2].map(|i| v[i] / l + spread * w[i]))
        })
        .prop_filter("a non-zero aim", |a| a.iter().any(|c| c.abs() > 1e-3))
}

fn length() -> impl Strategy<Value = f32> + Clone {
    magnitude(MIN_LENGTH, MAX_VALUE)
}

fn range() -> impl Strategy<Value = Option<f32>> + Clone {
    prop_oneof![2 => Just(None), 1 => magnitude(MIN_DISTANCE, MAX_VALUE).prop_map(Some)]
}

/// A punctual light of any model, anywhere the constructors accept, for the point `x`.
pub fn punctual_light_for(x: [f32; 3]) -> BoxedStrategy<LightParams> {
    let directional = (unit64(), color())
        .prop_map(|(d, color)| LightParams::Directional {
            toward: f32x3(d),
            color,
        })
        .boxed();
    let point = (position_for(x), color(), 0u8..=2, length(), range())
        .prop_map(|(position, color, beta, g, range)| LightParams::Point {
            position,
            color,
            beta,
            g,
            range,
        })
        .boxed();
    let spot = (position_for(x), color(), cone(), 0u8..=2, length(), range())
        .prop_flat_map(move |(position, color, (c_in, c_out), beta, g, range)| {
            aim_for(position, x).prop_map(move |aim| LightParams::Spot {
                position,
                aim,
                color,
                c_in,
                c_out,
                beta,
                g,
                range,
            })
        })
        .boxed();
    let directional_spot = (position_for(x), color(), cone())
        .prop_flat_map(move |(position, color, (c_in, c_out))| {
            aim_for(position, x).prop_map(move |aim| LightParams::DirectionalSpot {
                position,
                aim,
                color,
                c_in,
                c_out,
            })
        })
        .boxed();
    let cosine = (position_for(x), color())
        .prop_flat_map(move |(position, color)| {
            aim_for(position, x).prop_map(move |aim| LightParams::Cosine {
                position,
                aim,
                color,
            })
        })
        .boxed();
    prop_oneof![directional, point, spot, directional_spot, cosine].boxed()
}

/// An area light (sphere, disk or quad) anywhere the constructors accept, for the point `x`:
/// sizes from 2^-11 to 2047 (a quad's edges perpendicular), `x` inside a sphere too. Lights
/// the constructors refuse in either backend (a quad whose radiance `g²/A` does not fit) are
/// drawn again.
pub fn area_light_for(x: [f32; 3]) -> BoxedStrategy<LightParams> {
    let size = || magnitude(MIN_DISTANCE, MAX_VALUE);
    let sphere = (position_for(x), size(), color(), length())
        .prop_map(|(center, radius, color, g)| LightParams::Sphere {
            center,
            radius,
            color,
            g,
        })
        .boxed();
    let disk = (position_for(x), unit64(), size(), color(), length())
        .prop_map(|(center, f, radius, color, g)| LightParams::Disk {
            center,
            facing: f32x3(f),
            radius,
            color,
            g,
        })
        .boxed();
    let quad = (
        position_for(x),
        unit64(),
        unit64(),
        size(),
        size(),
        color(),
        length(),
    )
        .prop_filter_map(
            "two edges that are not parallel",
            |(center, a, b, wu, wv, color, g)| {
                // v: b without its part along a, so the edges are perpendicular.
                let ab = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
                let w = [0, 1, 2].map(|i| b[i] - ab * a[i]);
                let wl = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
                (wl > 1e-3).then(|| LightParams::Quad {
                    center,
                    u: f32x3(a.map(|c| c * wu as f64)),
                    v: f32x3(w.map(|c| c / wl * wv as f64)),
                    color,
                    g,
                })
            },
        )
        .boxed();
    prop_oneof![sphere, disk, quad]
        .prop_filter("accepted by both backends", |l| {
            l.build::<f32>().is_ok() && l.build::<lightcore::Fx>().is_ok()
        })
        .boxed()
}

/// Any light: punctual four times in five, else an area light.
pub fn light_for(x: [f32; 3]) -> BoxedStrategy<LightParams> {
    prop_oneof![4 => punctual_light_for(x), 1 => area_light_for(x)].boxed()
}

/// An exponent from 1 to 1024, the edges one draw in five.
pub fn exponent() -> impl Strategy<Value = u16> {
    prop_oneof![1 => Just(1u16), 1 => Just(MAX_EXPONENT), 8 => log_uniform(1.0, 1024.0).prop_map(|g| g.round() as u16)]
}

/// A material with any parts, each colour of the whole accepted range.
pub fn material() -> impl Strategy<Value = MaterialParams> {
    (
        prop_oneof![1 => Just(None), 3 => color().prop_map(Some)],
        (color(), exponent(), 0u8..3),
        prop_oneof![3 => Just([0.0f32; 3]), 1 => color()],
        prop_oneof![2 => Just([0.0f32; 3]), 1 => color()],
    )
        .prop_map(
            |(diffuse, (ms, gamma, kind), emission, ambient)| MaterialParams {
                diffuse,
                specular: match kind {
                    0 => SpecularParams::None,
                    1 => SpecularParams::Phong { ms, gamma },
                    _ => SpecularParams::Blinn { ms, gamma },
                },
                emission,
                ambient,
            },
        )
}

/// `(n, wr)`: unit vectors, the view near the mirror direction of `lx` half of the time
/// (where highlights are), rounded to f32.
fn normal_and_view(lx: [f64; 3]) -> impl Strategy<Value = ([f32; 3], [f32; 3])> {
    (unit64(), unit64(), log_uniform(1e-4, 0.5), any::<bool>()).prop_map(
        move |(n, w, spread, near_mirror)| {
            let wr = if near_mirror {
                let c = lx[0] * n[0] + lx[1] * n[1] + lx[2] * n[2];
                let r = [0, 1, 2].map(|i| 2.0 * c * n[i] - lx[i] + spread * w[i]);
                let l = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt().max(1e-30);
                r.map(|c| c / l)
            } else {
                w
            };
            (f32x3(n), f32x3(wr))
        },
    )
}

/// The unit vector from `x` toward a light (for aiming the view at its highlight).
fn toward(light: &LightParams, x: [f32; 3]) -> [f64; 3] {
    let v = match *light {
        LightParams::Directional { toward, .. } => toward.map(f64::from),
        LightParams::Point { position, .. }
        | LightParams::Spot { position, .. }
        | LightParams::DirectionalSpot { position, .. }
        | LightParams::Cosine { position, .. }
        | LightParams::Sphere {
            center: position, ..
        }
        | LightParams::Disk {
            center: position, ..
        }
        | LightParams::Quad {
            center: position, ..
        } => [0, 1, 2].map(|i| position[i] as f64 - x[i] as f64),
    };
    let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt().max(1e-30);
    v.map(|c| c / l)
}

/// A whole shading case from everything the constructors accept: 1 to `max_lights`
/// punctual lights, any material, ambient light, point, normal and view: the domain of the
/// asserted contract.
pub fn shade_case(max_lights: usize) -> BoxedStrategy<ShadeCase> {
    case_of(max_lights, punctual_light_for)
}

/// As [`shade_case`], with area lights among the lights one in five: measured against the
/// same contract, not asserted (docs/RELIABILITY.md).
pub fn shade_case_with_area_lights(max_lights: usize) -> BoxedStrategy<ShadeCase> {
    case_of(max_lights, light_for)
}

/// One area light (sphere, disk or quad, a third each) and everything else as
/// [`shade_case`]: the area lights' measured share ([`area_light_for`]).
pub fn area_light_case() -> BoxedStrategy<ShadeCase> {
    case_of(1, area_light_for)
}

/// A hemisphere ambient light: any sky and ground colours, `up` anywhere (of length 2^-10 to 2^10).
pub fn hemisphere() -> impl Strategy<Value = HemisphereParams> {
    (color(), color(), unit64(), -10.0f64..10.0).prop_map(|(sky, ground, up, e)| HemisphereParams {
        sky,
        ground,
        up: f32x3(up.map(|c| c * e.exp2())),
    })
}

fn case_of(
    max_lights: usize,
    light: fn([f32; 3]) -> BoxedStrategy<LightParams>,
) -> BoxedStrategy<ShadeCase> {
    (
        point(),
        1..=max_lights,
        material(),
        prop_oneof![1 => Just([0.0f32; 3]), 1 => color()],
        prop_oneof![2 => Just(None), 1 => hemisphere().prop_map(Some)],
    )
        .prop_flat_map(move |(x, count, material, la, hemisphere)| {
            (
                proptest::collection::vec(light(x), count),
                Just((x, material, la, hemisphere)),
            )
        })
        .prop_flat_map(|(lights, (x, material, la, hemisphere))| {
            let lx = toward(&lights[0], x);
            normal_and_view(lx).prop_map(move |(n, wr)| ShadeCase {
                lights: lights.clone(),
                ambient_light: la,
                hemisphere,
                material,
                position: x,
                normal: n,
                view: wr,
            })
        })
        .boxed()
}

/// A case of [`shade_case`]`(8)` drawn from a 32-byte seed (ChaCha): for the fuzz target
/// `differential`, whose bytes choose the seed, so that coverage guides which cases it keeps.
pub fn case_from_seed(seed: [u8; 32]) -> ShadeCase {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &seed);
    let mut runner = TestRunner::new_with_rng(Config::default(), rng);
    loop {
        // A draw fails only where a filter rejects too often, which a new draw mends.
        if let Ok(tree) = shade_case(8).new_tree(&mut runner) {
            return tree.current();
        }
    }
}
