//! Turns the golden fixture (host-tests/fixtures/golden.json, the expected fixed-point bits
//! every target must reproduce) into Rust: each case's parameters (as `lightcore-params`
//! values), the expected Q12.20 bits, and the f64 reference with the f32 bound.
//! Also puts the target's memory map where the linker finds it.

use lightcore_host_tests::golden;
use lightcore_host_tests::params::{HemisphereParams, LightParams, MaterialParams, SpecularParams};
use std::fmt::Write as _;
use std::{env, fs, path::PathBuf};

fn f(v: f32) -> String {
    format!("f32::from_bits({:#010x})", v.to_bits())
}

fn hemisphere(h: Option<HemisphereParams>) -> String {
    h.map_or("None".into(), |h| {
        format!(
            "Some(HemisphereParams {{ sky: {}, ground: {}, up: {} }})",
            v3(h.sky),
            v3(h.ground),
            v3(h.up)
        )
    })
}

fn v3(v: [f32; 3]) -> String {
    format!("[{}, {}, {}]", f(v[0]), f(v[1]), f(v[2]))
}

/// A light as Rust source: its `Debug` form is that (a struct-like variant of `f32`s, `u8`s
/// and `Option`s; Rust prints each `f32` as the shortest literal that reads back to its bits).
fn light(l: &LightParams) -> String {
    format!("LightParams::{l:?}")
}

fn material(m: &MaterialParams) -> String {
    let md = match m.diffuse {
        Some(md) => format!("Some({})", v3(md)),
        None => "None".into(),
    };
    let spec = match m.specular {
        SpecularParams::None => "SpecularParams::None".to_string(),
        SpecularParams::Phong { ms, gamma } => {
            format!("SpecularParams::Phong {{ ms: {}, gamma: {gamma} }}", v3(ms))
        }
        SpecularParams::Blinn { ms, gamma } => {
            format!("SpecularParams::Blinn {{ ms: {}, gamma: {gamma} }}", v3(ms))
        }
    };
    format!(
        "MaterialParams {{ diffuse: {md}, specular: {spec}, emission: {}, ambient: {} }}",
        v3(m.emission),
        v3(m.ambient)
    )
}

fn f64s(v: [f64; 3]) -> String {
    let one = |x: f64| format!("f64::from_bits({:#018x})", x.to_bits());
    format!("[{}, {}, {}]", one(v[0]), one(v[1]), one(v[2]))
}

fn main() {
    let out = PathBuf::from(env::var_os("OUT_DIR").unwrap());
    let target = env::var("TARGET").unwrap();
    let memory = if target.starts_with("riscv") {
        "memory-riscv.x"
    } else {
        "memory-arm.x"
    };
    fs::copy(memory, out.join("memory.x")).unwrap();
    println!("cargo::rustc-link-search={}", out.display());
    println!("cargo::rerun-if-changed=memory-arm.x");
    println!("cargo::rerun-if-changed=memory-riscv.x");
    println!("cargo::rerun-if-changed=build.rs");
    if env::var_os("CARGO_FEATURE_DEFMT").is_some() {
        println!("cargo::rustc-link-arg=-Tdefmt.x");
    }

    // The one fixture of expected bits every target checks (host-tests/src/golden.rs).
    let fixture = golden::fixture_path();
    println!("cargo::rerun-if-changed={}", fixture.display());
    let text = fs::read_to_string(&fixture).expect("host-tests/fixtures/golden.json");
    let cases = golden::from_json(&text).expect("the golden fixture parses");

    // Without the area lights (the size probes' second build) their cases cannot be built.
    let area = env::var_os("CARGO_FEATURE_AREA_LIGHTS").is_some();
    let mut code = String::from("pub static CASES: &[Case] = &[\n");
    for g in cases
        .iter()
        .filter(|g| area || !g.case.lights.iter().any(|l| l.is_area()))
    {
        let case = &g.case;
        let lights: Vec<String> = case.lights.iter().map(light).collect();
        writeln!(
            code,
            "    Case {{ lights: &[{}], la: {}, hemisphere: {}, material: {}, x: {}, n: {}, wr: {}, fixed: [{}, {}, {}], f32_bits: [{:#010x}, {:#010x}, {:#010x}], want: {}, tol: {}, in_domain: {} }},",
            lights.join(", "),
            v3(case.ambient_light),
            hemisphere(case.hemisphere),
            material(&case.material),
            v3(case.position),
            v3(case.normal),
            v3(case.view),
            g.fixed_bits[0],
            g.fixed_bits[1],
            g.fixed_bits[2],
            g.f32_bits[0],
            g.f32_bits[1],
            g.f32_bits[2],
            f64s(g.want),
            f64s(g.tol_f32),
            g.in_domain,
        )
        .unwrap();
    }
    code.push_str("];\n");
    fs::write(out.join("golden.rs"), code).unwrap();
}
