//! Runs the `lightcore` binary: renders, `shade` against the f64 reference, and bad files.

use assert_cmd::Command;
use lightcore_host_tests::params::{LightParams, MaterialParams, SpecularParams};
use lightcore_host_tests::reference::{self, Amplified, amplification};
use lightcore_host_tests::{F32_BOUND, FX_BOUND};
use std::path::{Path, PathBuf};

fn lightcore() -> Command {
    Command::cargo_bin("lightcore").unwrap()
}

fn scenes_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../scenes")
}

struct Png {
    width: u32,
    height: u32,
    rgb: Vec<u8>,
}

impl Png {
    fn read(path: &Path) -> Png {
        let decoder =
            png::Decoder::new(std::io::BufReader::new(std::fs::File::open(path).unwrap()));
        let mut reader = decoder.read_info().unwrap();
        let mut buf = vec![0; reader.output_buffer_size().unwrap()];
        let info = reader.next_frame(&mut buf).unwrap();
        assert_eq!(info.color_type, png::ColorType::Rgb);
        buf.truncate(info.buffer_size());
        Png {
            width: info.width,
            height: info.height,
            rgb: buf,
        }
    }

    fn at(&self, x: u32, y: u32) -> [u8; 3] {
        let i = ((y * self.width + x) * 3) as usize;
        [self.rgb[i], self.rgb[i + 1], self.rgb[i + 2]]
    }

    /// Mean of the three channels over a small square.
    fn brightness(&self, x: u32, y: u32) -> f64 {
        let mut sum = 0.0;
        for j in y..y + 3 {
            for i in x..x + 3 {
                sum += self.at(i, j).iter().map(|&c| c as f64).sum::<f64>() / 3.0;
            }
        }
        sum / 9.0
    }
}

/// No file but `keep` in the directory: nothing half-written, no temporary left behind.
fn only_files(dir: &Path, keep: &[&str]) {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().into_string().unwrap())
        .collect();
    names.sort();
    let mut expected: Vec<String> = keep.iter().map(|s| s.to_string()).collect();
    expected.sort();
    assert_eq!(names, expected);
}

#[test]
fn gallery_renders_every_model_and_the_physics_shows() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("gallery.png");
    let assert = lightcore()
        .args(["render", "-o"])
        .arg(&out)
        .assert()
        .success();
    // Not a terminal: no progress bar on stderr.
    assert!(assert.get_output().stderr.is_empty());
    let png = Png::read(&out);
    // Fifteen panels of 240x180 (plus a 14-pixel label) in five columns.
    assert_eq!((png.width, png.height), (5 * 240, 3 * (180 + 14)));
    let panel = |k: u32| ((k % 5) * 240, (k / 5) * 194 + 14);
    // Inverse-squared decay falls off faster with distance than no decay: compare the floor
    // far from the light (just below the horizon) with the floor near it (bottom of the panel).
    let falloff = |k: u32| {
        let (x0, y0) = panel(k);
        png.brightness(x0 + 20, y0 + 25) / png.brightness(x0 + 20, y0 + 174)
    };
    let (beta0, beta1, beta2) = (falloff(1), falloff(2), falloff(3));
    assert!(
        beta2 < beta1 && beta1 < beta0,
        "far/near: beta 0 {beta0}, 1 {beta1}, 2 {beta2}"
    );
    assert!(beta2 < 0.5 * beta0);
    // The spot panels are black outside the cone (the bottom corners of the floor) and
    // bright inside it.
    for k in [4, 5] {
        let (x0, y0) = panel(k);
        for corner in [
            png.at(x0 + 1, y0 + 178),
            png.at(x0 + 238, y0 + 178),
            png.at(x0 + 1, y0 + 20),
        ] {
            assert!(
                corner.iter().all(|&c| c <= 2),
                "panel {k}: {corner:?} outside the cone"
            );
        }
        let brightest = (0..180)
            .flat_map(|y| (0..240).map(move |x| (x, y)))
            .map(|(x, y)| png.at(x0 + x, y0 + y)[0])
            .max();
        assert!(brightest.unwrap() > 200);
    }
    // The range window: the far floor, beyond r, is exactly black; the floor near the light
    // is lit.
    let (x0, y0) = panel(7);
    assert_eq!(png.at(x0 + 20, y0 + 25), [0, 0, 0]);
    assert!(png.at(x0 + 200, y0 + 150)[0] > 150);
    // The hemisphere ambient light: the floor faces the blue sky; the sphere's lower half,
    // turned toward the warm ground, is less blue.
    let (x0, y0) = panel(8);
    let blueness = |c: [u8; 3]| c[2] as i32 - c[0] as i32;
    let floor = png.at(x0 + 200, y0 + 150);
    let underside = png.at(x0 + 120, y0 + 95);
    assert!(blueness(floor) > 40, "floor {floor:?}");
    assert!(
        blueness(underside) < blueness(floor) - 20,
        "{underside:?} vs {floor:?}"
    );
    // The area lights (panels 9 to 11) light the sphere and the floor below them.
    for k in 9..12 {
        let (x0, y0) = panel(k);
        let brightest = (0..180)
            .flat_map(|y| (0..240).map(move |x| (x, y)))
            .map(|(x, y)| png.at(x0 + x, y0 + y)[1])
            .max();
        assert!(brightest.unwrap() > 150, "panel {k}");
        assert!(
            png.at(x0 + 120, y0 + 170)[1] > 40,
            "panel {k}: the floor in front"
        );
    }
    // Every panel differs from every other.
    let panels: Vec<Vec<[u8; 3]>> = (0..15)
        .map(|k| {
            let (x0, y0) = panel(k);
            (0..180)
                .flat_map(|y| (0..240).map(move |x| (x, y)))
                .map(|(x, y)| png.at(x0 + x, y0 + y))
                .collect()
        })
        .collect();
    for a in 0..15 {
        for b in a + 1..15 {
            assert_ne!(panels[a], panels[b], "panels {a} and {b} are the same");
        }
    }
}

