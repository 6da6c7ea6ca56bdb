//! The f64 reference: CONVENTIONS.md's formulas, written again from the text, sharing no code
//! with `lightcore`. Parameters arrive as the same `f32` numbers lightcore gets, widened
//! exactly to `f64`.

use crate::params::{HemisphereParams, LightParams, MaterialParams, SpecularParams};

/// A vector or colour in f64.
pub type V3 = [f64; 3];

/// `[f32; 3]` widened (exactly) to f64.
pub fn wide(v: [f32; 3]) -> V3 {
    [v[0] as f64, v[1] as f64, v[2] as f64]
}

/// `a . b`.
pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

pub(crate) fn scale(a: V3, k: f64) -> V3 {
    [a[0] * k, a[1] * k, a[2] * k]
}

fn mul(a: V3, b: V3) -> V3 {
    [a[0] * b[0], a[1] * b[1], a[2] * b[2]]
}

/// `|a|`.
pub fn length(a: V3) -> f64 {
    dot(a, a).sqrt()
}

/// `a / |a|`, or `None` for the zero vector.
pub fn normalize(a: V3) -> Option<V3> {
    let l = length(a);
    (l > 0.0).then(|| scale(a, 1.0 / l))
}

/// `clamp(y)`: 0 below 0, y on [0, 1], 1 above 1.
pub fn clamp(y: f64) -> f64 {
    y.clamp(0.0, 1.0)
}

/// A light model's output: `lx` and `L(l, lx)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Illumination {
    /// `lx`.
    pub direction: V3,
    /// `L(l, lx)`.
    pub intensity: V3,
}

const NONE: Illumination = Illumination {
    direction: [0.0; 3],
    intensity: [0.0; 3],
};

fn decay(beta: u8, g: f64, distance: f64) -> f64 {
    (g / distance).powi(beta as i32)
}

fn cone(cos_a: f64, c_in: f64, c_out: f64) -> f64 {
    clamp((cos_a - c_out) / (c_in - c_out))
}

/// The unit vector from `x` toward `position` and the distance, or `None` at the position.
fn toward(position: [f32; 3], x: V3) -> Option<(V3, f64)> {
    let v = sub(wide(position), x);
    let d = length(v);
    (d > 0.0).then(|| (scale(v, 1.0 / d), d))
}

/// A spot's axis `d`: minus its aim, normalised.
fn axis(aim: [f32; 3]) -> V3 {
    scale(normalize(wide(aim)).unwrap_or([0.0; 3]), -1.0)
}

/// The range window `(clamp(1 − (d/r)^4))^2` of glTF's KHR_lights_punctual, or 1 without a
/// range.
pub fn window(range: Option<f32>, d: f64) -> f64 {
    match range {
        Some(r) => {
            let t = d / r as f64;
            clamp(1.0 - t * t * t * t).powi(2)
        }
        None => 1.0,
    }
}

/// The hemisphere ambient light `ground · (1 − k) + sky · k`, `k = clamp(0.5 (n . up) + 0.5)`,
/// with `up` normalised here.
pub fn hemisphere(sky: [f32; 3], ground: [f32; 3], up: [f32; 3], n: V3) -> V3 {
    let up = normalize(wide(up)).unwrap_or([0.0; 3]);
    let k = clamp(0.5 * dot(n, up) + 0.5);
    add(scale(wide(ground), 1.0 - k), scale(wide(sky), k))
}

