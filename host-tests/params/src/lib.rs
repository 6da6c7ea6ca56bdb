//! The parameters of lights and materials as a user writes them (`f32`), and their
//! conversion into lightcore's types. These are the types at the boundary: host-tests' f64
//! reference reads them, and the firmware builds its golden cases from them. `no_std`, so
//! the firmware can use them as they are.
#![no_std]

use lightcore::{
    Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, Error, Light, LightSet,
    Material, PointLight, Scalar, SpotLight,
};
#[cfg(feature = "area-lights")]
use lightcore::{DiskLight, QuadLight, SphereLight};

/// One light's parameters: the one description of each light model outside lightcore.
/// With the feature `serde`, its fields have the names of a scene file's light
/// (docs/scene-format.md: `p`, `l`, `d`, `r`, with `beta` 0 and `g` 1 where a file leaves
/// them out), externally tagged by the model's name (`{"directional_spot": {...}}`), which
/// keeps the JSON path of an error inside a light; host-tests' `scene_json` moves the tag
/// into the object's `type`, as files write it, and back. Its `Debug` form is Rust source
/// that builds it (the firmware's build script writes the golden cases with it).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(rename_all = "snake_case", deny_unknown_fields)
)]
pub enum LightParams {
    /// Directional light toward `toward`.
    Directional {
        /// `d`, toward the light (any length).
        #[cfg_attr(feature = "serde", serde(rename = "d"))]
        toward: [f32; 3],
        /// `l`.
        #[cfg_attr(feature = "serde", serde(rename = "l"))]
        color: [f32; 3],
    },
    /// Point light.
    Point {
        /// `p`.
        #[cfg_attr(feature = "serde", serde(rename = "p"))]
        position: [f32; 3],
        /// `l`.
        #[cfg_attr(feature = "serde", serde(rename = "l"))]
        color: [f32; 3],
        /// `beta`.
        #[cfg_attr(feature = "serde", serde(default))]
        beta: u8,
        /// `g` (1 if a file leaves it out).
        #[cfg_attr(feature = "serde", serde(default = "one"))]
        g: f32,
        /// `r`, the range of the window `(clamp(1 − (d/r)^4))^2`, or `None` for no window.
        #[cfg_attr(
            feature = "serde",
            serde(rename = "r", default, skip_serializing_if = "Option::is_none")
        )]
        range: Option<f32>,
    },
    /// Spot light on a point light.
    Spot {
        /// `p`.
        #[cfg_attr(feature = "serde", serde(rename = "p"))]
        position: [f32; 3],
        /// The direction it shines in (the axis `d` is minus this, normalised).
        aim: [f32; 3],
        /// `l`.
        #[cfg_attr(feature = "serde", serde(rename = "l"))]
        color: [f32; 3],
        /// `c_in`.
        c_in: f32,
        /// `c_out`.
        c_out: f32,
        /// `beta`.
        #[cfg_attr(feature = "serde", serde(default))]
        beta: u8,
        /// `g` (1 if a file leaves it out).
        #[cfg_attr(feature = "serde", serde(default = "one"))]
        g: f32,
        /// `r`, the range of the window, or `None`.
        #[cfg_attr(
            feature = "serde",
            serde(rename = "r", default, skip_serializing_if = "Option::is_none")
        )]
        range: Option<f32>,
    },
    /// Spot light on a directional light.
    DirectionalSpot {
        /// `p`.
        #[cfg_attr(feature = "serde", serde(rename = "p"))]
        position: [f32; 3],
        /// The direction it shines in.
        aim: [f32; 3],
        /// `l`.
        #[cfg_attr(feature = "serde", serde(rename = "l"))]
        color: [f32; 3],
        /// `c_in`.
        c_in: f32,
        /// `c_out`.
        c_out: f32,
    },
    /// Cosine light.
    Cosine {
        /// `p`.
        #[cfg_attr(feature = "serde", serde(rename = "p"))]
        position: [f32; 3],
        /// The direction it shines in.
        aim: [f32; 3],
        /// `l`.
        #[cfg_attr(feature = "serde", serde(rename = "l"))]
        color: [f32; 3],
    },
    #[cfg(feature = "area-lights")]
    /// Sphere light (an area light).
    Sphere {
        /// `c`, the centre.
        #[cfg_attr(feature = "serde", serde(rename = "p"))]
        center: [f32; 3],
        /// `R`.
        radius: f32,
        /// `l`.
        #[cfg_attr(feature = "serde", serde(rename = "l"))]
        color: [f32; 3],
        /// `g` (1 if a file leaves it out).
        #[cfg_attr(feature = "serde", serde(default = "one"))]
        g: f32,
    },
    #[cfg(feature = "area-lights")]
    /// Disk light (an area light).
    Disk {
        /// `c`, the centre.
        #[cfg_attr(feature = "serde", serde(rename = "p"))]
        center: [f32; 3],
        /// The direction it faces (any length).
        facing: [f32; 3],
        /// `R`.
        radius: f32,
        /// `l`.
        #[cfg_attr(feature = "serde", serde(rename = "l"))]
        color: [f32; 3],
        /// `g` (1 if a file leaves it out).
        #[cfg_attr(feature = "serde", serde(default = "one"))]
        g: f32,
    },
    #[cfg(feature = "area-lights")]
    /// Quad light (an area light): centre and perpendicular edges `u`, `v`, facing `u × v`.
    Quad {
        /// `c`, the centre.
        #[cfg_attr(feature = "serde", serde(rename = "p"))]
        center: [f32; 3],
        /// The first edge.
        u: [f32; 3],
        /// The second edge.
        v: [f32; 3],
        /// `l`.
        #[cfg_attr(feature = "serde", serde(rename = "l"))]
        color: [f32; 3],
        /// `g` (1 if a file leaves it out).
        #[cfg_attr(feature = "serde", serde(default = "one"))]
        g: f32,
    },
}

