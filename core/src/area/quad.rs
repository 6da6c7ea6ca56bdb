//! The quad light model: a rectangular panel, window or screen, an area light.

use crate::area::{
    abs, direction, doubled_while_short, edge_vector, halve_while_reaching, highlight,
    magnified_below, target_distance,
};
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
///   (within 9.1e-8), so there is no `acos`, and fixed point needs no float. Where every
///   edge spans at most 14.4° (a quad small or far from `x`) the same sum is taken as
///   `Σ a_i × a_{i+1}` from differences of the corners plus a short series in each edge's
///   chord, kept scaled by a power of four: the edges' terms would cancel to `|Φ| ≈ θ²`.
///   Where an edge spans more than a right angle (`x` near its line), its plane through `x`
///   and its crossing with the horizon come from the edge's midpoint and direction, not from
///   its nearly opposite corners, whose rounding a sliver's two long edges, cancelling to
///   its width, would magnify; the horizon's own edges lie in the plane of `n`. A sliver
///   (short edges within 2.5°; seen small, one pair of edges under a sixteenth of the
///   other's angle) is summed from its short edges' corner differences, whole or
///   cut across by the horizon, so that its long edges' terms do not cancel, taken again
///   from the short edge times `4^k` (exact): seen from far they are a few units of fixed
///   point's grid.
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
/// as for the sphere. Against f64 (the same formulas): a quad seen small keeps the plain
/// bounds, 1e-5 in f32 and 2^-9 in fixed point (`exactness::a_quad_light_seen_small_keeps_the_f32_bound`);
/// a point beside a long, thin quad, whose long edges span nearly a half-turn, only a few
/// percent in fixed point (docs/RELIABILITY.md).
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
    /// The edges as given (on fixed point's grid, their halves may not be: the frame is
    /// doubled where it can be, [`QuadLight::in_front`]).
    u: Vec3<S>,
    v: Vec3<S>,
    axis_u: Vec3<S>,
    axis_v: Vec3<S>,
    /// `|u|` and `|v|`, for the representative point's clamp.
    width: S,
    height: S,
    facing: Vec3<S>,
    /// `|u/2| + |v/2|` per axis: how far the corners reach from the centre along each.
    extent: Vec3<S>,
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
            Ok((full, axis, length as f64))
        };
        let (u, axis_u, length_u) = edge(u, Parameter::EdgeU)?;
        let (v, axis_v, length_v) = edge(v, Parameter::EdgeV)?;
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
            u,
            v,
            axis_u,
            axis_v,
            width: u.dot(axis_u),
            height: v.dot(axis_v),
            // (Halved before the sum: `|u_x| + |v_x|` may pass the range.)
            extent: Vec3::new(
                abs(u.x) * S::HALF + abs(v.x) * S::HALF,
                abs(u.y) * S::HALF + abs(v.y) * S::HALF,
                abs(u.z) * S::HALF + abs(v.z) * S::HALF,
            ),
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
        (self.u.scale(S::HALF), self.v.scale(S::HALF))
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
    /// with `x` in front of the light. Both times `4^k`, and `k`: a rectangle seen small has
    /// `|Φ| ≈ θ²` below fixed point's grid, so it is kept scaled until the last product.
    fn lambert(&self, frame: &Frame<S>, n: Vec3<S>) -> (Vec3<S>, S, u32) {
        let (offset, u, v) = (frame.offset, frame.half_u, frame.half_v);
        // Wound so that the sums come out positive in front.
        let seen = [
            offset - u - v,
            offset - u + v,
            offset + u + v,
            offset + u - v,
        ]
        .map(|c| c.normalize_or_zero_with_inv_length());
        let corners = seen.map(|(c, _, _)| c);
        // Edge i's plane through x from its midpoint and direction ([`edge_plane`]), the
        // horizon's edges (`HORIZON`) from the plane of `n`.
        let half_sum = |ring: &[Vec3<S>], edges: &[usize]| {
            let next = ring.iter().cycle().skip(1);
            let sum =
                ring.iter()
                    .zip(next)
                    .zip(edges)
                    .fold(Vec3::ZERO, |sum, ((&a, &b), &edge)| {
                        sum + edge_vector(a, b, || edge_plane(self.edge_line(frame, edge), n))
                    });
            sum.scale(S::HALF)
        };
        // Both special sums need one of the first two edges within 14.4° (`small_vector`,
        // `sliver_vector`): one test for the common case.
        let h = S::HALF;
        let near = S::ONE - h * h * h * h * h;
        let c01 = corners[0].dot(corners[1]);
        let cosines = (c01, corners[1].dot(corners[2]));
        let special = if cosines.0 >= near || cosines.1 >= near {
            // One pair of edges spanning less than a sixteenth of the other's angle (by its
            // chord): a sliver, though seen small, whose short edges' differences the sliver
            // sum keeps. From the chords, not `1 − cos`, which f32 rounds to nothing there.
            // (A ratio of 4 took a 3.2 by 4.2 quad seen at 75° from 1670 out of the bound in
            // fixed point; 16 leaves 19 fixed-point and 7 f32 quads outside in
            // `differential-report 300000 1 --area`, 64 left 20 and 7.)
            let chords = (chord(corners[0], corners[1]), chord(corners[1], corners[2]));
            let small = || self.small_vector(frame, &seen, cosines);
            let sliver = || self.sliver_vector(frame, &seen, cosines, chords);
            let (s0, s1) = chords;
            if times_4_pow(s0, 2) < s1 || times_4_pow(s1, 2) < s0 {
                sliver().or_else(small)
            } else {
                small().or_else(sliver)
            }
        } else {
            None
        };
        let (phi, k) = special.unwrap_or_else(|| (half_sum(&corners, &[0, 1, 2, 3]), 0));
        // `n . Φ` rounded once ([`dot_rounded`](crate::number::scalar::sealed::Sealed::dot_rounded)):
        // near the horizon it is a few units of the grid, which three products each rounded
        // down took up to three units below (quads outside in `differential-report 1000000 1
        // --area`, fixed point: 8 -> 5, with the clipped sliver's doublings below).
        if corners.iter().all(|c| c.dot(n) >= S::ZERO) {
            return (phi, S::dot_rounded(phi, n).max0(), k);
        }
        // Each kept corner with the edge that leaves it: the original edge it lies on, or
        // the horizon from where the polygon goes below it.
        let (mut polygon, mut edges) = ([Vec3::ZERO; 5], [HORIZON; 5]);
        let mut count = 0;
        let mut keep = |w: Vec3<S>, edge: usize| {
            if let (Some(slot), Some(leaves), Some(unit)) =
                (polygon.get_mut(count), edges.get_mut(count), direction(w))
            {
                (*slot, *leaves) = (unit, edge);
                count += 1;
            }
        };
        for (edge, (&a, &b)) in corners
            .iter()
            .zip(corners.iter().cycle().skip(1))
            .enumerate()
        {
            let (da, db) = (a.dot(n), b.dot(n));
            if da >= S::ZERO {
                keep(a, edge);
            }
            if (da >= S::ZERO) != (db >= S::ZERO) {
                let leaves = if da >= S::ZERO { HORIZON } else { edge };
                // From the line magnified: the crossing's direction at any scale.
                let crossing = self
                    .edge_line(frame, edge)
                    .and_then(|line| magnified_crossing(line, Vec3::ZERO, n))
                    .map_or_else(|| a.scale(abs(db)) + b.scale(abs(da)), |(p, _)| p);
                keep(crossing, leaves);
            }
        }
        // A clipped sliver's sum is times its own power of four, which may exceed `k` (where
        // the unclipped sum was the plain one): both are then brought to the larger power, as
        // far as `Φ` stays well within range, the rest of the clipped one's by halvings (it
        // was held to `k`: 14 fixed-point quads outside in the run named below, now 12).
        let Some((sum, own)) = self.clipped_sliver_vector(frame, &seen, (&edges, count), n) else {
            let sum = half_sum(polygon.get(..count).unwrap_or(&[]), &edges);
            return (phi, times_4_pow(S::dot_rounded(sum, n).max0(), k), k);
        };
        common_power((phi, k), (S::dot_rounded(sum, n).max0(), own))
    }

    /// `Φ` where every edge spans at most 14.4° (`a_i . a_{i+1} ≥ 31/32`, a rectangle small
    /// or far from `x`), else `None`. There the edges' terms `θ_i ĉ_i` are each about the
    /// angle `θ` and cancel to `|Φ| ≈ θ²`, so summing them loses the ratio `1/θ` of each
    /// rounding twice over (f32 was 3.5e-5 off for a 3.2 × 4.2 quad 1670 away). Instead
    /// `Σ θ_i ĉ_i = Σ a_i × a_{i+1} + Σ (θ_i/sin θ_i − 1) a_i × a_{i+1}`, the first sum as
    /// `(a_2 − a_0) × ((a_3 − a_0) − (a_1 − a_0))` from differences of corners computed without
    /// cancellation, `a_i − a_0 = r_i (w_i − k_i a_0)` (`w_i = v_i − v_0`, a sum of edges;
    /// `k_i = |v_i| − |v_0| = w_i . (a_0 + a_i) / (1 + a_0 . a_i)`; `r_i = 1/|v_i|`), the
    /// second from the series `θ/sin θ − 1 = t (2/3 + 8/15 t + 16/35 t² + 128/315 t³)` in
    /// `t = |b − a|²/4 = sin²(θ/2) ≤ 1/64` (the next term is below 2^-21 of `|Φ|`).
    ///
    /// Returned times `4^k`, with `k` (at most 10) the doublings that bring the largest
    /// difference near ½: the flat part keeps its bits in fixed point however small.
    fn small_vector(
        &self,
        frame: &Frame<S>,
        seen: &[(Vec3<S>, S::InvLength, bool); 4],
        (c01, c12): (S, S),
    ) -> Option<(Vec3<S>, u32)> {
        let h = S::HALF;
        let near = S::ONE - h * h * h * h * h;
        let [(a0, _, ok0), (a1, r1, ok1), (a2, r2, ok2), (a3, r3, ok3)] = *seen;
        let close = |a: Vec3<S>, b: Vec3<S>| a.dot(b) >= near;
        if !(ok0 && ok1 && ok2 && ok3)
            || !(c01 >= near && c12 >= near && close(a2, a3) && close(a3, a0))
        {
            return None;
        }
        let (u, v) = (frame.half_u, frame.half_v);
        let d1 = corner_difference(a0, v, a1, r1);
        let d2 = corner_difference(a0, u + v, a2, r2);
        let d3 = corner_difference(a0, u, a3, r3);
        let quarter = h * h;
        let small = |d: Vec3<S>| within(d, quarter);
        let (mut e1, mut e2, mut e3, mut k) = (d1, d2, d3, 0);
        while k < 10 && small(e1) && small(e2) && small(e3) {
            (e1, e2, e3, k) = (e1 + e1, e2 + e2, e3 + e3, k + 1);
        }
        let flat = e2.cross(e3 - e1);
        let bends = bend(a0, d1, e1)
            + bend(a1, d2 - d1, e2 - e1)
            + bend(a2, d3 - d2, e3 - e2)
            + bend(a3, Vec3::ZERO - d3, Vec3::ZERO - e3);
        Some(((flat + bends).scale(h), k))
    }

    /// `Φ` where two opposite edges each span at most 2.5° ([`sliver_near`]) and the other
    /// two less than a right angle (a sliver seen from far beside it), else `None`. There
    /// the long edges' terms, each about their angle, cancel to the width over the distance.
    /// The same sum ([`sliver_sum`]) from the short edges' corner differences, computed
    /// without cancellation as [`small_vector`](Self::small_vector) computes them, and again
    /// from the short edge times `4^k` ([`sliver_doublings`]): seen from far, a sliver's
    /// differences are a few units of fixed point's grid. Returned times `4^k`, with `k`.
    /// `c01`, `c12` are `a_0 . a_1` and `a_1 . a_2`, `chords` the edges' from `a_0` and `a_1`
    /// ([`chord`]).
    #[inline(never)] // a rare path: only its first test is paid for
    fn sliver_vector(
        &self,
        frame: &Frame<S>,
        seen: &[(Vec3<S>, S::InvLength, bool); 4],
        (c01, c12): (S, S),
        chords: (S, S),
    ) -> Option<(Vec3<S>, u32)> {
        let h = S::HALF;
        let near = sliver_near::<S>();
        let [(a0, _, ok0), (a1, r1, ok1), (a2, r2, ok2), (a3, r3, ok3)] = *seen;
        if !(ok0 && ok1 && ok2 && ok3) {
            return None;
        }
        let close = |a: Vec3<S>, b: Vec3<S>| a.dot(b) >= near;
        // The corners from a short edge's start, that edge's half, the inverse lengths of the
        // ends of the two short edges.
        let short = [c01 >= near && close(a2, a3), c12 >= near && close(a3, a0)];
        // Where both pairs are short, the shorter one.
        let (j, b, r, s) = if short[0] && (!short[1] || chords.0 <= chords.1) {
            (0, [a0, a1, a2, a3], r1, r2)
        } else if short[1] {
            (1, [a1, a2, a3, a0], r2, r3)
        } else {
            return None;
        };
        let w = frame.half_edge(j);
        let differences = |w| {
            [
                corner_difference(b[0], w, b[1], r),
                corner_difference(b[3], w, b[2], s),
            ]
        };
        let d = differences(w);
        let mut k = sliver_doublings(d, w, b[1].dot(b[2]) >= S::ZERO);
        let line = self.edge_line(frame, j + 1);
        // `b_2 − b_0` from its half diagonal where it spans at most 2.5° (seen from far): as
        // a subtraction it kept only the bits of the corners' rounding (f32 1.1e-4 off for a
        // 0.88 by 0.029 quad 1200 away).
        let diagonal = if close(b[0], b[2]) {
            corner_difference(b[0], w + frame.half_edge(j + 1), b[2], s)
        } else {
            b[2] - b[0]
        };
        // Seen from near beside its long edges `Φ` is up to `π`, and `4^k` from the
        // differences alone (a few units of the grid there too, the short edges being far)
        // took its terms past the range: a 0.0019 by 2050 sliver seen from 0.2, `k = 8`,
        // saturated, and its highlight turned 10° away (33% too dark). One power less until
        // the sum is within [`scaled_range`].
        let quarter_range = S::LIMIT * quarter_pow(S::ONE, 1);
        loop {
            // `4^k w` past a quarter of the range (seen from far, the doubled frame's short
            // edge is up to half of it): from its half, then doubled, so that the sums in
            // `corner_difference` stay within the range.
            let scaled = match (k, times_4_pow(w, k)) {
                (0, _) => d,
                (_, wide) if within(wide, quarter_range) => differences(wide),
                _ => {
                    let half = times_4_pow(w, k - 1);
                    differences(half + half).map(|e| e + e)
                }
            };
            let sum = sliver_sum(b, d, (scaled, k), line, w, diagonal)?;
            if k == 0 || within(sum, scaled_range::<S>()) {
                return Some((sum.scale(h), k));
            }
            k -= 1;
        }
    }

    /// [`sliver_vector`](Self::sliver_vector) for a sliver the horizon cuts across: the
    /// clipped polygon is the two corners of a short edge `j` (within 2.5°) above the
    /// horizon, and where the long edges `j + 1` and `j + 3` cross it ([`horizon_crossing`];
    /// within 14.4° of each other), whose difference,
    /// the short horizon edge, is `±(w (up . e) − e (up . w))` exactly (`w` edge `j`'s half,
    /// `e` edge `j + 1`'s direction). `None` for any other polygon (`edges` its labels,
    /// `count` its corners). Times `4^k`, with `k` what [`sliver_doublings`] allows from the
    /// differences.
    #[inline(never)]
    fn clipped_sliver_vector(
        &self,
        frame: &Frame<S>,
        seen: &[(Vec3<S>, S::InvLength, bool); 4],
        (edges, count): (&[usize; 5], usize),
        n: Vec3<S>,
    ) -> Option<(Vec3<S>, u32)> {
        let at = |i: usize| edges.get(i % 4).copied();
        let horizon = (0..4).find(|&i| at(i) == Some(HORIZON))?;
        let j = at(horizon + 2)?;
        if count != 4 || at(horizon + 3)? != (j + 1) % 4 || at(horizon + 1)? != (j + 3) % 4 {
            return None;
        }
        let h = S::HALF;
        let near = sliver_near::<S>();
        let (b0, _, ok0) = *seen.get(j)?;
        let (b1, r1, ok1) = *seen.get((j + 1) % 4)?;
        let w = frame.half_edge(j);
        let (m1, e1) = self.edge_line(frame, (j + 1) % 4)?;
        let up = direction(n)?;
        let ne = up.dot(e1);
        // p1 − p3 for the short edge's half `w` (linear in it: from `w` times `4^k` too).
        let across_of = |w: Vec3<S>| {
            let across = w.scale(ne) - e1.scale(up.dot(w));
            if ne < S::ZERO { -across } else { across }
        };
        // The near crossing from its line magnified with `w` ([`magnified_crossing`]), the
        // far one that less `across`, their difference: so the corners and their difference
        // agree. Unmagnified, fixed point kept few bits of the crossing's direction and of
        // `across` (3 widths from a 0.6 by 0.0036 quad: 8.6% too
        // bright; a 4.27 by 0.0073 quad whose long edges meet the horizon at 4.4°: 5.3%;
        // `differential-report 300000 1 --area`: fixed-point quads outside 19 -> 14 -> 11).
        let (p1, doubled) = magnified_crossing((m1, e1), w, n)?;
        let across = across_of(doubled);
        let (x1, s1) = p1.normalize_with_inv_length()?;
        let (x3, _) = (p1 - across).normalize_with_inv_length()?;
        // The horizon's edge within 14.4°, as for a quad seen small (`small_vector`): with
        // 2.5° only, the plain clipped sum of a 0.1 by 17 quad 1.2 away, cut a few degrees
        // across, kept 1.6e-5 of f32's bits (`differential-report 300000 1 --area`: f32
        // quads outside 4 -> 3, fixed point unchanged).
        let across_near = S::ONE - h * h * h * h * h;
        if !(ok0 && ok1 && b0.dot(b1) >= near && x1.dot(x3) >= across_near) {
            return None;
        }
        let differences = |w, across| {
            [
                corner_difference(b0, w, b1, r1),
                corner_difference(x3, across, x1, s1),
            ]
        };
        let d = differences(w, across.scale(h));
        // (From the doubled edge: `across` is recomputed from it times `4^own`.) Where the
        // kept long edges span less than a right angle, the doublings a sliver seen from far
        // is allowed ([`sliver_doublings`]): with the near bound, a 10 by 253 quad 1160 away
        // cut by the horizon kept `n . Φ` to about 50 units of the grid, 3.7% too dark in
        // fixed point (with the rounded `n . Φ`, 0.4%).
        let far = b1.dot(x1) >= S::ZERO;
        let mut own = sliver_doublings(d, doubled, far).min(sliver_doublings(d, across, far));
        let quarter_range = S::LIMIT * quarter_pow(S::ONE, 1);
        let b = [b0, b1, x1, x3];
        loop {
            // As in `sliver_vector`: `across` from edges within a quarter of the range, and
            // one power less until the sum is within [`scaled_range`].
            let magnified = times_4_pow(doubled, own);
            if own > 0 && !within(magnified, quarter_range) {
                own -= 1;
                continue;
            }
            let scaled = match own {
                0 => d,
                _ => differences(times_4_pow(w, own), across_of(magnified).scale(h)),
            };
            let sum = sliver_sum(b, d, (scaled, own), Some((m1, e1)), w, x1 - b0)?;
            if own == 0 || within(sum, scaled_range::<S>()) {
                return Some((sum.scale(h), own));
            }
            own -= 1;
        }
    }

    /// The unit direction toward the rectangle's point nearest the reflected ray `r`.
    fn representative_point(&self, frame: &Frame<S>, r: Vec3<S>) -> Vec3<S> {
        let f = self.facing;
        let (eu, ev) = (self.axis_u, self.axis_v);
        // From the offset and half extents doubled toward unit size, for the direction's bits,
        // or halved where the rectangle's far point could pass the backend's range.
        let (mut offset, mut extents, _) =
            doubled_while_short(frame.offset, [frame.half_width, frame.half_height], false);
        halve_while_reaching(&mut offset, &mut extents);
        let [w, h] = extents;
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
                return r.normalize_or_zero(); // the ray meets the rectangle: its direction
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
        let frame = self.in_front(p.position)?;
        let (phi, cosine_integral, k) = self.lambert(&frame, n);
        // |Φ| is the light's solid angle (for a small light; less for a large one), and the
        // most a unit normal gets: a longer normal does not brighten the light.
        // Its length, not `Φ . Φ/|Φ|`: a light that is small or far away has a |Φ| below
        // MIN_DISTANCE, where a direction would be refused (it went black: issue 14).
        let omega = S::length(phi.x, phi.y, phi.z);
        let lit = min(cosine_integral, omega);
        // `g²/A · |Φ|` may pass fixed point's range (a small quad with a far `g`, close by):
        // then its power of two goes to the last product, and the diffuse part is its share
        // `lit/|Φ|` of it (`kd ≤ strength`, one exponent for both).
        let (strength, pow2) = self.radiance.mul_split(omega);
        let kd = if pow2 == S::Pow2::default() {
            self.radiance * lit
        } else {
            match S::inv_length(phi.x, phi.y, phi.z) {
                Some(inv) => strength * lit.mul_inv_length(inv),
                None => strength,
            }
        };
        let ks = if matches!(specular, Specular::None) {
            S::ZERO
        } else {
            let r = Phong::reflect(wr, n); // the view's mirror direction
            let toward = self.representative_point(&frame, r);
            let strength = quarter_pow(strength, k);
            highlight(specular, strength, quarter_pow(omega, k), toward, n, wr)
        };
        Some(Factors {
            diffuse: quarter_pow(kd, k),
            specular: ks,
            pow2,
            reaches: true,
        })
    }

    /// Edge `edge` of the rectangle seen in `frame` (wound as [`lambert`](Self::lambert)
    /// winds it): its midpoint's offset from `x` and its unit direction; `None` past the
    /// four (the horizon's edges).
    fn edge_line(&self, frame: &Frame<S>, edge: usize) -> Option<(Vec3<S>, Vec3<S>)> {
        let (eu, ev) = (self.axis_u, self.axis_v);
        let along = match edge {
            0 => ev,
            1 => eu,
            2 => -ev,
            3 => -eu,
            _ => return None,
        };
        // The midpoint is the centre plus the half of the edge before it.
        Some((frame.offset + frame.half_edge(edge + 3), along))
    }

    /// The light seen from a point in front of it ([`Frame`]).
    fn in_front(&self, x: Vec3<S>) -> Option<Frame<S>> {
        let offset = self.center - x;
        // In front where `offset . facing < 0` exactly: rounded, the dot product could put a
        // point just behind the plane in front of it.
        if !S::exactly_negative(offset.dot(self.facing), offset, self.facing) {
            return None;
        }
        // Where a corner may lie beyond the backend's range from x (fixed point: 2047; a
        // corner of a quad 2047 across can be 3000 away on one axis), the frame's half.
        // Where every corner lies within 2^-9 of x on each axis (a small quad seen from near),
        // the frame magnified 1024 times, so that the corners keep a direction: fixed point
        // has none below 2^-11, a quad's smallest edge. (Magnified up to 1/16, one fixed-point
        // case in 15 000 of differential-report's draws fell outside: not wider than needed.)
        // Else doubled where it stays within half the range, so that `u/2` and `v/2` are the
        // edges as held: in fixed point the half of an edge of an odd number of units is
        // half a unit off, which tilts a small quad's plane (a 5e-4 by 0.018 quad seen
        // nearly edge-on from 0.02: 0.66% off from that alone).
        let e = self.extent;
        let h = S::HALF;
        // How far the corners may lie from x on the farthest axis.
        let reach = max(
            max(abs(offset.x) + e.x, abs(offset.y) + e.y),
            abs(offset.z) + e.z,
        );
        // `offset · k` and the edges times `k/2`.
        let frame = |k: S, edges: S| Frame {
            offset: offset.scale(k),
            half_u: self.u.scale(edges),
            half_v: self.v.scale(edges),
            half_width: self.width * edges,
            half_height: self.height * edges,
        };
        Some(if reach > S::LIMIT {
            frame(h, h * h)
        } else if reach < magnified_below() {
            frame(S::MAGNIFIER, S::MAGNIFIER * h)
        } else if reach > S::LIMIT * h {
            frame(S::ONE, h)
        } else {
            Frame {
                offset: offset + offset,
                half_u: self.u,
                half_v: self.v,
                half_width: self.width,
                half_height: self.height,
            }
        })
    }
}

