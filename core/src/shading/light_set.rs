//! [`LightSet`], the scene's lights.

use crate::brdf::{Material, SurfacePoint};
use crate::error::{Error, Parameter, Reason, err};
use crate::light::{Ambient, HemisphereAmbient};
use crate::number::input::color;
use crate::number::input::{ColorInput, VectorInput};
use crate::number::{Rgb, Scalar};
use crate::shading::Light;
use crate::shading::SceneLight;
use crate::shading::kernel::{Unmade, material_colors, shade_point};

/// The lights of a scene, at most `N` of them of the kind `L`, and the ambient light colour
/// `La`.
///
/// Fixed capacity on [`heapless::Vec`]: no allocation. Shading sums over the lights in the
/// order they were pushed. `L` is [`Light`] (any model) unless given: a set of
/// [`PunctualLight`](crate::PunctualLight)s, or of one model, links only those models' code
/// ([`SceneLight`]).
///
/// ```
/// use lightcore::{DirectionalLight, LightSet, Material, SurfacePoint, Vec3};
/// let mut lights = LightSet::<f32, 4>::new();
/// lights.push(DirectionalLight::new([0.0, 1.0, 0.0], [1.0; 3]).unwrap()).unwrap();
/// let chalk = Material::lambert([0.5; 3]).unwrap();
/// let up = Vec3::new(0.0, 1.0, 0.0);
/// let c = lights.shade(&chalk, &SurfacePoint::new(Vec3::ZERO, up, up));
/// assert_eq!(c.r, 0.5);
/// ```
#[derive(Clone, Debug)]
#[cfg_attr(feature = "defmt", derive(defmt::Format))]
pub struct LightSet<S: Scalar, const N: usize, L = Light<S>> {
    lights: heapless::Vec<L, N>,
    ambient: Ambient<S>,
}

impl<S: Scalar, const N: usize, L: SceneLight<S>> Default for LightSet<S, N, L> {
    /// [`LightSet::new`].
    fn default() -> Self {
        Self::new()
    }
}

impl<S: Scalar, const N: usize, L: SceneLight<S>> LightSet<S, N, L> {
    /// An empty light set with black ambient light. A `const fn`, so an empty set can be a
    /// `static` (filled at start-up with `push`).
    ///
    /// ```
    /// assert!(lightcore::LightSet::<f32, 8>::new().is_empty());
    /// static EMPTY: lightcore::LightSet<lightcore::Fx, 4> = lightcore::LightSet::new();
    /// assert_eq!(EMPTY.len(), 0);
    /// ```
    #[must_use]
    pub const fn new() -> Self {
        LightSet {
            lights: heapless::Vec::new(),
            ambient: Ambient::Constant(Rgb::BLACK),
        }
    }

    /// A light set holding `lights` (at most `N`: more is a compile error) under the ambient
    /// light `ambient`. A `const fn`: with lights made by the `new_const` constructors the
    /// whole scene is a `const` or `static`, built at compile time.
    ///
    /// ```
    /// use lightcore::{unwrap_const, Ambient, Decay, DirectionalLight, Fx, LightSet, PointLight, PunctualLight};
    /// const SCENE: LightSet<Fx, 4, PunctualLight<Fx>> = LightSet::from_lights(
    ///     [
    ///         PunctualLight::Directional(unwrap_const!(DirectionalLight::new_const([0.0, 1.0, 0.0], [0.5; 3]))),
    ///         PunctualLight::Point(unwrap_const!(PointLight::new_const([0.0, 2.0, 0.0], [4.0; 3], Decay::CONSTANT))),
    ///     ],
    ///     unwrap_const!(Ambient::constant_const([0.05; 3])),
    /// );
    /// assert_eq!(SCENE.len(), 2);
    /// let mut frame = SCENE; // a copy to animate
    /// frame.lights_mut()[0] = PunctualLight::Directional(DirectionalLight::new([1.0, 1.0, 0.0], [0.5; 3]).unwrap());
    /// ```
    #[must_use]
    pub const fn from_lights<const M: usize>(lights: [L; M], ambient: Ambient<S>) -> Self {
        LightSet {
            lights: heapless::Vec::from_array(lights),
            ambient,
        }
    }

    /// Sets the ambient light colour `La` (multiplied by each material's `ma`).
    ///
    /// Refused: a component not finite, negative or above [`Scalar::MAX_VALUE`].
    ///
    /// ```
    /// use lightcore::{Ambient, LightSet, Rgb};
    /// let mut set = LightSet::<f32, 1>::new();
    /// set.set_ambient([0.1; 3]).unwrap();
    /// assert_eq!(set.ambient(), Ambient::Constant(Rgb::new(0.1, 0.1, 0.1)));
    /// ```
    pub fn set_ambient(&mut self, la: impl ColorInput<S>) -> Result<(), Error> {
        self.ambient = Ambient::Constant(color(la, Parameter::AmbientLight)?);
        Ok(())
    }