#[test]
fn gallery_with_every_backend_and_heat_map() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("all.png");
    let assert = lightcore()
        .args(["render", "--backend", "all", "--size", "64x48", "-o"])
        .arg(&out)
        .assert()
        .success();
    let stdout = String::from_utf8(assert.get_output().stdout.clone()).unwrap();
    assert!(stdout.contains("heat map white"), "{stdout}");
    let png = Png::read(&out);
    assert_eq!((png.width, png.height), (4 * 64, 15 * (48 + 14)));
}

#[test]
fn every_example_scene_renders() {
    let dir = tempfile::tempdir().unwrap();
    let mut count = 0;
    for entry in std::fs::read_dir(scenes_dir()).unwrap() {
        let scene = entry.unwrap().path();
        for (backend, panels) in [("f64", 1), ("f32", 1), ("fixed", 1), ("all", 4)] {
            let out = dir.path().join(format!(
                "{}-{backend}.png",
                scene.file_stem().unwrap().to_str().unwrap()
            ));
            lightcore()
                .arg("render")
                .arg(&scene)
                .args(["--backend", backend, "--size", "100x80", "-o"])
                .arg(&out)
                .assert()
                .success();
            let png = Png::read(&out);
            assert_eq!(
                (png.width, png.height),
                (panels * 100, 80 + 14),
                "{}",
                scene.display()
            );
        }
        count += 1;
    }
    assert!(count >= 3, "examples/scenes holds {count} scenes");
}

/// The scene `shade_matches_the_f64_reference` writes, and its parameters for the reference.
fn reference_scene() -> (String, Vec<LightParams>, [f32; 3], MaterialParams) {
    let lights = vec![
        LightParams::Directional {
            toward: [0.3, 1.0, 0.2],
            color: [0.8, 0.7, 0.6],
        },
        LightParams::Point {
            position: [1.0, 2.0, 1.5],
            color: [3.0, 3.0, 2.0],
            beta: 2,
            g: 2.0,
            range: None,
        },
        LightParams::Spot {
            position: [-1.0, 3.0, 0.5],
            aim: [0.3, -1.0, -0.1],
            color: [2.0, 1.0, 0.5],
            c_in: 0.95,
            c_out: 0.8,
            beta: 1,
            g: 3.0,
            range: None,
        },
        LightParams::DirectionalSpot {
            position: [0.0, 4.0, 0.0],
            aim: [0.0, -1.0, 0.0],
            color: [0.5, 0.5, 1.0],
            c_in: 0.9,
            c_out: 0.7,
        },
        LightParams::Cosine {
            position: [2.0, 1.0, -1.0],
            aim: [-1.0, -0.5, 0.5],
            color: [1.0, 0.2, 0.2],
        },
    ];
    let la = [0.05, 0.05, 0.06];
    let material = MaterialParams {
        diffuse: Some([0.6, 0.5, 0.4]),
        specular: SpecularParams::Blinn {
            ms: [0.5, 0.5, 0.5],
            gamma: 40,
        },
        emission: [0.01, 0.0, 0.0],
        ambient: [0.6, 0.5, 0.4],
    };
    let json = r#"{
        "La": [0.05, 0.05, 0.06],
        "lights": [
            { "type": "directional", "d": [0.3, 1.0, 0.2], "l": [0.8, 0.7, 0.6] },
            { "type": "point", "p": [1.0, 2.0, 1.5], "l": [3.0, 3.0, 2.0], "beta": 2, "g": 2.0 },
            { "type": "spot", "p": [-1.0, 3.0, 0.5], "aim": [0.3, -1.0, -0.1], "l": [2.0, 1.0, 0.5],
              "c_in": 0.95, "c_out": 0.8, "beta": 1, "g": 3.0 },
            { "type": "directional_spot", "p": [0.0, 4.0, 0.0], "aim": [0.0, -1.0, 0.0], "l": [0.5, 0.5, 1.0],
              "c_in": 0.9, "c_out": 0.7 },
            { "type": "cosine", "p": [2.0, 1.0, -1.0], "aim": [-1.0, -0.5, 0.5], "l": [1.0, 0.2, 0.2] }
        ],
        "material": { "md": [0.6, 0.5, 0.4], "specular": "blinn", "ms": [0.5, 0.5, 0.5], "gamma": 40,
                      "Le": [0.01, 0.0, 0.0], "ma": [0.6, 0.5, 0.4] },
        "camera": { "position": [0.0, 1.0, 5.0], "target": [0.0, 0.0, 0.0] },
        "surfaces": []
    }"#;
    (json.to_string(), lights, la, material)
}

