//! [`Shader`]: a material under a light set, prepared for shading many points.

use crate::brdf::Material;
use crate::brdf::SurfacePoint;
use crate::light::AmbientTerm;
use crate::number::{ColorProduct, Rgb, Scalar, Vec3};
use crate::shading::kernel::{Batch, SurfacePoints, material_colors, shade_point};
use crate::shading::{Light, LightSet, SceneLight};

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
    constant: AmbientTerm<S>,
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
        let count = self.lights.len().min(self.products.len());
        // A constant term is where the first light's sums start (no pass of its own to
        // fill the outputs with it), but with no light.
        let mut first = None;
        match self.constant {
            AmbientTerm::Constant(c) if count > 0 => first = Some(c),
            AmbientTerm::Constant(c) => {
                for (o, v) in [(&mut *out_r, c.r), (&mut *out_g, c.g), (&mut *out_b, c.b)] {
                    o.iter_mut().take(n).for_each(|x| *x = v);
                }
            }
            hemisphere @ AmbientTerm::Hemisphere { .. } => {
                let outs = out_r.iter_mut().zip(out_g.iter_mut()).zip(out_b.iter_mut());
                for (i, ((r, g), b)) in outs.take(n).enumerate() {
                    let c = hemisphere.at(Vec3::new(at(nx, i), at(ny, i), at(nz, i)));
                    (*r, *g, *b) = (c.r, c.g, c.b);
                }
            }
        }
        let specular = self.material.specular();
        let spec = &specular;
        let lights = self.lights.iter().zip(self.products.iter());
        for (i, (light, &(lmd, lms))) in lights.enumerate() {
            let out = [&mut *out_r, &mut *out_g, &mut *out_b];
            let specular = spec;
            light.accumulate(Batch {
                points,
                n,
                out,
                lmd,
                lms,
                specular,
                first: if i == 0 { first } else { None },
                // The last light sanitises its sums as it stores them.
                last: i + 1 == count,
            });
        }
        if count == 0 {
            for o in [out_r, out_g, out_b] {
                o.iter_mut().take(n).for_each(|v| *v = v.sanitize());
            }
        }
        n
    }
}
