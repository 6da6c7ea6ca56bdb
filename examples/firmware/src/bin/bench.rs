//! Instructions per light-shade under QEMU with `-icount shift=0`, read from SysTick (clock
//! source: the core) over 1000 shades, minus the same loop without the shading.
//!
//! Prints `ticks NAME SHADE_TICKS OVERHEAD_TICKS N` lines; `scripts/bench.sh` turns ticks into
//! instructions with the board's factor (one SysTick tick is 40 instructions on mps2-an386 and
//! 62.5 on microbit under icount).
#![no_std]
#![no_main]

use core::hint::black_box;
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::SYST;
use lightcore::{
    Cone, Decay, DirectionalLight, Fx, LightSet, Material, PointLight, Scalar, SpotLight,
    SurfacePoint,
};
#[cfg(feature = "area-lights")]
use lightcore::{DiskLight, QuadLight, SphereLight};
use lightcore_firmware::{print, print_u32};

/// Shades per measurement: 1000, or 200 for the profile (every executed block is logged then).
const N: u32 = if cfg!(feature = "profile") { 200 } else { 1000 };

/// One benchmark case: a light, a material and a point.
fn case<S: Scalar>(which: u8) -> Option<(LightSet<S, 1>, Material<S>)> {
    let mut set = LightSet::new();
    let lambert = Material::lambert([0.8, 0.7, 0.6]).ok()?;
    let m = match which {
        0 => {
            set.push(DirectionalLight::new([0.3, 1.0, 0.2], [1.0; 3]).ok()?)
                .ok()?;
            lambert
        }
        1 => {
            set.push(PointLight::new([0.5, 2.0, 0.5], [2.0; 3], Decay::new(2, 1.5).ok()?).ok()?)
                .ok()?;
            lambert.with_blinn([0.5; 3], 32).ok()?
        }
        3 => {
            // The point light of case 1 with a range, under a hemisphere ambient light.
            let bulb = PointLight::new([0.5, 2.0, 0.5], [2.0; 3], Decay::new(2, 1.5).ok()?).ok()?;
            set.push(bulb.with_range(4.0).ok()?).ok()?;
            set.set_hemisphere_ambient([0.3, 0.4, 0.6], [0.2, 0.15, 0.1], [0.0, 1.0, 0.0])
                .ok()?;
            lambert
                .with_blinn([0.5; 3], 32)
                .ok()?
                .with_ambient([1.0; 3])
                .ok()?
        }
        #[cfg(feature = "area-lights")]
        4 => {
            set.push(SphereLight::new([0.5, 2.0, 0.5], 0.5, [2.0; 3], 1.5).ok()?)
                .ok()?;
            lambert.with_blinn([0.5; 3], 32).ok()?
        }
        #[cfg(feature = "area-lights")]
        5 => {
            let disk = DiskLight::new([0.5, 2.0, 0.5], [0.0, -1.0, 0.0], 0.5, [2.0; 3], 1.5);
            set.push(disk.ok()?).ok()?;
            lambert.with_blinn([0.5; 3], 32).ok()?
        }
        #[cfg(feature = "area-lights")]
        6 => {
            let quad = QuadLight::new(
                [0.5, 2.0, 0.5],
                [1.0, 0.0, 0.0],
                [0.0, 0.0, 0.6],
                [2.0; 3],
                1.5,
            );
            set.push(quad.ok()?).ok()?;
            lambert.with_blinn([0.5; 3], 32).ok()?
        }
        7 => {
            // The spot of case 2 aimed away: the point lies outside its cone, unlit.
            let cone = Cone::new(0.95, 0.8).ok()?;
            let decay = Decay::new(2, 1.5).ok()?;
            let away =
                SpotLight::aimed_at([0.5, 2.0, 0.5], [10.0, 0.0, 0.0], [2.0; 3], cone, decay);
            set.push(away.ok()?).ok()?;
            lambert.with_blinn([0.5; 3], 32).ok()?
        }
        _ => {
            let cone = Cone::new(0.95, 0.8).ok()?;
            set.push(
                SpotLight::aimed_at(
                    [0.5, 2.0, 0.5],
                    [0.0; 3],
                    [2.0; 3],
                    cone,
                    Decay::new(2, 1.5).ok()?,
                )
                .ok()?,
            )
            .ok()?;
            lambert.with_blinn([0.5; 3], 32).ok()?
        }
    };
    Some((set, m))
}

