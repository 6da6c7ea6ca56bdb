//! Shading with arbitrary points, normals and views against arbitrary valid light sets and
//! materials, in both backends, along every path (`LightSet::shade`, `shade_with`,
//! `Shader::shade`, `Shader::shade_batch`): no panic, every colour finite and non-negative,
//! and `LightSet::shade`, `Shader::shade` and the batch equal bit for bit (one kernel).
#![no_main]

use libfuzzer_sys::arbitrary::{Result, Unstructured};
use libfuzzer_sys::fuzz_target;
use lightcore::{shade_with, Fx, LightSet, Material, Scalar, Shader, SurfacePoint, Vec3};
use lightcore_fuzz::{check_colour, light_params, material_params, triple};
use lightcore_host_tests::measure::shade_batch_of;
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
    // Bit for bit (compared through f64 bits, so that a NaN would be caught too).
    let bits = |c: &lightcore::Rgb<S>| [c.r, c.g, c.b].map(|v| v.to_f64().to_bits());
    let mut singles = Vec::new();
    for p in &points {
        let general = set.shade(&material, p);
        check_colour(general, "LightSet::shade");
        check_colour(
            shade_with(set.lights(), set.ambient(), &material, p),
            "shade_with",
        );
        let c = shader.shade(p);
        check_colour(c, "Shader::shade");
        // One kernel: the general form and the prepared one round alike.
        assert!(
            bits(&general) == bits(&c),
            "LightSet::shade {general:?} differs from Shader::shade {c:?}"
        );
        singles.push(c);
    }
    let batch = shade_batch_of(&shader, &points);
    for (k, (one, many)) in singles.iter().zip(&batch).enumerate() {
        assert!(
            bits(one) == bits(many),
            "point {k}: batch {many:?} differs from Shader::shade {one:?}"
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