/// The label of a clipped polygon's edge along the horizon (edges 0 to 3 are the
/// rectangle's, wound as [`QuadLight::lambert`] winds them).
const HORIZON: usize = 4;

/// A quad light seen from a point: `c − x`, `u/2`, `v/2` and their lengths, all halved where
/// a corner could lie beyond the backend's range from the point (as the sphere's and disk's
/// lengths, [`halved_if_far`](crate::area::halved_if_far)): only directions and ratios of
/// lengths are taken from them.
struct Frame<S: Scalar> {
    offset: Vec3<S>,
    half_u: Vec3<S>,
    half_v: Vec3<S>,
    half_width: S,
    half_height: S,
}

impl<S: Scalar> Frame<S> {
    /// Half of edge `edge` (modulo 4) as [`QuadLight::lambert`] winds the corners:
    /// `v, u, −v, −u`.
    fn half_edge(&self, edge: usize) -> Vec3<S> {
        let (u, v) = (self.half_u, self.half_v);
        match edge % 4 {
            0 => v,
            1 => u,
            2 => -v,
            _ => -u,
        }
    }
}

/// `a − a_0` for unit corners `a_0 = v_0/|v_0|`, `a = v/|v|` (`r = 1/|v|`) from half their
/// edge `half_w = (v − v_0)/2`, without cancellation: `r (w − k a_0)` with
/// `k = |v| − |v_0| = w . (a_0 + a) / (1 + a_0 . a)`. Halves, so that fixed point holds
/// `k/2` (at most 1260 where [`QuadLight::small_vector`] uses it). Not inlined: three calls.
#[inline(never)]
fn corner_difference<S: Scalar>(
    a0: Vec3<S>,
    half_w: Vec3<S>,
    a: Vec3<S>,
    r: S::InvLength,
) -> Vec3<S> {
    let h = S::HALF;
    // 1/(1 + a_0 . a) = 1/(2 − s) = ½ Σ (s/2)^j with s = 1 − a_0 . a ≤ 0.124.
    let q = (S::ONE - a0.dot(a)) * h;
    let inv = h * (S::ONE + q * (S::ONE + q * (S::ONE + q * (S::ONE + q))));
    let half_k = half_w.dot(a0 + a) * inv;
    let t = (half_w - a0.scale(half_k)).mul_inv_length(r);
    t + t
}

