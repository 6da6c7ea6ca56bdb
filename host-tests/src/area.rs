//! The area lights in f64: their approximations written again from lightcore's docs
//! ([`factors`]), and the integral they approximate, computed by quadrature ([`integral`]).
//!
//! Both give two numbers per point and unit light colour: `kd`, the diffuse part
//! (`∫ (Le/l) clamp(lx . n) dω`, times `md`), and `ks`, the specular part
//! (`∫ (Le/l) lobe(lx) dω`, times `ms`, where `lobe` is Phong's `clamp(wr . r)^gamma` or
//! Blinn's `clamp(n . h)^gamma`, with no horizon cut, as for the punctual lights).

use crate::params::{LightParams, SpecularParams};
use crate::reference::{V3, add, dot, length, normalize, scale, sub, wide};
use std::f64::consts::PI;

/// `a × b`.
pub(crate) fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The specular lobe at `lx` (`ms = 1`); 0 without a specular part.
pub fn lobe(spec: &SpecularParams, lx: V3, n: V3, wr: V3) -> f64 {
    match *spec {
        SpecularParams::None => 0.0,
        SpecularParams::Phong { gamma, .. } => {
            let r = sub(scale(n, 2.0 * dot(lx, n)), lx);
            dot(wr, r).clamp(0.0, 1.0).powi(gamma as i32)
        }
        SpecularParams::Blinn { gamma, .. } => match normalize(add(lx, wr)) {
            Some(h) => dot(n, h).clamp(0.0, 1.0).powi(gamma as i32),
            None => 0.0,
        },
    }
}

/// `1/Ω_lobe`: `(gamma + 1)/(2π)` for Phong, `(gamma + 2)/(8π)` for Blinn.
pub fn inverse_lobe(spec: &SpecularParams) -> f64 {
    match *spec {
        SpecularParams::None => 0.0,
        SpecularParams::Phong { gamma, .. } => (gamma as f64 + 1.0) / (2.0 * PI),
        SpecularParams::Blinn { gamma, .. } => (gamma as f64 + 2.0) / (8.0 * PI),
    }
}

/// `Le / l`: `g²/(π R²)` for sphere and disk, `g²/A` for the quad.
pub fn radiance(light: &LightParams) -> f64 {
    match *light {
        LightParams::Sphere { radius, g, .. } | LightParams::Disk { radius, g, .. } => {
            (g as f64).powi(2) / (PI * (radius as f64).powi(2))
        }
        LightParams::Quad { u, v, g, .. } => {
            (g as f64).powi(2) / (length(wide(u)) * length(wide(v)))
        }
        _ => 0.0,
    }
}

/// The sphere/disk horizon wrap: `c` for `c ≥ s`, `(c + s)²/(4 s)` for `−s < c < s`, else 0.
pub fn horizon_cosine(c: f64, s: f64) -> f64 {
    if c >= s {
        c
    } else if c > -s {
        (c + s).powi(2) / (4.0 * s)
    } else {
        0.0
    }
}

/// The highlight: `strength · lobe(toward) / (1 + Ω/Ω_lobe)`.
fn highlight(spec: &SpecularParams, strength: f64, omega: f64, toward: V3, n: V3, wr: V3) -> f64 {
    // Blinn's lobe, seen from `wr`, covers `8π (n . wr)/(gamma + 2)` of the directions `lx`
    // (dω_l = 4 (wr . h) dω_h): it narrows as the view grazes; n . wr is taken in [1/16, 1].
    let k = match spec {
        SpecularParams::Blinn { .. } => 1.0 / dot(n, wr).clamp(0.0625, 1.0),
        _ => 1.0,
    };
    strength * lobe(spec, toward, n, wr) / (1.0 + omega * inverse_lobe(spec) * k)
}

fn reflected_ray(n: V3, wr: V3) -> V3 {
    sub(scale(n, 2.0 * dot(wr, n)), wr)
}

/// What an area light's model gives at `x` as a point light: the direction toward its
/// centre and `Le·Ω/l` (lightcore's `illuminate` for area lights); `None` where nothing.
pub fn equivalent(light: &LightParams, x: V3) -> Option<(V3, f64)> {
    seen(light, x).map(|s| (s.lx, s.strength))
}

