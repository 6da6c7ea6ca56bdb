//! The golden fixture (`fixtures/golden.json`) on x86_64: it is what the generator writes
//! from the domain today, and this machine computes exactly its fixed-point bits, along
//! `LightSet::shade` (the fixture's path), `Shader::shade` and `shade_batch`: one kernel, so
//! all three give the fixture's bits.
//! The same fixture is checked under QEMU by scripts/firmware.sh (thumbv6m, thumbv7em,
//! riscv32) and in Node by examples/web/test/determinism.test.mjs (wasm32).

use lightcore::{
    Fx, Light, LightSet, Material, PunctualLight, Rgb, Scalar, SceneLight, Shader, SurfacePoint,
};
use lightcore_host_tests::golden::{fixture_path, from_json, generate, to_json};
use lightcore_host_tests::measure::{shade_batch_of, shade_both};

fn fixture() -> String {
    std::fs::read_to_string(fixture_path()).expect("host-tests/fixtures/golden.json is in the repo")
}

#[test]
#[cfg_attr(
    feature = "std",
    ignore = "the fixture holds lightcore's own f32 maths; with std the f32 square root is std's"
)]
fn golden_fixture_is_what_the_generator_writes() {
    assert!(
        fixture() == to_json(&generate()),
        "host-tests/fixtures/golden.json is stale: run `cargo run -p lightcore-host-tests --bin golden-fixture` \
         (and say in the commit why the fixed-point bits changed)"
    );
}

#[test]
fn golden_fixture_reads_back_as_written() {
    let cases = from_json(&fixture()).expect("the fixture parses");
    assert_eq!(cases.len(), 118);
    assert_eq!(to_json(&cases), fixture());
}

#[test]
fn x86_64_reproduces_the_golden_fixed_point_bits() {
    for (k, g) in from_json(&fixture()).unwrap().iter().enumerate() {
        let (got, _) = shade_both::<Fx>(&g.case);
        let bits = [got.r.to_bits(), got.g.to_bits(), got.b.to_bits()];
        assert_eq!(bits, g.fixed_bits, "case {k}");
    }
}

#[test]
fn golden_cases_shader_and_its_batch_give_the_fixture_bits() {
    for (k, g) in from_json(&fixture()).unwrap().iter().enumerate() {
        let c = &g.case;
        let mut set = LightSet::<Fx, 8>::new();
        set.set_ambient(c.ambient_light).unwrap();
        if let Some(h) = c.hemisphere {
            h.apply(&mut set).unwrap();
        }
        for l in &c.lights {
            set.push(l.build().unwrap()).unwrap();
        }
        let m = c.material.build::<Fx>().unwrap();
        let shader = Shader::new(&set, &m);
        let p = SurfacePoint::<Fx>::from_f32(c.position, c.normal, c.view);
        let one: Rgb<Fx> = shader.shade(&p);
        assert_eq!(
            [one.r, one.g, one.b].map(Fx::to_bits),
            g.fixed_bits,
            "case {k}"
        );
        assert_eq!(shade_batch_of(&shader, &[p]), [one], "case {k}");
    }
}

#[test]
fn golden_cases_in_the_domain_are_within_the_f32_bound_of_f64() {
    for (k, g) in from_json(&fixture()).unwrap().iter().enumerate() {
        let (got, want) = shade_both::<f32>(&g.case);
        let got = [got.r as f64, got.g as f64, got.b as f64];
        for ch in 0..3 {
            assert!(got[ch].is_finite() && got[ch] >= 0.0, "case {k}");
            if g.in_domain {
                assert_eq!(
                    want[ch].to_bits(),
                    g.want[ch].to_bits(),
                    "case {k}: f64 reference"
                );
                assert!(
                    (got[ch] - want[ch]).abs() <= g.tol_f32[ch],
                    "case {k} channel {ch}"
                );
            }
        }
    }
}

/// `LightSet::shade`, `Shader::shade` and the batch of a set of `L`.
fn three_paths<S: Scalar, L: SceneLight<S>>(
    lights: &[L],
    m: &Material<S>,
    p: &SurfacePoint<S>,
) -> [Rgb<S>; 3] {
    let mut set = LightSet::<S, 8, L>::new();
    for l in lights {
        set.push(*l).unwrap();
    }
    let shader = Shader::new(&set, m);
    [
        set.shade(m, p),
        shader.shade(p),
        shade_batch_of(&shader, &[*p])[0],
    ]
}

/// A set of punctual lights only, or of one model only, links less code but is the same
/// kernel: every golden case, light by light and all its lights together, gives the same bits
/// through a set of `Light`, of `PunctualLight` and of the light's own model, along all three
/// paths, in both backends.
fn kinds_of_light_set_give_the_same_bits<S: Scalar>() {
    for (k, g) in from_json(&fixture()).unwrap().iter().enumerate() {
        let c = &g.case;
        let m = c.material.build::<S>().unwrap();
        let p = SurfacePoint::<S>::from_f32(c.position, c.normal, c.view);
        let lights: Vec<Light<S>> = c.lights.iter().map(|l| l.build().unwrap()).collect();
        let any = three_paths(&lights, &m, &p);
        assert!(any.iter().all(|c| *c == any[0]), "case {k}: {any:?}");
        let punctual: Vec<PunctualLight<S>> = lights
            .iter()
            .filter_map(|l| PunctualLight::try_from(*l).ok())
            .collect();
        if punctual.len() == lights.len() {
            assert_eq!(three_paths(&punctual, &m, &p), any, "case {k}");
        }
        for (i, l) in lights.iter().enumerate() {
            let one = three_paths(core::slice::from_ref(l), &m, &p);
            let own = match *l {
                Light::Directional(l) => three_paths(&[l], &m, &p),
                Light::Point(l) => three_paths(&[l], &m, &p),
                Light::Spot(l) => three_paths(&[l], &m, &p),
                Light::DirectionalSpot(l) => three_paths(&[l], &m, &p),
                Light::Cosine(l) => three_paths(&[l], &m, &p),
                Light::Sphere(l) => three_paths(&[l], &m, &p),
                Light::Disk(l) => three_paths(&[l], &m, &p),
                Light::Quad(l) => three_paths(&[l], &m, &p),
                _ => unreachable!("every model is listed"),
            };
            assert_eq!(own, one, "case {k}, light {i}");
            if let Ok(pl) = PunctualLight::try_from(*l) {
                assert_eq!(three_paths(&[pl], &m, &p), one, "case {k}, light {i}");
            }
        }
    }
}

#[test]
fn kinds_of_light_set_give_the_same_bits_in_fixed_point() {
    kinds_of_light_set_give_the_same_bits::<Fx>();
}

#[test]
fn kinds_of_light_set_give_the_same_bits_in_f32() {
    kinds_of_light_set_give_the_same_bits::<f32>();
}
