//! Runs one case through lightcore in a backend and through the reference, and measures
//! how far apart they are.

use crate::domain::ShadeCase;
use crate::params::{LightParams, MaterialParams};
use crate::reference::{self, V3, wide};
use lightcore::{Brdf, LightModel, LightSet, Rgb, Scalar, SurfacePoint, Vec3};

/// The error measure of every bound: absolute for values up to 1, relative above,
/// `|got − want| / max(1, |want|)`.
pub fn error(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs().max(1.0)
}

/// The largest [`error`] over three components.
pub fn error3(got: V3, want: V3) -> f64 {
    (0..3).map(|i| error(got[i], want[i])).fold(0.0, f64::max)
}

fn vec64<S: Scalar>(v: Vec3<S>) -> V3 {
    [v.x.to_f64(), v.y.to_f64(), v.z.to_f64()]
}

/// A colour as f64.
pub fn rgb64<S: Scalar>(c: Rgb<S>) -> V3 {
    [c.r.to_f64(), c.g.to_f64(), c.b.to_f64()]
}

/// A light model's direction and intensity at `x`: lightcore's in `S`, and the reference's.
pub struct LightValues {
    /// lightcore's direction.
    pub direction: V3,
    /// The reference direction.
    pub want_direction: V3,
    /// lightcore's intensity.
    pub intensity: V3,
    /// The reference intensity.
    pub want_intensity: V3,
}

/// Runs a light through lightcore in `S` and through the reference.
pub fn light_values<S: Scalar>(light: &LightParams, x: [f32; 3]) -> LightValues {
    let core = light.build::<S>().expect("domain lights are valid");
    let got = core.illuminate(Vec3::from_f32(x));
    let want = reference::illuminate(light, wide(x));
    LightValues {
        direction: vec64(got.direction),
        want_direction: want.direction,
        intensity: rgb64(got.intensity),
        want_intensity: want.intensity,
    }
}

/// A material's reflectance: lightcore's in `S`, and the reference's.
pub fn brdf_values<S: Scalar>(
    m: &MaterialParams,
    lx: [f32; 3],
    n: [f32; 3],
    wr: [f32; 3],
) -> (V3, V3) {
    let core = m.build::<S>().expect("domain materials are valid");
    let got = core.reflectance(Vec3::from_f32(lx), Vec3::from_f32(n), Vec3::from_f32(wr));
    (
        rgb64(got),
        reference::reflectance(m, wide(lx), wide(n), wide(wr)),
    )
}

/// A bound of the form `|got − want| ≤ base · max(1, |want|) + per_unit · A`, where `A` is
/// the case's amplification (see [`crate::reference::amplification`]): how much the formula
/// magnifies the rounding of a cosine. With `per_unit = 0` it is the plain bound.
#[derive(Clone, Copy, Debug)]
pub struct Bound {
    /// The plain part, absolute up to 1 and relative above.
    pub base: f64,
    /// The allowance per unit of amplification.
    pub per_unit: f64,
}

impl Bound {
    /// How much of the bound the worst component uses: at most 1 passes.
    pub fn ratio(&self, got: V3, want: V3, amplification: f64) -> f64 {
        self.ratio_with(got, want, amplification, 0.0)
    }

    /// As [`ratio`](Self::ratio), with `absolute` more allowed in every component.
    pub fn ratio_with(&self, got: V3, want: V3, amplification: f64, absolute: f64) -> f64 {
        let allowed = self.allowed(want, amplification, absolute);
        (0..3)
            .map(|i| (got[i] - want[i]).abs() / allowed[i])
            .fold(0.0, f64::max)
    }

    /// The error allowed in each component of `want`: `base · max(1, |want|) + per_unit ·
    /// amplification + absolute`.
    pub fn allowed(&self, want: V3, amplification: f64, absolute: f64) -> V3 {
        want.map(|w| self.base * w.abs().max(1.0) + self.per_unit * amplification + absolute)
    }
}

/// How lightcore shades a case.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Path {
    /// [`LightSet::shade`], the rendering equation as written.
    LightSet,
    /// [`lightcore::Shader`], with colour products computed in advance.
    Shader,
}