struct Seen {
    offset: V3,
    lx: V3,
    d: f64,
    /// `Le·Ω/l`.
    strength: f64,
    /// `sin` of the angular radius (sphere, disk).
    sine: f64,
    /// `Ω`.
    omega: f64,
}

fn seen(light: &LightParams, x: V3) -> Option<Seen> {
    match *light {
        LightParams::Sphere {
            center, radius, g, ..
        } => {
            let offset = sub(wide(center), x);
            let d = length(offset);
            let lx = normalize(offset)?;
            let (r, g) = (radius as f64, g as f64);
            let dd = d.max(r);
            let sine = r / dd;
            Some(Seen {
                offset,
                lx,
                d,
                strength: (g / dd).powi(2),
                sine,
                omega: PI * sine * sine,
            })
        }
        LightParams::Disk {
            center,
            facing,
            radius,
            g,
            ..
        } => {
            // The disk's vector irradiance Φ = π r² V in closed form (parallel and
            // perpendicular form factors), in lengths over h = sqrt(d² + R²).
            let offset = sub(wide(center), x);
            let f = normalize(wide(facing))?;
            let height = -dot(offset, f);
            if height <= 0.0 {
                return None;
            }
            let in_plane = add(offset, scale(f, height));
            let d = length(offset);
            let (rr, g) = (radius as f64, g as f64);
            let h = (d * d + rr * rr).sqrt();
            let (a, b, r) = (height / h, length(in_plane) / h, rr / h);
            let q = (1.0 - 4.0 * r * r * b * b).sqrt();
            let parallel = (1.0 - 2.0 * b * b / (1.0 + q)) / q;
            let perpendicular = 2.0 * a / (q * (1.0 + q));
            let v = sub(scale(in_plane, perpendicular / h), scale(f, parallel));
            let v_length = length(v);
            let sine = r * v_length.sqrt();
            Some(Seen {
                offset,
                lx: normalize(v)?,
                d,
                strength: (g / h).powi(2) * v_length,
                sine,
                omega: PI * sine * sine,
            })
        }
        LightParams::Quad {
            center, u, v, g, ..
        } => {
            let offset = sub(wide(center), x);
            let f = normalize(cross(wide(u), wide(v)))?;
            if dot(offset, f) >= 0.0 {
                return None;
            }
            let _ = g;
            // Φ = ½ Σ θ_i ĉ_i over the whole rectangle: its solid angle is about |Φ|.
            let phi = polygon_vector(&quad_corners(center, u, v, x));
            let omega = length(phi);
            Some(Seen {
                offset,
                lx: normalize(phi)?,
                d: length(offset),
                strength: radiance(light) * omega,
                sine: 0.0,
                omega,
            })
        }
        _ => None,
    }
}

/// Lambert's formula for a polygon given by directions from `x` (any lengths), clipped to
/// the horizon of `n`: `½ Σ θ_i n . ĉ_i`, with `θ = atan2(|a × b|, a . b)` (`acos` of the
/// dot product loses half its bits for a small `θ`).
pub fn polygon_cosine_integral(corners: &[V3], n: V3) -> f64 {
    let mut clipped: Vec<V3> = Vec::new();
    for i in 0..corners.len() {
        let (a, b) = (corners[i], corners[(i + 1) % corners.len()]);
        let (da, db) = (dot(a, n), dot(b, n));
        if da >= 0.0 {
            clipped.push(a);
        }
        if (da >= 0.0) != (db >= 0.0) {
            // The point of the edge a→b on the plane n . w = 0.
            let t = da / (da - db);
            clipped.push(add(a, scale(sub(b, a), t)));
        }
    }
    let units: Vec<V3> = clipped.iter().filter_map(|&w| normalize(w)).collect();
    let mut sum = 0.0;
    for i in 0..units.len() {
        let (a, b) = (units[i], units[(i + 1) % units.len()]);
        let c = cross(a, b);
        let s = length(c);
        if s > 0.0 {
            sum += s.atan2(dot(a, b)) * dot(n, c) / s;
        }
    }
    (0.5 * sum).max(0.0)
}

/// Lambert's vector for a polygon given by directions from `x`, unclipped: `½ Σ θ_i ĉ_i`.
pub fn polygon_vector(corners: &[V3]) -> V3 {
    let units: Vec<V3> = corners.iter().filter_map(|&w| normalize(w)).collect();
    let mut sum = [0.0; 3];
    for i in 0..units.len() {
        let (a, b) = (units[i], units[(i + 1) % units.len()]);
        let c = cross(a, b);
        let s = length(c);
        if s > 0.0 {
            sum = add(sum, scale(c, s.atan2(dot(a, b)) / s));
        }
    }
    scale(sum, 0.5)
}