/// The light model at `x`. A point exactly at a positional light gets no light.
pub fn illuminate(light: &LightParams, x: V3) -> Illumination {
    let lit = |direction: V3, color: [f32; 3], k: f64| Illumination {
        direction,
        intensity: scale(wide(color), k),
    };
    match *light {
        LightParams::Directional { toward, color } => {
            lit(normalize(wide(toward)).unwrap_or([0.0; 3]), color, 1.0)
        }
        LightParams::Point {
            position,
            color,
            beta,
            g,
            range,
        } => match toward(position, x) {
            Some((lx, d)) => lit(lx, color, decay(beta, g as f64, d) * window(range, d)),
            None => NONE,
        },
        LightParams::Spot {
            position,
            aim,
            color,
            c_in,
            c_out,
            beta,
            g,
            range,
        } => match toward(position, x) {
            Some((lx, d)) => {
                let dimming = cone(dot(lx, axis(aim)), c_in as f64, c_out as f64);
                lit(
                    lx,
                    color,
                    decay(beta, g as f64, d) * dimming * window(range, d),
                )
            }
            None => NONE,
        },
        LightParams::DirectionalSpot {
            position,
            aim,
            color,
            c_in,
            c_out,
        } => match toward(position, x) {
            Some((v, _)) => {
                let d = axis(aim);
                lit(d, color, cone(dot(v, d), c_in as f64, c_out as f64))
            }
            None => NONE,
        },
        LightParams::Cosine {
            position,
            aim,
            color,
        } => match toward(position, x) {
            Some((lx, _)) => lit(lx, color, clamp(dot(lx, axis(aim)))),
            None => NONE,
        },
        LightParams::Sphere { color, .. }
        | LightParams::Disk { color, .. }
        | LightParams::Quad { color, .. } => match crate::area::equivalent(light, x) {
            Some((lx, k)) => lit(lx, color, k),
            None => NONE,
        },
    }
}

/// The light one light reflects toward the viewer: `L(l, lx) * fr(x, lx, wr)`, or for an
/// area light `l * (md · kd + ms · ks)` with its documented approximation
/// ([`crate::area::factors`]).
pub fn reflected(light: &LightParams, m: &MaterialParams, x: V3, n: V3, wr: V3) -> V3 {
    match *light {
        LightParams::Sphere { color, .. }
        | LightParams::Disk { color, .. }
        | LightParams::Quad { color, .. } => {
            match crate::area::factors(light, x, n, wr, &m.specular) {
                Some((kd, ks)) => {
                    let md = m.diffuse.map_or([0.0; 3], wide);
                    let ms = match m.specular {
                        SpecularParams::None => [0.0; 3],
                        SpecularParams::Phong { ms, .. } | SpecularParams::Blinn { ms, .. } => {
                            wide(ms)
                        }
                    };
                    mul(wide(color), add(scale(md, kd), scale(ms, ks)))
                }
                None => [0.0; 3],
            }
        }
        _ => {
            let lit = illuminate(light, x);
            mul(lit.intensity, reflectance(m, lit.direction, n, wr))
        }
    }
}

/// Lambert: `md · clamp(lx . n)`.
pub fn lambert(md: V3, lx: V3, n: V3) -> V3 {
    scale(md, clamp(dot(lx, n)))
}

/// Phong: `ms · clamp(wr . r)^gamma`, `r = 2 (lx . n) n − lx`.
pub fn phong(ms: V3, gamma: u16, lx: V3, n: V3, wr: V3) -> V3 {
    let r = sub(scale(n, 2.0 * dot(lx, n)), lx);
    scale(ms, clamp(dot(wr, r)).powi(gamma as i32))
}

/// Blinn: `ms · clamp(n . h)^gamma`, `h = (lx + wr)/|lx + wr|` (0 where h is undefined).
pub fn blinn(ms: V3, gamma: u16, lx: V3, n: V3, wr: V3) -> V3 {
    match normalize(add(lx, wr)) {
        Some(h) => scale(ms, clamp(dot(n, h)).powi(gamma as i32)),
        None => [0.0; 3],
    }
}

/// `fr = f_diffuse + f_specular`.
pub fn reflectance(m: &MaterialParams, lx: V3, n: V3, wr: V3) -> V3 {
    let diffuse = m.diffuse.map_or([0.0; 3], |md| lambert(wide(md), lx, n));
    let specular = match m.specular {
        SpecularParams::None => [0.0; 3],
        SpecularParams::Phong { ms, gamma } => phong(wide(ms), gamma, lx, n, wr),
        SpecularParams::Blinn { ms, gamma } => blinn(wide(ms), gamma, lx, n, wr),
    };
    add(diffuse, specular)
}

