//! The disk light model: a round panel or a downlight's diffuser, radius `R` around `c`,
//! facing one way; an area light.

use crate::area::{
    Seen, area_constructors, direction_of_offset, divide, doubled_while_short,
    halve_while_reaching, halved_if_far, highlight, horizon_cosine, positive, sqrt_and_inverse,
};
use crate::brdf::{Material, Phong, Specular, SurfacePoint};
use crate::light::{Factors, Illumination, LightModel};
use crate::number::{Rgb, Scalar, Vec3};

/// A disk light: a one-sided disk of radius `R` around `c`, facing `f` (it emits toward the
/// side `f` points to), with the uniform radiance `Le = l · g² / (π R²)`, so that far along
/// its axis it gives what a [`PointLight`](crate::PointLight) of colour `l` with
/// [`Decay::inverse_squared(g)`](crate::Decay::inverse_squared) gives.
///
/// An area light (`L(x, wr) = ∫ Le · fr(x, lx, wr) dω`). With `d = |c − x|`,
/// `h = sqrt(d² + R²)`, and nothing behind the disk:
///
/// - diffuse (Lambert): `md · l · (g²/(π R²)) · n . Φ`, with `Φ = ∫ lx dω` the disk's vector
///   irradiance in closed form (from the form factors of a parallel and a perpendicular
///   receiver, Hottel; Howell's catalogue B-12, B-13), exact while the disk is above the
///   horizon. At the horizon, the disk is treated as the sphere with the same `Φ` (angular
///   radius `sin² α = |Φ|/π`, centred on `Φ/|Φ|`) and `cos θ = n . Φ/|Φ|` wrapped as for the
///   [`SphereLight`](crate::SphereLight) (Heitz et al. use this sphere for their polygon lights).
///   On the axis, `(g/h)² · cos θ`: `R²/(d² + R²)` is the disk's form factor there.
/// - specular (Phong, Blinn): the representative point, where the reflected ray
///   `2 (wr . n) n − wr` meets the disk's plane, moved to the disk's rim if it falls outside
///   (or, for a ray that does not meet the plane, the disk's point nearest where the ray is at
///   distance `d`), lit as by a point light of the same power (`Le |Φ|`), divided by
///   `1 + Ω/Ω_lobe` with `Ω = |Φ|`.
///
/// # Accuracy against the integral
/// Measured as for the [`SphereLight`](crate::SphereLight) (fractions of `(g/h)²`, what the
/// disk gives face on): the diffuse part is exact where the sphere of the same `Φ` is above
/// the horizon, within 1e-3 (`R/d ≤ 0.25`) and 2.5e-3 (up to 0.9) wherever the disk itself is,
/// and within 1% and 7% where the horizon cuts it. The highlight: within 5% (20%) in 90% of
/// configurations, at worst 70% (80%), weakest as for the sphere.
///
/// ```
/// use lightcore::{DiskLight, LightModel, Material, SurfacePoint};
/// let panel = DiskLight::<f32>::new([0.0, 2.0, 0.0], [0.0, -1.0, 0.0], 1.0, [1.0; 3], 2.0).unwrap();
/// let chalk = Material::lambert([1.0; 3]).unwrap();
/// let below = SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
/// let above = SurfacePoint::from_f32([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], [0.0, -1.0, 0.0]);
/// // On the axis: l · g² / (d² + R²) = 4 / 5.
/// assert!((panel.reflected(&chalk, &below).r - 0.8).abs() < 1e-6);
/// assert_eq!(panel.reflected(&chalk, &above).r, 0.0); // behind the disk
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct DiskLight<S: Scalar> {
    center: Vec3<S>,
    facing: Vec3<S>,
    radius: S,
    inv_radius: S::InvLength,
    color: Rgb<S>,
    target_distance: S,
}

area_constructors! {
    DiskLight {
        center = point(center, Position);
        facing = direction(facing, Facing);
        radius, inv_radius = radius(radius_r);
        color = color(color_l, LightColor);
        target_distance = target_distance(target_distance_g);
    }
    new {
        /// A disk light around `center` facing `facing` (any length), of radius `R`, colour `l`
        /// and target distance `g`.
        ///
        /// Refused: as [`SphereLight::new`](crate::SphereLight::new), and a `facing` of zero
        /// length or not finite.
        ///
        /// ```
        /// use lightcore::{DiskLight, Parameter};
        /// let e = DiskLight::<f32>::new([0.0; 3], [0.0; 3], 1.0, [1.0; 3], 1.0).unwrap_err();
        /// assert_eq!(e.parameter, Parameter::Facing);
        /// ```
    }
    new_const {
        /// ```
        /// use lightcore::{unwrap_const, DiskLight, Fx};
        /// const PANEL: DiskLight<Fx> = unwrap_const!(DiskLight::new_const([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], 0.4, [2.0; 3], 1.5));
        /// assert_eq!(PANEL, DiskLight::new([0.0, 3.0, 0.0], [0.0, -1.0, 0.0], 0.4, [2.0; 3], 1.5).unwrap());
        /// ```
    }
}

