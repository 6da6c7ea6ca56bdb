//! The golden cases again, logging each result with defmt (over semihosting) instead of
//! plain text: how a firmware logs lightcore's types, which derive `defmt::Format` with the
//! `defmt` feature. Decode the output with `defmt-print -e <this ELF>`.
#![no_std]
#![no_main]

use defmt_semihosting as _;
use lightcore::{Fx, SurfacePoint};
use lightcore_firmware::{check, scene, CASES};

fn run() -> bool {
    let mut passed = 0u32;
    for (i, case) in CASES.iter().enumerate() {
        let o = check(case);
        if let Ok((lights, material)) = scene::<Fx>(case) {
            let p = SurfacePoint::<Fx>::from_f32(case.x, case.n, case.wr);
            let colour = lights.shade(&material, &p);
            defmt::println!(
                "case {=usize}: fixed exact {=bool}, f32 within {=bool}, colour {}",
                i,
                o.fixed_exact,
                o.f32_within,
                colour
            );
        }
        passed += (o.fixed_exact && o.f32_within) as u32;
    }
    defmt::println!(
        "golden cases passed: {=u32} of {=usize}",
        passed,
        CASES.len()
    );
    passed as usize == CASES.len()
}

lightcore_firmware::firmware_main!(run);