/// The quad's corners `c ± u/2 ± v/2` relative to `x`, wound so that Lambert's sum is
/// positive in front.
fn quad_corners(center: [f32; 3], u: [f32; 3], v: [f32; 3], x: V3) -> [V3; 4] {
    let o = sub(wide(center), x);
    let (hu, hv) = (scale(wide(u), 0.5), scale(wide(v), 0.5));
    [
        sub(sub(o, hu), hv),
        add(sub(o, hu), hv),
        add(add(o, hu), hv),
        sub(add(o, hu), hv),
    ]
}

/// The approximations lightcore documents, in f64: `(kd, ks)` per unit colour, or `None`
/// where the light gives nothing (behind a disk or quad, at a sphere's centre).
pub fn factors(
    light: &LightParams,
    x: V3,
    n: V3,
    wr: V3,
    spec: &SpecularParams,
) -> Option<(f64, f64)> {
    let s = seen(light, x)?;
    let kd = match *light {
        LightParams::Sphere { .. } | LightParams::Disk { .. } => {
            s.strength * horizon_cosine(dot(s.lx, n), s.sine)
        }
        LightParams::Quad { center, u, v, .. } => {
            radiance(light) * polygon_cosine_integral(&quad_corners(center, u, v, x), n)
        }
        _ => return None,
    };
    let toward = representative_point(light, &s, reflected_ray(n, wr))?;
    let ks = highlight(spec, s.strength, s.omega, toward, n, wr);
    Some((kd, ks))
}

/// The highlight's direction `lx` (toward the representative point) and its strength
/// `Le·Ω/l`, as [`factors`] takes them: what a Blinn half vector is made from.
pub fn highlight_direction(light: &LightParams, x: V3, n: V3, wr: V3) -> Option<(V3, f64)> {
    let s = seen(light, x)?;
    let toward = representative_point(light, &s, reflected_ray(n, wr))?;
    Some((toward, s.strength))
}

/// The unit direction toward the light's point nearest the mirror ray `r`.
fn representative_point(light: &LightParams, s: &Seen, r: V3) -> Option<V3> {
    let closest = match *light {
        LightParams::Sphere { radius, .. } => {
            let on_ray = scale(r, dot(s.offset, r).max(0.0));
            let to_ray = sub(on_ray, s.offset);
            let rr = radius as f64;
            // Inside the sphere (or on it) the mirror ray meets the light in every direction.
            if length(s.offset) <= rr {
                r
            } else if length(to_ray) > rr {
                add(s.offset, scale(normalize(to_ray)?, rr))
            } else {
                on_ray
            }
        }
        LightParams::Disk { facing, radius, .. } => {
            let f = normalize(wide(facing))?;
            let rr = radius as f64;
            let rim = |w: V3| {
                if length(w) > rr {
                    scale(normalize(w).unwrap_or([0.0; 3]), rr)
                } else {
                    w
                }
            };
            let b = dot(r, f);
            if b < 0.0 {
                let t = dot(s.offset, f) / b;
                add(s.offset, rim(sub(scale(r, t), s.offset)))
            } else {
                let q = sub(scale(r, s.d), s.offset);
                add(s.offset, rim(sub(q, scale(f, dot(q, f)))))
            }
        }
        LightParams::Quad { u, v, .. } => {
            let f = normalize(cross(wide(u), wide(v)))?;
            let (eu, ev) = (normalize(wide(u))?, normalize(wide(v))?);
            let (w, h) = (0.5 * length(wide(u)), 0.5 * length(wide(v)));
            let b = dot(r, f);
            let hit = if b < 0.0 {
                let t = dot(s.offset, f) / b;
                sub(scale(r, t), s.offset)
            } else {
                sub(scale(r, s.d), s.offset)
            };
            let (pu, pv) = (dot(hit, eu).clamp(-w, w), dot(hit, ev).clamp(-h, h));
            add(s.offset, add(scale(eu, pu), scale(ev, pv)))
        }
        _ => return None,
    };
    Some(normalize(closest).unwrap_or([0.0; 3]))
}