/// Random unit vectors and points from a fixed-seed generator.
fn random_points(count: usize) -> Vec<([f32; 3], [f32; 3], [f32; 3])> {
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let unit = move |next: &mut dyn FnMut() -> f64| {
        let z = next() * 2.0 - 1.0;
        let phi = next() * std::f64::consts::TAU;
        let r = (1.0 - z * z).sqrt();
        [(r * phi.cos()) as f32, (r * phi.sin()) as f32, z as f32]
    };
    (0..count)
        .map(|_| {
            let x = [
                (next() * 6.0 - 3.0) as f32,
                (next() * 2.0 - 1.0) as f32,
                (next() * 6.0 - 3.0) as f32,
            ];
            (x, unit(&mut next), unit(&mut next))
        })
        .collect()
}

#[test]
fn shade_matches_the_f64_reference() {
    let dir = tempfile::tempdir().unwrap();
    let (json, lights, la, material) = reference_scene();
    let scene = dir.path().join("scene.json");
    std::fs::write(&scene, json).unwrap();
    let points = random_points(500);
    let points_json: Vec<_> = points
        .iter()
        .map(|(x, n, wr)| serde_json::json!({ "x": x, "n": n, "wr": wr }))
        .collect();
    let points_file = dir.path().join("points.json");
    std::fs::write(&points_file, serde_json::to_string(&points_json).unwrap()).unwrap();
    for backend in ["f64", "f32", "fixed"] {
        let out = lightcore()
            .arg("shade")
            .arg(&scene)
            .arg("--points")
            .arg(&points_file)
            .args(["--backend", backend])
            .assert()
            .success();
        let stdout = String::from_utf8(out.get_output().stdout.clone()).unwrap();
        let lines: Vec<&str> = stdout.lines().collect();
        assert_eq!(lines.len(), points.len());
        for (line, (x, n, wr)) in lines.iter().zip(&points) {
            let v: serde_json::Value = serde_json::from_str(line).unwrap();
            let rgb: [f64; 3] = serde_json::from_value(v["rgb"].clone()).unwrap();
            assert_eq!(
                serde_json::from_value::<[f32; 3]>(v["x"].clone()).unwrap(),
                *x
            );
            let want = reference::shade(
                &lights,
                la,
                &material,
                reference::wide(*x),
                reference::wide(*n),
                reference::wide(*wr),
            );
            let a = amplification(Amplified::Shade(&lights, &material, *x));
            match backend {
                "f64" => assert_eq!(rgb, want),
                "f32" => assert!(
                    F32_BOUND.ratio(rgb, want, a) <= 1.0,
                    "f32 {rgb:?} vs {want:?}"
                ),
                _ => assert!(
                    FX_BOUND.ratio(rgb, want, a) <= 1.0,
                    "fixed {rgb:?} vs {want:?}"
                ),
            }
        }
    }
}