/// Ticks elapsed on the down-counting 24-bit SysTick between two readings.
fn elapsed(start: u32, end: u32) -> u32 {
    start.wrapping_sub(end) & 0x00FF_FFFF
}

fn measure<S: Scalar>(which: u8) -> Option<(u32, u32)> {
    // Opaque to the compiler, as a scene built or loaded at run time is: with the scene known,
    // LLVM folded its light kind and parameters into the loop, or did not, as unrelated code
    // moved (the Cortex-M4F's f32 point light 210 or 232 with the same kernel, 2026-12-24).
    let (lights, material) = black_box(case::<S>(which)?);
    let p = SurfacePoint::<S>::from_f32([0.1, 0.0, -0.2], [0.0, 1.0, 0.0], [0.0, 0.6, 0.8]);
    // The loop with the shading: through `LightSet::shade`, or (feature `prepared`) a
    // `Shader` made once, as a loop over many points (an LED strip's) uses it, with the
    // colour products `l * md`, `l * ms` and the ambient term computed in advance. A build of
    // its own: a firmware holding both paths compiles each differently (the inlining moves).
    #[cfg(feature = "prepared")]
    let shader = lightcore::Shader::new(&lights, &material);
    let t0 = SYST::get_current();
    for _ in 0..N {
        #[cfg(not(feature = "prepared"))]
        black_box(lights.shade(&material, black_box(&p)));
        #[cfg(feature = "prepared")]
        black_box(shader.shade(black_box(&p)));
    }
    let t1 = SYST::get_current();
    // The same loop without it: the overhead to subtract.
    for _ in 0..N {
        black_box(black_box(&p));
    }
    let t2 = SYST::get_current();
    Some((elapsed(t0, t1), elapsed(t1, t2)))
}

fn report(name: &[u8], r: Option<(u32, u32)>) -> bool {
    let Some((shade, overhead)) = r else {
        return false;
    };
    print(b"ticks ");
    print(name);
    print(b" ");
    print_u32(shade);
    print(b" ");
    print_u32(overhead);
    print(b" ");
    print_u32(N);
    print(b"\n");
    true
}

fn run() -> bool {
    let Some(mut p) = cortex_m::Peripherals::take() else {
        return false;
    };
    p.SYST.set_clock_source(SystClkSource::Core);
    p.SYST.set_reload(0x00FF_FFFF);
    p.SYST.clear_current();
    p.SYST.enable_counter();
    if cfg!(feature = "profile") {
        // The profile: only point + Lambert + Blinn, in the backend its goal is about (fixed
        // point on the Cortex-M0, f32 on the Cortex-M4F).
        return if cfg!(target_abi = "eabihf") {
            report(b"point+lambert+blinn_f32", measure::<f32>(1))
        } else {
            report(b"point+lambert+blinn_fixed", measure::<Fx>(1))
        };
    }
    let mut ok = true;
    for (which, name) in [
        (0u8, &b"directional+lambert"[..]),
        (1, b"point+lambert+blinn"),
        (2, b"spot+lambert+blinn"),
        (7, b"spot+lambert+blinn_outside_the_cone"),
        (3, b"ranged-point+hemisphere+lambert+blinn"),
        #[cfg(feature = "area-lights")]
        (4, b"sphere+lambert+blinn"),
        #[cfg(feature = "area-lights")]
        (5, b"disk+lambert+blinn"),
        #[cfg(feature = "area-lights")]
        (6, b"quad+lambert+blinn"),
    ] {
        let mut fixed_name = [0u8; 48];
        let mut float_name = [0u8; 48];
        let (a, b) = (
            label(&mut fixed_name, name, b"_fixed"),
            label(&mut float_name, name, b"_f32"),
        );
        ok &= report(a, measure::<Fx>(which));
        ok &= report(b, measure::<f32>(which));
    }
    ok
}

/// `name` followed by `suffix`, in `buf`.
fn label<'a>(buf: &'a mut [u8; 48], name: &[u8], suffix: &[u8]) -> &'a [u8] {
    let mut len = 0;
    for (slot, &b) in buf.iter_mut().zip(name.iter().chain(suffix)) {
        *slot = b;
        len += 1;
    }
    buf.get(..len).unwrap_or(&[])
}

lightcore_firmware::firmware_main!(run);