/// `Σ θ_i ĉ_i` over the quadrilateral of unit corners `b` whose edges `b_0 b_1` and
/// `b_2 b_3` are short, from their differences `d_1 = b_1 − b_0` and `d_2 = b_2 − b_3` known
/// to their last bits; `None` where one long edge spans less than a right angle and the
/// other more. The short edges' `θ/sin θ − 1` from [`bend`]; with `p = θ/sin θ` from
/// [`THETA_OVER_SINE`](crate::number::scalar::sealed::Sealed::THETA_OVER_SINE) at
/// `y = |cos θ|`, the long edges' pair `b_1 × b_2 + b_3 × b_0 = b_0 × d_2 + d_1 × b_3 + d_1 × d_2`,
/// and `p_3 − p_1` the polynomial's divided difference times
/// `±(y_3 − y_1) = ∓(b_0 . d_2 + d_1 . b_3 + d_1 . d_2)`: nothing that cancels.
///
/// Long edges within a right angle (a sliver seen from far beside it), with `D = b_2 − b_0`
/// (`diagonal`, from the corners' differences where it is short):
/// `Σ b_i × b_{i+1} = (d_1 + d_2) × D`, plus `(p_1 − 1) pair + (p_3 − p_1) b_3 × b_0`.
/// Beyond it (seen from near, beside its long edges, where each edge's term is
/// `π ĉ − p a × b`): `b_0 × d_1 − b_2 × d_2` for the short edges, plus
/// `π (ĉ_1 + ĉ_3) − p_1 pair − (p_3 − p_1) b_3 × b_0`, the two planes' normals summed by
/// [`opposite_planes`] from `line` (the long edge from `b_1`: its midpoint's offset and
/// direction) and `w` (half the short edge between the long ones).
#[inline(never)]
fn sliver_sum<S: Scalar>(
    b: [Vec3<S>; 4],
    [d1, d2]: [Vec3<S>; 2],
    ([e1, e2], k): ([Vec3<S>; 2], u32),
    line: Option<(Vec3<S>, Vec3<S>)>,
    w: Vec3<S>,
    diagonal: Vec3<S>,
) -> Option<Vec3<S>> {
    let [b0, b1, b2, b3] = b;
    let (y1, y3) = (b1.dot(b2), b3.dot(b0));
    let obtuse = y1 < S::ZERO;
    if obtuse != (y3 < S::ZERO) {
        return None;
    }
    // Each term times 4^k: those linear in the differences from the scaled ones (`e`).
    let short = scaled_bend(b0, d1, e1, k) + scaled_bend(b2, Vec3::ZERO - d2, Vec3::ZERO - e2, k);
    let pair = b0.cross(e2) + e1.cross(b3) + e1.cross(d2);
    let dy = b0.dot(d2) + d1.dot(b3) + d1.dot(d2); // y_1 − y_3
    let scaled_dy = b0.dot(e2) + e1.dot(b3) + e1.dot(d2);
    let (y1, y3, dy, scaled_dy) = if obtuse {
        (-y1, -y3, -dy, -scaled_dy)
    } else {
        (y1, y3, dy, scaled_dy)
    };
    // p(y_3) and the divided difference p[y_1, y_3], by one Horner pass.
    let (p3, slope) = S::THETA_OVER_SINE
        .iter()
        .rev()
        .fold((S::ZERO, S::ZERO), |(q, dd), &c| (c + y3 * q, q + y1 * dd));
    let p1 = p3 + slope * dy;
    let skew = b3.cross(b0).scale(slope * scaled_dy); // (p_1 − p_3) b_3 × b_0
    if obtuse {
        let edges = b0.cross(e1) - b2.cross(e2);
        let planes = opposite_planes(line?, w, k)?;
        return Some(edges + short + planes.scale(S::PI) - pair.scale(p1) + skew);
    }
    let flat = (e1 + e2).cross(diagonal);
    Some(flat + short + pair.scale(p1 - S::ONE) - skew)
}

