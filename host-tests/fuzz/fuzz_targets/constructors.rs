//! Every constructor, in both backends, from arbitrary numbers: none panics; each either
//! refuses with an error naming a parameter and a reason, or gives a value whose light
//! models, BRDFs and encoders return finite, non-negative results at arbitrary points.
#![no_main]

use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use lightcore::{
    Blinn, Brdf, Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, DiskLight,
    Encoding, Error, Fx, HemisphereAmbient, Lambert, Light, LightModel, LightSet, Material, Phong,
    PointLight, QuadLight, RangeWindow, Rgb, Scalar, Shader, SphereLight, SpotLight, SurfacePoint,
    Vec3,
};
use lightcore_fuzz::{check_colour, check_finite, check_illumination, number, triple};

fn refused(e: Error) {
    assert!(!e.parameter.name().is_empty() && !e.reason.describe().is_empty());
}

fn lit<S: Scalar>(u: &mut Unstructured, light: Result<impl Into<Light<S>>, Error>) -> Result<()> {
    match light {
        Ok(l) => {
            let l: Light<S> = l.into();
            check_colour(l.color(), "light colour");
            for _ in 0..3 {
                check_illumination(l.illuminate(Vec3::from_f32(triple(u)?)), "illuminate");
            }
        }
        Err(e) => refused(e),
    }
    Ok(())
}

fn brdf<S: Scalar>(u: &mut Unstructured, b: Result<impl Brdf<S>, Error>) -> Result<()> {
    match b {
        Ok(b) => {
            let v = |u: &mut Unstructured| Ok(Vec3::<S>::from_f32(triple(u)?));
            // Unit vectors as a user's code makes them, and raw ones as they come.
            let unit =
                |u: &mut Unstructured| Ok(Vec3::<S>::from_f32(triple(u)?).normalize_or_zero());
            check_colour(b.reflectance(unit(u)?, unit(u)?, unit(u)?), "reflectance");
            check_colour(
                b.reflectance(v(u)?, v(u)?, v(u)?),
                "reflectance, raw vectors",
            );
        }
        Err(e) => refused(e),
    }
    Ok(())
}

/// A valid cone (the cone's own refusals are case 3).
fn cone_of<S: Scalar>(u: &mut Unstructured) -> Result<Cone<S>> {
    let c_out = f32::from(u.int_in_range(0u8..=200)?) / 100.0 - 1.0;
    Ok(Cone::new((c_out + 0.5).min(1.0), c_out)
        .unwrap_or_else(|_| Cone::new(1.0, 0.0).expect("valid")))
}