/// A whole case shaded by lightcore in `S` (light set of capacity 16) and by the reference.
pub fn shade_both<S: Scalar>(case: &ShadeCase) -> (Rgb<S>, V3) {
    shade_by::<S>(case, Path::LightSet)
}

/// As [`shade_both`], along the given path.
pub fn shade_by<S: Scalar>(case: &ShadeCase, path: Path) -> (Rgb<S>, V3) {
    let mut set = LightSet::<S, 16>::new();
    for l in &case.lights {
        set.push(l.build::<S>().expect("domain lights are valid"))
            .expect("at most 16 lights");
    }
    set.set_ambient(case.ambient_light).expect("valid ambient");
    if let Some(h) = case.hemisphere {
        h.apply(&mut set).expect("valid hemisphere");
    }
    let material = case.material.build::<S>().expect("valid material");
    let point = SurfacePoint::from_f32(case.position, case.normal, case.view);
    let got = match path {
        Path::LightSet => set.shade(&material, &point),
        Path::Shader => lightcore::Shader::new(&set, &material).shade(&point),
    };
    let want = reference::shade(
        &case.lights,
        reference::AmbientLight::of(case.ambient_light, case.hemisphere),
        &case.material,
        wide(case.position),
        wide(case.normal),
        wide(case.view),
    );
    (got, want)
}

/// Sorted errors, summarised.
#[derive(Clone, Debug, Default)]
pub struct Stats {
    errors: Vec<f64>,
}

impl Stats {
    /// Adds one error.
    pub fn push(&mut self, e: f64) {
        self.errors.push(e);
    }

    /// How many errors.
    pub fn len(&self) -> usize {
        self.errors.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.errors.is_empty()
    }

    /// The share of errors at most `limit`.
    pub fn share_at_most(&self, limit: f64) -> f64 {
        if self.errors.is_empty() {
            return 1.0;
        }
        self.errors.iter().filter(|&&e| e <= limit).count() as f64 / self.errors.len() as f64
    }

    /// The largest.
    pub fn max(&self) -> f64 {
        self.errors.iter().copied().fold(0.0, f64::max)
    }

    /// The q-quantile (0.999 for the 99.9th percentile), nearest rank.
    pub fn quantile(&self, q: f64) -> f64 {
        if self.errors.is_empty() {
            return 0.0;
        }
        let mut v = self.errors.clone();
        v.sort_by(f64::total_cmp);
        let rank = ((q * v.len() as f64).ceil() as usize).clamp(1, v.len());
        v[rank - 1]
    }
}

/// `Shader::shade_batch` over `points`, laid out as the structure of arrays it takes: the
/// colour of each point. The outputs start at 1, not 0, so that one the batch left unwritten
/// shows (its first light writes them without reading them).
pub fn shade_batch_of<S: Scalar, const N: usize, L: lightcore::SceneLight<S>>(
    shader: &lightcore::Shader<'_, S, N, L>,
    points: &[SurfacePoint<S>],
) -> Vec<Rgb<S>> {
    let col = |f: fn(&SurfacePoint<S>) -> S| points.iter().map(f).collect::<Vec<S>>();
    let cols = [
        col(|p| p.position.x),
        col(|p| p.position.y),
        col(|p| p.position.z),
        col(|p| p.normal.x),
        col(|p| p.normal.y),
        col(|p| p.normal.z),
        col(|p| p.view.x),
        col(|p| p.view.y),
        col(|p| p.view.z),
    ];
    let soa = lightcore::SurfacePoints {
        positions: [&cols[0], &cols[1], &cols[2]],
        normals: [&cols[3], &cols[4], &cols[5]],
        views: [&cols[6], &cols[7], &cols[8]],
    };
    let n = points.len();
    let (mut r, mut g, mut b) = (vec![S::ONE; n], vec![S::ONE; n], vec![S::ONE; n]);
    let shaded = shader.shade_batch(&soa, [&mut r, &mut g, &mut b]);
    assert_eq!(shaded, n, "shade_batch shades every point");
    (0..n).map(|i| Rgb::new(r[i], g[i], b[i])).collect()
}

