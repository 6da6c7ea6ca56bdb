//! The wasm module's parameter block (examples/wasm/src/block.rs, compiled here as it is
//! there) from arbitrary `f32`s: no panic; a refused block gets an error code and a message
//! that fits the module's buffer; an accepted one shades arbitrary points with finite,
//! non-negative colours in both backends.
#![no_main]

use libfuzzer_sys::arbitrary::Unstructured;
use libfuzzer_sys::fuzz_target;
use lightcore::{Fx, Scalar, SurfacePoint};
use lightcore_fuzz::{check_colour, number, triple};

#[path = "../../../examples/wasm/src/block.rs"]
#[allow(dead_code)]
mod block;

fn run<S: Scalar>(p: &[f32; block::PARAMS], u: &mut Unstructured, backend: &str) {
    match block::scene::<S>(p) {
        Ok((set, material)) => {
            for _ in 0..4 {
                let (Ok(x), Ok(n), Ok(wr)) = (triple(u), triple(u), triple(u)) else {
                    return;
                };
                check_colour(
                    set.shade(&material, &SurfacePoint::from_f32(x, n, wr)),
                    "param block shade",
                );
            }
        }
        Err(refusal) => {
            let mut buf = [0u8; 128];
            let (code, len) = block::describe(&refusal, backend, &mut buf);
            assert!(code != 0 && len > 0 && len <= buf.len());
            assert!(std::str::from_utf8(&buf[..len]).is_ok(), "message is UTF-8");
        }
    }
}

fuzz_target!(|data: &[u8]| {
    let mut u = Unstructured::new(data);
    let mut p = [0.0f32; block::PARAMS];
    // The small integer fields (types, counts, exponents) are drawn as such half the time,
    // so that the fuzzer reaches accepted scenes and shading.
    for (i, slot) in p.iter_mut().enumerate() {
        let Ok(v) = number(&mut u) else { break };
        let small = matches!(i, 6 | 10 | 17) || (i >= 18 && (i - 18) % 16 == 0);
        *slot = if small && u.arbitrary().unwrap_or(false) {
            f32::from(u.arbitrary::<u8>().unwrap_or(0) % 10)
        } else {
            v
        };
    }
    run::<f32>(&p, &mut u, "f32");
    run::<Fx>(&p, &mut u, "fixed point");
});
