//! [`Shader`]: a material under a light set, prepared for shading many points.

use crate::error::{err, Error, Parameter, Reason};
#[cfg(feature = "area-lights")]
use crate::light::Factors;
use crate::light::{material_colors, shade_point, Punctual, Within};
use crate::range_window::Everywhere;
use crate::{
    Ambient, Blinn, Lambert, Light, LightSet, Material, Phong, Rgb, Scalar, Specular, SurfacePoint,
    Vec3,
};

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
        let (md, ms) = material_colors(material);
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
        let products = self.lights.iter().zip(self.products.iter().copied());
        shade_point(products, &self.constant, &self.material.specular(), point)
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
            match light {
                Light::Directional(l) => accumulate_punctual(points, n, outs, lmd, lms, spec, l),
                // With the reach as a type, so that a light without a range has no window code.
                Light::Point(l) => match l.range_window() {
                    None => accumulate_punctual(
                        points,
                        n,
                        outs,
                        lmd,
                        lms,
                        spec,
                        &Within(*l, Everywhere),
                    ),
                    Some(w) => accumulate_punctual(points, n, outs, lmd, lms, spec, &Within(*l, w)),
                },
                Light::Spot(l) => match l.range_window() {
                    None => accumulate_punctual(
                        points,
                        n,
                        outs,
                        lmd,
                        lms,
                        spec,
                        &Within(*l, Everywhere),
                    ),
                    Some(w) => accumulate_punctual(points, n, outs, lmd, lms, spec, &Within(*l, w)),
                },
                Light::DirectionalSpot(l) => {
                    accumulate_punctual(points, n, outs, lmd, lms, spec, l)
                }
                Light::Cosine(l) => accumulate_punctual(points, n, outs, lmd, lms, spec, l),
                #[cfg(feature = "area-lights")]
                _ => accumulate(points, n, outs, lmd, lms, spec, |p| light.factors(p, spec)),
            }
        }
        for o in [out_r, out_g, out_b] {
            o.iter_mut().take(n).for_each(|v| *v = v.sanitize());
        }
        n
    }
}

/// How many points a batch stage handles at a time: each stage is a loop over this many
/// points that the compiler can vectorise, with its results in four arrays on the stack
/// (`4 · 64 · 4` = 1 KiB), and the checks before each vectorised loop are paid per chunk.
const CHUNK: usize = 64;

/// Adds one punctual light's `l*md · kd + l*ms · ks` to the first `n` outputs, from its
/// `(lx, k)` at each point ([`Punctual::toward`]), as [`punctual`] and [`shade_point`] compute it, so that
/// the bits are the same. In three stages per chunk of points, each a loop without branches:
/// the directions, factors and the specular cosine; the cosine raised to the exponent, bit by
/// bit of the exponent over the whole chunk (a loop over the exponent inside the loop over
/// points would keep that loop from vectorising); the sums.
#[inline(always)]
fn accumulate_punctual<S: Scalar>(
    points: &SurfacePoints<'_, S>,
    n: usize,
    out: [&mut [S]; 3],
    lmd: Rgb<S>,
    lms: Rgb<S>,
    specular: &Specular<S>,
    light: &impl Punctual<S>,
) {
    match specular {
        Specular::None => stages(points, n, out, lmd, lms, 0, light, |_, _, _| S::ZERO),
        Specular::Phong(p) => stages(points, n, out, lmd, lms, p.exponent(), light, Phong::cosine),
        Specular::Blinn(b) => stages(points, n, out, lmd, lms, b.exponent(), light, Blinn::cosine),
    }
}