/// The ambient light: a constant `La`, or a hemisphere.
#[derive(Clone, Copy, Debug)]
pub enum AmbientLight {
    /// `La`.
    Constant([f32; 3]),
    /// Sky and ground ([`hemisphere`]).
    Hemisphere(HemisphereParams),
}

impl From<[f32; 3]> for AmbientLight {
    fn from(la: [f32; 3]) -> Self {
        AmbientLight::Constant(la)
    }
}

impl AmbientLight {
    /// The ambient light a surface with normal `n` receives.
    pub fn at(&self, n: V3) -> V3 {
        match *self {
            AmbientLight::Constant(la) => wide(la),
            AmbientLight::Hemisphere(h) => hemisphere(h.sky, h.ground, h.up, n),
        }
    }

    /// A case's ambient light: its hemisphere if it has one, else `La`.
    pub fn of(la: [f32; 3], hemisphere: Option<HemisphereParams>) -> Self {
        hemisphere.map_or(AmbientLight::Constant(la), AmbientLight::Hemisphere)
    }

    /// Its part of a shaded point's [`amplification`]: how far `La(n) * ma` moves per unit of
    /// rounding in `n . up`, `0.5 · |sky − ground| · ma` (largest channel) for a hemisphere,
    /// whose blend `k = 0.5 (n . up) + 0.5` follows the normal; 0 for a constant `La`.
    pub fn amplification(&self, m: &MaterialParams) -> f64 {
        match *self {
            AmbientLight::Constant(_) => 0.0,
            AmbientLight::Hemisphere(h) => (0..3)
                .map(|i| 0.5 * (h.sky[i] as f64 - h.ground[i] as f64).abs() * m.ambient[i] as f64)
                .fold(0.0, f64::max),
        }
    }

    /// Its part of the fixed-point [`quantisation`] allowance: for a hemisphere, the two
    /// products `sky * ma` and `ground * ma` times the blend's share, as a light's colour
    /// product times its factor: `(1 + P_sky) + (1 + P_ground)` (largest channel each); 0 for
    /// a constant `La`, whose one product saturates or rounds once.
    pub fn quantisation(&self, m: &MaterialParams) -> f64 {
        let product = |c: [f32; 3]| {
            (0..3)
                .map(|i| c[i] as f64 * m.ambient[i] as f64)
                .fold(0.0, f64::max)
        };
        match *self {
            AmbientLight::Constant(_) => 0.0,
            AmbientLight::Hemisphere(h) => 2.0 + product(h.sky) + product(h.ground),
        }
    }
}

/// `L(x, wr) = Le + La(n) * ma + Σ_l L(l, lx) * fr(x, lx, wr)`.
pub fn shade(
    lights: &[LightParams],
    ambient_light: impl Into<AmbientLight>,
    m: &MaterialParams,
    x: V3,
    n: V3,
    wr: V3,
) -> V3 {
    let la = ambient_light.into().at(n);
    let mut sum = add(wide(m.emission), mul(la, wide(m.ambient)));
    for light in lights {
        sum = add(sum, reflected(light, m, x, n, wr));
    }
    sum
}

/// sRGB encoding of a linear value (IEC 61966-2-1), after clamping.
pub fn srgb_encode(v: f64) -> f64 {
    let v = clamp(v);
    if v <= 0.0031308 {
        12.92 * v
    } else {
        1.055 * v.powf(1.0 / 2.4) - 0.055
    }
}

/// Gamma 2.2 encoding after clamping.
pub fn gamma22_encode(v: f64) -> f64 {
    clamp(v).powf(1.0 / 2.2)
}

/// `round(255 · e)`.
pub fn to_code(e: f64) -> u8 {
    (255.0 * e).round() as u8
}

/// The 8-bit code of a linear value in the given encoding, in f64.
pub fn encode(encoding: lightcore::Encoding, v: f64) -> u8 {
    to_code(match encoding {
        lightcore::Encoding::Linear => clamp(v),
        lightcore::Encoding::Srgb => srgb_encode(v),
        lightcore::Encoding::Gamma22 => gamma22_encode(v),
    })
}