const GOOD: &str = r#"{
    "lights": [ { "type": "spot", "p": [0, 3, 0], "target": [0, 0, 0], "l": [1, 1, 1], "c_in": 0.9, "c_out": 0.8 } ],
    "material": { "md": [0.5, 0.5, 0.5] },
    "camera": { "position": [0, 2, 5], "target": [0, 0, 0] },
    "surfaces": [ { "type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0] } ]
}"#;

/// Each class of bad scene: exit code 2, a message naming the path and the reason, and no
/// output file (an existing one is left as it was).
#[test]
fn bad_scene_files_are_refused_and_nothing_is_written() {
    let cases: Vec<(&str, String, &str)> = vec![
        (
            "syntax error",
            GOOD.replace("\"lights\":", "\"lights\"").to_string(),
            "line",
        ),
        (
            "missing field",
            GOOD.replace("\"c_in\": 0.9, ", ""),
            "lights[0]: missing field `c_in`",
        ),
        (
            "unknown field",
            GOOD.replace("\"md\"", "\"diffuse\""),
            "material.diffuse: unknown field `diffuse`",
        ),
        (
            "unknown light model",
            GOOD.replace("\"spot\"", "\"laser\""),
            "lights[0].type: unknown variant `laser`",
        ),
        (
            "wrong type",
            GOOD.replace("\"c_in\": 0.9", "\"c_in\": \"wide\""),
            "lights[0].c_in: invalid type: string \"wide\"",
        ),
        (
            "wrong type in a light's vector",
            GOOD.replace("\"p\": [0, 3, 0]", "\"p\": \"abc\""),
            "lights[0].p: invalid type",
        ),
        (
            "wrong type in a surface",
            GOOD.replace("\"normal\": [0, 1, 0]", "\"normal\": 7"),
            "surfaces[0].normal: invalid type",
        ),
        (
            "unknown field in a light",
            GOOD.replace("\"c_in\": 0.9", "\"c_inner\": 0.9"),
            "lights[0].c_inner: unknown field `c_inner`",
        ),
        (
            "a light without a type",
            GOOD.replace("\"type\": \"spot\", ", ""),
            "lights[0]: missing field `type`",
        ),
        (
            "a 10 MB unknown field name is not echoed whole",
            GOOD.replace("\"md\"", &format!("\"{}\"", "m".repeat(10_000_000))),
            "bytes in all)",
        ),
        (
            "c_in <= c_out",
            GOOD.replace("\"c_in\": 0.9", "\"c_in\": 0.7"),
            "lights[0].c_in: must be greater than c_out",
        ),
        (
            "beta out of range",
            GOOD.replace("\"c_out\": 0.8", "\"c_out\": 0.8, \"beta\": 3"),
            "lights[0].beta: must be 0, 1 or 2",
        ),
        (
            "negative colour",
            GOOD.replace("\"l\": [1, 1, 1]", "\"l\": [1, -1, 1]"),
            "lights[0].l: must not be negative",
        ),
        (
            "aim and target",
            GOOD.replace(
                "\"target\": [0, 0, 0], \"l\"",
                "\"target\": [0, 0, 0], \"aim\": [0, -1, 0], \"l\"",
            ),
            "lights[0]: give `aim` or `target`, not both",
        ),
        (
            "neither aim nor target",
            GOOD.replace("\"target\": [0, 0, 0], \"l\"", "\"l\""),
            "lights[0]: give `aim` or `target`",
        ),
        (
            "a target on a light that is not aimed",
            GOOD.replace("\"type\": \"spot\"", "\"type\": \"point\"")
                .replace(", \"c_in\": 0.9, \"c_out\": 0.8", ""),
            "lights[0].target: unknown field `target`, expected one of `p`, `l`, `beta`, `g`, `r`",
        ),
        (
            "target at the light's position",
            GOOD.replace("\"target\": [0, 0, 0], \"l\"", "\"target\": [0, 3, 0], \"l\""),
            "lights[0].target: must differ from the light's position `p`",
        ),
        (
            "an unused but invalid exponent",
            GOOD.replace("\"md\": [0.5, 0.5, 0.5]", "\"md\": [0.5, 0.5, 0.5], \"gamma\": 0"),
            "material.gamma: must lie in 1..=1024",
        ),
        (
            "an unused but negative specular colour",
            GOOD.replace("\"md\": [0.5, 0.5, 0.5]", "\"md\": [0.5, 0.5, 0.5], \"ms\": [0, -1, 0]"),
            "material.ms: must not be negative",
        ),
        (
            "1e39 in a surface",
            GOOD.replace("\"point\": [0, 0, 0]", "\"point\": [0, 1e39, 0]"),
            "surfaces[0].point: must be finite",
        ),
        (
            "zero radius",
            GOOD.replace(
                "\"surfaces\": [",
                "\"surfaces\": [ { \"type\": \"sphere\", \"center\": [0, 0, 0], \"radius\": 0 },",
            ),
            "surfaces[0].radius",
        ),
        (
            "too wide for fixed point",
            GOOD.replace("\"l\": [1, 1, 1]", "\"l\": [3000, 1, 1]"),
            "lights[0].l: is out of range for this backend",
        ),
        (
            "exponent",
            GOOD.replace(
                "\"md\": [0.5, 0.5, 0.5]",
                "\"md\": [0.5, 0.5, 0.5], \"specular\": \"phong\", \"gamma\": 0",
            ),
            "material.gamma: must lie in 1..=1024",
        ),
        (
            "area light with a zero radius",
            GOOD.replace(
                "\"lights\": [",
                "\"lights\": [ { \"type\": \"sphere\", \"p\": [0, 3, 0], \"radius\": 0, \"l\": [1, 1, 1] },",
            ),
            "lights[0].radius: must be greater than zero",
        ),
        (
            "quad light with edges not perpendicular",
            GOOD.replace(
                "\"lights\": [",
                "\"lights\": [ { \"type\": \"quad\", \"p\": [0, 3, 0], \"u\": [1, 0, 0], \"v\": [1, 0, 1], \"l\": [1, 1, 1] },",
            ),
            "lights[0].v: must be perpendicular to the other edge",
        ),
        (
            "disk light facing nowhere",
            GOOD.replace(
                "\"lights\": [",
                "\"lights\": [ { \"type\": \"disk\", \"p\": [0, 3, 0], \"facing\": [0, 0, 0], \"radius\": 1, \"l\": [1, 1, 1] },",
            ),
            "lights[0].facing: must not have zero length",
        ),
        (
            "range not positive",
            GOOD.replace("\"c_out\": 0.8", "\"c_out\": 0.8, \"r\": 0"),
            "lights[0].r: must be greater than zero",
        ),
        (
            "hemisphere without up",
            GOOD.replace(
                "\"lights\":",
                "\"hemisphere\": { \"sky\": [1, 1, 1], \"ground\": [0, 0, 0], \"up\": [0, 0, 0] }, \"lights\":",
            ),
            "hemisphere.up: must not have zero length",
        ),
        (
            "hemisphere with a negative colour",
            GOOD.replace(
                "\"lights\":",
                "\"hemisphere\": { \"sky\": [1, 1, 1], \"ground\": [0, -1, 0] }, \"lights\":",
            ),
            "hemisphere.ground: must not be negative",
        ),
        ("empty file", String::new(), "line 1"),
    ];
    let dir = tempfile::tempdir().unwrap();
    for (what, text, expected) in cases {
        let scene = dir.path().join("bad.json");
        std::fs::write(&scene, &text).unwrap();
        let out = dir.path().join("out.png");
        let assert = lightcore()
            .arg("render")
            .arg(&scene)
            .arg("-o")
            .arg(&out)
            .assert()
            .code(2);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert!(
            stderr.contains("bad.json") && stderr.contains(expected),
            "{what}: {stderr}"
        );
        assert!(!out.exists(), "{what}: an output file was left");
        only_files(dir.path(), &["bad.json"]);
        // An existing image is not touched by a failed run.
        std::fs::write(&out, b"previous").unwrap();
        lightcore()
            .arg("render")
            .arg(&scene)
            .arg("-o")
            .arg(&out)
            .assert()
            .code(2);
        assert_eq!(std::fs::read(&out).unwrap(), b"previous");
        std::fs::remove_file(&out).unwrap();
    }
    // A file that does not exist.
    let missing = dir.path().join("missing.json");
    let assert = lightcore()
        .arg("render")
        .arg(&missing)
        .arg("-o")
        .arg(dir.path().join("x.png"))
        .assert()
        .code(2);
    assert!(String::from_utf8_lossy(&assert.get_output().stderr).contains("missing.json"));
    only_files(dir.path(), &["bad.json"]);
}

#[test]
fn bad_points_files_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.json");
    std::fs::write(&scene, GOOD).unwrap();
    for (text, expected) in [
        (
            r#"[{"x": [0, 0, 0], "n": [0, 1, 0]}]"#,
            "[0]: missing field `wr`",
        ),
        (
            r#"[{"x": [0, 0, 0], "n": [0, 1, 0], "wr": [0, 1, 0], "w": 1}]"#,
            "[0].w: unknown field `w`",
        ),
        (r#"{"x": [0, 0, 0]}"#, "invalid type"),
        (
            r#"[{"x": [0, 0], "n": [0, 1, 0], "wr": [0, 1, 0]}]"#,
            "[0].x",
        ),
    ] {
        let points = dir.path().join("points.json");
        std::fs::write(&points, text).unwrap();
        let assert = shade_command(&scene, &points, "f32").assert().code(2);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert!(
            stderr.contains("points.json") && stderr.contains(expected),
            "{text}: {stderr}"
        );
        assert!(assert.get_output().stdout.is_empty());
    }
}

#[test]
fn bad_arguments_are_refused() {
    lightcore()
        .args(["render", "--size", "10", "-o", "x.png"])
        .assert()
        .code(2);
    lightcore()
        .args(["render", "--size", "0x10", "-o", "x.png"])
        .assert()
        .code(2);
    lightcore()
        .args(["render", "--backend", "f16", "-o", "x.png"])
        .assert()
        .code(2);
    assert!(!Path::new("x.png").exists());
}

/// On a terminal, a render that takes more than a second shows progress. `script` (util-linux,
/// essential on Debian) runs the tool with its output on a pseudo-terminal.
#[test]
fn progress_shows_on_a_terminal_for_long_renders() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("big.png");
    let bin = assert_cmd::cargo::cargo_bin("lightcore");
    let scene = scenes_dir().join("studio.json");
    // Big enough to take well over a second in either build profile.
    let (w, h) = if cfg!(debug_assertions) {
        (1200, 900)
    } else {
        (4000, 3000)
    };
    let command = format!(
        "{} render {} --backend all --size {w}x{h} -o {}",
        bin.display(),
        scene.display(),
        out.display()
    );
    let output = std::process::Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .output()
        .expect("`script` runs (package bsdutils)");
    assert!(output.status.success());
    let text = String::from_utf8_lossy(&output.stdout);
    assert!(text.contains("rendering"), "no progress shown: {text}");
    assert_eq!(Png::read(&out).width, 4 * w);
}