/// `g`'s default in a file.
#[cfg(feature = "serde")]
fn one() -> f32 {
    1.0
}

impl LightParams {
    /// The light model's name, as the error report prints it.
    pub fn model_name(&self) -> &'static str {
        match self {
            LightParams::Directional { .. } => "directional",
            LightParams::Point { .. } => "point",
            LightParams::Spot { .. } => "spot",
            LightParams::DirectionalSpot { .. } => "directional spot",
            LightParams::Cosine { .. } => "cosine",
            #[cfg(feature = "area-lights")]
            LightParams::Sphere { .. } => "sphere",
            #[cfg(feature = "area-lights")]
            LightParams::Disk { .. } => "disk",
            #[cfg(feature = "area-lights")]
            LightParams::Quad { .. } => "quad",
        }
    }

    /// The same light with range `range` if it is a point or spot light (other models have
    /// no range: they come back as they are).
    pub fn with_range(self, range: Option<f32>) -> Self {
        let mut light = self;
        if let LightParams::Point { range: r, .. } | LightParams::Spot { range: r, .. } = &mut light
        {
            *r = range;
        }
        light
    }

    /// Whether it is an area light (sphere, disk, quad).
    pub fn is_area(&self) -> bool {
        #[cfg(feature = "area-lights")]
        return matches!(
            self,
            LightParams::Sphere { .. } | LightParams::Disk { .. } | LightParams::Quad { .. }
        );
        #[cfg(not(feature = "area-lights"))]
        false
    }

    /// The light's position `p` (an area light's centre), if it has one.
    pub fn position(&self) -> Option<[f32; 3]> {
        match *self {
            LightParams::Directional { .. } => None,
            LightParams::Point { position, .. }
            | LightParams::Spot { position, .. }
            | LightParams::DirectionalSpot { position, .. }
            | LightParams::Cosine { position, .. } => Some(position),
            #[cfg(feature = "area-lights")]
            LightParams::Sphere { center, .. }
            | LightParams::Disk { center, .. }
            | LightParams::Quad { center, .. } => Some(center),
        }
    }

    /// The lightcore light, in backend `S`.
    pub fn build<S: Scalar>(&self) -> Result<Light<S>, Error> {
        Ok(match *self {
            LightParams::Directional { toward, color } => {
                DirectionalLight::new(toward, color)?.into()
            }
            LightParams::Point {
                position,
                color,
                beta,
                g,
                range,
            } => {
                let light = PointLight::new(position, color, Decay::new(beta, g)?)?;
                match range {
                    Some(r) => light.with_range(r)?,
                    None => light,
                }
                .into()
            }
            LightParams::Spot {
                position,
                aim,
                color,
                c_in,
                c_out,
                beta,
                g,
                range,
            } => {
                let cone = Cone::new(c_in, c_out)?;
                let light = SpotLight::new(position, aim, color, cone, Decay::new(beta, g)?)?;
                match range {
                    Some(r) => light.with_range(r)?,
                    None => light,
                }
                .into()
            }
            LightParams::DirectionalSpot {
                position,
                aim,
                color,
                c_in,
                c_out,
            } => DirectionalSpotLight::new(position, aim, color, Cone::new(c_in, c_out)?)?.into(),
            LightParams::Cosine {
                position,
                aim,
                color,
            } => CosineLight::new(position, aim, color)?.into(),
            #[cfg(feature = "area-lights")]
            LightParams::Sphere {
                center,
                radius,
                color,
                g,
            } => SphereLight::new(center, radius, color, g)?.into(),
            #[cfg(feature = "area-lights")]
            LightParams::Disk {
                center,
                facing,
                radius,
                color,
                g,
            } => DiskLight::new(center, facing, radius, color, g)?.into(),
            #[cfg(feature = "area-lights")]
            LightParams::Quad {
                center,
                u,
                v,
                color,
                g,
            } => QuadLight::new(center, u, v, color, g)?.into(),
        })
    }
}