/// The unclamped light reaching `x` before any cone, `l · (g/|p − x|)^beta`, largest channel.
fn unconed(light: &LightParams, x: V3) -> f64 {
    let (color, decay_factor) = color_and_decay(light, x);
    wide(color).iter().fold(0.0, |a: f64, &b| a.max(b)) * decay_factor
}

/// A light's colour `l` and its decay at `x`: `(g/|p − x|)^beta`, 1 for lights without one,
/// and for an area light what a point light of its power gives.
fn color_and_decay(light: &LightParams, x: V3) -> ([f32; 3], f64) {
    match *light {
        LightParams::Directional { color, .. }
        | LightParams::DirectionalSpot { color, .. }
        | LightParams::Cosine { color, .. } => (color, 1.0),
        LightParams::Point {
            position,
            color,
            beta,
            g,
            ..
        }
        | LightParams::Spot {
            position,
            color,
            beta,
            g,
            ..
        } => (color, decay(beta, g as f64, length(sub(wide(position), x)))),
        LightParams::Sphere { color, .. }
        | LightParams::Disk { color, .. }
        | LightParams::Quad { color, .. } => (
            color,
            crate::area::equivalent(light, x).map_or(0.0, |(_, k)| k),
        ),
    }
}

/// How steeply a light's intensity depends on a cosine: `1/(c_in − c_out)` for the spots,
/// 1 for the cosine light, 0 for lights without a cone.
/// How much a range window moves when the distance moves by a relative rounding: for
/// `t = d/r < 1`, `8 t^4 (1 − t^4) (1 + 1/(2d))` (the window's relative slope, at most 2,
/// and in fixed point the distance's own absolute rounding, larger in relative terms close
/// to the light); 0 without a range or beyond it.
fn window_slope(light: &LightParams, x: V3) -> f64 {
    match *light {
        LightParams::Point {
            position,
            range: Some(r),
            ..
        }
        | LightParams::Spot {
            position,
            range: Some(r),
            ..
        } => {
            let d = length(sub(wide(position), x));
            let t4 = (d / r as f64).powi(4);
            if t4 < 1.0 {
                8.0 * t4 * (1.0 - t4) * (1.0 + 0.5 / d)
            } else {
                0.0
            }
        }
        _ => 0.0,
    }
}

fn cone_slope(light: &LightParams) -> f64 {
    match *light {
        LightParams::Spot { c_in, c_out, .. }
        | LightParams::DirectionalSpot { c_in, c_out, .. } => 1.0 / (c_in as f64 - c_out as f64),
        LightParams::Cosine { .. } => 1.0,
        // The horizon wrap's slope, and the disk's and quad's emitter cosine.
        LightParams::Sphere { .. } | LightParams::Disk { .. } | LightParams::Quad { .. } => 1.0,
        _ => 0.0,
    }
}

/// How steeply a material's reflectance depends on a cosine: `gamma · max(ms)` for the
/// specular part, plus `max(md)` for the diffuse part.
fn brdf_slope(m: &MaterialParams) -> f64 {
    let max = |c: [f32; 3]| c.iter().fold(0.0f64, |a, &b| a.max(b as f64));
    let diffuse = m.diffuse.map_or(0.0, max);
    let specular = match m.specular {
        SpecularParams::None => 0.0,
        SpecularParams::Phong { ms, gamma } | SpecularParams::Blinn { ms, gamma } => {
            gamma as f64 * max(ms)
        }
    };
    diffuse + specular
}

