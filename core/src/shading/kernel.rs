//! The one kernel every shading path runs: each light's per-point factors and the batch loops
//! over structure-of-arrays points, in one rounding order, so that [`LightSet::shade`],
//! [`Shader::shade`] and [`Shader::shade_batch`] give the same bits.
//!
//! [`LightSet::shade`]: crate::LightSet::shade
//! [`Shader::shade`]: crate::Shader::shade
//! [`Shader::shade_batch`]: crate::Shader::shade_batch

#[cfg(feature = "area-lights")]
use crate::area::{DiskLight, QuadLight, SphereLight};
use crate::brdf::{Blinn, Lambert, Material, Phong, Specular, SurfacePoint};
use crate::light::point::Positional;
use crate::light::range_window::{Everywhere, Reach};
use crate::light::{
    AmbientTerm, CosineLight, DirectionalLight, DirectionalSpotLight, Factors, PointLight,
    RangeWindow, SpotLight, Toward,
};
use crate::number::{ColorProduct, Rgb, Scalar, Vec3};
use core::convert::Infallible;

/// What the shading paths ask of a light, sealed: only this crate's kinds implement it, so
/// that the per-point factors stay an internal of the one kernel.
pub(crate) mod dispatch {
    use super::Batch;
    use super::Incidence;
    use crate::brdf::{Specular, SurfacePoint};
    use crate::light::Factors;
    use crate::number::{Rgb, Scalar};
    use core::convert::Infallible;

    /// What an [`Incidence`] holds for an area light: [`Factors`], or `Infallible` where
    /// there is none.
    pub trait AreaPart<S: Scalar>: Copy + Into<Factors<S>> {}
    impl<S: Scalar> AreaPart<S> for Factors<S> {}
    impl<S: Scalar> AreaPart<S> for Infallible {}

    impl<S: Scalar> From<Infallible> for Factors<S> {
        fn from(never: Infallible) -> Self {
            match never {}
        }
    }

    /// One implementation per light model; the enums forward by `match`.
    pub trait Dispatch<S: Scalar>: Copy {
        /// `l`, the light's colour.
        fn light_color(&self) -> Rgb<S>;
        /// The light's `(diffuse, specular)` factors at `point` ([`Factors`]): its
        /// [`Dispatch::incidence`], then the BRDF.
        #[inline(always)]
        fn factors_at(&self, point: &SurfacePoint<S>, specular: &Specular<S>) -> Factors<S> {
            self.incidence(point, specular).factors(point, specular)
        }
        /// What the light gives at `point` before the BRDF ([`Incidence`]): an enum of lights
        /// matches on its kind for this alone, so that the BRDF's code follows once, not once
        /// per model.
        fn incidence(
            &self,
            point: &SurfacePoint<S>,
            specular: &Specular<S>,
        ) -> Incidence<S, Self::Area>;
        /// An area light's part of its [`Incidence`]: its [`Factors`], or `Infallible` for a
        /// kind that holds no area light, whose code then has no such case at all.
        type Area: AreaPart<S>;
        /// Adds the light's `l*md · diffuse + l*ms · specular` to the batch's outputs, in the
        /// order of `shade_point`, with the batch loop of its model.
        fn accumulate(&self, batch: Batch<'_, '_, S>);
    }
}
pub(crate) use dispatch::{AreaPart, Dispatch};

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

