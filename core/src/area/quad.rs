//! The quad light model: a rectangular panel, window or screen, an area light.

use crate::area::{edge_vector, highlight, target_distance};
use crate::brdf::{Material, Phong, Specular, SurfacePoint};
use crate::error::{Error, Parameter, Reason, err};
use crate::light::{Factors, Illumination, LightModel};
use crate::number::input::{color, point};
use crate::number::{Rgb, Scalar, Vec3};

/// A quad light: a one-sided rectangle with centre `c` and perpendicular edges `u` and `v`
/// (corners `c ± u/2 ± v/2`), emitting toward `f = u × v / |u × v|`, with the uniform radiance
/// `Le = l · g² / A` (`A = |u| |v|`), so that far along its axis it gives what a
/// [`PointLight`](crate::PointLight) of colour `l` with
/// [`Decay::inverse_squared(g)`](crate::Decay::inverse_squared) gives.
///
/// An area light (`L(x, wr) = ∫ Le · fr(x, lx, wr) dω`):
///
/// - diffuse (Lambert): `md · (Le/l)·l · ½ Σ_i θ_i (n . (v_i × v_{i+1}) / |v_i × v_{i+1}|)`,
///   Lambert's formula for the polygon's form factor: a sum over its edges, seen from `x` as the
///   unit directions `v_i` toward its corners, with `θ_i` the angle an edge spans. The
///   rectangle is first clipped to the surface's horizon (`n . v ≥ 0`), which can give it a
///   fifth corner. Exact but for rounding: `θ / sin θ` comes from a polynomial in `cos θ`
///   (within 9.1e-8), so there is no `acos`, and fixed point needs no float.
/// - specular (Phong, Blinn): the representative point, where the reflected ray
///   `2 (wr . n) n − wr` meets the light's plane, clamped into the rectangle (or, for a ray that
///   does not meet the plane, the rectangle's point nearest where the ray is at distance
///   `d = |c − x|`), lit as by a point light of the same power, divided by `1 + Ω/Ω_lobe`,
///   with `Ω = |Φ|`, `Φ = ½ Σ θ_i ĉ_i` over the unclipped rectangle (its vector irradiance,
///   about its solid angle).
///
/// Nothing reaches a point behind the light's plane.
///
/// # Accuracy against the integral
/// Measured as for the [`SphereLight`](crate::SphereLight) (fractions of `g²/(d² + A/π)`,
/// what the quad gives face on): the diffuse part is exact, horizon included (within 1e-4,
/// which is the quadrature's own error). The highlight: within 5% (half-edges up to 0.25 of
/// the distance) or 20% (up to 0.9) in 90% of configurations, at worst 70% (80%), weakest
/// as for the sphere. In fixed point the diffuse part carries about `g²/A · 2^-18` of
/// rounding (the edge terms nearly cancel for a small, far quad).
///
/// ```
/// use lightcore::{LightModel, Material, QuadLight, SurfacePoint};
/// // A 2 × 2 panel one unit above the point, facing down.
/// let panel = QuadLight::<f32>::new([0.0, 1.0, 0.0], [2.0, 0.0, 0.0], [0.0, 0.0, 2.0], [1.0; 3], 2.0).unwrap();
/// let chalk = Material::lambert([1.0; 3]).unwrap();
/// let x = SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
/// // Le = l g²/A = 1; each edge spans θ = acos(1/3) at n . ĉ = 1/√2, so
/// // ∫ cos dω = ½ · 4 · acos(1/3) / √2 = 1.7409.
/// assert!((panel.reflected(&chalk, &x).r - 1.7409).abs() < 1e-4);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct QuadLight<S: Scalar> {
    center: Vec3<S>,
    half_u: Vec3<S>,
    half_v: Vec3<S>,
    axis_u: Vec3<S>,
    axis_v: Vec3<S>,
    /// `|u|/2` and `|v|/2`, for the representative point's clamp.
    half_width: S,
    half_height: S,
    facing: Vec3<S>,
    /// `g² / A`.
    radiance: S,
    color: Rgb<S>,
    target_distance: S,
}