/// `ĉ_1 + ĉ_3` for the planes through `x` and a sliver's two long edges, `ĉ_1` that of the
/// line through `m` along `e` (`line`) and `ĉ_3` that of the line through `m − 2w` along
/// `−e` (`w` half the short edge between them), without the cancellation of two nearly
/// opposite unit vectors: with `A = m × e`, `W = w × e` and `B = A − 2W`,
/// `A/|A| − B/|B| = 2W/|B| − 4 Â (W . (Â − W/|A|)) ρ/|B|`, `ρ = 1/(1 + |B|/|A|)`. Times
/// `4^k`, from `W` times `4^k` where it is linear: `W` is what a sliver seen from far has
/// few bits of.
#[inline(never)]
fn opposite_planes<S: Scalar>((m, e): (Vec3<S>, Vec3<S>), w: Vec3<S>, k: u32) -> Option<Vec3<S>> {
    let a = m.cross(e);
    let across = w.cross(e);
    let scaled = if k == 0 {
        across
    } else {
        times_4_pow(w, k).cross(e)
    };
    let b = a - across - across;
    // Lengths from the vectors, not their squares: the line may be beyond 45 from `x`.
    let (inv_a, inv_b) = (S::inv_length(a.x, a.y, a.z)?, S::inv_length(b.x, b.y, b.z)?);
    let (a_unit, b_unit) = (a.mul_inv_length(inv_a), b.mul_inv_length(inv_b));
    let (a_length, b_length) = (a.dot(a_unit), b.dot(b_unit)); // no second root
    // Within 128 smallest distances of a line (1/16 in fixed point, 1.2e-4 in f32), the
    // rounding of `A` or `B`, a few units of the grid, leaves their directions too few bits
    // for a term many times `Φ`; the plain sum, with each edge's plane from its line, does
    // better there (`differential-report 300000 1 --area`, 2026-12-21, before the horizon
    // edge's side and slivers seen small: fixed-point quads outside 25 of 14 111 with this
    // limit, 69 with none, 40 with 16 smallest distances, 27 with 64).
    let near = S::from_f32(S::MIN_DISTANCE * 128.0);
    if a_length < near || b_length < near {
        return None;
    }
    let rho = (S::ONE + b_length.mul_inv_length(inv_a)).recip()?;
    let bent = scaled.dot(a_unit - across.mul_inv_length(inv_a)) * rho;
    let turned = a_unit.scale(bent + bent);
    Some(
        (scaled - turned)
            .mul_inv_length(inv_b)
            .scale(S::ONE + S::ONE),
    )
}

