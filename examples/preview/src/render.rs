//! Rendering a scene: a pinhole camera, analytic surfaces, and each backend's shading.

use crate::scene::{MAX_LIGHTS, Scene, Surface};
use glam::Vec3;
use lightcore::{Encoding, Fx, LightSet, Material, Scalar, SurfacePoint};
use lightcore_host_tests::params::MaterialParams;
use lightcore_host_tests::reference;

/// Which arithmetic shades the points.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Backend {
    /// The f64 reference of `host-tests` (CONVENTIONS.md's formulas).
    F64,
    /// lightcore's f32 backend.
    F32,
    /// lightcore's Q12.20 fixed-point backend.
    Fixed,
}

impl Backend {
    /// Its name as printed on panels.
    pub fn name(self) -> &'static str {
        match self {
            Backend::F64 => "f64",
            Backend::F32 => "f32",
            Backend::Fixed => "fixed",
        }
    }
}

/// A surface point as every backend receives it: the same `f32` numbers.
#[derive(Clone, Copy, Debug)]
pub struct Hit {
    /// `x`.
    pub x: [f32; 3],
    /// `n`.
    pub n: [f32; 3],
    /// `wr`.
    pub wr: [f32; 3],
    /// Which surface.
    pub surface: usize,
}

/// The nearest surface along the ray from `origin` in the unit direction `dir`.
fn intersect(surfaces: &[(Surface, MaterialParams)], origin: Vec3, dir: Vec3) -> Option<Hit> {
    let mut best: Option<(f32, Vec3, usize)> = None;
    for (i, (s, _)) in surfaces.iter().enumerate() {
        let hit = match s {
            Surface::Plane { point, normal, .. } => {
                let n = Vec3::from_array(*normal).normalize();
                let denom = n.dot(dir);
                if denom.abs() < 1e-6 {
                    None
                } else {
                    let t = (Vec3::from_array(*point) - origin).dot(n) / denom;
                    // Face the viewer: a plane is lit from the side it is seen from.
                    (t > 1e-4).then(|| (t, if denom < 0.0 { n } else { -n }))
                }
            }
            Surface::Sphere { center, radius, .. } => {
                let c = Vec3::from_array(*center);
                let oc = origin - c;
                let b = oc.dot(dir);
                let disc = b * b - (oc.length_squared() - radius * radius);
                if disc < 0.0 {
                    None
                } else {
                    let t = -b - disc.sqrt();
                    (t > 1e-4).then(|| (t, (origin + dir * t - c) / *radius))
                }
            }
        };
        if let Some((t, n)) = hit
            && best.is_none_or(|(bt, _, _)| t < bt)
        {
            best = Some((t, n, i));
        }
    }
    best.map(|(t, n, surface)| Hit {
        x: (origin + dir * t).to_array(),
        n: n.normalize().to_array(),
        wr: (-dir).to_array(),
        surface,
    })
}

/// The surface point seen through each pixel of a `width × height` image (row-major).
pub fn trace(scene: &Scene, width: u32, height: u32) -> Vec<Option<Hit>> {
    let c = &scene.camera;
    let eye = Vec3::from_array(c.position);
    let forward = (Vec3::from_array(c.target) - eye).normalize();
    let up_hint = if forward.y.abs() > 0.999 {
        Vec3::Z
    } else {
        Vec3::Y
    };
    let right = forward.cross(up_hint).normalize();
    let up = right.cross(forward);
    let half_h = (c.fov_y_degrees.to_radians() * 0.5).tan();
    let half_w = half_h * width as f32 / height as f32;
    let mut hits = Vec::with_capacity((width * height) as usize);
    for j in 0..height {
        for i in 0..width {
            let u = ((i as f32 + 0.5) / width as f32 * 2.0 - 1.0) * half_w;
            let v = (1.0 - (j as f32 + 0.5) / height as f32 * 2.0) * half_h;
            let dir = (forward + right * u + up * v).normalize();
            hits.push(intersect(&scene.surfaces, eye, dir));
        }
    }
    hits
}

