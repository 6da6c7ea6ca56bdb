//! What the area lights share: the horizon wrap of sphere and disk lights, the edge integral of
//! the quad light, the representative-point highlight, and division-free reciprocals.
//!
//! Each area light reduces to two numbers per point, `kd` and `ks`, with
//! `L(x, wr) += l * md · kd + l * ms · ks`: `kd` is `∫ (Le/l) clamp(lx . n) dω` over the light
//! (closed form or its approximation), `ks` the highlight by the representative-point method.
//! Each light's `factors` is not inlined: the light set, the shader and the batch all call it,
//! and one copy of that much code is smaller (and no slower to call) than three.

pub(crate) mod disk;
pub(crate) mod quad;
pub(crate) mod sphere;

pub use disk::DiskLight;
pub use quad::QuadLight;
pub use sphere::SphereLight;

use crate::brdf::{Material, Specular};
use crate::error::{Error, Parameter};
use crate::light::{Decay, Factors};
use crate::number::Fx;
use crate::number::input::{attempt, fx_positive_length, positive_length};
use crate::number::{Rgb, Scalar, Vec3};

/// `R` and `1/R` for a radius, refused as a range is ([`positive_length`]).
pub(crate) fn radius<S: Scalar>(r: f32) -> Result<(S, S::InvLength), Error> {
    positive_length(r, Parameter::Radius)
}

/// [`radius`] at compile time, in fixed point, from an `f32` (`new_const`): the same checks
/// and bits.
pub(crate) const fn fx_radius(r: f32) -> Result<(Fx, <Fx as Scalar>::InvLength), Error> {
    fx_positive_length(r, Parameter::Radius)
}

/// [`target_distance`] at compile time, in fixed point, from an `f32` (`new_const`).
pub(crate) const fn fx_target_distance(g: f32) -> Result<Fx, Error> {
    Ok(attempt!(Decay::new_const(2, g)).target_distance())
}

/// `g`, refused as [`Decay::new`] refuses it.
pub(crate) fn target_distance<S: Scalar>(g: f32) -> Result<S, Error> {
    Ok(Decay::<S>::inverse_squared(g)?.target_distance())
}