/// `1 − 2^-10`: a sliver's short edges span at most 2.5° (`a . b` at least this). Only
/// there do its long edges cancel enough for [`sliver_sum`] to be the better sum: for a quad
/// whose edges are all wide its own terms cancel as the plain sum's do.
fn sliver_near<S: Scalar>() -> S {
    let h = S::HALF;
    let h5 = h * h * h * h * h;
    S::ONE - h5 * h5
}

/// `(θ/sin θ − 1) a × b` for an edge from the unit corner `a` with chord `b − a`, times
/// `4^k` where `scaled` is the chord times `2^k`: `a × (b − a) = a × b` with the chord known
/// to its last bits, `θ/sin θ − 1` from [`SMALL_EDGE`](crate::number::scalar::SMALL_EDGE)
/// at `t = |b − a|²/4`, and `t 2^k` from the scaled chord, so that no rounding of these small
/// terms is magnified. Not inlined: four calls.
#[inline(never)]
fn bend<S: Scalar>(a: Vec3<S>, chord: Vec3<S>, scaled: Vec3<S>) -> Vec3<S> {
    let quarter = S::HALF * S::HALF;
    let scaled_t = scaled.dot(chord) * quarter;
    a.cross(scaled).scale(scaled_t * small_edge_series(chord))
}

