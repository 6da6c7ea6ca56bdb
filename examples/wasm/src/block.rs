//! The parameter block: lights and material as `f32`s, turned into lightcore values (or
//! refused with the reason), with no allocation, no `core::fmt` and no reachable panic. A
//! file of its own, depending on lightcore only, so that the fuzz target `param_block`
//! (host-tests/fuzz) compiles and runs the very code the module runs.

use lightcore::{
    Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, Error, LightSet, Material,
    PointLight, Scalar, SpotLight,
};
#[cfg(feature = "area-lights")]
use lightcore::{DiskLight, QuadLight, SphereLight};

/// The kind of light a scene holds: any light, or (a module without area lights) the
/// punctual ones only, so that no area-light code is in the module.
#[cfg(feature = "area-lights")]
pub type Light<S> = lightcore::Light<S>;
/// The kind of light a scene holds: any light, or (a module without area lights) the
/// punctual ones only, so that no area-light code is in the module.
#[cfg(not(feature = "area-lights"))]
pub type Light<S> = lightcore::PunctualLight<S>;

/// The light types this module knows: 0 to 7, or 0 to 4 without area lights.
pub const LIGHT_TYPES: u16 = if cfg!(feature = "area-lights") { 7 } else { 4 };

/// A scene in backend `S`: its lights and material.
pub type Scene<S> = (LightSet<S, MAX_LIGHTS, Light<S>>, Material<S>);

/// Most lights in a scene.
pub const MAX_LIGHTS: usize = 8;
/// Where the ambient light's kind and hemisphere are: after the lights.
pub const AMBIENT: usize = 18 + 16 * MAX_LIGHTS;
/// `f32`s in the parameter block.
pub const PARAMS: usize = AMBIENT + 10;

fn v3(p: &[f32; PARAMS], at: usize) -> [f32; 3] {
    let g = |i: usize| p.get(at + i).copied().unwrap_or(0.0);
    [g(0), g(1), g(2)]
}

/// Why a configuration was refused: which light (or the material), and lightcore's error.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Refusal {
    /// Light `i` was refused by lightcore.
    Light(usize, Error),
    /// The ambient light or the material was refused.
    Scene(Error),
    /// The number of lights is not 0 to [`MAX_LIGHTS`].
    Count,
    /// Light `i` has a type other than 0 to 7.
    UnknownType(usize),
    /// The specular BRDF is not 0, 1 or 2.
    UnknownSpecular,
    /// The ambient light's kind is not 0 (constant) or 1 (hemisphere).
    UnknownAmbient,
}

/// A field that holds a whole number from 0 to `max`: anything else (a fraction, NaN, an
/// infinity, out of range) is `None`, so that no bad block is read as a near-by good one.
fn whole(v: f32, max: u16) -> Option<u16> {
    (v >= 0.0 && v <= f32::from(max) && v == (v as u16) as f32).then_some(v as u16)
}

fn light<S: Scalar>(p: &[f32; PARAMS], i: usize) -> Result<Light<S>, Refusal> {
    let at = 18 + 16 * i;
    let kind = p.get(at).copied().unwrap_or(-1.0);
    let (pos, dir, l) = (v3(p, at + 1), v3(p, at + 4), v3(p, at + 7));
    let c = |k: usize| p.get(at + k).copied().unwrap_or(0.0);
    let (c_in, c_out, g) = (c(10), c(11), c(13));
    // The range of a point or spot light: 0 for none (anything else goes to lightcore).
    let range = Some(c(14)).filter(|&r| r != 0.0);
    // Not a whole number below 256: 255, which lightcore refuses naming `beta`.
    let beta = whole(c(12), 255).map_or(255, |b| b as u8);
    let e = |err| Refusal::Light(i, err);
    let built: Result<Light<S>, Error> = match whole(kind, LIGHT_TYPES).unwrap_or(u16::MAX) {
        0 => DirectionalLight::new(dir, l).map(Light::from),
        1 => Decay::new(beta, g)
            .and_then(|d| PointLight::new(pos, l, d))
            .and_then(|light| match range {
                Some(r) => light.with_range(r),
                None => Ok(light),
            })
            .map(Light::from),
        2 => Cone::new(c_in, c_out)
            .and_then(|cone| SpotLight::new(pos, dir, l, cone, Decay::new(beta, g)?))
            .and_then(|light| match range {
                Some(r) => light.with_range(r),
                None => Ok(light),
            })
            .map(Light::from),
        3 => Cone::new(c_in, c_out)
            .and_then(|cone| DirectionalSpotLight::new(pos, dir, l, cone))
            .map(Light::from),
        4 => CosineLight::new(pos, dir, l).map(Light::from),
        // Area lights: the radius in slot 10, a quad's second edge in 10..13.
        #[cfg(feature = "area-lights")]
        5 => SphereLight::new(pos, c_in, l, g).map(Light::from),
        #[cfg(feature = "area-lights")]
        6 => DiskLight::new(pos, dir, c_in, l, g).map(Light::from),
        #[cfg(feature = "area-lights")]
        7 => QuadLight::new(pos, dir, v3(p, at + 10), l, g).map(Light::from),
        _ => return Err(Refusal::UnknownType(i)),
    };
    built.map_err(e)
}

