//! The sphere light model: a bulb or a glowing ball of radius `R` around `c`, an area light.

use crate::area::{
    Seen, area_constructors, direction_of_offset, halved_if_far, highlight, horizon_cosine,
};
use crate::brdf::{Material, Phong, Specular, SurfacePoint};
use crate::light::{Factors, Illumination, LightModel};
use crate::number::{Rgb, Scalar, Vec3};

/// A sphere light: a ball of radius `R` around `c` that glows with the uniform radiance
/// `Le = l · g² / (π R²)`, so that from afar it gives what a [`PointLight`](crate::PointLight)
/// of colour `l` with [`Decay::inverse_squared(g)`](crate::Decay::inverse_squared) gives.
///
/// It is an area light: the rendering equation integrates over the light's surface,
/// `L(x, wr) = ∫ Le · fr(x, lx, wr) dω`. With `d = |c − x|`, `lx` toward `c`, `sin α = R/d`
/// (1 inside the sphere) and `cos θ = lx . n`:
///
/// - diffuse (Lambert): `md · l · (g/d)² · cos θ`, exact while the sphere is wholly above the
///   horizon (`cos θ ≥ sin α`); where it is partly below, `cos θ` becomes the C¹ wrap
///   `(cos θ + sin α)² / (4 sin α)` of Unreal Engine 4, and 0 once it is wholly below.
/// - specular (Phong, Blinn): the representative point, the point of the sphere closest to the
///   reflected ray `2 (wr . n) n − wr`, lit as by a point light of the same power, divided by
///   `1 + Ω/Ω_lobe` with `Ω = π sin² α` (see [`Phong::inverse_lobe_solid_angle`](crate::Phong::inverse_lobe_solid_angle)).
///
/// Inside the sphere (and on it) `d` is taken as `R`, and the representative point is along
/// the mirror ray, which meets the light whatever its direction; at the centre itself the
/// point receives nothing.
///
/// # Accuracy against the integral
/// Measured by `lightcore-host-tests` (`tests/area_lights.rs` asserts, `area-report` prints)
/// over 2000 seeded configurations per size class, as fractions of what the sphere gives a
/// surface facing it (`(g/d)²`): the diffuse part is exact (to 1e-12) wherever the sphere is
/// wholly above the horizon; where the horizon cuts it, within 1% for `sin α ≤ 0.25` and 7%
/// up to 0.9 (the wrap is weakest for large spheres at the horizon). The highlight is within
/// 5% in 90% of configurations for `sin α ≤ 0.25` (20% up to 0.9), and at worst 70% (80%):
/// the representative point is weakest for broad lobes (`gamma ≤ 16`, Blinn) at grazing
/// views with the sphere near the horizon. The backends compute these formulas within the
/// punctual lights' plain bounds (1e-5 in f32, 2^-9 in fixed point).
///
/// ```
/// use lightcore::{Decay, LightModel, Material, PointLight, SphereLight, SurfacePoint};
/// let bulb = SphereLight::<f32>::new([0.0, 4.0, 0.0], 0.5, [1.0; 3], 2.0).unwrap();
/// let point = PointLight::<f32>::new([0.0, 4.0, 0.0], [1.0; 3], Decay::inverse_squared(2.0).unwrap()).unwrap();
/// let chalk = Material::lambert([0.8; 3]).unwrap();
/// let x = SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
/// // Wholly above the horizon, a Lambert surface sees the sphere as a point light.
/// assert!((bulb.reflected(&chalk, &x).r - point.reflected(&chalk, &x).r).abs() < 1e-6);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct SphereLight<S: Scalar> {
    center: Vec3<S>,
    radius: S,
    inv_radius: S::InvLength,
    color: Rgb<S>,
    target_distance: S,
}