/// A small valid scene: one directional light over the floor.
const SMALL_SCENE: &str = r#"{"lights":[{"type":"directional","d":[0,1,0],"l":[1,1,1]}],
"material":{"md":[0.5,0.5,0.5]},"camera":{"position":[0,2,5],"target":[0,0,0]},"surfaces":[]}"#;

#[test]
fn anything_after_the_json_document_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    for (name, tail) in [
        ("second", " {}"),
        ("garbage", "\ngarbage {{{"),
        ("nul", "\0"),
    ] {
        let scene = dir.path().join(format!("{name}.json"));
        std::fs::write(&scene, format!("{SMALL_SCENE}{tail}")).unwrap();
        let out = dir.path().join(format!("{name}.png"));
        let assert = lightcore()
            .arg("render")
            .arg(&scene)
            .args(["--size", "16x12", "-o"])
            .arg(&out)
            .assert()
            .code(2);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert!(stderr.contains("trailing characters"), "{name}: {stderr}");
        assert!(!out.exists(), "{name}: an image was written");
    }
    // White space after the document is fine.
    let scene = dir.path().join("spaces.json");
    std::fs::write(&scene, format!("{SMALL_SCENE}\n\n  ")).unwrap();
    lightcore()
        .arg("render")
        .arg(&scene)
        .args(["--size", "16x12", "-o"])
        .arg(dir.path().join("spaces.png"))
        .assert()
        .success();
}

