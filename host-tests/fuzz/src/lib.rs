//! What the fuzz targets share: numbers and parameters drawn from the fuzzer's bytes, and the
//! properties every shading result must have (CONVENTIONS.md: shading accepts anything and
//! returns a finite, non-negative colour).

use libfuzzer_sys::arbitrary::{Result, Unstructured};
use lightcore::{Illumination, Rgb, Scalar, Vec3};
use lightcore_params::{LightParams, MaterialParams, SpecularParams};

/// Values where the edges are: zero of both signs, units, the cone and decay boundaries, the
/// fixed-point range (±2047, 2^-20, 2^-11), f32's extremes, subnormals, infinities and NaN.
const EDGES: [f32; 24] = [
    0.0,
    -0.0,
    1.0,
    -1.0,
    0.5,
    0.9,
    0.8,
    1e-3,
    1.0 / 1_048_576.0, // 2^-20
    1.0 / 2048.0,      // 2^-11
    2047.0,
    2048.0,
    -2048.0,
    1024.0,
    1e6,
    1e30,
    f32::MAX,
    f32::MIN,
    f32::MIN_POSITIVE,
    1e-40, // subnormal
    -1e-40,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NAN,
];

/// Any `f32`: a quarter of the time an edge value, half the time a moderate value (so that
/// valid lights are common), else any bit pattern.
pub fn number(u: &mut Unstructured) -> Result<f32> {
    Ok(match u.int_in_range(0u8..=3)? {
        0 => EDGES[u.choose_index(EDGES.len())?],
        1 | 2 => f32::from(u.arbitrary::<i16>()?) / 256.0,
        _ => f32::from_bits(u.arbitrary()?),
    })
}

/// Three [`number`]s.
pub fn triple(u: &mut Unstructured) -> Result<[f32; 3]> {
    Ok([number(u)?, number(u)?, number(u)?])
}

/// No range half the time, else any number.
fn range(u: &mut Unstructured) -> Result<Option<f32>> {
    Ok(if u.arbitrary()? {
        Some(number(u)?)
    } else {
        None
    })
}

/// Any light's parameters, valid or not.
pub fn light_params(u: &mut Unstructured) -> Result<LightParams> {
    Ok(match u.int_in_range(0u8..=7)? {
        0 => LightParams::Directional {
            toward: triple(u)?,
            color: triple(u)?,
        },
        1 => LightParams::Point {
            position: triple(u)?,
            color: triple(u)?,
            beta: u.arbitrary()?,
            g: number(u)?,
            range: range(u)?,
        },
        2 => LightParams::Spot {
            position: triple(u)?,
            aim: triple(u)?,
            color: triple(u)?,
            c_in: number(u)?,
            c_out: number(u)?,
            beta: u.arbitrary()?,
            g: number(u)?,
            range: range(u)?,
        },
        3 => LightParams::DirectionalSpot {
            position: triple(u)?,
            aim: triple(u)?,
            color: triple(u)?,
            c_in: number(u)?,
            c_out: number(u)?,
        },
        4 => LightParams::Cosine {
            position: triple(u)?,
            aim: triple(u)?,
            color: triple(u)?,
        },
        5 => LightParams::Sphere {
            center: triple(u)?,
            radius: number(u)?,
            color: triple(u)?,
            g: number(u)?,
        },
        6 => LightParams::Disk {
            center: triple(u)?,
            facing: triple(u)?,
            radius: number(u)?,
            color: triple(u)?,
            g: number(u)?,
        },
        _ => LightParams::Quad {
            center: triple(u)?,
            u: triple(u)?,
            v: triple(u)?,
            color: triple(u)?,
            g: number(u)?,
        },
    })
}

/// Any material's parameters, valid or not.
pub fn material_params(u: &mut Unstructured) -> Result<MaterialParams> {
    let diffuse = if u.arbitrary()? {
        Some(triple(u)?)
    } else {
        None
    };
    let specular = match u.int_in_range(0u8..=2)? {
        0 => SpecularParams::None,
        1 => SpecularParams::Phong {
            ms: triple(u)?,
            gamma: u.arbitrary()?,
        },
        _ => SpecularParams::Blinn {
            ms: triple(u)?,
            gamma: u.arbitrary()?,
        },
    };
    Ok(MaterialParams {
        diffuse,
        specular,
        emission: triple(u)?,
        ambient: triple(u)?,
    })
}

/// Panics (a finding) unless `v` is finite and non-negative.
pub fn check_value<S: Scalar>(v: S, what: &str) {
    let x = v.to_f64();
    assert!(
        x.is_finite() && x >= 0.0,
        "{what}: {x} is not finite and non-negative"
    );
}

/// Panics unless every channel of `c` is finite and non-negative.
pub fn check_colour<S: Scalar>(c: Rgb<S>, what: &str) {
    for v in [c.r, c.g, c.b] {
        check_value(v, what);
    }
}

/// Panics unless every component of `v` is finite.
pub fn check_finite<S: Scalar>(v: Vec3<S>, what: &str) {
    for x in [v.x, v.y, v.z] {
        assert!(
            x.to_f64().is_finite(),
            "{what}: {} is not finite",
            x.to_f64()
        );
    }
}

/// Panics unless an illumination is as `LightModel::illuminate` promises: a finite direction
/// and a finite, non-negative intensity.
pub fn check_illumination<S: Scalar>(i: Illumination<S>, what: &str) {
    check_finite(i.direction, what);
    check_colour(i.intensity, what);
}