/// The specular part of a material.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SpecularParams {
    /// None.
    None,
    /// Phong with `ms` and `gamma`.
    Phong {
        /// `ms`.
        ms: [f32; 3],
        /// `gamma`.
        gamma: u16,
    },
    /// Blinn with `ms` and `gamma`.
    Blinn {
        /// `ms`.
        ms: [f32; 3],
        /// `gamma`.
        gamma: u16,
    },
}

/// A material's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MaterialParams {
    /// `md`, if there is a Lambert part.
    pub diffuse: Option<[f32; 3]>,
    /// The specular part.
    pub specular: SpecularParams,
    /// `Le`.
    pub emission: [f32; 3],
    /// `ma`.
    pub ambient: [f32; 3],
}

impl MaterialParams {
    /// The lightcore material, in backend `S`.
    pub fn build<S: Scalar>(&self) -> Result<Material<S>, Error> {
        let base = match self.diffuse {
            Some(md) => Material::lambert(md)?,
            None => Material::new(None, lightcore::Specular::None),
        };
        let m = match self.specular {
            SpecularParams::None => base,
            SpecularParams::Phong { ms, gamma } => base.with_phong(ms, gamma)?,
            SpecularParams::Blinn { ms, gamma } => base.with_blinn(ms, gamma)?,
        };
        m.with_emission(self.emission)?.with_ambient(self.ambient)
    }
}

/// A hemisphere ambient light's parameters: `sky` above, `ground` below, `up` toward the sky.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HemisphereParams {
    /// The sky colour.
    pub sky: [f32; 3],
    /// The ground colour.
    pub ground: [f32; 3],
    /// Toward the sky (any length).
    pub up: [f32; 3],
}

impl HemisphereParams {
    /// Sets it as the ambient light of `set`.
    pub fn apply<S: Scalar, const N: usize>(&self, set: &mut LightSet<S, N>) -> Result<(), Error> {
        set.set_hemisphere_ambient(self.sky, self.ground, self.up)
    }
}