/// `(θ/sin θ − 1)/t` for an edge with chord `b − a`, `t = |b − a|²/4 = sin²(θ/2)`, from
/// [`SMALL_EDGE`](crate::number::scalar::SMALL_EDGE): the part of [`bend`] and
/// [`scaled_bend`] that needs only a few bits.
#[inline(always)]
fn small_edge_series<S: Scalar>(chord: Vec3<S>) -> S {
    let [c0, c1, c2, c3] = S::SMALL_EDGE;
    let t = chord.dot(chord) * (S::HALF * S::HALF);
    c0 + t * (c1 + t * (c2 + t * c3))
}

/// [`bend`] times `4^k` where `scaled` is the chord times `4^k` (a sliver's short edge,
/// recomputed from its scaled width): made at `64^k` and brought down by halvings, so that
/// it is rounded once, at the end. Made from the chord and taken times `4^k`, each of the
/// two short edges' terms, below fixed point's grid when seen from far, rounded down a unit
/// per axis and kept that `4^k` times: a 147 by 12 quad seen nearly edge-on from 1024 was
/// 3% too dark.
fn scaled_bend<S: Scalar>(a: Vec3<S>, chord: Vec3<S>, scaled: Vec3<S>, k: u32) -> Vec3<S> {
    let scaled_t = scaled.dot(scaled) * (S::HALF * S::HALF); // 16^k t
    let bent = a.cross(scaled).scale(scaled_t * small_edge_series(chord));
    let down = |v: S| quarter_pow(v, 2 * k);
    Vec3::new(down(bent.x), down(bent.y), down(bent.z))
}

