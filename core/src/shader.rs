//! [`Shader`]: a material under a light set, prepared for shading many points.

use crate::color::ColorProduct;
#[cfg(feature = "area-lights")]
use crate::light::Factors;
use crate::light::{material_colors, shade_point, Punctual, SceneLight, Within};
use crate::range_window::Everywhere;
use crate::{
    Ambient, Blinn, Lambert, Light, LightSet, Material, Phong, RangeWindow, Rgb, Scalar, Specular,
    SurfacePoint, Vec3,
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
/// specular BRDF. Per light and point that is two scalar products and six colour products;
/// [`LightSet::shade`] computes the same, with the colour products per call, so the results
/// are equal bit for bit: one kernel (tested in `host-tests`).
///
/// ```
/// use lightcore::{Decay, LightSet, Material, PointLight, Shader, SurfacePoint, Vec3};
/// let mut lights = LightSet::<f32, 2>::new();
/// lights.push(PointLight::new([0.0, 2.0, 0.0], [4.0; 3], Decay::inverse_squared(1.0).unwrap()).unwrap()).unwrap();
/// let m = Material::lambert([0.5; 3]).unwrap();
/// let shader = Shader::new(&lights, &m);
/// let up = Vec3::new(0.0, 1.0, 0.0);
/// let p = SurfacePoint::new(Vec3::ZERO, up, up);
/// assert_eq!(shader.shade(&p), lights.shade(&m, &p));
/// ```
#[derive(Clone, Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct Shader<'a, S: Scalar, const N: usize, L = Light<S>> {
    lights: &'a [L],
    /// `(l * md, l * ms)` for each light.
    products: heapless::Vec<(ColorProduct<S>, ColorProduct<S>), N>,
    /// `Le + La(n) * ma`: a colour, or for a hemisphere ambient light a blend per point.
    constant: Ambient<S>,
    material: Material<S>,
}

impl<'a, S: Scalar, const N: usize, L: SceneLight<S>> Shader<'a, S, N, L> {
    /// Prepares `material` under `lights`: the colour products `l * md`, `l * ms` and the
    /// constant `Le + La * ma`, computed as [`LightSet::shade`] computes them (so in fixed
    /// point a product beyond [`Fx::MAX`](crate::Fx::MAX) saturates in both alike), with
    /// integer or float arithmetic of the backend only.
    ///
    /// ```
    /// use lightcore::{DirectionalLight, Fx, LightSet, Material, Shader, SurfacePoint, Vec3};
    /// let mut lights = LightSet::<Fx, 1>::new();
    /// lights.push(DirectionalLight::new([0.0, 1.0, 0.0], [2.0; 3]).unwrap()).unwrap();
    /// let m = Material::lambert([0.5; 3]).unwrap();
    /// let up = SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
    /// assert_eq!(Shader::new(&lights, &m).shade(&up), lights.shade(&m, &up));
    /// ```
    pub fn new(lights: &'a LightSet<S, N, L>, material: &Material<S>) -> Self {
        let (md, ms) = material_colors(material);
        let mut products = heapless::Vec::new();
        for light in lights.lights() {
            let l = light.light_color();
            // Cannot fail: the light set holds at most N lights.
            let _ = products.push((ColorProduct::new(l, md), ColorProduct::new(l, ms)));
        }
        Shader {
            lights: lights.lights(),
            products,
            constant: lights
                .ambient()
                .times_plus(material.ambient(), material.emission()),
            material: *material,
        }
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
    /// let c = Shader::new(&lights, &m).shade(&SurfacePoint::new(Vec3::ZERO, up, up));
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
    #[must_use]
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
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

impl<S: Scalar, const N: usize, L: SceneLight<S>> Shader<'_, S, N, L> {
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
    /// let shader = Shader::new(&lights, &m);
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
            light.accumulate(points, n, outs, lmd, lms, spec);
        }
        for o in [out_r, out_g, out_b] {
            o.iter_mut().take(n).for_each(|v| *v = v.sanitize());
        }
        n
    }
}

/// How many points a batch stage handles at a time: each stage is a loop over this many
/// points that the compiler can vectorise, its results in arrays on the stack (seven of
/// `32 · 4` bytes, under 1 KiB), and the checks before each vectorised loop are paid per chunk.
const CHUNK: usize = 32;