    /// Sets a [`HemisphereAmbient`] light instead of the constant `La`: `sky` above, `ground`
    /// below, blended by `0.5 · (n . up) + 0.5` (and multiplied by each material's `ma`).
    ///
    /// Refused as [`HemisphereAmbient::new`]; the previous ambient light is then kept.
    ///
    /// ```
    /// use lightcore::{LightSet, Material, Rgb, SurfacePoint};
    /// let mut set = LightSet::<f32, 1>::new();
    /// set.set_hemisphere_ambient([0.5, 0.7, 1.0], [0.1, 0.1, 0.0], [0.0, 1.0, 0.0]).unwrap();
    /// let m = Material::lambert([0.0; 3]).unwrap().with_ambient([1.0; 3]).unwrap();
    /// let up = SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]);
    /// assert_eq!(set.shade(&m, &up), Rgb::new(0.5, 0.7, 1.0));
    /// ```
    pub fn set_hemisphere_ambient(
        &mut self,
        sky: impl ColorInput<S>,
        ground: impl ColorInput<S>,
        up: impl VectorInput<S>,
    ) -> Result<(), Error> {
        self.ambient = Ambient::Hemisphere(HemisphereAmbient::new(sky, ground, up)?);
        Ok(())
    }

    /// The ambient light: `Ambient::Constant(La)` (black unless set) or a hemisphere.
    ///
    /// ```
    /// use lightcore::{Ambient, LightSet, Rgb};
    /// assert_eq!(LightSet::<f32, 1>::new().ambient(), Ambient::Constant(Rgb::BLACK));
    /// ```
    pub fn ambient(&self) -> Ambient<S> {
        self.ambient
    }

    /// Adds a light. Refused with [`Reason::Full`] when the set holds `N` lights already;
    /// the set is then unchanged.
    ///
    /// ```
    /// use lightcore::{DirectionalLight, LightSet, Reason};
    /// let sun = DirectionalLight::<f32>::new([0.0, 1.0, 0.0], [1.0; 3]).unwrap();
    /// let mut set = LightSet::<f32, 1>::new();
    /// set.push(sun).unwrap();
    /// assert_eq!(set.push(sun).unwrap_err().reason, Reason::Full);
    /// assert_eq!(set.len(), 1);
    /// ```
    pub fn push(&mut self, light: impl Into<L>) -> Result<(), Error> {
        self.lights
            .push(light.into())
            .map_err(|_| err(Parameter::LightSet, Reason::Full))
    }

    /// Removes every light; the ambient colour stays.
    ///
    /// ```
    /// let mut set = lightcore::LightSet::<f32, 2>::new();
    /// set.clear();
    /// assert!(set.is_empty());
    /// ```
    pub fn clear(&mut self) {
        self.lights.clear();
    }

    /// The lights, in the order pushed.
    ///
    /// ```
    /// assert!(lightcore::LightSet::<f32, 2>::new().lights().is_empty());
    /// ```
    pub fn lights(&self) -> &[L] {
        &self.lights
    }

    /// Mutable access to the lights, to move or recolour them between frames.
    ///
    /// ```
    /// let mut set = lightcore::LightSet::<f32, 2>::new();
    /// assert!(set.lights_mut().is_empty());
    /// ```
    pub fn lights_mut(&mut self) -> &mut [L] {
        &mut self.lights
    }

    /// How many lights the set holds.
    ///
    /// ```
    /// assert_eq!(lightcore::LightSet::<f32, 2>::new().len(), 0);
    /// ```
    pub fn len(&self) -> usize {
        self.lights.len()
    }

    /// Whether the set holds no light.
    ///
    /// ```
    /// assert!(lightcore::LightSet::<f32, 2>::new().is_empty());
    /// ```
    pub fn is_empty(&self) -> bool {
        self.lights.is_empty()
    }

    /// The rendering equation at one point:
    /// `L(x, wr) = Le + La * ma + Σ_l L(l, lx) * fr(x, lx, wr)`.
    ///
    /// Accepts any input and returns a finite, non-negative colour; see
    /// [`shade_with`](crate::shade_with).
    ///
    /// ```
    /// use lightcore::{Decay, LightSet, Material, PointLight, SurfacePoint, Vec3};
    /// let mut lights = LightSet::<f32, 2>::new();
    /// lights.set_ambient([0.1; 3]).unwrap();
    /// lights.push(PointLight::new([0.0, 2.0, 0.0], [4.0; 3], Decay::inverse_squared(1.0).unwrap()).unwrap()).unwrap();
    /// let m = Material::lambert([0.5; 3]).unwrap().with_ambient([1.0; 3]).unwrap();
    /// let up = Vec3::new(0.0, 1.0, 0.0);
    /// let c = lights.shade(&m, &SurfacePoint::new(Vec3::ZERO, up, up));
    /// assert!((c.r - 0.6).abs() < 1e-6); // 0.1 · 1 + 4 · (1/2)^2 · 0.5
    /// ```
    pub fn shade(&self, material: &Material<S>, point: &SurfacePoint<S>) -> Rgb<S> {
        let (md, ms) = material_colors(material);
        let constant = self
            .ambient
            .times_plus(material.ambient(), material.emission());
        let specular = material.specular_ref();
        // The colour read once (in an enum of lights its place differs per model), the
        // products made where they are used.
        let products = self.lights.iter().map(|l| {
            let l_color = l.light_color();
            (l, Unmade { l: l_color, md, ms })
        });
        shade_point(products, &constant, specular, point)
    }
}