/// The amplification `A` of the error bounds: how much a result moves when a cosine
/// it depends on moves by 1. A cosine computed in a backend carries a few units of its
/// rounding `u` (2^-24 in f32, 2^-20 in fixed point), so the result carries about `u · A`.
///
/// - a light model: `l · (g/|p − x|)^beta / (c_in − c_out)` for the spots, `l` for the cosine
///   light, 0 for the directional and point lights (their intensity does not depend on a
///   cosine); for a light with a range, plus `l · (g/|p − x|)^beta` times the window's slope
///   (`window_slope`: at most 2, more close to the light in fixed point);
/// - a BRDF: `gamma · ms` for Phong and Blinn, `md` for Lambert;
/// - a shaded point: the sum over lights of `l · (g/|p − x|)^beta · (slope of the cone · fr_max
///   + slope of the BRDF)`.
pub fn amplification(case: Amplified<'_>) -> f64 {
    match case {
        Amplified::Light(light, x) => {
            unconed(light, wide(x)) * (cone_slope(light) + window_slope(light, wide(x)))
        }
        Amplified::Brdf(m) => brdf_slope(m),
        Amplified::Shade(lights, m, x) => {
            let max = |c: [f32; 3]| c.iter().fold(0.0f64, |a, &b| a.max(b as f64));
            let fr_max = m.diffuse.map_or(0.0, max)
                + match m.specular {
                    SpecularParams::None => 0.0,
                    SpecularParams::Phong { ms, .. } | SpecularParams::Blinn { ms, .. } => max(ms),
                };
            lights
                .iter()
                .map(|l| {
                    let slope = cone_slope(l) + window_slope(l, wide(x));
                    unconed(l, wide(x)) * (slope * fr_max + brdf_slope(m))
                })
                .sum()
        }
    }
}