area_constructors! {
    SphereLight {
        center = point(center, Position);
        radius, inv_radius = radius(radius_r);
        color = color(color_l, LightColor);
        target_distance = target_distance(target_distance_g);
    }
    new {
        /// A sphere light around `center` of radius `R`, colour `l` and target distance `g`.
        ///
        /// Refused: a coordinate or colour component not finite (or too large for the backend),
        /// a negative colour, `R` or `g` not positive, or beyond the backend's distances.
        ///
        /// ```
        /// use lightcore::{Parameter, Reason, SphereLight};
        /// let e = SphereLight::<f32>::new([0.0; 3], 0.0, [1.0; 3], 1.0).unwrap_err();
        /// assert_eq!((e.parameter, e.reason), (Parameter::Radius, Reason::NotPositive));
        /// ```
    }
    new_const {
        /// ```
        /// use lightcore::{unwrap_const, Fx, SphereLight};
        /// const BULB: SphereLight<Fx> = unwrap_const!(SphereLight::new_const([0.0, 4.0, 0.0], 0.5, [1.0; 3], 2.0));
        /// assert_eq!(BULB, SphereLight::new([0.0, 4.0, 0.0], 0.5, [1.0; 3], 2.0).unwrap());
        /// ```
    }
}

impl<S: Scalar> SphereLight<S> {
    /// `lx` toward the centre, `(g/d)²` (with `d ≥ R`), `sin α` and `1/sin α`.
    fn seen_from(&self, x: Vec3<S>) -> Option<Seen<S>> {
        let offset = self.center - x;
        // A point nearer the centre than the backend's smallest distance is inside (R is at
        // least that), where `inv_d` is not used, and lit as any point inside.
        let (lx, inv_d) = direction_of_offset(offset)?;
        // `d/R` from the offset's half where `d` is beyond the backend's range.
        let part = halved_if_far(offset, lx);
        let outside = part.distance > part.part(self.radius);
        let ((a, t), s, inv_s) = if outside {
            (
                self.target_distance.mul_inv_length_split(inv_d),
                self.radius.mul_inv_length(inv_d),
                part.whole(part.distance.mul_inv_length(self.inv_radius)),
            )
        } else {
            let a = self.target_distance.mul_inv_length_split(self.inv_radius);
            (a, S::ONE, S::ONE)
        };
        Some(Seen {
            offset: part.offset,
            radius: part.part(self.radius),
            direction: lx,
            strength: a * a,
            pow2: S::pow2_product(t, t),
            sine: s,
            inverse_sine: inv_s,
            inside: !outside,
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
            direction: lx,
            strength,
            pow2,
            sine: s,
            inverse_sine: inv_s,
            inside,
            ..
        } = self.seen_from(p.position)?;
        let kd = strength * horizon_cosine(lx.dot(n), s, inv_s);
        let ks = if matches!(specular, Specular::None) {
            S::ZERO
        } else {
            let r = Phong::reflect(wr, n); // the view's mirror direction
            let omega = S::PI * s * s;
            // Inside the sphere (or on it) the mirror ray meets the light whatever its
            // direction: the representative point is along it.
            let toward = if !inside {
                // The point of the ray nearest the centre, then the sphere's point nearest it,
                // in lengths over d: `lx` for the centre, `sin α = R/d` for the radius. Lengths
                // of their own would be those of a small sphere near x, too short for a
                // direction in fixed point (2^-11) although the sphere covers much of the sky.
                let on_ray = r.scale(lx.dot(r).max0());
                let to_ray = on_ray - lx;
                let closest = match to_ray.normalize_with_inv_length() {
                    Some((u, inv)) if s.mul_inv_length(inv) < S::ONE => lx + u.scale(s),
                    _ => on_ray, // the ray passes through the sphere
                };
                // Just outside the surface the nearest point is nearly x itself, too near
                // for a direction: then the direction toward the centre, which is where it
                // lies (a zero direction would give Blinn the full highlight `n . wr`, even
                // facing away from the light).
                closest.normalize_with_inv_length().map_or(lx, |(u, _)| u)
            } else {
                r.normalize_or_zero()
            };
            highlight(specular, strength, omega, toward, n, wr)
        };
        Some(Factors {
            diffuse: kd,
            specular: ks,
            pow2,
            reaches: true,
        })
    }
}

crate::light::light_fields!(
    SphereLight,
    "lightcore::SphereLight::new([0.0, 2.0, 0.0], 0.5, [0.5; 3], 2.0).unwrap()",
    center radius color target_distance
);

crate::area::area_light_model!(
    SphereLight from seen_from,
    "The sphere seen as a point light at its centre: `lx` toward `c`, `L = l · (g/d)²` (with `d ≥ R`)."
);
