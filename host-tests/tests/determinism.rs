//! The golden fixture (`fixtures/golden.json`) on x86_64: it is what the generator writes
//! from the domain today, and this machine computes exactly its fixed-point bits, along
//! `LightSet::shade` (the fixture's path), `Shader::shade` and `shade_batch`: one kernel, so
//! all three give the fixture's bits.
//! The same fixture is checked under QEMU by scripts/firmware.sh (thumbv6m, thumbv7em,
//! riscv32) and in Node by examples/web/test/determinism.test.mjs (wasm32).

use lightcore::{Fx, LightSet, Rgb, Shader, SurfacePoint};
use lightcore_host_tests::golden::{fixture_path, from_json, generate, to_json};
use lightcore_host_tests::measure::{shade_batch_of, shade_both};

fn fixture() -> String {
    std::fs::read_to_string(fixture_path()).expect("host-tests/fixtures/golden.json is in the repo")
}

#[test]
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
    assert_eq!(cases.len(), 117);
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