/// What [`amplification`] is asked about.
#[derive(Clone, Copy, Debug)]
pub enum Amplified<'a> {
    /// A light model at a point.
    Light(&'a LightParams, [f32; 3]),
    /// A material's reflectance.
    Brdf(&'a MaterialParams),
    /// A whole shaded point.
    Shade(&'a [LightParams], &'a MaterialParams, [f32; 3]),
}

/// The quantisation allowance `Q` of the fixed-point contract over the whole accepted domain:
/// `Σ_l (1 + P_l) · max(1, D_l)`, with `D_l = (g/|p − x|)^beta` the decay (1 for lights
/// without one) and `P_l` the largest colour product `l * md` or `l * ms`.
///
/// A light's term is `(l * m) · k · cos`, each factor held to 2^-20 in Q12.20: a unit in the
/// colour product is multiplied by the decay, a unit in `k · cos` by the colour product (and
/// by the decay beyond 1). Where both are moderate (a light of strength `l·m ≤ 1` no nearer
/// than `g`), `4 · 2^-20 · Q` is below 2^-17 per light; it is large only where a dim colour
/// product meets a decay far above 1 (a point much nearer than `g`) or a product of colours
/// far above 1 meets a small factor, where the fixed-point term has few significant bits.
pub fn quantisation(lights: &[LightParams], m: &MaterialParams, x: [f32; 3]) -> f64 {
    let ms = match m.specular {
        SpecularParams::None => [0.0; 3],
        SpecularParams::Phong { ms, .. } | SpecularParams::Blinn { ms, .. } => ms,
    };
    let md = m.diffuse.unwrap_or([0.0; 3]);
    lights
        .iter()
        .map(|l| {
            let (color, d) = color_and_decay(l, wide(x));
            let p = (0..3)
                .map(|i| color[i] as f64 * (md[i] as f64).max(ms[i] as f64))
                .fold(0.0, f64::max);
            (1.0 + p) * d.max(1.0)
        })
        .sum()
}

/// The backend units an area light's point may move by in the whole-domain contract's
/// conditioning term ([`position_conditioning`]): six, as the contract allows six roundings
/// per unit of a cosine's amplification (`crate::F32_WHOLE_DOMAIN`).
pub const CONDITIONING_UNITS: f64 = 6.0;

/// The conditioning term `P` of the whole-domain contract, for the area lights among
/// `lights`: per area light, the largest change of any channel of the light it reflects
/// (f64) when `x` moves by `δ = 6 · unit · (|c − x| + offset)` along the light's axis (a disk's
/// or quad's normal, toward a sphere's centre), either way; summed over the lights.
///
/// A backend computes with the directions toward the light's parts rounded to its `unit`
/// (2^-24 in f32, 2^-20 in fixed point), which is the light seen from a point up to about
/// `unit · |c − x|` away; fixed point also holds `x` and `c` on its 2^-20 grid, up to
/// `√3 · 2^-20` apart along the axis (`offset = √3`). Where the result hardly depends on
/// where the point is, `P` is far below the bound; where it does, seen nearly edge-on (a
/// point within `10^-3` of `|c − x|` of a small quad's plane gives about `L · δ/h` for its
/// height `h`) or from the surface of a small sphere, no arithmetic in the backend's
/// precision that takes `c − x` in it can do better, and `P` is that change.
pub fn position_conditioning(
    lights: &[LightParams],
    m: &MaterialParams,
    x: [f32; 3],
    (n, wr): ([f32; 3], [f32; 3]),
    (unit, offset): (f64, f64),
) -> f64 {
    let (x, n, wr) = (wide(x), wide(n), wide(wr));
    lights
        .iter()
        .filter_map(|light| {
            let (c, axis) = match *light {
                LightParams::Sphere { center, .. } => (wide(center), sub(wide(center), x)),
                LightParams::Disk { center, facing, .. } => (wide(center), wide(facing)),
                LightParams::Quad { center, u, v, .. } => {
                    (wide(center), crate::area::cross(wide(u), wide(v)))
                }
                _ => return None,
            };
            let e = normalize(axis)?;
            let delta = CONDITIONING_UNITS * unit * (length(sub(c, x)) + offset);
            let here = reflected(light, m, x, n, wr);
            let change = [-delta, delta]
                .iter()
                .map(|&t| {
                    let moved = reflected(light, m, add(x, scale(e, t)), n, wr);
                    (0..3)
                        .map(|i| (moved[i] - here[i]).abs())
                        .fold(0.0, f64::max)
                })
                .fold(0.0, f64::max);
            Some(change)
        })
        .sum()
}

/// The half-vector allowance of the whole-domain contract, for a Blinn material: per light,
/// with `s = |lx + wr|` (the unnormalised half vector, in f64) and `L = l · (g/|p − x|)^beta`
/// (largest channel), returns `(extra amplification, absolute allowance)`.
///
/// Blinn's `n . h` moves by about `1/s` times a rounding of `lx`, so where the light is nearly
/// opposite the view (`s` small) the amplification is `L · gamma · ms · (1/s − 1)` more than
/// [`amplification`] counts. Where `s` is below four times the backend's `min_distance`, the
/// backend may find no half vector at all (a vector that short has no direction in it: fixed
/// point's 2^-11) and give no highlight: the allowance is then the whole highlight, `L · ms`.
/// Both are zero without Blinn. For an area light `lx` is its highlight's direction, toward
/// the representative point, and `L` its colour times that highlight's strength
/// ([`crate::area::highlight_direction`]).
pub fn half_vector_allowance(
    lights: &[LightParams],
    m: &MaterialParams,
    x: [f32; 3],
    (n, wr): ([f32; 3], [f32; 3]),
    min_distance: f64,
) -> (f64, f64) {
    let (ms, gamma) = match m.specular {
        SpecularParams::Blinn { ms, gamma } => (ms, gamma as f64),
        _ => return (0.0, 0.0),
    };
    let ms = ms.iter().fold(0.0f64, |a, &b| a.max(b as f64));
    let mut extra = 0.0;
    let mut absolute = 0.0;
    for light in lights {
        let (lx, strength) = match light {
            LightParams::Sphere { color, .. }
            | LightParams::Disk { color, .. }
            | LightParams::Quad { color, .. } => {
                let Some((lx, k)) =
                    crate::area::highlight_direction(light, wide(x), wide(n), wide(wr))
                else {
                    continue;
                };
                (lx, wide(*color).iter().fold(0.0f64, |a, &b| a.max(b)) * k)
            }
            _ => (
                illuminate(light, wide(x)).direction,
                unconed(light, wide(x)),
            ),
        };
        let s = length(add(lx, wide(wr)));
        if s < 4.0 * min_distance {
            absolute += strength * ms;
        } else {
            extra += strength * gamma * ms * (1.0 / s - 1.0).max(0.0);
        }
    }
    (extra, absolute)
}
