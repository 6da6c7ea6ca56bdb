//! [`Shader`]: a material under a light set, prepared for shading many points.

use crate::error::{err, Error, Parameter, Reason};
use crate::light::punctual;
use crate::{Ambient, Light, LightSet, Material, Rgb, Scalar, SurfacePoint, Vec3};

/// A material lit by a [`LightSet`], ready to shade many points: the same rendering equation
/// as [`LightSet::shade`], with everything that does not depend on the point computed once.
///
/// ```text
/// L(x, wr) = C + Σ_l (l * md) · (k_l · clamp(lx . n)) + (l * ms) · (k_l · f_s)
/// ```
///
/// where `C = Le + La * ma`, `l * md` and `l * ms` are the colour products, `k_l` is the light
/// model's scalar factor (decay, cone: `L(l, lx) = l · k_l`) and `f_s` the scalar part of the
/// specular BRDF. Per light and point that is two scalar products and six colour products,
/// instead of the nine colour products of the general form.
///
/// Results equal [`LightSet::shade`]'s up to rounding (tested in `host-tests`).
///
/// ```
/// use lightcore::{Decay, LightSet, Material, PointLight, Shader, SurfacePoint, Vec3};
/// let mut lights = LightSet::<f32, 2>::new();
/// lights.push(PointLight::new([0.0, 2.0, 0.0], [4.0; 3], Decay::inverse_squared(1.0).unwrap()).unwrap()).unwrap();
/// let m = Material::lambert([0.5; 3]).unwrap();
/// let shader = Shader::new(&lights, &m).unwrap();
/// let up = Vec3::new(0.0, 1.0, 0.0);
/// let p = SurfacePoint::new(Vec3::ZERO, up, up);
/// assert_eq!(shader.shade(&p), lights.shade(&m, &p));
/// ```
#[derive(Clone, Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Shader<'a, S: Scalar, const N: usize> {
    lights: &'a [Light<S>],
    /// `(l * md, l * ms)` for each light.
    products: heapless::Vec<(Rgb<S>, Rgb<S>), N>,
    /// `Le + La(n) * ma`: a colour, or for a hemisphere ambient light a blend per point.
    constant: Ambient<S>,
    material: Material<S>,
}

impl<'a, S: Scalar, const N: usize> Shader<'a, S, N> {
    /// Prepares `material` under `lights`.
    ///
    /// Refused with [`Reason::OutOfRange`] on [`Parameter::LightColor`] when a colour product
    /// `l * md` or `l * ms` exceeds [`Scalar::MAX_VALUE`] (in fixed point it would saturate
    /// where the general form would not).
    ///
    /// ```
    /// use lightcore::{DirectionalLight, Fx, LightSet, Material, Reason, Shader};
    /// let mut lights = LightSet::<Fx, 1>::new();
    /// lights.push(DirectionalLight::new([0.0, 1.0, 0.0], [2000.0; 3]).unwrap()).unwrap();
    /// let m = Material::lambert([2.0; 3]).unwrap();
    /// assert_eq!(Shader::new(&lights, &m).unwrap_err().reason, Reason::OutOfRange);
    /// ```
    pub fn new(lights: &'a LightSet<S, N>, material: &Material<S>) -> Result<Self, Error> {
        let md = material.diffuse().map_or(Rgb::BLACK, |d| d.color());
        let ms = material.specular().color();
        let mut products = heapless::Vec::new();
        for light in lights.lights() {
            let l = light.color();
            for (a, b) in [
                (l.r, md.r),
                (l.g, md.g),
                (l.b, md.b),
                (l.r, ms.r),
                (l.g, ms.g),
                (l.b, ms.b),
            ] {
                if a.to_f64() * b.to_f64() > S::MAX_VALUE as f64 {
                    return Err(err(Parameter::LightColor, Reason::OutOfRange));
                }
            }
            // Cannot fail: the light set holds at most N lights.
            let _ = products.push((l * md, l * ms));
        }
        Ok(Shader {
            lights: lights.lights(),
            products,
            constant: lights
                .ambient()
                .times_plus(material.ambient(), material.emission()),
            material: *material,
        })
    }