/// The scene of parameter block `p` in backend `S`, or why it is refused.
pub fn scene<S: Scalar>(p: &[f32; PARAMS]) -> Result<Scene<S>, Refusal> {
    let count =
        whole(p.get(17).copied().unwrap_or(-1.0), MAX_LIGHTS as u16).ok_or(Refusal::Count)?;
    let mut set = LightSet::new();
    set.set_ambient(v3(p, 0)).map_err(Refusal::Scene)?;
    match whole(p.get(AMBIENT).copied().unwrap_or(-1.0), 1) {
        Some(0) => {}
        Some(_) => {
            let (sky, ground, up) = (v3(p, AMBIENT + 1), v3(p, AMBIENT + 4), v3(p, AMBIENT + 7));
            set.set_hemisphere_ambient(sky, ground, up)
                .map_err(Refusal::Scene)?;
        }
        None => return Err(Refusal::UnknownAmbient),
    }
    for i in 0..count as usize {
        set.push(light::<S>(p, i)?).map_err(Refusal::Scene)?;
    }
    // Not a whole number: 0, which lightcore refuses naming the exponent.
    let gamma = whole(p.get(10).copied().unwrap_or(0.0), u16::MAX).unwrap_or(0);
    let base = Material::lambert(v3(p, 3)).map_err(Refusal::Scene)?;
    let m = match whole(p.get(6).copied().unwrap_or(-1.0), 2) {
        Some(0) => Ok(base),
        Some(1) => base.with_phong(v3(p, 7), gamma),
        Some(2) => base.with_blinn(v3(p, 7), gamma),
        _ => return Err(Refusal::UnknownSpecular),
    }
    .and_then(|m| m.with_emission(v3(p, 11)))
    .and_then(|m| m.with_ambient(v3(p, 14)))
    .map_err(Refusal::Scene)?;
    Ok((set, m))
}

/// A fixed-size text buffer for the error message, filled without `core::fmt` (which would
/// more than double the module).
struct Message<'a> {
    buf: &'a mut [u8; 128],
    len: usize,
}

impl Message<'_> {
    fn put(&mut self, s: &str) -> &mut Self {
        for &b in s.as_bytes() {
            if let Some(slot) = self.buf.get_mut(self.len) {
                *slot = b;
                self.len += 1;
            }
        }
        self
    }

    fn light(&mut self, i: usize) -> &mut Self {
        let digit = [b'0' + (i % 10) as u8];
        self.put("light ")
            .put(core::str::from_utf8(&digit).unwrap_or("?"))
            .put(": ")
    }

    fn error(&mut self, e: Error) -> &mut Self {
        self.put(e.parameter.name())
            .put(": ")
            .put(e.reason.describe())
    }
}

/// Writes the message for `refusal` in the backend named `backend` into `buf` (cut at its
/// end), as `backend: light i: parameter: reason`. Returns the error code `lc_shade` gives
/// and the message's length.
pub fn describe(refusal: &Refusal, backend: &str, buf: &mut [u8; 128]) -> (i32, usize) {
    let mut m = Message { buf, len: 0 };
    m.put(backend).put(": ");
    let code = match *refusal {
        Refusal::Light(i, e) => {
            m.light(i).error(e);
            1 + i as i32
        }
        Refusal::Scene(e) => {
            m.error(e);
            100
        }
        Refusal::Count => {
            m.put("the number of lights must be a whole number from 0 to 8");
            101
        }
        Refusal::UnknownType(i) => {
            m.light(i).put(if cfg!(feature = "area-lights") {
                "type must be 0 to 7"
            } else {
                "type must be 0 to 4 (this module has no area lights)"
            });
            1 + i as i32
        }
        Refusal::UnknownSpecular => {
            m.put("specular BRDF must be 0 (none), 1 (Phong) or 2 (Blinn)");
            102
        }
        Refusal::UnknownAmbient => {
            m.put("ambient light must be 0 (constant La) or 1 (hemisphere)");
            103
        }
    };
    (code, m.len)
}