fn one<S: Scalar>(u: &mut Unstructured) -> Result<()> {
    match u.int_in_range(0u8..=14)? {
        0 => {
            let l = DirectionalLight::<S>::new(triple(u)?, triple(u)?);
            lit(u, l)?
        }
        1 => {
            let d = Decay::<S>::new(u.arbitrary()?, number(u)?);
            let l = d.and_then(|d| {
                PointLight::new(
                    triple(u).unwrap_or_default(),
                    triple(u).unwrap_or_default(),
                    d,
                )
            });
            lit(u, l)?
        }
        2 => {
            for d in [
                Decay::<S>::inverse_squared(number(u)?),
                Decay::<S>::inverse_linear(number(u)?),
            ] {
                match d {
                    Ok(d) => {
                        let l = PointLight::new(triple(u)?, triple(u)?, d);
                        lit(u, l)?
                    }
                    Err(e) => refused(e),
                }
            }
        }
        3 => match Cone::<S>::new(number(u)?, number(u)?) {
            Ok(c) => {
                for _ in 0..3 {
                    lightcore_fuzz::check_value(c.factor(S::from_f32(number(u)?)), "cone factor");
                }
            }
            Err(e) => refused(e),
        },
        4 => {
            let (p, a, l) = (triple(u)?, triple(u)?, triple(u)?);
            let (c_in, c_out, beta, g) = (number(u)?, number(u)?, u.arbitrary()?, number(u)?);
            let aimed: bool = u.arbitrary()?;
            let spot = Cone::<S>::new(c_in, c_out).and_then(|cone| {
                let d = Decay::new(beta, g)?;
                if aimed {
                    SpotLight::aimed_at(p, a, l, cone, d)
                } else {
                    SpotLight::new(p, a, l, cone, d)
                }
            });
            lit(u, spot)?;
            let dspot = Cone::<S>::new(c_in, c_out).and_then(|cone| {
                if aimed {
                    DirectionalSpotLight::aimed_at(p, a, l, cone)
                } else {
                    DirectionalSpotLight::new(p, a, l, cone)
                }
            });
            lit(u, dspot)?;
        }
        5 => {
            let (p, a, l) = (triple(u)?, triple(u)?, triple(u)?);
            lit(u, CosineLight::<S>::new(p, a, l))?;
            lit(u, CosineLight::<S>::aimed_at(p, a, l))?;
        }
        6 => {
            let b = Lambert::<S>::new(triple(u)?);
            brdf(u, b)?
        }
        7 => {
            let b = Phong::<S>::new(triple(u)?, u.arbitrary()?);
            brdf(u, b)?
        }
        8 => {
            let b = Blinn::<S>::new(triple(u)?, u.arbitrary()?);
            brdf(u, b)?
        }
        9 => {
            let m = Material::<S>::lambert(triple(u)?)
                .and_then(|m| {
                    m.with_phong(triple(u).unwrap_or_default(), u.arbitrary().unwrap_or(0))
                })
                .and_then(|m| {
                    m.with_blinn(triple(u).unwrap_or_default(), u.arbitrary().unwrap_or(0))
                })
                .and_then(|m| m.with_emission(triple(u).unwrap_or_default()))
                .and_then(|m| m.with_ambient(triple(u).unwrap_or_default()));
            brdf(u, m)?;
        }
        10 => {
            // An over-full set refuses the ninth light and keeps the first eight.
            let mut set = LightSet::<S, 8>::new();
            if let Err(e) = set.set_ambient(triple(u)?) {
                refused(e);
            }
            for _ in 0..u.int_in_range(0u8..=12)? {
                match DirectionalLight::<S>::new(triple(u)?, triple(u)?) {
                    Ok(l) => {
                        let full = set.len() == 8;
                        match set.push(l) {
                            Ok(()) => assert!(!full),
                            Err(e) => {
                                assert!(full);
                                refused(e);
                            }
                        }
                    }
                    Err(e) => refused(e),
                }
            }
            assert!(set.len() <= 8);
            let m = Material::<S>::lambert(triple(u)?);
            if let Ok(m) = m {
                let p = SurfacePoint::<S>::from_f32(triple(u)?, triple(u)?, triple(u)?);
                check_colour(set.shade(&m, &p), "LightSet::shade");
                check_colour(Shader::new(&set, &m).shade(&p), "Shader::shade");
            }
        }
        11 => {
            // A range window, alone and on point and spot lights.
            let r = number(u)?;
            match RangeWindow::<S>::new(r) {
                Ok(w) => {
                    for _ in 0..3 {
                        let d = S::from_f32(number(u)?);
                        lightcore_fuzz::check_value(w.factor(d), "range window");
                    }
                }
                Err(e) => refused(e),
            }
            let bulb = PointLight::<S>::new(triple(u)?, triple(u)?, Decay::CONSTANT);
            lit(u, bulb.and_then(|l| l.with_range(r)))?;
            let spot = SpotLight::<S>::new(
                triple(u)?,
                triple(u)?,
                triple(u)?,
                cone_of(u)?,
                Decay::CONSTANT,
            );
            lit(u, spot.and_then(|l| l.with_range(r)))?;
        }
        12 => match HemisphereAmbient::<S>::new(triple(u)?, triple(u)?, triple(u)?) {
            Ok(h) => {
                for _ in 0..3 {
                    check_colour(h.at(Vec3::from_f32(triple(u)?)), "hemisphere ambient");
                }
                let mut set = LightSet::<S, 1>::new();
                let (sky, ground, up) = (triple(u)?, triple(u)?, triple(u)?);
                if let Err(e) = set.set_hemisphere_ambient(sky, ground, up) {
                    refused(e);
                }
            }
            Err(e) => refused(e),
        },
        13 => {
            // The area lights: their constructors, then `reflected` (the area integral) with
            // a Lambert + Phong or Blinn material at arbitrary points.
            let light: Result<Light<S>, Error> = match u.int_in_range(0u8..=2)? {
                0 => SphereLight::new(triple(u)?, number(u)?, triple(u)?, number(u)?)
                    .map(Light::from),
                1 => DiskLight::new(triple(u)?, triple(u)?, number(u)?, triple(u)?, number(u)?)
                    .map(Light::from),
                _ => QuadLight::new(triple(u)?, triple(u)?, triple(u)?, triple(u)?, number(u)?)
                    .map(Light::from),
            };
            match light {
                Ok(l) => {
                    let gamma = u.int_in_range(1u16..=1024)?;
                    let base = Material::<S>::lambert([0.5; 3]).expect("valid");
                    let m = if u.arbitrary()? {
                        base.with_phong([0.5; 3], gamma)
                    } else {
                        base.with_blinn([0.5; 3], gamma)
                    }
                    .expect("valid");
                    for _ in 0..3 {
                        let p = SurfacePoint::<S>::from_f32(triple(u)?, triple(u)?, triple(u)?);
                        check_colour(l.reflected(&m, &p), "area light reflected");
                        check_illumination(l.illuminate(p.position), "area light illuminate");
                    }
                }
                Err(e) => refused(e),
            }
        }
        _ => {
            let v = Vec3::<S>::from_f32(triple(u)?);
            check_finite(v, "Vec3::from_f32");
            check_finite(v.normalize_or_zero(), "normalize_or_zero");
            let p = SurfacePoint::<S>::from_f32(triple(u)?, triple(u)?, triple(u)?);
            check_finite(p.position, "SurfacePoint position");
            check_finite(p.normal, "SurfacePoint normal");
            check_finite(p.view, "SurfacePoint view");
            let c = Rgb::<S>::from_f32(triple(u)?).sanitize();
            check_colour(c, "Rgb::sanitize");
            for e in [Encoding::Linear, Encoding::Srgb, Encoding::Gamma22] {
                let _ = (c.to_rgb8(e), c.to_rgb565(e), e.encode(c.r));
            }
        }
    }
    Ok(())
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    while !u.is_empty() {
        let fixed: bool = u.arbitrary().unwrap_or(false);
        let r = if fixed {
            one::<Fx>(&mut u)
        } else {
            one::<f32>(&mut u)
        };
        if r.is_err() {
            break;
        }
    }
});