    /// The rendering equation at one point; see [`LightSet::shade`] for what it accepts and
    /// returns (any input; a finite, non-negative colour).
    ///
    /// ```
    /// use lightcore::{DirectionalLight, LightSet, Material, Shader, SurfacePoint, Vec3};
    /// let mut lights = LightSet::<f32, 1>::new();
    /// lights.push(DirectionalLight::new([0.0, 1.0, 0.0], [1.0; 3]).unwrap()).unwrap();
    /// let m = Material::lambert([0.25; 3]).unwrap();
    /// let up = Vec3::new(0.0, 1.0, 0.0);
    /// let c = Shader::new(&lights, &m).unwrap().shade(&SurfacePoint::new(Vec3::ZERO, up, up));
    /// assert_eq!(c.g, 0.25);
    /// ```
    pub fn shade(&self, point: &SurfacePoint<S>) -> Rgb<S> {
        let n = point.normal;
        let specular = self.material.specular();
        let mut sum = self.constant.at(n);
        for (light, (lmd, lms)) in self.lights.iter().zip(self.products.iter()) {
            if let Some((kd, ks)) = light.factors(point, &specular) {
                sum = sum + lmd.scale(kd);
                if let Some(ks) = ks {
                    sum = sum + lms.scale(ks);
                }
            }
        }
        sum.sanitize()
    }
}