/// One chunk's intermediate results: `lx`, `k`, `kd = k · clamp(lx . n)`, the specular
/// cosine and its power.
struct Stage<S: Scalar> {
    lx: [[S; CHUNK]; 3],
    k: [S; CHUNK],
    /// The power of two of `k` ([`Toward`]): zero-sized in f32.
    pow2: [S::Pow2; CHUNK],
    kd: [S; CHUNK],
    base: [S; CHUNK],
    power: [S; CHUNK],
}

/// Adds one punctual light's `l*md · kd + l*ms · ks` to the first `n` outputs, from its
/// `(lx, k)` at each point ([`Punctual::toward`]), as [`punctual`](crate::light::punctual) and
/// [`shade_point`] compute it, so that the bits are the same. In stages per chunk of points,
/// each a loop without branches: the light model's `(lx, k)` and `kd` (the only stage that
/// depends on the model, so the only code there is once per model); the specular cosine; its
/// power, bit by bit of the exponent over the whole chunk (a loop over the exponent inside the
/// loop over points would keep that loop from vectorising); the sums.
pub(crate) fn accumulate_punctual<S: Scalar>(
    points: &SurfacePoints<'_, S>,
    n: usize,
    out: [&mut [S]; 3],
    lmd: ColorProduct<S>,
    lms: ColorProduct<S>,
    specular: &Specular<S>,
    light: &impl Punctual<S>,
) {
    // A copy, so that its fields are values the loops keep in registers rather than memory
    // that the stores to the stage arrays might alias.
    let light = *light;
    let [px, py, pz] = points.positions.map(|s| s.get(..n).unwrap_or(&[]));
    let [nx, ny, nz] = points.normals.map(|s| s.get(..n).unwrap_or(&[]));
    let [out_r, out_g, out_b] = out.map(|s| s.get_mut(..n).unwrap_or(&mut []));
    let zero = [S::ZERO; CHUNK];
    let mut stage = Stage {
        lx: [zero; 3],
        k: zero,
        pow2: [S::Pow2::default(); CHUNK],
        kd: zero,
        base: zero,
        power: zero,
    };
    let mut start = 0;
    while start < n {
        let end = n.min(start + CHUNK);
        let [px, py, pz, nx, ny, nz] =
            [px, py, pz, nx, ny, nz].map(|c| c.get(start..end).unwrap_or(&[]));
        // Stage 1, the light model: (lx, k) and the diffuse factor.
        let [lx_x, lx_y, lx_z] = &mut stage.lx;
        let results = lx_x.iter_mut().zip(lx_y.iter_mut()).zip(lx_z.iter_mut());
        let results = results.zip(stage.k.iter_mut()).zip(stage.kd.iter_mut());
        let results = results.zip(stage.pow2.iter_mut());
        let inputs = px.iter().zip(py).zip(pz).zip(nx).zip(ny).zip(nz);
        for ((((((x, y), z), a), b), c), (((((lx_x, lx_y), lx_z), k), kd), pow2)) in
            inputs.zip(results)
        {
            let t = light.toward(Vec3::new(*x, *y, *z));
            let lx = t.direction;
            *kd = t.factor * Lambert::cosine(lx, Vec3::new(*a, *b, *c));
            (*lx_x, *lx_y, *lx_z, *k, *pow2) = (lx.x, lx.y, lx.z, t.factor, t.pow2);
        }
        let outs = [&mut *out_r, &mut *out_g, &mut *out_b]
            .map(|o| o.get_mut(start..end).unwrap_or(&mut []));
        specular_and_sums(points, start, end, &mut stage, specular, outs, lmd, lms);
        start = end;
    }
}

/// [`accumulate_punctual`] for a point or spot light, with its reach as a type, so that a
/// light without a range has no window code in its loop.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub(crate) fn accumulate_reaching<S: Scalar, L: Copy>(
    points: &SurfacePoints<'_, S>,
    n: usize,
    out: [&mut [S]; 3],
    lmd: ColorProduct<S>,
    lms: ColorProduct<S>,
    specular: &Specular<S>,
    light: L,
    window: Option<RangeWindow<S>>,
) where
    Within<L, Everywhere>: Punctual<S>,
    Within<L, RangeWindow<S>>: Punctual<S>,
{
    match window {
        None => accumulate_punctual(
            points,
            n,
            out,
            lmd,
            lms,
            specular,
            &Within(light, Everywhere),
        ),
        Some(w) => accumulate_punctual(points, n, out, lmd, lms, specular, &Within(light, w)),
    }
}