fn min<S: Scalar>(a: S, b: S) -> S {
    if a < b { a } else { b }
}

// A comparison and a select (`f32::max` is a call to `fmaxf` on thumbv7em and wasm32).
fn max<S: Scalar>(a: S, b: S) -> S {
    if a > b { a } else { b }
}

/// `Φ · 4^k` and a clipped sum `c · 4^j` brought to one power of four, `j` as far as `Φ`
/// stays within [`scaled_range`] (exact), the rest of `c`'s by halvings: `(Φ', c', power)`.
fn common_power<S: Scalar>((phi, k): (Vec3<S>, u32), (c, j): (S, u32)) -> (Vec3<S>, S, u32) {
    let range = scaled_range::<S>();
    let (mut phi, mut power) = (phi, k);
    while power < j {
        let next = times_4_pow(phi, 1);
        if !within(next, range) {
            break;
        }
        (phi, power) = (next, power + 1);
    }
    let c = if j > power {
        quarter_pow(c, j - power)
    } else {
        times_4_pow(c, power - j)
    };
    (phi, c, power)
}

/// `v · 4^k`, by doublings (exact).
fn times_4_pow<T: Copy + core::ops::Add<Output = T>>(v: T, k: u32) -> T {
    (0..2 * k).fold(v, |v, _| v + v)
}

/// `|b − a|₁`, the chord between unit corners `a`, `b` summed over its axes: within `√3`
/// of `2 sin(θ/2)`, with its bits where `θ` is small (a square would lose them in fixed point).
fn chord<S: Scalar>(a: Vec3<S>, b: Vec3<S>) -> S {
    let d = b - a;
    abs(d.x) + abs(d.y) + abs(d.z)
}

/// Whether every component of `v` lies within `(−bound, bound)`.
fn within<S: Scalar>(v: Vec3<S>, bound: S) -> bool {
    let inside = |t: S| abs(t) < bound;
    inside(v.x) && inside(v.y) && inside(v.z)
}