impl<S: Scalar> DiskLight<S> {
    /// `f`, the unit direction the disk faces.
    ///
    /// ```
    /// let d = lightcore::DiskLight::<f32>::new([0.0; 3], [0.0, -3.0, 0.0], 0.5, [1.0; 3], 1.0).unwrap();
    /// assert_eq!(d.facing().y, -1.0);
    /// ```
    pub fn facing(&self) -> Vec3<S> {
        self.facing
    }

    /// The offset `c − x`, the direction `Φ̂` of the disk's vector irradiance, `(g/h)² · |V|`
    /// (`Le·|Φ|/l`), `sin α = r sqrt|V|` and `1/sin α` of the sphere with the same `Φ`;
    /// `None` behind the disk.
    ///
    /// `Φ = ∫ lx dω = π r² V` in closed form, from the form factors of a parallel and a
    /// perpendicular receiver (Hottel; Howell's catalogue, B-12 and B-13), written in
    /// lengths over `h = sqrt(d² + R²)` so that no square of a distance appears
    /// (`a = H/h`, `b = ρ/h`, `r = R/h`, `H` the height over the disk's plane, `ρ` the
    /// distance from its axis, `q = sqrt(1 − 4 r² b²)`):
    /// `V = −f (1 − 2b²/(1 + q))/q + (p/h) · 2a/(q (1 + q))`, `p` the offset in the plane.
    fn seen_from(&self, x: Vec3<S>) -> Option<Seen<S>> {
        let f = self.facing;
        let offset = self.center - x;
        let side = offset.dot(f);
        // In front where `offset . f < 0` exactly (rounded, it could put a point just behind
        // the plane in front of it); the height `−side` is then positive.
        if !S::exactly_negative(side, offset, f) {
            return None;
        }
        let height = -side;
        // The lengths below from the offset's half where it is beyond the backend's range:
        // only their ratios to `h` are used (`g/h` and `h/R` from halves too). A point nearer
        // the centre than the backend's smallest distance sees the disk as well as any
        // (`h ≥ R`): its direction toward the centre from the magnified offset.
        let (toward, _) = direction_of_offset(offset)?;
        let part = halved_if_far(offset, toward);
        // A small disk seen from near it: the offset and radius doubled (exactly) while both
        // are below 1/4, as the height and distance keep few bits otherwise in fixed point
        // (the smallest disk seen from near: up to 176 times the bound). Only ratios of the
        // doubled lengths are used: `d/R` and `g/h` with the inverse lengths scaled back.
        let (offset, radius, doublings) = if part.far {
            (part.offset, part.part(self.radius), 0)
        } else {
            let (offset, [radius], doublings) =
                doubled_while_short(part.offset, [self.radius], true);
            (offset, radius, doublings)
        };
        let near = doublings > 0;
        let d = if near {
            offset.dot(toward)
        } else {
            part.distance
        };
        let height = if part.far || near {
            -offset.dot(f)
        } else {
            height
        };
        let in_plane = offset + f.scale(height);
        // 1/h from the pair (d, R): no square of d, which fixed point could not hold.
        let inv_h = S::inv_length(d, radius, S::ZERO)?;
        let (a, r) = (height.mul_inv_length(inv_h), radius.mul_inv_length(inv_h));
        let pb = in_plane.mul_inv_length(inv_h);
        let (a2, b2, r2) = (a * a, pb.dot(pb), r * r);
        // q² = 1 − 4r²b² = (a² + b² + r²)² − 4r²b² = a⁴ + 2a²(b² + r²) + (b² − r²)², a sum of
        // squares: near the rim (b near r, a small) 1 − 4r²b² cancelled to a few hundredths.
        let rim = b2 - r2;
        let q2 = a2 * a2 + (a2 + a2) * (b2 + r2) + rim * rim;
        let inv_q = q2.inv_sqrt()?;
        let q = q2.mul_inv_length(inv_q);
        // Both parts divide by 1 + q: one inverse square root, squared in the applying.
        let inv = (S::ONE + q).inv_sqrt()?;
        let over = |x: S| x.mul_inv_length(inv).mul_inv_length(inv);
        // 1 + q − 2b² = 2 (a² + r²) − 4r²b²/(1 + q), as a² + b² + r² = 1: the same without
        // the cancellation of 1 − 2b²/(1 + q) for a point near the disk's plane (b near 1).
        // Near the rim (q small) that cancels too; there 1 + q − 2b² = q − (b² − r² − a²),
        // and just outside the rim (q near b² − r²) 4a²b² / (q + b² − r² − a²), as
        // q² − (b² − r² − a²)² = 4a²b².
        let excess = rim - a2;
        let four = S::ONE + S::ONE + S::ONE + S::ONE;
        let numerator = if q + q >= S::ONE {
            (a2 + r2) + (a2 + r2) - over(r2 * b2 * four)
        } else if positive(excess) {
            divide(four * a2 * b2, q + excess)?
        } else {
            q - excess
        };
        let parallel = over(numerator).mul_inv_length(inv_q);
        let perpendicular = over(a + a).mul_inv_length(inv_q);
        let v = pb.scale(perpendicular) - f.scale(parallel);
        let (direction, _) = v.normalize_with_inv_length()?;
        let v_length = v.dot(direction);
        let (root, inv_root) = sqrt_and_inverse(v_length)?;
        // 1/sin α = (h/R) / sqrt|V|, h/R = (d/h)(d/R) + R/h: again without a square, and
        // without h itself, which fixed point cannot hold for a disk 2047 across (up to 5000).
        let d_over_r = if near {
            // 1/R of the doubled radius: the light's own 1/R, halved as often (exact).
            d.mul_inv_length(S::inv_length_times_pow2(
                self.inv_radius,
                -(doublings as i32),
            ))
        } else {
            part.whole(d.mul_inv_length(self.inv_radius))
        };
        let h_over_r = d.mul_inv_length(inv_h) * d_over_r + r;
        let inv_s = h_over_r.mul_inv_length(inv_root);
        let (g, t) = if near {
            let inv_h = S::inv_length_times_pow2(inv_h, doublings as i32);
            self.target_distance.mul_inv_length_split(inv_h)
        } else {
            part.part(self.target_distance).mul_inv_length_split(inv_h)
        };
        Some(Seen {
            offset,
            radius,
            direction,
            strength: g * g * v_length,
            pow2: S::pow2_product(t, t),
            sine: r * root,
            inverse_sine: inv_s,
            inside: false,
        })
    }

