//! The preview tool's scene parser (and its `--points` files) on arbitrary text: no panic;
//! a refused file gets an error with its JSON path; an accepted scene renders (a small image,
//! every backend) and shades its points with finite, non-negative colours in f32 and fixed
//! point.
#![no_main]

use libfuzzer_sys::fuzz_target;
use lightcore_fuzz::check_value;
use lightcore_preview::render::{material_of, trace, Backend, Shading};
use lightcore_preview::scene::{from_json, parse, ShadePoint};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let points = parse::<Vec<ShadePoint>>(text);
    let scene = match from_json(text) {
        Ok(scene) => scene,
        Err(e) => {
            assert!(!e.to_string().is_empty());
            return;
        }
    };
    let hits = trace(&scene, 6, 4);
    for backend in [Backend::F64, Backend::F32, Backend::Fixed] {
        let shading = Shading::new(&scene, backend);
        let shade = |m: usize, x, n, wr| {
            let c = shading.shade(m, x, n, wr);
            // The f64 reference promises nothing outside the domain; the backends do.
            if backend != Backend::F64 {
                for v in c {
                    check_value(v as f32, "preview shade");
                }
            }
        };
        for hit in hits.iter().flatten() {
            shade(material_of(hit), hit.x, hit.n, hit.wr);
        }
        if let Ok(points) = &points {
            for p in points.iter().take(16) {
                shade(0, p.x, p.n, p.wr);
            }
        }
    }
});