#[cfg(unix)]
#[test]
fn images_get_the_usual_mode_and_a_replaced_file_keeps_its_own() {
    use std::os::unix::fs::PermissionsExt;
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.json");
    std::fs::write(&scene, SMALL_SCENE).unwrap();
    let render = |out: &Path| {
        lightcore()
            .arg("render")
            .arg(&scene)
            .args(["--size", "16x12", "-o"])
            .arg(out)
            .assert()
            .success();
    };
    let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
    // A new file: as `File::create` makes one here (0666 less this process's umask).
    let probe = dir.path().join("probe");
    std::fs::File::create(&probe).unwrap();
    let new = dir.path().join("new.png");
    render(&new);
    assert_eq!(mode(&new), mode(&probe));
    assert_ne!(mode(&new), 0o600, "tempfile's mode");
    // A replaced file keeps its mode.
    let old = dir.path().join("old.png");
    std::fs::write(&old, b"old").unwrap();
    std::fs::set_permissions(&old, std::fs::Permissions::from_mode(0o640)).unwrap();
    render(&old);
    assert_eq!(mode(&old), 0o640);
    assert_ne!(std::fs::read(&old).unwrap(), b"old");
    only_files(dir.path(), &["scene.json", "probe", "new.png", "old.png"]);
}

#[cfg(unix)]
#[test]
fn only_regular_files_are_written_over() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.json");
    std::fs::write(&scene, SMALL_SCENE).unwrap();
    let target = dir.path().join("target.txt");
    std::fs::write(&target, b"keep me").unwrap();
    let link = dir.path().join("link.png");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let sub = dir.path().join("a-directory.png");
    std::fs::create_dir(&sub).unwrap();
    for out in [&link, &sub, &PathBuf::from("/dev/null")] {
        let assert = lightcore()
            .arg("render")
            .arg(&scene)
            .args(["--size", "16x12", "-o"])
            .arg(out)
            .assert()
            .code(1);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert!(
            stderr.contains("not a regular file"),
            "{}: {stderr}",
            out.display()
        );
    }
    assert!(
        std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(std::fs::read(&target).unwrap(), b"keep me");
    assert!(
        std::fs::metadata("/dev/null")
            .unwrap()
            .file_type()
            .is_char_device_like()
    );
    only_files(
        dir.path(),
        &["scene.json", "target.txt", "link.png", "a-directory.png"],
    );
}