/// The largest value of Q12.20, where fixed point saturates.
pub const FX_TOP: f64 = 2048.0 - 1.0 / 1_048_576.0;

/// How much of the accuracy contract over the whole accepted domain a case uses in backend
/// `S` (at most 1 passes), with lightcore's and the reference's colours.
///
/// The contract, per channel: f32 within [`crate::F32_WHOLE_DOMAIN`] of f64; fixed point within
/// [`crate::FX_WHOLE_DOMAIN`] of `min(f64, top)` ([`allowance`]). Along [`Path::LightSet`]:
/// the largest error over the allowed one, lightcore's colour and the value compared with.
pub fn contract_share<S: Scalar + 'static>(case: &ShadeCase) -> (f64, V3, V3) {
    let (share, _, got, want) = contract_shares::<S>(case);
    (share, got, want)
}

/// [`contract_share`], and the share without the area lights' conditioning term `P`
/// ([`reference::position_conditioning`]): a case within the contract with it and outside
/// without it is within only because the f64 result moves that much with the point.
pub fn contract_shares<S: Scalar + 'static>(case: &ShadeCase) -> (f64, f64, V3, V3) {
    let (got, want) = shade_by::<S>(case, Path::LightSet);
    let got = rgb64(got);
    let want = if is_fixed::<S>() {
        want.map(|w| w.min(FX_TOP))
    } else {
        want
    };
    let (bound, amplification, absolute, p) = allowance_parts::<S>(case);
    (
        bound.ratio_with(got, want, amplification, absolute + p),
        bound.ratio_with(got, want, amplification, absolute),
        got,
        want,
    )
}

fn is_fixed<S: 'static>() -> bool {
    std::any::TypeId::of::<S>() == std::any::TypeId::of::<lightcore::Fx>()
}

/// What the contract allows backend `S` on `case` ([`Bound::allowed`] of f64's colour, or in
/// fixed point of `min(f64, top)`): the bound, the amplification `A + Q + H`
/// ([`reference::amplification`] and the ambient light's, [`reference::quantisation`] and the
/// ambient light's in fixed point, and the half-vector part of
/// [`reference::half_vector_allowance`]), and the absolute allowance: that function's where a
/// Blinn half vector is too short for the backend, plus the area lights' conditioning
/// [`reference::position_conditioning`]. The golden fixture's and the wasm
/// fixture's f32 tolerances come from it (the wasm fixture's fixed-point one is the domain's
/// [`crate::FX_BOUND`]).
pub fn allowance<S: Scalar + 'static>(case: &ShadeCase) -> (Bound, f64, f64) {
    let (bound, amplification, absolute, p) = allowance_parts::<S>(case);
    (bound, amplification, absolute + p)
}

/// [`allowance`] with its absolute part in two: the half vector's, and `P`.
fn allowance_parts<S: Scalar + 'static>(case: &ShadeCase) -> (Bound, f64, f64, f64) {
    let fixed = is_fixed::<S>();
    let ambient = reference::AmbientLight::of(case.ambient_light, case.hemisphere);
    let a = reference::amplification(reference::Amplified::Shade(
        &case.lights,
        &case.material,
        case.position,
    )) + ambient.amplification(&case.material);
    let (h, undefined) = reference::half_vector_allowance(
        &case.lights,
        &case.material,
        case.position,
        (case.normal, case.view),
        S::MIN_DISTANCE as f64,
    );
    let (bound, q, grid) = if fixed {
        let q = reference::quantisation(&case.lights, &case.material, case.position)
            + ambient.quantisation(&case.material);
        (crate::FX_WHOLE_DOMAIN, q, (2f64.powi(-20), 3f64.sqrt()))
    } else {
        (crate::F32_WHOLE_DOMAIN, 0.0, (2f64.powi(-24), 0.0))
    };
    let p = reference::position_conditioning(
        &case.lights,
        &case.material,
        case.position,
        (case.normal, case.view),
        grid,
    );
    (bound, a + q + h, undefined, p)
}