/// Gauss–Legendre nodes and weights on [0, 1] (8 points), for the composite rules below.
fn gauss8() -> [(f64, f64); 8] {
    const X: [f64; 4] = [
        0.1834346424956498,
        0.525532409916329,
        0.7966664774136267,
        0.9602898564975363,
    ];
    const W: [f64; 4] = [
        0.362683783378362,
        0.3137066458778873,
        0.2223810344533745,
        0.1012285362903763,
    ];
    let mut out = [(0.0, 0.0); 8];
    for i in 0..4 {
        out[2 * i] = (0.5 - 0.5 * X[i], 0.5 * W[i]);
        out[2 * i + 1] = (0.5 + 0.5 * X[i], 0.5 * W[i]);
    }
    out
}

/// Calls `f(s, t, weight)` at the nodes of a composite rule for `∫∫ ds dt` over [0, 1]²:
/// `panels` × `panels` cells of 8 × 8 Gauss points.
fn square_rule(panels: usize, mut f: impl FnMut(f64, f64, f64)) {
    let g = gauss8();
    let h = 1.0 / panels as f64;
    for i in 0..panels {
        for &(xs, ws) in &g {
            let s = (i as f64 + xs) * h;
            for j in 0..panels {
                for &(xt, wt) in &g {
                    let t = (j as f64 + xt) * h;
                    f(s, t, ws * wt * h * h);
                }
            }
        }
    }
}

/// The rendering integral over the light, `(∫ (Le/l) clamp(lx . n) dω, ∫ (Le/l) lobe(lx) dω)`,
/// by composite Gauss–Legendre quadrature with `panels`² cells of 64 points: over the cone of
/// directions a sphere fills (in `cos` of the angle from its centre and azimuth), over a
/// disk's area in polar coordinates, over a quad's area. Only for `x` outside the sphere or
/// in front of the disk or quad.
pub fn integral(
    light: &LightParams,
    x: V3,
    n: V3,
    wr: V3,
    spec: &SpecularParams,
    panels: usize,
) -> (f64, f64) {
    let le = radiance(light);
    let mut diffuse = 0.0;
    let mut specular = 0.0;
    let mut add_direction = |lx: V3, weight: f64| {
        diffuse += weight * dot(lx, n).max(0.0);
        specular += weight * lobe(spec, lx, n, wr);
    };
    match *light {
        LightParams::Sphere { center, radius, .. } => {
            let offset = sub(wide(center), x);
            let d = length(offset);
            let w = scale(offset, 1.0 / d);
            let cos_alpha = (1.0 - (radius as f64 / d).powi(2)).max(0.0).sqrt();
            // An orthonormal frame around the centre direction.
            let helper = if w[0].abs() < 0.9 {
                [1.0, 0.0, 0.0]
            } else {
                [0.0, 1.0, 0.0]
            };
            let a = normalize(cross(w, helper)).unwrap();
            let b = cross(w, a);
            // dω = d(cos) dφ over cos in [cos α, 1], φ in [0, 2π).
            let jacobian = (1.0 - cos_alpha) * 2.0 * PI;
            square_rule(panels, |s, t, weight| {
                let c = cos_alpha + (1.0 - cos_alpha) * s;
                let sn = (1.0 - c * c).max(0.0).sqrt();
                let phi = 2.0 * PI * t;
                let lx = add(
                    scale(w, c),
                    add(scale(a, sn * phi.cos()), scale(b, sn * phi.sin())),
                );
                add_direction(lx, weight * le * jacobian);
            });
        }
        LightParams::Disk {
            center,
            facing,
            radius,
            ..
        } => {
            let f = normalize(wide(facing)).unwrap();
            let helper = if f[0].abs() < 0.9 {
                [1.0, 0.0, 0.0]
            } else {
                [0.0, 1.0, 0.0]
            };
            let a = normalize(cross(f, helper)).unwrap();
            let b = cross(f, a);
            let r = radius as f64;
            square_rule(panels, |s, t, weight| {
                let rho = r * s;
                let phi = 2.0 * PI * t;
                let y = add(
                    wide(center),
                    add(scale(a, rho * phi.cos()), scale(b, rho * phi.sin())),
                );
                let to = sub(y, x);
                let dist = length(to);
                let lx = scale(to, 1.0 / dist);
                let emit = (-dot(lx, f)).max(0.0);
                // dA = ρ dρ dφ; dω = emit dA / dist².
                add_direction(lx, weight * le * emit / (dist * dist) * rho * r * 2.0 * PI);
            });
        }
        LightParams::Quad { center, u, v, .. } => {
            let f = normalize(cross(wide(u), wide(v))).unwrap();
            let area = length(wide(u)) * length(wide(v));
            square_rule(panels, |s, t, weight| {
                let y = add(
                    wide(center),
                    add(scale(wide(u), s - 0.5), scale(wide(v), t - 0.5)),
                );
                let to = sub(y, x);
                let dist = length(to);
                let lx = scale(to, 1.0 / dist);
                let emit = (-dot(lx, f)).max(0.0);
                add_direction(lx, weight * le * emit / (dist * dist) * area);
            });
        }
        _ => {}
    }
    (diffuse, specular)
}