/// [`accumulate_punctual`] for one specular BRDF, given by its cosine and exponent (0: none).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn stages<S: Scalar>(
    points: &SurfacePoints<'_, S>,
    n: usize,
    out: [&mut [S]; 3],
    lmd: Rgb<S>,
    lms: Rgb<S>,
    exponent: u16,
    light: &impl Punctual<S>,
    cosine: impl Fn(Vec3<S>, Vec3<S>, Vec3<S>) -> S,
) {
    let [px, py, pz] = points.positions.map(|s| s.get(..n).unwrap_or(&[]));
    let [nx, ny, nz] = points.normals.map(|s| s.get(..n).unwrap_or(&[]));
    let [vx, vy, vz] = points.views.map(|s| s.get(..n).unwrap_or(&[]));
    let [out_r, out_g, out_b] = out.map(|s| s.get_mut(..n).unwrap_or(&mut []));
    let columns = [px, py, pz, nx, ny, nz, vx, vy, vz];
    // A copy, so that its fields are values the loops keep in registers rather than memory
    // that the stores to the stage arrays might alias.
    let light = *light;
    let (mut kd, mut k) = ([S::ZERO; CHUNK], [S::ZERO; CHUNK]);
    let (mut base, mut power) = ([S::ZERO; CHUNK], [S::ZERO; CHUNK]);
    let mut start = 0;
    while start < n {
        let end = n.min(start + CHUNK);
        let m = end - start;
        let chunk = columns.map(|c| c.get(start..end).unwrap_or(&[]));
        let [px, py, pz, nx, ny, nz, vx, vy, vz] = chunk;
        // Stage 1: (lx, k), the diffuse factor and the specular cosine.
        let inputs = px
            .iter()
            .zip(py)
            .zip(pz)
            .zip(nx)
            .zip(ny)
            .zip(nz)
            .zip(vx)
            .zip(vy)
            .zip(vz);
        let results = kd.iter_mut().zip(k.iter_mut()).zip(base.iter_mut());
        for (((((((((x, y), z), a), b), c), d), e), f), ((kd, k), base)) in inputs.zip(results) {
            let normal = Vec3::new(*a, *b, *c);
            let (lx, factor, _) = light.toward(Vec3::new(*x, *y, *z));
            *kd = factor * Lambert::cosine(lx, normal);
            *k = factor;
            // Unconditional (a conditional store would keep the loop from vectorising).
            *base = cosine(lx, normal, Vec3::new(*d, *e, *f));
        }
        // Stage 2: k · base^exponent by repeated squaring, the products of `powi` (whose first
        // one, 1 · base^(2^i), is exact, so it is a copy here).
        if exponent != 0 {
            let base = base.get_mut(..m).unwrap_or(&mut []);
            let power = power.get_mut(..m).unwrap_or(&mut []);
            let mut e = exponent;
            while e & 1 == 0 {
                base.iter_mut().for_each(|b| *b = *b * *b);
                e >>= 1;
            }
            power.iter_mut().zip(base.iter()).for_each(|(p, b)| *p = *b);
            e >>= 1;
            while e != 0 {
                base.iter_mut().for_each(|b| *b = *b * *b);
                if e & 1 == 1 {
                    power
                        .iter_mut()
                        .zip(base.iter())
                        .for_each(|(p, b)| *p = *p * *b);
                }
                e >>= 1;
            }
            k.iter_mut()
                .zip(power.iter())
                .for_each(|(k, p)| *k = *k * *p);
        }
        // Stage 3: the sums, in the order of `shade_point`.
        let outs = out_r.get_mut(start..end).unwrap_or(&mut []).iter_mut();
        let outs = outs
            .zip(out_g.get_mut(start..end).unwrap_or(&mut []))
            .zip(out_b.get_mut(start..end).unwrap_or(&mut []));
        if exponent != 0 {
            for (((r, g), b), (kd, ks)) in outs.zip(kd.iter().zip(&k)) {
                *r = (*r + lmd.r * *kd) + lms.r * *ks;
                *g = (*g + lmd.g * *kd) + lms.g * *ks;
                *b = (*b + lmd.b * *kd) + lms.b * *ks;
            }
        } else {
            for (((r, g), b), kd) in outs.zip(&kd) {
                *r = *r + lmd.r * *kd;
                *g = *g + lmd.g * *kd;
                *b = *b + lmd.b * *kd;
            }
        }
        start = end;
    }
}

/// Adds one light's `l*md · kd + l*ms · ks` to the first `n` outputs, `(kd, ks)` from
/// `factors` at each point, in the order of [`shade_point`], so that both give the same bits.
/// For the area lights, point by point.
#[cfg(feature = "area-lights")]
#[inline(always)]
fn accumulate<S: Scalar>(
    points: &SurfacePoints<'_, S>,
    n: usize,
    out: [&mut [S]; 3],
    lmd: Rgb<S>,
    lms: Rgb<S>,
    specular: &Specular<S>,
    factors: impl Fn(&SurfacePoint<S>) -> Factors<S>,
) {
    // Every access is `get`, so no bounds check can panic (the firmware's link proves it).
    let at = |s: &[S], i: usize| s.get(i).copied().unwrap_or(S::ZERO);
    let [px, py, pz] = points.positions;
    let [nx, ny, nz] = points.normals;
    let [vx, vy, vz] = points.views;
    let [out_r, out_g, out_b] = out;
    let with_specular = !matches!(specular, Specular::None);
    for i in 0..n {
        let x = Vec3::new(at(px, i), at(py, i), at(pz, i));
        let normal = Vec3::new(at(nx, i), at(ny, i), at(nz, i));
        let view = Vec3::new(at(vx, i), at(vy, i), at(vz, i));
        let f = factors(&SurfacePoint::new(x, normal, view));
        if let (Some(r), Some(g), Some(bl)) = (out_r.get_mut(i), out_g.get_mut(i), out_b.get_mut(i))
        {
            let a = lmd.scale(f.diffuse);
            *r = *r + a.r;
            *g = *g + a.g;
            *bl = *bl + a.b;
            if with_specular {
                let b = lms.scale(f.specular);
                *r = *r + b.r;
                *g = *g + b.g;
                *bl = *bl + b.b;
            }
        }
    }
}