/// `new` and `new_const` of a round area light (sphere, disk) from one list of its
/// parameters, in the order they are taken and checked (the first refused is the one
/// reported), each with the fields its check gives:
///
/// ```text
/// area_constructors! {
///     DiskLight {
///         center = point(center, Position);
///         facing = direction(facing, Facing);
///         radius, inv_radius = radius(radius_r);
///         color = color(color_l, LightColor);
///         target_distance = target_distance(target_distance_g);
///     }
///     new { /// The doc of `new`. }
///     new_const { /// Its example. }
/// }
/// ```
///
/// `new` runs each check in `S`, `new_const` its `fx_` twin in fixed point at compile time:
/// the same checks and the same bits.
macro_rules! area_constructors {
    (
        $model:ident {
            $($($field:ident),+ = $check:ident($arg:ident $(, $param:ident)?);)*
        }
        new { $(#[$new_doc:meta])* }
        new_const { $(#[$const_doc:meta])* }
    ) => {
        impl<S: Scalar> $model<S> {
            $(#[$new_doc])*
            pub fn new(
                $($arg: crate::area::area_constructors!(@input $check),)*
            ) -> Result<Self, crate::error::Error> {
                $(let crate::area::area_constructors!(@fields $($field),+) =
                    crate::area::area_constructors!(@checked $check $arg $(, $param)?)?;)*
                Ok($model { $($($field,)+)* })
            }
        }

        impl $model<crate::number::Fx> {
            #[doc = concat!("[`", stringify!($model), "::new`] as a `const fn`, in fixed point: in a `const` or `static` it runs at compile time, so no float is linked for it, and [`unwrap_const!`](crate::unwrap_const) makes a refused parameter a compile error. The same checks and the same bits as [`", stringify!($model), "::new`].")]
            ///
            $(#[$const_doc])*
            pub const fn new_const(
                $($arg: crate::area::area_constructors!(@input $check),)*
            ) -> Result<Self, crate::error::Error> {
                $(let crate::area::area_constructors!(@fields $($field),+) = crate::number::input::attempt!(
                    crate::area::area_constructors!(@const_checked $check $arg $(, $param)?));)*
                Ok($model { $($($field,)+)* })
            }
        }
    };
    (@input point) => { [f32; 3] };
    (@input direction) => { [f32; 3] };
    (@input color) => { [f32; 3] };
    (@input $check:ident) => { f32 };
    (@fields $field:ident) => { $field };
    (@fields $($field:ident),+) => { ($($field),+) };
    (@checked $check:ident $arg:ident, $param:ident) => {
        crate::number::input::$check($arg, crate::error::Parameter::$param)
    };
    (@checked $check:ident $arg:ident) => { crate::area::$check($arg) };
    (@const_checked point $arg:ident, $param:ident) => {
        crate::number::input::fx_point($arg, crate::error::Parameter::$param)
    };
    (@const_checked direction $arg:ident, $param:ident) => {
        crate::number::input::fx_direction($arg, crate::error::Parameter::$param)
    };
    (@const_checked color $arg:ident, $param:ident) => {
        crate::number::input::fx_color($arg, crate::error::Parameter::$param)
    };
    (@const_checked radius $arg:ident) => { crate::area::fx_radius($arg) };
    (@const_checked target_distance $arg:ident) => { crate::area::fx_target_distance($arg) };
}
pub(crate) use area_constructors;

/// [`LightModel`](crate::LightModel) for an area light, declared once: `illuminate` from the model's
/// `representative(x)` (the direction `lx` it is seen in as a point light and its strength,
/// `L = l · strength · 2^pow2`, `None` where it gives nothing), `reflected` from its factors.
macro_rules! area_light_model {
    // `representative` from the model's `seen_from` (sphere and disk).
    ($model:ident from seen_from, $seen_as:literal) => {
        impl<S: Scalar> $model<S> {
            /// `lx` and the strength of the light seen as a point light at `x` (`illuminate`).
            fn representative(&self, x: Vec3<S>) -> Option<(Vec3<S>, S, S::Pow2)> {
                self.seen_from(x)
                    .map(|seen| (seen.direction, seen.strength, seen.pow2))
            }
        }
        crate::area::area_light_model!($model, $seen_as);
    };
    ($model:ident, $seen_as:literal) => {
        impl<S: Scalar> LightModel<S> for $model<S> {
            #[doc = concat!($seen_as, " What a BRDF of your own gets; [`reflected`](LightModel::reflected) is the area integral.")]
            fn illuminate(&self, x: Vec3<S>) -> Illumination<S> {
                match self.representative(x) {
                    Some((direction, strength, pow2)) => Illumination {
                        direction,
                        intensity: self.color.scale(strength).times_pow2(pow2),
                    },
                    None => Illumination::NONE,
                }
            }

            fn reflected(&self, material: &Material<S>, point: &SurfacePoint<S>) -> Rgb<S> {
                crate::area::reflected(self.color, material, self.factors(point, &material.specular()))
            }
        }
    };
}
pub(crate) use area_light_model;

/// `l * (md · kd + ms · ks)`: what an area light's two factors give with a material.
pub(crate) fn reflected<S: Scalar>(
    color: Rgb<S>,
    material: &Material<S>,
    factors: Option<Factors<S>>,
) -> Rgb<S> {
    let Some(f) = factors else {
        return Rgb::BLACK;
    };
    let md = material.diffuse().map_or(Rgb::BLACK, |d| d.color());
    let mut sum = md.scale(f.diffuse);
    let specular = material.specular();
    if !matches!(specular, Specular::None) {
        sum = sum + specular.color().scale(f.specular);
    }
    // Finite and non-negative whatever the point (a huge normal or view in f32 can overflow).
    (color * sum).times_pow2(f.pow2).sanitize()
}

/// One edge's term in Lambert's formula as a vector, `θ ĉ`, for unit directions `a`, `b`
/// toward two neighbouring corners (`θ` the angle between them, `ĉ = (a × b)/|a × b|`):
/// half the sum over a polygon's edges is its vector irradiance (per unit radiance)
/// `Φ = ∫ lx dω`, and `n . Φ` the integral of `lx . n` over it. No `acos`:
/// `(a × b) · θ/sin θ`, with `θ/sin θ` from [`Sealed::THETA_OVER_SINE`](crate::number::scalar::sealed::Sealed::THETA_OVER_SINE) at `y = a . b` for `y ≥ 0`.
/// For `y < 0`, with `θ = π − θ'`, it is `π ĉ − (a × b) · θ'/sin θ'`, `ĉ` from `plane` where
/// it gives one (the edge's plane known otherwise than from its corners), else the
/// normalisation of `a × b` (`1 − y²` would lose the bits where `sin θ` is small). An edge of
/// zero length gives 0.
///
/// Accuracy (unit test below, `n . θ ĉ`): f32 within 4e-7 relative; `Fx` within 2^-17 plus
/// `2^-18 / sin θ` for `y < 0`, where the edge nearly spans a half-turn (a point close to the
/// light's edge line).
pub(crate) fn edge_vector<S: Scalar>(
    a: Vec3<S>,
    b: Vec3<S>,
    plane: impl FnOnce() -> Option<Vec3<S>>,
) -> Vec3<S> {
    let cross = a.cross(b);
    let x = a.dot(b);
    let y = if x < S::ZERO { -x } else { x }.clamp01();
    let p = S::THETA_OVER_SINE
        .iter()
        .rev()
        .fold(S::ZERO, |p, &c| p * y + c);
    if x >= S::ZERO {
        return cross.scale(p);
    }
    match plane().or_else(|| direction(cross)) {
        Some(c) => c.scale(S::PI) - cross.scale(p),
        None => Vec3::ZERO,
    }
}

/// `v / |v|` where `v` only carries a direction: below the backend's smallest length
/// (2^-11 in fixed point), which `normalize` refuses as a distance, from `1024 v`, exactly
/// scaled (a cross product of nearly opposite corners seen from a point beside a long edge;
/// a horizon crossing between them). `None` for the zero vector.
pub(crate) fn direction<S: Scalar>(v: Vec3<S>) -> Option<Vec3<S>> {
    match v.normalize_with_inv_length() {
        Some((unit, _)) => Some(unit),
        None => {
            let widened = (0..10).fold(v, |w, _| w + w);
            widened.normalize_with_inv_length().map(|(unit, _)| unit)
        }
    }
}

/// `sqrt(v)` for `v > 0` as `v · (1/sqrt v)`, and `1/sqrt v`; `None` where `v` is not positive.
pub(crate) fn sqrt_and_inverse<S: Scalar>(v: S) -> Option<(S, S::InvLength)> {
    let inv = v.inv_sqrt()?;
    Some((v.mul_inv_length(inv), inv))
}

/// The cosine term of a sphere or disk of angular radius `α` (`s = sin α`, `inv_s = 1/s`)
/// whose centre is at angle `θ` from the normal (`c = cos θ`): exactly `c` while the light is
/// wholly above the horizon (`c ≥ s`); 0 once it is wholly below (`c ≤ −s`); between them the
/// Hermite wrap `(c + s)² / (4 s)` of Unreal Engine 4 (`SphereHorizonCosWrap`, Karis 2013),
/// which meets both with value and slope (C¹). Its error against the exact integral is in
/// host-tests (`area_lights.rs`) and on [`SphereLight`].
pub(crate) fn horizon_cosine<S: Scalar>(c: S, s: S, inv_s: S) -> S {
    if c >= s {
        // A cosine: at most 1 (a normal longer than a unit cannot brighten the light).
        return c.clamp01();
    }
    // max0 also maps a NaN (from a NaN normal) to 0. `t/s` first, at most 2: `t²` of a light
    // under 2^-10 across underflows in fixed point (a small disk 10 away across the horizon
    // gave 0 for 0.03). Where `1/s` is beyond the backend's range (in fixed point below 2^-11
    // across: it saturated, 0.0198 for 0.0299), `t/s` is a division by `s`.
    let t = (c + s).max0();
    let ratio = if inv_s < S::LIMIT {
        t * inv_s
    } else {
        divide(t, s).unwrap_or(S::ZERO)
    };
    t * ratio * (S::HALF * S::HALF)
}

/// What a sphere or disk light presents to a point: the offset `c − x` and the radius (both
/// halved where the offset is beyond the backend's range, [`halved_if_far`]: for the
/// highlight's directions), the direction of its (vector) irradiance, `strength = Le·Ω/l`,
/// and `sin α` and `1/sin α` of its angular radius (for the disk, of the sphere with the same
/// vector irradiance).
pub(crate) struct Seen<S: Scalar> {
    pub offset: Vec3<S>,
    pub radius: S,
    pub direction: Vec3<S>,
    /// At most 1024 where `pow2` is not 0: the strength is `strength · 2^pow2`.
    pub strength: S,
    /// The power of two of the strength beyond fixed point's range (`(g/d)²` reaches 2^44),
    /// applied by the last product only, as a point light's decay is.
    pub pow2: S::Pow2,
    pub sine: S,
    pub inverse_sine: S,
    /// Whether `x` is inside the light or on it (a sphere's; never for a disk).
    pub inside: bool,
}

/// `v / |v|` and `1/|v|`; where `v` is shorter than the backend's smallest distance (but not
/// zero), those of `v` magnified by [`MAGNIFIER`](crate::number::scalar::sealed::Sealed::MAGNIFIER)
/// (exact: a power of two), so that a point that near a sphere's or disk's centre still sees
/// the light. The inverse length is then the magnified vector's: for callers that use it only
/// where `v` is long enough. `None` for a zero `v`.
pub(crate) fn direction_of_offset<S: Scalar>(v: Vec3<S>) -> Option<(Vec3<S>, S::InvLength)> {
    v.normalize_with_inv_length()
        .or_else(|| v.scale(S::MAGNIFIER).normalize_with_inv_length())
}

/// `c − x` as the sphere and disk measure lengths from it: the offset itself, or its half
/// where its length is beyond the backend's largest value (fixed point holds 2047, and
/// coordinates within 1024 put a light up to 3547 away: `d`, `h` and heights saturated
/// there). Ratios of lengths from the half are those of the whole; a length from it is
/// doubled back with [`Halved::whole`]. `toward` is the offset's direction.
pub(crate) fn halved_if_far<S: Scalar>(offset: Vec3<S>, toward: Vec3<S>) -> Halved<S> {
    let distance = offset.dot(toward);
    if distance > S::LIMIT {
        let offset = offset.scale(S::HALF);
        Halved {
            offset,
            distance: offset.dot(toward),
            far: true,
        }
    } else {
        Halved {
            offset,
            distance,
            far: false,
        }
    }
}

/// The result of [`halved_if_far`].
pub(crate) struct Halved<S: Scalar> {
    /// `c − x` or its half.
    pub offset: Vec3<S>,
    /// Its length.
    pub distance: S,
    /// Whether it is the half.
    pub far: bool,
}

impl<S: Scalar> Halved<S> {
    /// `v` halved as the offset was: a length to compare with lengths from the offset.
    pub fn part(&self, v: S) -> S {
        if self.far { v * S::HALF } else { v }
    }

    /// `v`, a ratio of a length from the offset to a whole one, as that of the whole.
    pub fn whole(&self, v: S) -> S {
        if self.far { v + v } else { v }
    }
}

/// 2^-9: where every corner of a quad's frame lies within it of the point on each axis, the
/// frame is magnified by [`MAGNIFIER`](crate::number::scalar::sealed::Sealed::MAGNIFIER)
/// before directions are taken from it, so that the magnified lengths stay below 2 and the
/// corners keep a direction in fixed point (none below 2^-11).
pub(crate) fn magnified_below<S: Scalar>() -> S {
    let h = S::HALF;
    let sixteenth = (h * h) * (h * h);
    sixteenth * sixteenth * h
}

/// `offset` and `lengths` doubled (exactly) together while the offset is below 1/4 on every
/// axis (and, where `lengths_too`, every length below 1/4), and how many times: a direction
/// or a ratio of lengths is the same at any scale, and a short offset keeps few bits of it in
/// fixed point (2^-10 from a disk's centre, ten: its highlight was 7 times too bright), or
/// none below 2^-11. The representative points take directions only, compared with lengths
/// of the offset's order: their lengths may double past the range (saturating there). A
/// disk's vector irradiance takes ratios of its radius too: `lengths_too`.
pub(crate) fn doubled_while_short<S: Scalar, const N: usize>(
    mut offset: Vec3<S>,
    mut lengths: [S; N],
    lengths_too: bool,
) -> (Vec3<S>, [S; N], u32) {
    let quarter = S::HALF * S::HALF;
    let short = |v: S| abs(v) < quarter;
    // At most 20 doublings in fixed point (an offset of one unit, 2^-20, takes 18); the bound
    // only ends the loop for an f32 offset too small to matter.
    let mut doublings = 0;
    while short(offset.x)
        && short(offset.y)
        && short(offset.z)
        && (!lengths_too || lengths.iter().all(|&l| short(l)))
        && doublings < 24
    {
        offset = offset + offset;
        lengths = lengths.map(|v| v + v);
        doublings += 1;
    }
    (offset, lengths, doublings)
}

/// Halves `offset` and `lengths` together (at most four times) while `|offset|₁ + Σ lengths`
/// passes half the backend's range: a representative point's sums and differences of them,
/// at most twice that, then stay within it. Only directions are taken from them. (In fixed
/// point the rim point of a disk 2047 in radius seen from 1460 saturated: 4.20 for 4.37.)
pub(crate) fn halve_while_reaching<S: Scalar>(offset: &mut Vec3<S>, lengths: &mut [S]) {
    let h = S::HALF;
    for _ in 0..4 {
        let o = *offset;
        let reach = lengths
            .iter()
            .fold(abs(o.x) + abs(o.y) + abs(o.z), |sum, &v| sum + v);
        if reach <= S::LIMIT * h {
            return;
        }
        *offset = o.scale(h);
        lengths.iter_mut().for_each(|v| *v = *v * h);
    }
}

/// `|t|`.
pub(crate) fn abs<S: Scalar>(t: S) -> S {
    if t < S::ZERO { -t } else { t }
}

/// `v > 0`, false for NaN.
pub(crate) fn positive<S: Scalar>(v: S) -> bool {
    matches!(v.partial_cmp(&S::ZERO), Some(core::cmp::Ordering::Greater))
}

/// `x / v` for `v > 0` without a division: `x · (1/sqrt v) · (1/sqrt v)`, rounded twice.
/// `None` when `v` is not positive (or below what the backend's inverse square root takes).
pub(crate) fn divide<S: Scalar>(x: S, v: S) -> Option<S> {
    let inv = v.inv_sqrt()?;
    Some(x.mul_inv_length(inv).mul_inv_length(inv))
}

/// The highlight of an area light by the representative-point method (Karis 2013): the
/// specular BRDF evaluated toward `toward`, the point on the light closest to the reflected
/// ray, times `strength = Le · Ω / l` (what a point light of the same power would give),
/// divided by `1 + Ω / Ω_lobe`, with `Ω_lobe = 2π/(gamma + 1)` for Phong and
/// `8π (n . wr)/(gamma + 2)` for Blinn (`n . wr` taken in [1/16, 1]).
///
/// The division is the normalisation: a lobe of solid angle `Ω_lobe` seen through a light of
/// solid angle `Ω` is widened to about `Ω_lobe + Ω`, and keeps its energy, so its peak falls
/// by `Ω_lobe / (Ω_lobe + Ω)`. A small light then gives the point light's highlight, a
/// light much larger than the lobe `Le · Ω_lobe`, the integral of the lobe, and never more.
pub(crate) fn highlight<S: Scalar>(
    specular: &Specular<S>,
    strength: S,
    omega: S,
    toward: Vec3<S>,
    n: Vec3<S>,
    wr: Vec3<S>,
) -> S {
    // Blinn's lobe, seen from wr, covers 8π (n . wr)/(gamma + 2) of the directions lx
    // (dω_l = 4 (wr . h) dω_h): it narrows as the view grazes. n . wr in [1/16, 1] (a cosine,
    // and a long normal must not make the lobe wider than it can be). With Ω_lobe = Ω_n · f,
    // `1 / (1 + Ω/Ω_lobe) = f / (f + Ω/Ω_n)`: one inverse square root `1/sqrt(f + Ω/Ω_n)`, for
    // Phong (f = 1) and Blinn alike.
    let facing = match specular {
        Specular::Blinn(_) => {
            let sixteenth = (S::HALF * S::HALF) * (S::HALF * S::HALF);
            let f = n.dot(wr).clamp01();
            if f > sixteenth { f } else { sixteenth }
        }
        _ => S::ONE,
    };
    let widening = facing + omega * specular.inverse_lobe_solid_angle();
    let Some(inv) = widening.inv_sqrt() else {
        return S::ZERO;
    };
    let strength = strength * specular.factor(toward, n, wr);
    match specular {
        // Times `f / sqrt(f + Ω/Ω_n)` (at most `sqrt f`) before the last factor: times `f`
        // first, a weak light's strength of a few dozen units of 2^-20 lost its low bits in
        // fixed point (49 units at `f = 1/16` came back as 32); `f / (f + Ω/Ω_n)` first loses
        // them where that is small (a light much larger than the lobe).
        Specular::Blinn(_) => (strength * facing.mul_inv_length(inv)).mul_inv_length(inv),
        _ => strength.mul_inv_length(inv).mul_inv_length(inv),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::number::Fx;
    use crate::number::scalar::THETA_OVER_SINE;

    fn exact(x: f64) -> f64 {
        if x >= 1.0 {
            return 1.0;
        }
        x.acos() / (1.0 - x * x).sqrt()
    }

    #[test]
    fn the_polynomial_is_within_its_stated_error() {
        let mut worst = 0f64;
        for i in 0..=20000 {
            let y = i as f64 / 20000.0;
            let p = THETA_OVER_SINE.iter().rev().fold(0.0, |p, &c| p * y + c);
            worst = worst.max((p - exact(y)).abs());
        }
        assert!(worst < 9.1e-8, "{worst:e}");
    }

    #[test]
    fn both_backends_follow_the_edge_vector() {
        for i in 1..=2000 {
            // a and b in the plane x-y tilted toward n, the angle between them up to ~π.
            let theta = i as f64 / 2000.0 * (core::f64::consts::PI - 0.0016);
            let tilt = 0.3f64;
            let a = [tilt.cos(), 0.0, tilt.sin()];
            let b = [
                tilt.cos() * theta.cos(),
                tilt.cos() * theta.sin(),
                tilt.sin(),
            ];
            let run = |a: [f64; 3], b: [f64; 3]| -> (f64, f64, f64) {
                let f = |v: [f64; 3]| Vec3::<f32>::from_f32(v.map(|c| c as f32));
                let q = |v: [f64; 3]| Vec3::<Fx>::from_f32(v.map(|c| c as f32));
                let nf = Vec3::new(0.0f32, 0.0, 1.0);
                let nq = Vec3::new(Fx::ZERO, Fx::ZERO, Fx::ONE);
                // exact, in f64, at the f32 inputs
                let (fa, fb) = (f(a), f(b));
                let w = |v: Vec3<f32>| [v.x as f64, v.y as f64, v.z as f64];
                let (ea, eb) = (w(fa), w(fb));
                let cr = [
                    ea[1] * eb[2] - ea[2] * eb[1],
                    ea[2] * eb[0] - ea[0] * eb[2],
                    ea[0] * eb[1] - ea[1] * eb[0],
                ];
                let len = (cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]).sqrt();
                let dot = ea[0] * eb[0] + ea[1] * eb[1] + ea[2] * eb[2];
                let theta = len.atan2(dot);
                let exact = theta * cr[2] / len;
                (
                    exact,
                    edge_vector(fa, fb, || None).dot(nf) as f64,
                    edge_vector(q(a), q(b), || None).dot(nq).to_f64(),
                )
            };
            let (exact, f, q) = run(a, b);
            let sine = theta.sin();
            assert!(
                (f - exact).abs() <= 4e-7 * exact.abs().max(1.0),
                "f32 at θ = {theta}: {f} vs {exact}"
            );
            let bound = 2f64.powi(-17)
                + if theta > core::f64::consts::FRAC_PI_2 {
                    2f64.powi(-18) / sine
                } else {
                    0.0
                };
            assert!(
                (q - exact).abs() <= bound,
                "Fx at θ = {theta}: {q} vs {exact}"
            );
        }
    }

    #[test]
    fn the_wrap_meets_the_cosine_with_value_and_slope() {
        let s = 0.4f32;
        let (below, above) = (
            horizon_cosine(s - 1e-3, s, 1.0 / s),
            horizon_cosine(s, s, 1.0 / s),
        );
        assert!((below - (s - 1e-3)).abs() < 1e-6 && above == s);
        assert_eq!(horizon_cosine(-s, s, 1.0 / s), 0.0);
        assert_eq!(horizon_cosine(f32::NAN, s, 1.0 / s), 0.0);
    }

    #[test]
    fn divide_needs_no_division_and_is_close() {
        assert_eq!(divide(3.0f32, 4.0), Some(0.75));
        let q = divide(Fx::ONE, Fx::from_f32(3.0)).unwrap().to_f64();
        assert!((q - 1.0 / 3.0).abs() < 2e-6);
        assert_eq!(divide(Fx::ONE, Fx::ZERO), None);
        assert_eq!(divide(1.0f32, -1.0), None);
    }
}