/// Seeded random configurations of area lights, for the tests and `area-report`.
pub mod sample {
    use super::*;

    /// A small seeded generator (xorshift64*), so that every run checks the same
    /// configurations.
    pub struct Rng(pub u64);

    impl Rng {
        /// Uniform in [0, 1).
        pub fn uniform(&mut self) -> f64 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
        }
        /// Uniform in [a, b).
        pub fn range(&mut self, a: f64, b: f64) -> f64 {
            a + (b - a) * self.uniform()
        }
        /// A unit vector, uniform on the sphere, rounded to f32.
        pub fn unit(&mut self) -> V3 {
            loop {
                let v = [
                    self.range(-1.0, 1.0),
                    self.range(-1.0, 1.0),
                    self.range(-1.0, 1.0),
                ];
                let l2 = dot(v, v);
                if l2 > 0.01 && l2 <= 1.0 {
                    return narrow(normalize(v).unwrap_or([0.0, 0.0, 1.0]));
                }
            }
        }
        /// A unit vector with `v . n >= min`.
        pub fn above(&mut self, n: V3, min: f64) -> V3 {
            loop {
                let v = self.unit();
                if dot(v, n) >= min {
                    return v;
                }
            }
        }
    }

    /// `v` rounded to f32 and back: what lightcore will be given.
    pub fn narrow(v: V3) -> V3 {
        [v[0] as f32 as f64, v[1] as f32 as f64, v[2] as f32 as f64]
    }

    /// `v` as f32.
    pub fn f32x3(v: V3) -> [f32; 3] {
        [v[0] as f32, v[1] as f32, v[2] as f32]
    }

    /// The three area lights.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub enum Shape {
        /// [`LightParams::Sphere`].
        Sphere,
        /// [`LightParams::Disk`].
        Disk,
        /// [`LightParams::Quad`].
        Quad,
    }

    impl Shape {
        /// All three.
        pub const ALL: [Shape; 3] = [Shape::Sphere, Shape::Disk, Shape::Quad];
    }

    /// The two size classes of the measurements: `size` is the sphere's `sin α`, the disk's
    /// `R/d`, or each of the quad's half-edges over `d`.
    pub const SIZES: [(f64, f64); 2] = [(0.02, 0.25), (0.25, 0.9)];

    /// A random area light near `x` (distance 1 to 8, any direction; a disk or quad facing
    /// `x` within 85°), of the given size class, colour 1 and `g` from 0.5 to 3.
    pub fn light(rng: &mut Rng, shape: Shape, size: (f64, f64), x: V3) -> LightParams {
        let d = rng.range(1.0, 8.0);
        let toward = rng.unit();
        let center = f32x3(add(x, scale(toward, d)));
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
                let facing = rng.above(scale(toward, -1.0), 0.09);
                LightParams::Disk {
                    center,
                    facing: f32x3(facing),
                    radius: (d * rng.range(size.0, size.1)) as f32,
                    color,
                    g,
                }
            }
            Shape::Quad => {
                let facing = rng.above(scale(toward, -1.0), 0.09);
                let a = normalize(cross(facing, rng.unit())).unwrap_or([1.0, 0.0, 0.0]);
                let b = cross(facing, a); // a × b = facing
                let (w, h) = (
                    2.0 * d * rng.range(size.0, size.1),
                    2.0 * d * rng.range(size.0, size.1),
                );
                LightParams::Quad {
                    center,
                    u: f32x3(scale(a, w)),
                    v: f32x3(scale(b, h)),
                    color,
                    // Le/l = g²/A at most 500, within fixed point's range.
                    g: g.min((500.0 * w * h).sqrt() as f32),
                }
            }
        }
    }

    /// Phong or Blinn, `ms = 1`, with `gamma` one of 1, 4, 16, 64, 256.
    pub fn specular(rng: &mut Rng) -> SpecularParams {
        let gamma = [1u16, 4, 16, 64, 256][(rng.uniform() * 5.0) as usize % 5];
        if rng.uniform() < 0.5 {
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

    /// The scale of the approximations' errors: what the light gives a surface facing it,
    /// seen face on, at its distance: `(g/d)²` for the sphere (`d ≥ R`), `(g/h)²` for the
    /// disk, `g²/(d² + A/π)` for the quad.
    pub fn face_on(l: &LightParams, x: V3) -> f64 {
        let c = wide(l.position().unwrap_or([0.0; 3]));
        let d2 = dot(sub(c, x), sub(c, x));
        match *l {
            LightParams::Sphere { radius, g, .. } => {
                (g as f64).powi(2) / d2.max((radius as f64).powi(2))
            }
            LightParams::Disk { radius, g, .. } => {
                (g as f64).powi(2) / (d2 + (radius as f64).powi(2))
            }
            LightParams::Quad { u, v, g, .. } => {
                (g as f64).powi(2) / (d2 + length(wide(u)) * length(wide(v)) / PI)
            }
            _ => 0.0,
        }
    }

    /// Whether every point of the light is above the horizon of `n` at `x`.
    pub fn wholly_above(l: &LightParams, x: V3, n: V3) -> bool {
        match *l {
            LightParams::Sphere { center, radius, .. } => {
                let o = sub(wide(center), x);
                dot(o, n) >= radius as f64
            }
            LightParams::Disk {
                center,
                facing,
                radius,
                ..
            } => {
                // The lowest point of the rim: n . (c − x) − R |n projected on the disk|.
                let f = normalize(wide(facing)).unwrap_or([0.0; 3]);
                let o = sub(wide(center), x);
                let along = dot(n, f);
                let across = (1.0 - along * along).max(0.0).sqrt();
                dot(o, n) - radius as f64 * across > 0.0
            }
            LightParams::Quad { center, u, v, .. } => quad_corners(center, u, v, x)
                .iter()
                .all(|&c| dot(c, n) > 0.0),
            _ => false,
        }
    }

    /// The errors of one shape and size class over `configs` configurations, as fractions
    /// of [`face_on`]: the diffuse part everywhere, the diffuse part where the light is
    /// wholly above the horizon, and the specular part.
    #[derive(Clone, Debug, Default)]
    pub struct Errors {
        /// `|kd − ∫| / face_on`, every configuration.
        pub diffuse: Vec<f64>,
        /// The same, where the light is wholly above the horizon.
        pub diffuse_above: Vec<f64>,
        /// `|ks − ∫| / face_on`, every configuration.
        pub specular: Vec<f64>,
    }

    /// Measures [`Errors`]: seeded by `seed`, quadrature with `panels`² cells.
    pub fn measure(
        shape: Shape,
        size: (f64, f64),
        configs: usize,
        seed: u64,
        panels: usize,
    ) -> Errors {
        let mut rng = Rng(seed);
        let mut e = Errors::default();
        let x = [0.0; 3];
        for _ in 0..configs {
            let l = light(&mut rng, shape, size, x);
            let n = rng.unit();
            let wr = rng.above(n, 0.05);
            let spec = specular(&mut rng);
            let (kd, ks) = factors(&l, x, n, wr, &spec).unwrap_or((0.0, 0.0));
            let (td, ts) = integral(&l, x, n, wr, &spec, panels);
            let scale = face_on(&l, x);
            let ed = (kd - td).abs() / scale;
            e.diffuse.push(ed);
            if wholly_above(&l, x, n) {
                e.diffuse_above.push(ed);
            }
            e.specular.push((ks - ts).abs() / scale);
        }
        for v in [&mut e.diffuse, &mut e.diffuse_above, &mut e.specular] {
            v.sort_by(f64::total_cmp);
        }
        e
    }

    /// The `p`-quantile of sorted values (0 for none).
    pub fn quantile(sorted: &[f64], p: f64) -> f64 {
        if sorted.is_empty() {
            return 0.0;
        }
        sorted[((sorted.len() - 1) as f64 * p).round() as usize]
    }
}