/// `FileTypeExt::is_char_device`, spelled so the test reads.
trait CharDevice {
    fn is_char_device_like(&self) -> bool;
}

#[cfg(unix)]
impl CharDevice for std::fs::FileType {
    fn is_char_device_like(&self) -> bool {
        use std::os::unix::fs::FileTypeExt;
        self.is_char_device()
    }
}

#[test]
fn the_scene_is_never_written_over_and_a_missing_directory_is_found_first() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.json");
    std::fs::write(&scene, SMALL_SCENE).unwrap();
    let assert = lightcore()
        .arg("render")
        .arg(&scene)
        .args(["--size", "16x12", "-o"])
        .arg(&scene)
        .assert()
        .code(1);
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert!(stderr.contains("is the scene file itself"), "{stderr}");
    assert_eq!(std::fs::read_to_string(&scene).unwrap(), SMALL_SCENE);
    // A missing directory: refused at once, before a large render.
    let missing = dir.path().join("no-such-dir").join("out.png");
    let start = std::time::Instant::now();
    let assert = lightcore()
        .arg("render")
        .arg(&scene)
        .args(["--size", "4096x4096", "-o"])
        .arg(&missing)
        .assert()
        .code(1);
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert!(stderr.contains("does not exist"), "{stderr}");
    // Not a timing assertion: a full render of 16 million pixels would print its progress
    // lines and take far longer; the refusal comes before any row is shaded.
    let _ = start;
    only_files(dir.path(), &["scene.json"]);
}

/// `lightcore shade SCENE --points POINTS --backend BACKEND`.
fn shade_command(scene: &Path, points: &Path, backend: &str) -> Command {
    let mut c = lightcore();
    c.arg("shade")
        .arg(scene)
        .arg("--points")
        .arg(points)
        .args(["--backend", backend]);
    c
}

/// The non-empty lines of an output.
fn lines(out: &[u8]) -> usize {
    out.split(|&b| b == b'\n').filter(|l| !l.is_empty()).count()
}

/// Asserts that `dir` holds no file at all (no output, no temporary file).
fn assert_nothing_left(dir: &Path, what: &str) {
    let left: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert!(left.is_empty(), "{what}: left {left:?}");
}

/// A write limit (`ulimit -f`, SIGXFSZ) during the PNG's write: the run fails, and neither the
/// output nor its temporary file is left.
#[test]
fn a_write_limit_leaves_no_temporary_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out.png");
    let bin = assert_cmd::cargo::cargo_bin("lightcore");
    let status = std::process::Command::new("sh")
        .arg("-c")
        .arg("ulimit -f 1 && exec \"$0\" render -o \"$1\" --size 160x120")
        .arg(&bin)
        .arg(&out)
        .stderr(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(
        !status.success(),
        "a 1-block write limit must stop the write"
    );
    assert_nothing_left(dir.path(), "a write limit");
}