/// Surface points as structure of arrays: `x`, `n` and `wr`, one slice per component, all of
/// the same length (the shortest one counts).
#[derive(Clone, Copy, Debug)]
pub struct SurfacePoints<'a, S> {
    /// `x`: the x, y and z components.
    pub positions: [&'a [S]; 3],
    /// `n`: the unit normals' components.
    pub normals: [&'a [S]; 3],
    /// `wr`: the unit view directions' components.
    pub views: [&'a [S]; 3],
}

impl<S> SurfacePoints<'_, S> {
    /// How many points: the length of the shortest slice.
    ///
    /// ```
    /// let z = [0.0f32; 4];
    /// let pts = lightcore::SurfacePoints { positions: [&z, &z, &z], normals: [&z, &z, &z], views: [&z, &z, &z[..2]] };
    /// assert_eq!(pts.len(), 2);
    /// ```
    pub fn len(&self) -> usize {
        self.positions
            .iter()
            .chain(&self.normals)
            .chain(&self.views)
            .map(|s| s.len())
            .min()
            .unwrap_or(0)
    }

    /// Whether there are none.
    ///
    /// ```
    /// let e: [f32; 0] = [];
    /// assert!(lightcore::SurfacePoints { positions: [&e, &e, &e], normals: [&e, &e, &e], views: [&e, &e, &e] }.is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl<S: Scalar, const N: usize> Shader<'_, S, N> {
    /// The rendering equation at many points at once, into `out` (red, green and blue slices):
    /// the same result as [`Shader::shade`] point by point, bit for bit, in both backends.
    ///
    /// The loops run light by light over all points, so that a light's constants stay in
    /// registers across the points. Shades `min(points.len(), shortest out slice)` points and
    /// returns that count; the rest of `out` is left as it was.
    ///
    /// ```
    /// use lightcore::{DirectionalLight, LightSet, Material, Shader, SurfacePoints};
    /// let mut lights = LightSet::<f32, 1>::new();
    /// lights.push(DirectionalLight::new([0.0, 1.0, 0.0], [1.0; 3]).unwrap()).unwrap();
    /// let m = Material::lambert([0.5; 3]).unwrap();
    /// let shader = Shader::new(&lights, &m).unwrap();
    /// let (zero, one) = ([0.0f32; 2], [1.0f32; 2]);
    /// let points = SurfacePoints { positions: [&zero, &zero, &zero], normals: [&zero, &one, &zero], views: [&zero, &one, &zero] };
    /// let (mut r, mut g, mut b) = ([0.0f32; 2], [0.0f32; 2], [0.0f32; 2]);
    /// assert_eq!(shader.shade_batch(&points, [&mut r, &mut g, &mut b]), 2);
    /// assert_eq!(g, [0.5, 0.5]);
    /// ```
    pub fn shade_batch(&self, points: &SurfacePoints<'_, S>, out: [&mut [S]; 3]) -> usize {
        let [out_r, out_g, out_b] = out;
        let n = points
            .len()
            .min(out_r.len())
            .min(out_g.len())
            .min(out_b.len());
        // Every access is `get`, so no bounds check can panic (the firmware's link proves it).
        let at = |s: &[S], i: usize| s.get(i).copied().unwrap_or(S::ZERO);
        let [nx, ny, nz] = points.normals;
        match self.constant {
            Ambient::Constant(c) => {
                for (o, v) in [(&mut *out_r, c.r), (&mut *out_g, c.g), (&mut *out_b, c.b)] {
                    o.iter_mut().take(n).for_each(|x| *x = v);
                }
            }
            Ambient::Hemisphere(h) => {
                let outs = out_r.iter_mut().zip(out_g.iter_mut()).zip(out_b.iter_mut());
                for (i, ((r, g), b)) in outs.take(n).enumerate() {
                    let c = h.at(Vec3::new(at(nx, i), at(ny, i), at(nz, i)));
                    (*r, *g, *b) = (c.r, c.g, c.b);
                }
            }
        }
        let specular = self.material.specular();
        let spec = &specular;
        for (light, &(lmd, lms)) in self.lights.iter().zip(self.products.iter()) {
            let outs = [&mut *out_r, &mut *out_g, &mut *out_b];
            // One loop per light model, chosen once per light: each loop is then the model's
            // own code, which the compiler keeps tight (a match per pixel would not be).
            let punctual = |t: Option<(Vec3<S>, S)>, p: &SurfacePoint<S>| {
                t.map(|(lx, k)| punctual(lx, k, p, spec))
            };
            match light {
                Light::Directional(l) => accumulate(points, n, outs, lmd, lms, |p| {
                    punctual(Some((l.direction(), S::ONE)), p)
                }),
                Light::Point(l) => accumulate(points, n, outs, lmd, lms, |p| {
                    punctual(l.toward(p.position), p)
                }),
                Light::Spot(l) => accumulate(points, n, outs, lmd, lms, |p| {
                    punctual(l.toward(p.position), p)
                }),
                Light::DirectionalSpot(l) => accumulate(points, n, outs, lmd, lms, |p| {
                    punctual(l.toward(p.position), p)
                }),
                Light::Cosine(l) => accumulate(points, n, outs, lmd, lms, |p| {
                    punctual(l.toward(p.position), p)
                }),
                #[cfg(feature = "area-lights")]
                Light::Sphere(l) => accumulate(points, n, outs, lmd, lms, |p| l.factors(p, spec)),
                #[cfg(feature = "area-lights")]
                Light::Disk(l) => accumulate(points, n, outs, lmd, lms, |p| l.factors(p, spec)),
                #[cfg(feature = "area-lights")]
                Light::Quad(l) => accumulate(points, n, outs, lmd, lms, |p| l.factors(p, spec)),
            }
        }
        for o in [out_r, out_g, out_b] {
            o.iter_mut().take(n).for_each(|v| *v = v.sanitize());
        }
        n
    }
}

/// Adds one light's `l*md · kd + l*ms · ks` to the first `n` outputs, `(kd, ks)` from
/// `factors` at each point: `(sum + l*md·kd) + l*ms·ks`, in the order `Shader::shade` adds
/// them, so that both give the same bits.
#[inline(always)]
fn accumulate<S: Scalar>(
    points: &SurfacePoints<'_, S>,
    n: usize,
    out: [&mut [S]; 3],
    lmd: Rgb<S>,
    lms: Rgb<S>,
    factors: impl Fn(&SurfacePoint<S>) -> Option<(S, Option<S>)>,
) {
    // Every access is `get`, so no bounds check can panic (the firmware's link proves it).
    let at = |s: &[S], i: usize| s.get(i).copied().unwrap_or(S::ZERO);
    let [px, py, pz] = points.positions;
    let [nx, ny, nz] = points.normals;
    let [vx, vy, vz] = points.views;
    let [out_r, out_g, out_b] = out;
    for i in 0..n {
        let x = Vec3::new(at(px, i), at(py, i), at(pz, i));
        let normal = Vec3::new(at(nx, i), at(ny, i), at(nz, i));
        let view = Vec3::new(at(vx, i), at(vy, i), at(vz, i));
        if let Some((kd, ks)) = factors(&SurfacePoint::new(x, normal, view)) {
            let a = lmd.scale(kd);
            if let (Some(r), Some(g), Some(bl)) =
                (out_r.get_mut(i), out_g.get_mut(i), out_b.get_mut(i))
            {
                *r = *r + a.r;
                *g = *g + a.g;
                *bl = *bl + a.b;
                if let Some(ks) = ks {
                    let b = lms.scale(ks);
                    *r = *r + b.r;
                    *g = *g + b.g;
                    *bl = *bl + b.b;
                }
            }
        }
    }
}