/// Each model's incidence and batch loop, from one declaration per model: `incidence` in
/// terms of `(light, point, specular)`, `batch` of `(light, batch)`.
macro_rules! dispatch {
    ($(
        $(#[$meta:meta])*
        $model:ident($area:ty): |$l:ident, $p:ident, $s:ident| $incidence:expr, |$bl:ident, $b:ident| $batch:expr;
    )*) => {$(
        $(#[$meta])*
        impl<S: Scalar> Dispatch<S> for $model<S> {
            type Area = $area;

            #[inline(always)]
            fn light_color(&self) -> Rgb<S> {
                self.color()
            }

            #[inline(always)]
            #[allow(unused_variables)]
            fn incidence(&self, $p: &SurfacePoint<S>, $s: &Specular<S>) -> Incidence<S, $area> {
                let $l = self;
                $incidence
            }

            fn accumulate(&self, $b: Batch<'_, '_, S>) {
                let $bl = self;
                $batch
            }
        }
    )*};
}

dispatch! {
    // k = 1: no product by it (in fixed point a product is a routine on some cores).
    DirectionalLight(Infallible): |l, p, s| Incidence::unit(l.direction()), |l, b| b.punctual(l);
    DirectionalSpotLight(Infallible): |l, p, s| Incidence::punctual(l.toward(p.position)), |l, b| b.punctual(l);
    CosineLight(Infallible): |l, p, s| Incidence::punctual(l.toward(p.position)), |l, b| b.punctual(l);
    // The loop chosen by the light's reach.
    PointLight(Infallible): |l, p, s| Incidence::punctual(Positional::toward(l, p.position)),
        |l, b| b.reaching(*l, l.range_window());
    SpotLight(Infallible): |l, p, s| Incidence::punctual(Positional::toward(l, p.position)),
        |l, b| b.reaching(*l, l.range_window());
    // Their own factors, point by point in the batch.
    #[cfg(feature = "area-lights")]
    SphereLight(Factors<S>): |l, p, s| Incidence::area(l.factors(p, s)),
        |l, b| b.point_by_point(l);
    #[cfg(feature = "area-lights")]
    DiskLight(Factors<S>): |l, p, s| Incidence::area(l.factors(p, s)),
        |l, b| b.point_by_point(l);
    #[cfg(feature = "area-lights")]
    QuadLight(Factors<S>): |l, p, s| Incidence::area(l.factors(p, s)),
        |l, b| b.point_by_point(l);
}

/// What a light gives at a point before the BRDF: a punctual light's `(lx, k)`, a
/// directional light's `lx` (`k = 1`, with no product by it), or an area light's own
/// factors (`A`: [`AreaPart`]). Opaque outside the crate, as [`Dispatch`] is sealed.
#[derive(Clone, Copy)]
pub struct Incidence<S: Scalar, A>(Given<S, A>);

/// [`Incidence`]'s cases.
#[derive(Clone, Copy)]
enum Given<S: Scalar, A> {
    /// `lx` and `k` ([`Toward`]).
    Punctual(Toward<S>),
    /// `lx`, with `k = 1`.
    Unit(Vec3<S>),
    /// An area light's factors (`Infallible` for a kind without area lights: there is no
    /// such case then, not even a match arm, and none is made without `area-lights`).
    #[cfg_attr(not(feature = "area-lights"), allow(dead_code))]
    Area(A),
}

impl<S: Scalar> Incidence<S, Infallible> {
    /// A punctual light's `(lx, k)`.
    #[inline(always)]
    fn punctual(toward: Toward<S>) -> Self {
        Incidence(Given::Punctual(toward))
    }

    /// A directional light's `lx`.
    #[inline(always)]
    fn unit(lx: Vec3<S>) -> Self {
        Incidence(Given::Unit(lx))
    }
}

#[cfg(feature = "area-lights")]
impl<S: Scalar> Incidence<S, Factors<S>> {
    /// An area light's factors (none where it does not reach).
    #[inline(always)]
    fn area(factors: Option<Factors<S>>) -> Self {
        Incidence(Given::Area(factors.unwrap_or_else(Factors::none)))
    }
}

impl<S: Scalar, A: AreaPart<S>> Incidence<S, A> {
    /// The same, as the incidence of a kind of light whose area part is `B`.
    #[inline(always)]
    pub(crate) fn widen<B: AreaPart<S> + From<A>>(self) -> Incidence<S, B> {
        Incidence(match self.0 {
            Given::Punctual(t) => Given::Punctual(t),
            Given::Unit(lx) => Given::Unit(lx),
            Given::Area(a) => Given::Area(B::from(a)),
        })
    }

    /// The light's factors at `point` ([`punctual`], [`unit_punctual`]).
    #[inline(always)]
    pub(crate) fn factors(self, point: &SurfacePoint<S>, specular: &Specular<S>) -> Factors<S> {
        match self.0 {
            Given::Punctual(t) => punctual(t, point, specular),
            Given::Unit(lx) => unit_punctual(lx, point, specular),
            Given::Area(a) => a.into(),
        }
    }
}

/// A punctual light model: at `x`, the direction `lx`, the factor `k` of `L(l, lx) = l · k`,
/// and whether `x` is lit at all (`k` is 0 where not). Written with selects rather than
/// branches, so that the batch loops over points vectorise.
pub(crate) trait Punctual<S: Scalar>: Copy {
    /// `lx`, `k` and whether `x` is lit.
    fn toward(&self, x: Vec3<S>) -> Toward<S>;
}

impl<S: Scalar> Punctual<S> for DirectionalLight<S> {
    #[inline(always)]
    fn toward(&self, _x: Vec3<S>) -> Toward<S> {
        Toward::new(self.direction(), S::ONE, true)
    }
}

macro_rules! punctual_forwards {
    ($($model:ident),*) => {$(
        impl<S: Scalar> Punctual<S> for $model<S> {
            #[inline(always)]
            fn toward(&self, x: Vec3<S>) -> Toward<S> {
                $model::toward(self, x)
            }
        }
    )*};
}
punctual_forwards!(DirectionalSpotLight, CosineLight);

impl<S: Scalar> Punctual<S> for PointLight<S> {
    #[inline(always)]
    fn toward(&self, x: Vec3<S>) -> Toward<S> {
        Positional::toward(self, x)
    }
}

impl<S: Scalar> Punctual<S> for SpotLight<S> {
    #[inline(always)]
    fn toward(&self, x: Vec3<S>) -> Toward<S> {
        Positional::toward(self, x)
    }
}

/// A point or spot light with its reach as a type (`R`: [`Everywhere`] or a [`RangeWindow`]),
/// for the batch loops: [`Punctual::toward`] then has no run-time test of the window.
#[derive(Clone, Copy)]
pub(crate) struct Within<L, R>(pub(crate) L, pub(crate) R);

impl<S: Scalar, R: Reach<S>> Punctual<S> for Within<PointLight<S>, R> {
    #[inline(always)]
    fn toward(&self, x: Vec3<S>) -> Toward<S> {
        Positional::toward_within(&self.0, x, &self.1)
    }
}

impl<S: Scalar, R: Reach<S>> Punctual<S> for Within<SpotLight<S>, R> {
    #[inline(always)]
    fn toward(&self, x: Vec3<S>) -> Toward<S> {
        Positional::toward_within(&self.0, x, &self.1)
    }
}

/// A punctual light's factors from its `(lx, k)`: `diffuse = k · clamp(lx . n)`,
/// `specular = k · clamp(c)^gamma` with `c` the specular BRDF's cosine.
#[inline(always)]
pub(crate) fn punctual<S: Scalar>(
    toward: Toward<S>,
    point: &SurfacePoint<S>,
    specular: &Specular<S>,
) -> Factors<S> {
    let (lx, k) = (toward.direction, toward.factor);
    // Where the light does not reach (outside its cone or range, or too far) both factors
    // are 0 exactly: `k` times a clamped cosine or its power, each in [0, 1]. So the BRDF is
    // left out there, and (`reaches: false`) the light's colour products in `shade_point`,
    // with the same bits.
    if k == S::ZERO {
        return Factors::none();
    }
    let (n, wr) = (point.normal, point.view);
    Factors {
        diffuse: k * Lambert::cosine(lx, n),
        specular: match specular {
            Specular::None => S::ZERO,
            s => k * specular_factor(s, lx, n, wr),
        },
        pow2: toward.pow2,
        reaches: true,
    }
}

/// [`Specular::factor`]: a call where products are dear (fixed point, soft float), so that
/// its code is there once; inlined where they are cheap ([`Specular::factor_inline`]).
#[inline(always)]
fn specular_factor<S: Scalar>(s: &Specular<S>, lx: Vec3<S>, n: Vec3<S>, wr: Vec3<S>) -> S {
    if S::DEAR_PRODUCTS {
        s.factor(lx, n, wr)
    } else {
        s.factor_inline(lx, n, wr)
    }
}

/// [`punctual`] for `k = 1`, with the same bits (`1 · y = y` exactly in both backends).
#[inline(always)]
fn unit_punctual<S: Scalar>(
    lx: Vec3<S>,
    point: &SurfacePoint<S>,
    specular: &Specular<S>,
) -> Factors<S> {
    let (n, wr) = (point.normal, point.view);
    Factors {
        diffuse: Lambert::cosine(lx, n),
        // Matched here, as in `punctual`: without it `factor` stays a call that returns 0.
        specular: match specular {
            Specular::None => S::ZERO,
            s => specular_factor(s, lx, n, wr),
        },
        pow2: S::Pow2::default(),
        reaches: true,
    }
}

/// A light's colour products `(l * md, l * ms)`: made in advance ([`Shader`](crate::Shader)),
/// or from `l`, `md` and `ms` where they are used ([`LightSet::shade`](crate::LightSet::shade):
/// so `l * ms` is made only with a specular BRDF, in the branch that uses it).
pub(crate) trait ColorProducts<S: Scalar> {
    /// `l * md`.
    fn diffuse(&self) -> ColorProduct<S>;
    /// `l * ms`.
    fn specular(&self) -> ColorProduct<S>;
}

impl<S: Scalar> ColorProducts<S> for (ColorProduct<S>, ColorProduct<S>) {
    #[inline(always)]
    fn diffuse(&self) -> ColorProduct<S> {
        self.0
    }
    #[inline(always)]
    fn specular(&self) -> ColorProduct<S> {
        self.1
    }
}

/// `l`, `md` and `ms`, whose products are made when asked for.
#[derive(Clone, Copy)]
pub(crate) struct Unmade<S> {
    pub(crate) l: Rgb<S>,
    pub(crate) md: Rgb<S>,
    pub(crate) ms: Rgb<S>,
}

impl<S: Scalar> ColorProducts<S> for Unmade<S> {
    #[inline(always)]
    fn diffuse(&self) -> ColorProduct<S> {
        ColorProduct::new(self.l, self.md)
    }
    #[inline(always)]
    fn specular(&self) -> ColorProduct<S> {
        ColorProduct::new(self.l, self.ms)
    }
}

/// The rendering equation at one point in the order every shading path adds it, so that
/// they give the same bits: `C + Σ_l (l * md) · diffuse_l + (l * ms) · specular_l`, light by
/// light, the specular term left out without a specular BRDF. `constant` is
/// `Le + La(n) * ma` ([`AmbientTerm`]); `products` gives each light with its
/// `(l * md, l * ms)`. Each light's term saturates once, at its last product.
#[inline(always)]
pub(crate) fn shade_point<'a, S: Scalar + 'a, L: Dispatch<S> + 'a, P: ColorProducts<S>>(
    products: impl IntoIterator<Item = (&'a L, P)>,
    constant: &AmbientTerm<S>,
    specular: &Specular<S>,
    point: &SurfacePoint<S>,
) -> Rgb<S> {
    let mut sum = constant.at(point.normal);
    for (light, products) in products {
        let f = light.factors_at(point, specular);
        // A light that does not reach the point adds 0: its products are left out.
        if !f.reaches {
            continue;
        }
        sum = sum + products.diffuse().times(f.diffuse, f.pow2);
        if !matches!(specular, Specular::None) {
            sum = sum + products.specular().times(f.specular, f.pow2);
        }
    }
    sum.sanitize()
}

/// `(md, ms)` of a material, black where it has no such part.
pub(crate) fn material_colors<S: Scalar>(material: &Material<S>) -> (Rgb<S>, Rgb<S>) {
    let md = material.diffuse().map_or(Rgb::BLACK, |d| d.color());
    (md, material.specular().color())
}

/// How many points a batch stage handles at a time: each stage is a loop over this many
/// points that the compiler can vectorise, its results in arrays on the stack (seven of
/// `CHUNK · 4` bytes), and the checks before each vectorised loop are paid per chunk. 64 where
/// there are vector units to fill (the host's f32 batch is 1.14 to 1.17 times as fast as with
/// 32, 2026-12-24); 32 on bare-metal cores, which have none and small stacks (under 1 KiB).
#[cfg(not(target_os = "none"))]
const CHUNK: usize = 64;
/// See above.
#[cfg(target_os = "none")]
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

/// One light's share of a batch: the points, how many of them, the outputs to add to, the
/// light's colour products `(l * md, l * ms)`, the material's specular BRDF; for the set's
/// first light under a constant ambient term, that term, which its sums start from rather
/// than from the outputs; and whether it is the set's last light, whose sums are then
/// sanitised as they are stored. (Each a pass of its own over the outputs, the fill and the
/// sanitising were each about a sixth of the host's one-light batch.)
pub struct Batch<'p, 'o, S: Scalar> {
    pub(crate) points: &'p SurfacePoints<'p, S>,
    pub(crate) n: usize,
    pub(crate) out: [&'o mut [S]; 3],
    pub(crate) lmd: ColorProduct<S>,
    pub(crate) lms: ColorProduct<S>,
    pub(crate) specular: &'p Specular<S>,
    pub(crate) first: Option<Rgb<S>>,
    pub(crate) last: bool,
}

impl<S: Scalar> Batch<'_, '_, S> {
    /// Adds one punctual light's `l*md · kd + l*ms · ks` to the first `n` outputs, from its
    /// `(lx, k)` at each point ([`Punctual::toward`]), as [`punctual`] and
    /// [`shade_point`] compute it, so that the bits are the same. In stages per chunk of points,
    /// each a loop without branches: the light model's `(lx, k)` and `kd` (the only stage that
    /// depends on the model, so the only code there is once per model); the specular cosine; its
    /// power, bit by bit of the exponent over the whole chunk (a loop over the exponent inside the
    /// loop over points would keep that loop from vectorising); the sums.
    fn punctual(self, light: &impl Punctual<S>) {
        let Batch {
            points,
            n,
            out,
            lmd,
            lms,
            specular,
            first,
            last,
        } = self;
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
            specular_and_sums(
                points,
                start,
                end,
                &mut stage,
                specular,
                outs,
                (lmd, lms),
                (first, last),
            );
            start = end;
        }
    }

    /// [`Batch::punctual`] for a point or spot light, with its reach as a type, so that a
    /// light without a range has no window code in its loop.
    #[inline(always)]
    fn reaching<L: Copy>(self, light: L, window: Option<RangeWindow<S>>)
    where
        Within<L, Everywhere>: Punctual<S>,
        Within<L, RangeWindow<S>>: Punctual<S>,
    {
        match window {
            None => self.punctual(&Within(light, Everywhere)),
            Some(w) => self.punctual(&Within(light, w)),
        }
    }

    /// Adds one light's `l*md · kd + l*ms · ks` to the first `n` outputs, `(kd, ks)` from its
    /// [`Dispatch::factors_at`] at each point, in the order of [`shade_point`], so that both give
    /// the same bits. For the area lights, point by point.
    #[cfg(feature = "area-lights")]
    #[inline(always)]
    fn point_by_point(self, light: &impl Dispatch<S>) {
        let (points, n, out, specular) = (self.points, self.n, self.out, self.specular);
        let (first, last) = (self.first, self.last);
        let (lmd, lms) = (self.lmd, self.lms);
        let factors = |p: &SurfacePoint<S>| light.factors_at(p, specular);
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
            if let (Some(r), Some(g), Some(bl)) =
                (out_r.get_mut(i), out_g.get_mut(i), out_b.get_mut(i))
            {
                if let Some(c) = first {
                    (*r, *g, *bl) = (c.r, c.g, c.b);
                }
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
                if last {
                    (*r, *g, *bl) = (r.sanitize(), g.sanitize(), bl.sanitize());
                }
            }
        }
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
    products: (ColorProduct<S>, ColorProduct<S>),
    (first, last): (Option<Rgb<S>>, bool),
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
        // Two squarings a pass while the exponent's next two bits are 0 (a pass each cost a
        // load and a store per point; four a pass gained nothing more).
        while e & 3 == 0 {
            base.iter_mut().for_each(|b| {
                let s = *b * *b;
                *b = s * s;
            });
            e >>= 2;
        }
        while e & 1 == 0 {
            base.iter_mut().for_each(|b| *b = *b * *b);
            e >>= 1;
        }
        e >>= 1;
        // A power of two is the base itself now.
        let power: &[S] = if e == 0 {
            base
        } else {
            power.iter_mut().zip(base.iter()).for_each(|(p, b)| *p = *b);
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
            power
        };
        stage
            .k
            .iter_mut()
            .zip(power.iter())
            .for_each(|(k, p)| *k = *k * *p);
    }
    // The sums, in the order of `shade_point`: from the constant term for the set's first
    // light, sanitised after its last.
    let s = exponent != 0;
    match (first, last) {
        (None, false) => sums::<S, false, false>(stage, out, products, Rgb::BLACK, s),
        (None, true) => sums::<S, false, true>(stage, out, products, Rgb::BLACK, s),
        (Some(c), false) => sums::<S, true, false>(stage, out, products, c, s),
        (Some(c), true) => sums::<S, true, true>(stage, out, products, c, s),
    }
}

/// The sums of [`specular_and_sums`], from `c` rather than the outputs where `FROM_C`, each
/// sanitised where `SANITIZE` (constants, so that each loop has no test in it and
/// vectorises).
#[inline(always)]
fn sums<S: Scalar, const FROM_C: bool, const SANITIZE: bool>(
    stage: &Stage<S>,
    out: [&mut [S]; 3],
    (lmd, lms): (ColorProduct<S>, ColorProduct<S>),
    c: Rgb<S>,
    with_specular: bool,
) {
    let start = |v: &S, c: S| if FROM_C { c } else { *v };
    let finish = |v: S| if SANITIZE { v.sanitize() } else { v };
    let [out_r, out_g, out_b] = out;
    let outs = out_r.iter_mut().zip(out_g.iter_mut()).zip(out_b.iter_mut());
    let factors = stage.kd.iter().zip(&stage.pow2);
    if with_specular {
        for (((r, g), b), ((kd, s), ks)) in outs.zip(factors.zip(&stage.k)) {
            let (d, sp) = (lmd.times(*kd, *s), lms.times(*ks, *s));
            *r = finish((start(r, c.r) + d.r) + sp.r);
            *g = finish((start(g, c.g) + d.g) + sp.g);
            *b = finish((start(b, c.b) + d.b) + sp.b);
        }
    } else {
        for (((r, g), b), (kd, s)) in outs.zip(factors) {
            let d = lmd.times(*kd, *s);
            *r = finish(start(r, c.r) + d.r);
            *g = finish(start(g, c.g) + d.g);
            *b = finish(start(b, c.b) + d.b);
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
