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

fn opt(v: Option<f32>) -> String {
    v.map_or("None".into(), |r| format!("Some({})", f(r)))
}

fn v3(v: [f32; 3]) -> String {
    format!("[{}, {}, {}]", f(v[0]), f(v[1]), f(v[2]))
}

fn light(l: &LightParams) -> String {
    match *l {
        LightParams::Directional { toward, color } => {
            format!(
                "LightParams::Directional {{ toward: {}, color: {} }}",
                v3(toward),
                v3(color)
            )
        }
        LightParams::Point {
            position,
            color,
            beta,
            g,
            range,
        } => format!(
            "LightParams::Point {{ position: {}, color: {}, beta: {beta}, g: {}, range: {} }}",
            v3(position),
            v3(color),
            f(g),
            opt(range)
        ),
        LightParams::Spot {
            position,
            aim,
            color,
            c_in,
            c_out,
            beta,
            g,
            range,
        } => format!(
            "LightParams::Spot {{ position: {}, aim: {}, color: {}, c_in: {}, c_out: {}, beta: {beta}, g: {}, range: {} }}",
            v3(position),
            v3(aim),
            v3(color),
            f(c_in),
            f(c_out),
            f(g),
            opt(range)
        ),
        LightParams::DirectionalSpot {
            position,
            aim,
            color,
            c_in,
            c_out,
        } => format!(
            "LightParams::DirectionalSpot {{ position: {}, aim: {}, color: {}, c_in: {}, c_out: {} }}",
            v3(position),
            v3(aim),
            v3(color),
            f(c_in),
            f(c_out)
        ),
        LightParams::Cosine {
            position,
            aim,
            color,
        } => format!(
            "LightParams::Cosine {{ position: {}, aim: {}, color: {} }}",
            v3(position),
            v3(aim),
            v3(color)
        ),
        LightParams::Sphere {
            center,
            radius,
            color,
            g,
        } => format!(
            "LightParams::Sphere {{ center: {}, radius: {}, color: {}, g: {} }}",
            v3(center),
            f(radius),
            v3(color),
            f(g)
        ),
        LightParams::Disk {
            center,
            facing,
            radius,
            color,
            g,
        } => format!(
            "LightParams::Disk {{ center: {}, facing: {}, radius: {}, color: {}, g: {} }}",
            v3(center),
            v3(facing),
            f(radius),
            v3(color),
            f(g)
        ),
        LightParams::Quad {
            center,
            u,
            v,
            color,
            g,
        } => format!(
            "LightParams::Quad {{ center: {}, u: {}, v: {}, color: {}, g: {} }}",
            v3(center),
            v3(u),
            v3(v),
            v3(color),
            f(g)
        ),
    }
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
