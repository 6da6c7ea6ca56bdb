//! Generates the golden cases on the host, from the same inputs host-tests uses: each case's
//! parameters (as `lightcore-params` values, the types host-tests draws), the host's
//! fixed-point result (bits) and the f64 reference with the f32 bound.
//! Also puts the target's memory map where the linker finds it.

use lightcore::Fx;
use lightcore_host_tests::domain::{shade_case, ShadeCase};
use lightcore_host_tests::measure::{shade_both, Path as ShadePath};
use lightcore_host_tests::params::{LightParams, MaterialParams, SpecularParams};
use lightcore_host_tests::reference::{amplification, Amplified};
use lightcore_host_tests::F32_BOUND;
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::TestRunner;
use std::fmt::Write as _;
use std::{env, fs, path::PathBuf};

/// Random scenes from the host-tests domain.
const RANDOM_CASES: usize = 96;

fn f(v: f32) -> String {
    format!("f32::from_bits({:#010x})", v.to_bits())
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
        } => format!(
            "LightParams::Point {{ position: {}, color: {}, beta: {beta}, g: {} }}",
            v3(position),
            v3(color),
            f(g)
        ),
        LightParams::Spot {
            position,
            aim,
            color,
            c_in,
            c_out,
            beta,
            g,
        } => format!(
            "LightParams::Spot {{ position: {}, aim: {}, color: {}, c_in: {}, c_out: {}, beta: {beta}, g: {} }}",
            v3(position),
            v3(aim),
            v3(color),
            f(c_in),
            f(c_out),
            f(g)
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

/// Edge cases: a point at a light, zero and NaN normals, coordinates beyond fixed point's range.
fn edge_cases() -> Vec<ShadeCase> {
    let bulb = LightParams::Point {
        position: [0.5, 1.0, 0.0],
        color: [2.0; 3],
        beta: 2,
        g: 1.0,
    };
    let spot = LightParams::Spot {
        position: [0.0, 2.0, 0.0],
        aim: [0.0, -1.0, 0.0],
        color: [1.0; 3],
        c_in: 0.9,
        c_out: 0.8,
        beta: 1,
        g: 2.0,
    };
    let m = MaterialParams {
        diffuse: Some([0.8; 3]),
        specular: SpecularParams::Phong {
            ms: [0.5; 3],
            gamma: 8,
        },
        emission: [0.0; 3],
        ambient: [0.0; 3],
    };
    let case = |x: [f32; 3], n: [f32; 3], wr: [f32; 3]| ShadeCase {
        lights: vec![bulb, spot],
        ambient_light: [0.1; 3],
        material: m,
        position: x,
        normal: n,
        view: wr,
    };
    vec![
        case([0.5, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
        case([0.0, 0.0, 0.0], [0.0; 3], [0.0, 0.6, 0.8]),
        case([0.0, 0.0, 0.0], [f32::NAN, 1.0, 0.0], [0.0, 0.6, 0.8]),
        case([5000.0, -5000.0, 1e30], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
        case([0.0, 0.0, 0.0], [0.0, 1.0, 0.0], [f32::INFINITY, 0.0, 0.0]),
    ]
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

    let strategy = shade_case(4);
    let mut runner = TestRunner::deterministic();
    let mut cases: Vec<(ShadeCase, bool)> = (0..RANDOM_CASES)
        .map(|_| (strategy.new_tree(&mut runner).unwrap().current(), true))
        .collect();
    cases.extend(edge_cases().into_iter().map(|c| (c, false)));

    let mut code = String::from("pub static CASES: &[Case] = &[\n");
    for (case, in_domain) in &cases {
        let (fixed, want) = shade_both::<Fx>(case);
        let _ = ShadePath::LightSet;
        let a = amplification(Amplified::Shade(
            &case.lights,
            &case.material,
            case.position,
        ));
        let tol = want.map(|w| F32_BOUND.base * w.abs().max(1.0) + F32_BOUND.per_unit * a);
        let lights: Vec<String> = case.lights.iter().map(light).collect();
        writeln!(
            code,
            "    Case {{ lights: &[{}], la: {}, material: {}, x: {}, n: {}, wr: {}, fixed: [{}, {}, {}], want: {}, tol: {}, in_domain: {in_domain} }},",
            lights.join(", "),
            v3(case.ambient_light),
            material(&case.material),
            v3(case.position),
            v3(case.normal),
            v3(case.view),
            fixed.r.to_bits(),
            fixed.g.to_bits(),
            fixed.b.to_bits(),
            f64s(want),
            f64s(tol),
        )
        .unwrap();
    }
    code.push_str("];\n");
    fs::write(out.join("golden.rs"), code).unwrap();
}