/// The materials by index: 0 is the scene's, `i + 1` surface `i`'s.
fn materials(scene: &Scene) -> Vec<MaterialParams> {
    std::iter::once(scene.material)
        .chain(scene.surfaces.iter().map(|(_, m)| *m))
        .collect()
}

/// The material index of a hit surface.
pub fn material_of(hit: &Hit) -> usize {
    hit.surface + 1
}

/// Shades points in one backend: the linear colour of each, as f64.
pub struct Shading {
    backend: Backend,
    f32_sets: Option<(LightSet<f32, MAX_LIGHTS>, Vec<Material<f32>>)>,
    fx_sets: Option<(LightSet<Fx, MAX_LIGHTS>, Vec<Material<Fx>>)>,
    scene: Scene,
}

fn build<S: Scalar>(scene: &Scene) -> (LightSet<S, MAX_LIGHTS>, Vec<Material<S>>) {
    // The scene was checked in both backends, so nothing here is refused.
    let mut set = LightSet::new();
    set.set_ambient(scene.ambient_light).expect("checked");
    if let Some(h) = scene.hemisphere {
        h.apply(&mut set).expect("checked");
    }
    for l in &scene.lights {
        set.push(l.build::<S>().expect("checked")).expect("checked");
    }
    let materials = materials(scene)
        .iter()
        .map(|m| m.build::<S>().expect("checked"))
        .collect();
    (set, materials)
}

fn shade_with<S: Scalar>(
    sets: &(LightSet<S, MAX_LIGHTS>, Vec<Material<S>>),
    material: usize,
    x: [f32; 3],
    n: [f32; 3],
    wr: [f32; 3],
) -> [f64; 3] {
    let (set, materials) = sets;
    let c = set.shade(&materials[material], &SurfacePoint::from_f32(x, n, wr));
    [c.r.to_f64(), c.g.to_f64(), c.b.to_f64()]
}

impl Shading {
    /// Prepares a checked scene for one backend.
    pub fn new(scene: &Scene, backend: Backend) -> Self {
        Shading {
            backend,
            f32_sets: (backend == Backend::F32).then(|| build::<f32>(scene)),
            fx_sets: (backend == Backend::Fixed).then(|| build::<Fx>(scene)),
            scene: scene.clone(),
        }
    }

    /// The linear colour at `x` with normal `n` seen from `wr`, with material `material`
    /// (0: the scene's; see [`material_of`]).
    pub fn shade(&self, material: usize, x: [f32; 3], n: [f32; 3], wr: [f32; 3]) -> [f64; 3] {
        match self.backend {
            Backend::F64 => {
                let m = materials(&self.scene)[material];
                reference::shade(
                    &self.scene.lights,
                    reference::AmbientLight::of(self.scene.ambient_light, self.scene.hemisphere),
                    &m,
                    reference::wide(x),
                    reference::wide(n),
                    reference::wide(wr),
                )
            }
            Backend::F32 => shade_with(self.f32_sets.as_ref().expect("built"), material, x, n, wr),
            Backend::Fixed => shade_with(self.fx_sets.as_ref().expect("built"), material, x, n, wr),
        }
    }
}

/// A linear colour as sRGB 8-bit: lightcore's encoder for its backends, the f64 curve for f64.
pub fn to_srgb8(backend: Backend, c: [f64; 3]) -> [u8; 3] {
    match backend {
        Backend::F64 => c.map(|v| reference::encode(Encoding::Srgb, v)),
        // The value came from the backend exactly (f32 and Q12.20 are both exact in f64).
        Backend::F32 => {
            lightcore::Rgb::new(c[0] as f32, c[1] as f32, c[2] as f32).to_rgb8(Encoding::Srgb)
        }
        Backend::Fixed => lightcore::Rgb::new(
            Fx::from_bits((c[0] * 1_048_576.0) as i32),
            Fx::from_bits((c[1] * 1_048_576.0) as i32),
            Fx::from_bits((c[2] * 1_048_576.0) as i32),
        )
        .to_rgb8(Encoding::Srgb),
    }
}