/// The stages after the light model's, for the points `start..end` (one chunk): the specular
/// factor `k · clamp(c)^gamma` and the sums, in the order of [`shade_point`].
#[allow(clippy::too_many_arguments)]
#[inline(never)]
fn specular_and_sums<S: Scalar>(
    points: &SurfacePoints<'_, S>,
    start: usize,
    end: usize,
    stage: &mut Stage<S>,
    specular: &Specular<S>,
    out: [&mut [S]; 3],
    lmd: ColorProduct<S>,
    lms: ColorProduct<S>,
) {
    let [nx, ny, nz, vx, vy, vz] = [
        points.normals[0],
        points.normals[1],
        points.normals[2],
        points.views[0],
        points.views[1],
        points.views[2],
    ]
    .map(|c| c.get(start..end).unwrap_or(&[]));
    let [lx_x, lx_y, lx_z] = &stage.lx;
    let m = end - start;
    let exponent = match specular {
        Specular::None => 0,
        Specular::Phong(p) => p.exponent(),
        Specular::Blinn(b) => b.exponent(),
    };
    // The specular cosine, one loop per BRDF.
    let inputs = lx_x
        .iter()
        .zip(lx_y)
        .zip(lx_z)
        .zip(nx)
        .zip(ny)
        .zip(nz)
        .zip(vx)
        .zip(vy)
        .zip(vz);
    let cosines = inputs.zip(stage.base.iter_mut());
    let vectors = |((((((((x, y), z), a), b), c), d), e), f): Columns<'_, S>| {
        let v = |x: &S, y: &S, z: &S| Vec3::new(*x, *y, *z);
        (v(x, y, z), v(a, b, c), v(d, e, f))
    };
    match specular {
        Specular::None => {}
        Specular::Phong(_) => cosines.for_each(|(i, base)| {
            let (lx, n, wr) = vectors(i);
            *base = Phong::cosine(lx, n, wr);
        }),
        Specular::Blinn(_) => cosines.for_each(|(i, base)| {
            let (lx, n, wr) = vectors(i);
            *base = Blinn::cosine(lx, n, wr);
        }),
    }
    // k · base^exponent by repeated squaring, the products of `powi` (whose first one,
    // 1 · base^(2^i), is exact, so it is a copy here).
    if exponent != 0 {
        let base = stage.base.get_mut(..m).unwrap_or(&mut []);
        let power = stage.power.get_mut(..m).unwrap_or(&mut []);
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
        stage
            .k
            .iter_mut()
            .zip(power.iter())
            .for_each(|(k, p)| *k = *k * *p);
    }
    // The sums, in the order of `shade_point`.
    let [out_r, out_g, out_b] = out;
    let outs = out_r.iter_mut().zip(out_g.iter_mut()).zip(out_b.iter_mut());
    let factors = stage.kd.iter().zip(&stage.pow2);
    if exponent != 0 {
        for (((r, g), b), ((kd, s), ks)) in outs.zip(factors.zip(&stage.k)) {
            let (d, sp) = (lmd.times(*kd, *s), lms.times(*ks, *s));
            *r = (*r + d.r) + sp.r;
            *g = (*g + d.g) + sp.g;
            *b = (*b + d.b) + sp.b;
        }
    } else {
        for (((r, g), b), (kd, s)) in outs.zip(factors) {
            let d = lmd.times(*kd, *s);
            *r = *r + d.r;
            *g = *g + d.g;
            *b = *b + d.b;
        }
    }
}

/// Nine zipped columns: `lx`, `n` and `wr` of one point.
type Columns<'a, S> = (
    (
        ((((((&'a S, &'a S), &'a S), &'a S), &'a S), &'a S), &'a S),
        &'a S,
    ),
    &'a S,
);

/// Adds one light's `l*md · kd + l*ms · ks` to the first `n` outputs, `(kd, ks)` from
/// `factors` at each point, in the order of [`shade_point`], so that both give the same bits.
/// For the area lights, point by point.
#[cfg(feature = "area-lights")]
#[inline(always)]
pub(crate) fn accumulate<S: Scalar>(
    points: &SurfacePoints<'_, S>,
    n: usize,
    out: [&mut [S]; 3],
    lmd: ColorProduct<S>,
    lms: ColorProduct<S>,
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
            let a = lmd.times(f.diffuse, f.pow2);
            *r = *r + a.r;
            *g = *g + a.g;
            *bl = *bl + a.b;
            if with_specular {
                let b = lms.times(f.specular, f.pow2);
                *r = *r + b.r;
                *g = *g + b.g;
                *bl = *bl + b.b;
            }
        }
    }
}