/// The `k` (at most 10) for which a sliver's corner differences `d`, a few units of fixed
/// point's grid where it is seen from far, come within 1/4 times `4^k`, recomputed from its
/// short edge's half `w` times `4^k` (kept within [`scaled_range`], exact). Where its long
/// edges span less than a right angle (`far`), `Φ 4^k` is at most about their angle times
/// the differences, and `d` may reach 1/2 and `4^k w` half the range (the differences are
/// then made from its half, [`QuadLight::sliver_vector`]): the terms rounded down a unit
/// each (fixed point) are then 16 times smaller against `Φ` (a 147 by 12 quad seen nearly
/// edge-on from 1024 was 0.5% off with `k = 2`, which `w`'s old bound set, and is within
/// 2^-9 with 3). Seen from near, beside its long edges, `Φ` is up to `π` and its planes'
/// term `2 W/|B|` grows with `w`: the old bounds there (in `differential-report 300000 1
/// --area`, fixed-point quads outside 11 before; 18 with `w` to a quarter of the range for
/// every sliver, 13 with `w` to a sixteenth; 10 with the new bounds only where `far`).
fn sliver_doublings<S: Scalar>(d: [Vec3<S>; 2], w: Vec3<S>, far: bool) -> u32 {
    let h = S::HALF;
    let (near, wide) = if far {
        (h * h * h, S::LIMIT * quarter_pow(h, 1))
    } else {
        (h * h * h * h, scaled_range::<S>())
    };
    let (mut d, mut w, mut k) = (d, w, 0);
    while k < 10 && d.iter().all(|&e| within(e, near)) && within(w, wide) {
        (d, w, k) = (d.map(|e| times_4_pow(e, 1)), times_4_pow(w, 1), k + 1);
    }
    k
}

/// 1/128 of the backend's range (16 in fixed point): how far what is kept times `4^k` may
/// grow, so that the sums and products of it stay within the range.
fn scaled_range<S: Scalar>() -> S {
    S::LIMIT * quarter_pow(S::HALF, 3)
}

/// `v / 4^k`, by halvings (in fixed point each rounds down, together one rounding down).
fn quarter_pow<S: Scalar>(v: S, k: u32) -> S {
    (0..2 * k).fold(v, |v, _| v * S::HALF)
}

/// The unit normal `ĉ` of the plane through `x` and the edge `line` (its midpoint's offset
/// `m` and direction `e`: `m × e` normalised), not from the corners' `a × b`: for an edge
/// seen across nearly a half-turn (`x` close to its line) `a × b` keeps only the bits of the
/// corners' rounding, which a sliver's two long edges, whose terms cancel to its width,
/// magnify. A horizon edge's (`None`) is `n`'s, normalised, always on the side of `n`: the
/// rectangle seen from in front is a convex polygon wound with positive triple products
/// (`det(v_0, v_1, v_2) = −4 (v_0 . f) |u × v| > 0`), so is its part above the horizon, whose
/// next corner lies above it; `a × b` of a horizon edge across nearly a half-turn (a point
/// almost in a large quad's plane) had too few bits for that sign in fixed point. Not
/// inlined: only edges spanning more than a right angle call it.
#[inline(never)]
fn edge_plane<S: Scalar>(line: Option<(Vec3<S>, Vec3<S>)>, n: Vec3<S>) -> Option<Vec3<S>> {
    match line {
        Some((m, e)) => direction(direction(m)?.cross(e)),
        None => direction(n),
    }
}

/// Where the edge `line` (midpoint offset `m`, direction `e`) crosses the horizon of `n`,
/// from the line as the planes are (a positive combination of nearly opposite corners would
/// cancel): `p = m + t e` with `up . p = 0` (`up = n/|n|`), as
/// `(up . e) p = (up . e) m − (up . m) e`,
/// halved to stay in range, its sign made positive. Not inlined: only a rectangle the
/// horizon cuts calls it.
#[inline(never)]
fn horizon_crossing<S: Scalar>(line: Option<(Vec3<S>, Vec3<S>)>, n: Vec3<S>) -> Option<Vec3<S>> {
    let ((m, e), up) = (line?, direction(n)?);
    let (ne, nm) = (up.dot(e), up.dot(m));
    let p = m.scale(ne * S::HALF) - e.scale(nm * S::HALF);
    Some(if ne < S::ZERO { -p } else { p })
}

/// [`horizon_crossing`] of the line `(m, e)` with `m` and `w` doubled (exactly) together
/// until the crossing reaches 1/4 on an axis (or `m` or `w` nears the range), and the doubled
/// `w`: `(up . e) m − (up . m) e` is as short as the line's `up . e` and its
/// midpoint's offset make it, and fixed point keeps few bits of a short vector's direction.
fn magnified_crossing<S: Scalar>(
    (mut m, e): (Vec3<S>, Vec3<S>),
    mut w: Vec3<S>,
    n: Vec3<S>,
) -> Option<(Vec3<S>, Vec3<S>)> {
    let (quarter, wide) = (S::HALF * S::HALF, scaled_range::<S>());
    let mut p = horizon_crossing(Some((m, e)), n)?;
    let mut doublings = 0;
    // The test from `p` doubled, the crossing itself from the doubled line.
    while doublings < 24 && within(p, quarter) && within(m, wide) && within(w, wide) {
        (m, w, p, doublings) = (m + m, w + w, p + p, doublings + 1);
    }
    Some((horizon_crossing(Some((m, e)), n)?, w))
}

crate::light::light_fields!(
    QuadLight,
    "lightcore::QuadLight::new([0.0, 2.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.5; 3], 2.0).unwrap()",
    center color target_distance
);

impl<S: Scalar> QuadLight<S> {
    /// `lx` and the strength of the light seen as a point light at `x` (`illuminate`).
    fn representative(&self, x: Vec3<S>) -> Option<(Vec3<S>, S, S::Pow2)> {
        let frame = self.in_front(x)?;
        // Φ does not depend on n: any normal will do.
        let (phi, _, k) = self.lambert(&frame, Vec3::ZERO);
        let direction = direction(phi)?;
        let (strength, pow2) = self.radiance.mul_split(phi.dot(direction));
        Some((direction, quarter_pow(strength, k), pow2))
    }
}

crate::area::area_light_model!(
    QuadLight,
    "The rectangle seen as a point light in the direction of its vector irradiance: `lx = Φ/|Φ|`, `L = l · (g²/A) · |Φ|`."
);