impl<S: Scalar> QuadLight<S> {
    /// A quad light with centre `center` and edges `u`, `v` (full lengths; they must be
    /// perpendicular), colour `l` and target distance `g`. It emits toward `u × v`.
    ///
    /// Refused: a coordinate or colour component not finite (or too large for the backend),
    /// a negative colour; an edge of zero length, or shorter than the backend's smallest
    /// distance ([`Reason::ZeroLength`]); edges not perpendicular (`|û . v̂| > 1e-3`,
    /// [`Reason::NotPerpendicular`]); `g` refused as by [`Decay::new`](crate::Decay::new),
    /// or `g² / A` beyond the backend ([`Parameter::TargetDistance`], [`Reason::OutOfRange`]).
    ///
    /// ```
    /// use lightcore::{Parameter, QuadLight, Reason};
    /// let e = QuadLight::<f32>::new([0.0; 3], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [1.0; 3], 1.0).unwrap_err();
    /// assert_eq!((e.parameter, e.reason), (Parameter::EdgeV, Reason::NotPerpendicular));
    /// ```
    pub fn new(
        center: [f32; 3],
        u: [f32; 3],
        v: [f32; 3],
        color_l: [f32; 3],
        target_distance_g: f32,
    ) -> Result<Self, Error> {
        let center = point(center, Parameter::Position)?;
        let edge = |e: [f32; 3], parameter| -> Result<(Vec3<S>, Vec3<S>, f64), Error> {
            let full: Vec3<S> = point(e, parameter)?;
            let (axis, _) = full
                .normalize_with_inv_length()
                .ok_or(err(parameter, Reason::ZeroLength))?;
            // |e| in f32 (finite and within the backend's range, so e . e cannot overflow).
            let square = e[0] * e[0] + e[1] * e[1] + e[2] * e[2];
            let length = f32::inv_sqrt(square).map_or(0.0, |inv| square * inv);
            let half = Vec3::from_f32([e[0] * 0.5, e[1] * 0.5, e[2] * 0.5]);
            Ok((half, axis, length as f64))
        };
        let (half_u, axis_u, length_u) = edge(u, Parameter::EdgeU)?;
        let (half_v, axis_v, length_v) = edge(v, Parameter::EdgeV)?;
        if axis_u.dot(axis_v).to_f64().abs() > 1e-3 {
            return Err(err(Parameter::EdgeV, Reason::NotPerpendicular));
        }
        let facing = axis_u.cross(axis_v).normalize_or_zero();
        let g = target_distance::<S>(target_distance_g)?;
        let area = length_u * length_v;
        let radiance = g.to_f64() * g.to_f64() / area;
        if radiance.is_nan() || radiance > S::MAX_VALUE as f64 {
            return Err(err(Parameter::TargetDistance, Reason::OutOfRange));
        }
        Ok(QuadLight {
            center,
            half_u,
            half_v,
            axis_u,
            axis_v,
            half_width: half_u.dot(axis_u),
            half_height: half_v.dot(axis_v),
            facing,
            radiance: S::from_f32(radiance as f32),
            color: color(color_l, Parameter::LightColor)?,
            target_distance: g,
        })
    }
}

impl<S: Scalar> QuadLight<S> {
    /// `u/2` and `v/2`: the corners are `c ± u/2 ± v/2`.
    ///
    /// ```
    /// let q = lightcore::QuadLight::<f32>::new([0.0; 3], [2.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0; 3], 1.0).unwrap();
    /// assert_eq!(q.half_edges().0.x, 1.0);
    /// ```
    pub fn half_edges(&self) -> (Vec3<S>, Vec3<S>) {
        (self.half_u, self.half_v)
    }

    /// `f = u × v / |u × v|`, the direction the light faces.
    ///
    /// ```
    /// let q = lightcore::QuadLight::<f32>::new([0.0; 3], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [1.0; 3], 1.0).unwrap();
    /// assert_eq!(q.facing().y, -1.0);
    /// ```
    pub fn facing(&self) -> Vec3<S> {
        self.facing
    }

    /// `Φ = ½ Σ θ_i ĉ_i` over the whole rectangle (its vector irradiance per unit radiance,
    /// `∫ lx dω`) and `∫ clamp(lx . n) dω`: `n . Φ` where the rectangle is wholly above the
    /// horizon of `n`, else the same sum over the rectangle clipped to it. `offset = c − x`,
    /// with `x` in front of the light.
    fn lambert(&self, offset: Vec3<S>, n: Vec3<S>) -> (Vec3<S>, S) {
        let (u, v) = (self.half_u, self.half_v);
        // Wound so that the sums come out positive in front.
        let corners = [
            offset - u - v,
            offset - u + v,
            offset + u + v,
            offset + u - v,
        ]
        .map(|c| c.normalize_or_zero());
        let half_sum = |ring: &[Vec3<S>]| {
            let sum = ring
                .iter()
                .zip(ring.iter().cycle().skip(1))
                .fold(Vec3::ZERO, |sum, (&a, &b)| sum + edge_vector(a, b));
            sum.scale(S::HALF)
        };
        let phi = half_sum(&corners);
        if corners.iter().all(|c| c.dot(n) >= S::ZERO) {
            return (phi, phi.dot(n).max0());
        }
        let mut polygon = [Vec3::ZERO; 5];
        let mut count = 0;
        let mut keep = |w: Vec3<S>| {
            if let (Some(slot), Some((unit, _))) =
                (polygon.get_mut(count), w.normalize_with_inv_length())
            {
                *slot = unit;
                count += 1;
            }
        };
        for (&a, &b) in corners.iter().zip(corners.iter().cycle().skip(1)) {
            let (da, db) = (a.dot(n), b.dot(n));
            if da >= S::ZERO {
                keep(a);
            }
            if (da >= S::ZERO) != (db >= S::ZERO) {
                // Where the edge crosses the horizon: a positive combination on n . w = 0.
                let abs = |t: S| if t < S::ZERO { -t } else { t };
                keep(a.scale(abs(db)) + b.scale(abs(da)));
            }
        }
        let clipped = half_sum(polygon.get(..count).unwrap_or(&[]));
        (phi, clipped.dot(n).max0())
    }

