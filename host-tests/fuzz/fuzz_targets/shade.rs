//! Shading with arbitrary points, normals and views against arbitrary valid light sets and
//! materials, in both backends, along every path (`LightSet::shade`, `shade_with`,
//! `Shader::shade`, `Shader::shade_batch`): no panic, every colour finite and non-negative,
//! and the batch result equal to the per-point `Shader::shade` bit for bit.
#![no_main]

use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use lightcore::{
    shade_with, Fx, LightSet, Material, Scalar, Shader, SurfacePoint, SurfacePoints, Vec3,
};
use lightcore_fuzz::{check_colour, light_params, material_params, triple};
use lightcore_params::{LightParams, MaterialParams};

const MAX_LIGHTS: usize = 8;
const MAX_POINTS: usize = 8;

/// `x`, `n`, `wr`, and whether to take them as they come rather than normalise `n` and `wr`
/// first (as a user should).
type Point = ([f32; 3], [f32; 3], [f32; 3], bool);

struct Input {
    lights: Vec<LightParams>,
    ambient: [f32; 3],
    /// A hemisphere ambient light instead of the constant one, sometimes.
    hemisphere: Option<([f32; 3], [f32; 3], [f32; 3])>,
    material: MaterialParams,
    points: Vec<Point>,
}

fn input(u: &mut Unstructured) -> Result<Input> {
    let lights = (0..u.int_in_range(0..=MAX_LIGHTS)?)
        .map(|_| light_params(u))
        .collect::<Result<_>>()?;
    let ambient = triple(u)?;
    let hemisphere = if u.arbitrary()? {
        Some((triple(u)?, triple(u)?, triple(u)?))
    } else {
        None
    };
    let material = material_params(u)?;
    let points = (0..u.int_in_range(1..=MAX_POINTS)?)
        .map(|_| Ok((triple(u)?, triple(u)?, triple(u)?, u.arbitrary()?)))
        .collect::<Result<_>>()?;
    Ok(Input {
        lights,
        ambient,
        hemisphere,
        material,
        points,
    })
}

fn run<S: Scalar>(input: &Input) {
    // The valid lights (the others are refused, which the constructors target covers).
    let mut set = LightSet::<S, MAX_LIGHTS>::new();
    let _ = set.set_ambient(input.ambient);
    if let Some((sky, ground, up)) = input.hemisphere {
        let _ = set.set_hemisphere_ambient(sky, ground, up);
    }
    for l in &input.lights {
        if let Ok(light) = l.build::<S>() {
            set.push(light).expect("at most MAX_LIGHTS lights");
        }
    }
    let material = input
        .material
        .build::<S>()
        .or_else(|_| Material::lambert([0.5; 3]))
        .expect("a plain Lambert material is valid");
    let shader = Shader::new(&set, &material);
    let points: Vec<SurfacePoint<S>> = input
        .points
        .iter()
        .map(|&(x, n, wr, raw)| {
            if raw {
                SurfacePoint::from_f32(x, n, wr)
            } else {
                let unit = |v| Vec3::from_f32(v).normalize_or_zero();
                SurfacePoint::new(Vec3::from_f32(x), unit(n), unit(wr))
            }
        })
        .collect();
    let mut singles = Vec::new();
    for p in &points {
        check_colour(set.shade(&material, p), "LightSet::shade");
        check_colour(
            shade_with(set.lights(), set.ambient(), &material, p),
            "shade_with",
        );
        if let Ok(shader) = &shader {
            let c = shader.shade(p);
            check_colour(c, "Shader::shade");
            singles.push(c);
        }
    }
    let Ok(shader) = shader else { return };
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
    let soa = SurfacePoints {
        positions: [&cols[0], &cols[1], &cols[2]],
        normals: [&cols[3], &cols[4], &cols[5]],
        views: [&cols[6], &cols[7], &cols[8]],
    };
    let n = points.len();
    let (mut r, mut g, mut b) = (vec![S::ZERO; n], vec![S::ZERO; n], vec![S::ZERO; n]);
    assert_eq!(shader.shade_batch(&soa, [&mut r, &mut g, &mut b]), n);
    for (k, c) in singles.iter().enumerate() {
        // Bit for bit (f32 compared by bits, so that a NaN would be caught too).
        let same = |a: S, b: S| a.to_f64().to_bits() == b.to_f64().to_bits();
        assert!(
            same(r[k], c.r) && same(g[k], c.g) && same(b[k], c.b),
            "point {k}: batch {:?} differs from Shader::shade {c:?}",
            [r[k], g[k], b[k]]
        );
    }
}

fuzz_target!(|data: &[u8]| {
    let Ok(input) = input(&mut Unstructured::new(data)) else {
        return;
    };
    run::<f32>(&input);
    run::<Fx>(&input);
});