    /// `kd` and `ks` with `L = l * md · kd + l * ms · ks` (`ks` 0 without a specular BRDF).
    #[inline(never)] // one copy for every path (`area`)
    pub(crate) fn factors(
        &self,
        p: &SurfacePoint<S>,
        specular: &Specular<S>,
    ) -> Option<Factors<S>> {
        let (n, wr) = (p.normal, p.view);
        let Seen {
            offset,
            radius,
            direction,
            strength,
            pow2,
            sine: s,
            inverse_sine: inv_s,
            ..
        } = self.seen_from(p.position)?;
        let kd = strength * horizon_cosine(direction.dot(n), s, inv_s);
        let ks = if matches!(specular, Specular::None) {
            S::ZERO
        } else {
            let r = Phong::reflect(wr, n); // the view's mirror direction
            let toward = self.representative_point(offset, radius, r);
            highlight(specular, strength, S::PI * s * s, toward, n, wr)
        };
        Some(Factors {
            diffuse: kd,
            specular: ks,
            pow2,
            reaches: true,
        })
    }

    /// The unit direction toward the disk's point nearest the reflected ray `r`, from `offset`
    /// and `radius` as [`Seen`] gives them.
    fn representative_point(&self, offset: Vec3<S>, radius: S, r: Vec3<S>) -> Vec3<S> {
        let f = self.facing;
        // From the offset and radius doubled toward unit size, for the direction's bits, or
        // halved where the disk's far point could pass the backend's range.
        let (mut offset, [mut radius], _) = doubled_while_short(offset, [radius], false);
        halve_while_reaching(&mut offset, core::slice::from_mut(&mut radius));
        let b = r.dot(f);
        let depth = offset.dot(f); // < 0: x is in front
        let rim = |v: Vec3<S>| match v.normalize_with_inv_length() {
            Some((u, _)) if v.dot(u) > radius => u.scale(radius),
            _ => v,
        };
        if b < S::ZERO {
            // The hit is c + (r·depth − offset·b)/b; compare without dividing by b.
            let scaled_hit = r.scale(depth) - offset.scale(b);
            match scaled_hit.normalize_with_inv_length() {
                Some((u, _)) if scaled_hit.dot(u) > radius * (-b) => {
                    (offset - u.scale(radius)).normalize_or_zero()
                }
                // The ray meets the disk: its direction, unit as every other branch's (`r` is
                // as long as `wr` is: a view 1e-6 short made a highlight of exponent 1024
                // 1e-3 too dark in f32).
                _ => r.normalize_or_zero(),
            }
        } else {
            let d = offset.dot(offset.normalize_or_zero());
            let q = r.scale(d) - offset;
            let in_plane = q - f.scale(q.dot(f));
            (offset + rim(in_plane)).normalize_or_zero()
        }
    }
}

crate::light::light_fields!(
    DiskLight,
    "lightcore::DiskLight::new([0.0, 2.0, 0.0], [0.0, -1.0, 0.0], 0.5, [0.5; 3], 2.0).unwrap()",
    center radius color target_distance
);

crate::area::area_light_model!(
    DiskLight from seen_from,
    "The disk seen as a point light in the direction of its vector irradiance: `lx = Φ/|Φ|`, `L = l · (g²/(π R²)) · |Φ|`."
);