/// SIGTERM and SIGINT during a render: exit status 128 + the signal, and no file left.
#[test]
fn a_signal_during_a_render_leaves_no_file_and_exits_with_its_status() {
    let bin = assert_cmd::cargo::cargo_bin("lightcore");
    for (name, number) in [("TERM", 15), ("INT", 2)] {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("out.png");
        let mut child = std::process::Command::new(&bin)
            .args(["render", "-o"])
            .arg(&out)
            .args(["--size", "4000x3000"])
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(std::time::Duration::from_millis(700));
        let killed = std::process::Command::new("kill")
            .arg(format!("-{name}"))
            .arg(child.id().to_string())
            .status()
            .unwrap();
        assert!(killed.success());
        let status = child.wait().unwrap();
        assert_eq!(status.code(), Some(128 + number), "SIG{name}: {status:?}");
        assert_nothing_left(dir.path(), &format!("SIG{name}"));
    }
}

/// `shade` streams its points: a long file is shaded line by line, and a bad point stops it
/// with its path after the lines of the points before it.
#[test]
fn shade_streams_its_points() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.json");
    std::fs::write(&scene, GOOD).unwrap();
    let point = r#"{"x": [0, 0, 0], "n": [0, 1, 0], "wr": [0, 1, 0]}"#;
    let points = dir.path().join("points.json");
    let many = vec![point; 20_000].join(",\n");
    std::fs::write(&points, format!("[{many}]")).unwrap();
    let assert = shade_command(&scene, &points, "fixed").assert().success();
    assert_eq!(lines(&assert.get_output().stdout), 20_000);
    std::fs::write(&points, format!("[{point}, {point}, {{\"x\": [0, 0, 0]}}]")).unwrap();
    let assert = shade_command(&scene, &points, "fixed").assert().code(2);
    let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
    assert!(stderr.contains("[2]: missing field `n`"), "{stderr}");
    assert_eq!(lines(&assert.get_output().stdout), 2);
}

/// `--points -` reads the points from standard input, and `shade` shades in fixed point
/// unless asked otherwise, as `render` does: the same lines as from the file with
/// `--backend fixed`; a bad point on standard input is reported as there.
#[test]
fn shade_reads_points_from_standard_input_in_fixed_point_by_default() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.json");
    std::fs::write(&scene, GOOD).unwrap();
    let text = r#"[{"x": [0, 0, 0], "n": [0, 1, 0], "wr": [0, 1, 0]},
        {"x": [0.5, 0, 0.25], "n": [0, 0.6, 0.8], "wr": [0, 1, 0]}]"#;
    let points = dir.path().join("points.json");
    std::fs::write(&points, text).unwrap();
    let from_file = shade_command(&scene, &points, "fixed").assert().success();
    let from_stdin = lightcore()
        .arg("shade")
        .arg(&scene)
        .args(["--points", "-"])
        .write_stdin(text)
        .assert()
        .success();
    assert_eq!(lines(&from_file.get_output().stdout), 2);
    assert_eq!(
        from_stdin.get_output().stdout,
        from_file.get_output().stdout
    );
    let f32_lines = shade_command(&scene, &points, "f32").assert().success();
    assert_ne!(f32_lines.get_output().stdout, from_file.get_output().stdout);
    let bad = lightcore()
        .arg("shade")
        .arg(&scene)
        .args(["--points", "-"])
        .write_stdin(r#"[{"x": [0, 0, 0]}]"#)
        .assert()
        .code(2);
    let stderr = String::from_utf8(bad.get_output().stderr.clone()).unwrap();
    assert!(
        stderr.contains("standard input") && stderr.contains("missing field `n`"),
        "{stderr}"
    );
}

/// The documented input limits: a scene file over 16 MiB and more than 1024 surfaces are
/// refused with the limit named.
#[test]
fn inputs_beyond_the_limits_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let scene = dir.path().join("scene.json");
    let out = dir.path().join("out.png");
    // Renders `text` as a scene: refused with exit code 2 and a message containing `expected`.
    let refused = |text: String, expected: &str| {
        std::fs::write(&scene, text).unwrap();
        let assert = lightcore()
            .arg("render")
            .arg(&scene)
            .arg("-o")
            .arg(&out)
            .assert()
            .code(2);
        let stderr = String::from_utf8(assert.get_output().stderr.clone()).unwrap();
        assert!(stderr.contains(expected), "{stderr}");
    };
    refused(
        format!("{GOOD}{}", " ".repeat(17 << 20)),
        "at most 16777216 bytes",
    );
    let plane = r#"{ "type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0] }"#;
    let surfaces = vec![plane; 1025].join(", ");
    let many = GOOD.replace(
        r#""surfaces": [ { "type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0] } ]"#,
        &format!("\"surfaces\": [{surfaces}]"),
    );
    assert_ne!(many, GOOD);
    refused(many, "surfaces: at most 1024 surfaces, got 1025");
    assert!(!out.exists());
}