    /// The unit direction toward the rectangle's point nearest the reflected ray `r`.
    fn representative_point(&self, offset: Vec3<S>, r: Vec3<S>) -> Vec3<S> {
        let f = self.facing;
        let (eu, ev) = (self.axis_u, self.axis_v);
        let (w, h) = (self.half_width, self.half_height);
        let clamp = |t: S, limit: S| {
            if t >= -limit && t <= limit {
                t
            } else if t > limit {
                limit
            } else {
                -limit // also a NaN
            }
        };
        let b = r.dot(f);
        let in_plane = if b < S::ZERO {
            // The hit is c + (r·depth − offset·b)/b; test it against the edges before dividing.
            let scaled_hit = r.scale(offset.dot(f)) - offset.scale(b);
            let (su, sv) = (scaled_hit.dot(eu), scaled_hit.dot(ev));
            let reach = -b;
            if clamp(su, w * reach) == su && clamp(sv, h * reach) == sv {
                return r; // the ray meets the rectangle
            }
            // Both coordinates divide by the reach: one inverse square root.
            let unscale = |t: S| match reach.inv_sqrt() {
                Some(inv) => (-t).mul_inv_length(inv).mul_inv_length(inv),
                None => -t,
            };
            (unscale(su), unscale(sv))
        } else {
            // The ray leaves the light's plane: where it is at the light's distance.
            let d = offset.dot(offset.normalize_or_zero());
            let q = r.scale(d) - offset;
            (q.dot(eu), q.dot(ev))
        };
        let point = offset + eu.scale(clamp(in_plane.0, w)) + ev.scale(clamp(in_plane.1, h));
        point.normalize_or_zero()
    }

    /// `kd` and `ks` with `L = l * md · kd + l * ms · ks` (`ks` 0 without a specular BRDF).
    #[inline(never)] // one copy for every path (`area`)
    pub(crate) fn factors(
        &self,
        p: &SurfacePoint<S>,
        specular: &Specular<S>,
    ) -> Option<Factors<S>> {
        let (n, wr) = (p.normal, p.view);
        let offset = self.in_front(p.position)?;
        let (phi, cosine_integral) = self.lambert(offset, n);
        // |Φ| is the light's solid angle (for a small light; less for a large one), and the
        // most a unit normal gets: a longer normal does not brighten the light.
        // Its length, not `Φ . Φ/|Φ|`: a light that is small or far away has a |Φ| below
        // MIN_DISTANCE, where a direction would be refused (it went black: issue 14).
        let omega = S::length(phi.x, phi.y, phi.z);
        let kd = self.radiance * min(cosine_integral, omega);
        let ks = if matches!(specular, Specular::None) {
            S::ZERO
        } else {
            let r = Phong::reflect(wr, n); // the view's mirror direction
            let toward = self.representative_point(offset, r);
            highlight(specular, self.radiance * omega, omega, toward, n, wr)
        };
        Some(Factors {
            diffuse: kd,
            specular: ks,
            pow2: S::Pow2::default(),
        })
    }

    /// `c − x` for a point in front of the light.
    fn in_front(&self, x: Vec3<S>) -> Option<Vec3<S>> {
        let offset = self.center - x;
        (offset.dot(self.facing) < S::ZERO).then_some(offset)
    }
}

fn min<S: Scalar>(a: S, b: S) -> S {
    if a < b { a } else { b }
}

crate::light::light_fields!(
    QuadLight,
    "lightcore::QuadLight::new([0.0, 2.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.5; 3], 2.0).unwrap()",
    center color target_distance
);

impl<S: Scalar> QuadLight<S> {
    /// `lx` and the strength of the light seen as a point light at `x` (`illuminate`).
    fn representative(&self, x: Vec3<S>) -> Option<(Vec3<S>, S, S::Pow2)> {
        let offset = self.in_front(x)?;
        // Φ does not depend on n: any normal will do.
        let (phi, _) = self.lambert(offset, Vec3::ZERO);
        let (direction, _) = phi.normalize_with_inv_length()?;
        Some((
            direction,
            self.radiance * phi.dot(direction),
            S::Pow2::default(),
        ))
    }
}

crate::area::area_light_model!(
    QuadLight,
    "The rectangle seen as a point light in the direction of its vector irradiance: `lx = Φ/|Φ|`, `L = l · (g²/A) · |Φ|`."
);
