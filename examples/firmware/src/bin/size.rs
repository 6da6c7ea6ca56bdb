//! The size probe: built with `--features probe-fixed` (or `probe-float`) it links what a
//! typical firmware uses of lightcore; built without, the same program minus lightcore. The
//! difference of the two is lightcore's share of flash and RAM.
#![no_std]
#![no_main]

use lightcore_firmware::print_u32;

/// The kind of light the probe's set holds: punctual lights only, or (`probe-light-enum`) any
/// light, which links every light model.
#[cfg(not(feature = "probe-light-enum"))]
#[allow(dead_code)]
type Kind<S> = lightcore::PunctualLight<S>;
#[cfg(feature = "probe-light-enum")]
#[allow(dead_code)]
type Kind<S> = lightcore::Light<S>;

/// Inputs read with volatile loads, so the compiler cannot fold the shading away.
static INPUTS: [f32; 16] = [
    0.0, 3.0, 0.0, 1.0, 0.9, 0.8, 0.95, 0.85, 2.0, 0.1, 0.0, 0.2, 0.0, 1.0, 0.0, 0.6,
];

fn run() -> u32 {
    let mut inputs = [0f32; 16];
    for (i, slot) in inputs.iter_mut().enumerate() {
        // SAFETY: reading an element of a static array.
        *slot = unsafe { core::ptr::read_volatile(INPUTS.as_ptr().add(i)) };
    }
    let acc = inputs[0].to_bits();
    #[cfg(feature = "probe-fixed")]
    let acc = acc ^ lightcore_firmware::size_probe::<lightcore::Fx, Kind<lightcore::Fx>>(&inputs);
    #[cfg(feature = "probe-float")]
    let acc = acc ^ lightcore_firmware::size_probe::<f32, Kind<f32>>(&inputs);
    #[cfg(feature = "probe-const")]
    let acc = acc ^ {
        // The shaded point as Q12.20 bits: x = (0.1, 0, 0.2), n = (0, 1, 0), wr = (0, 0.6, 0.8).
        static BITS: [i32; 9] = [104_858, 0, 209_715, 0, 1 << 20, 0, 0, 629_146, 838_861];
        let mut bits = [0i32; 9];
        for (i, slot) in bits.iter_mut().enumerate() {
            // SAFETY: reading an element of a static array.
            *slot = unsafe { core::ptr::read_volatile(BITS.as_ptr().add(i)) };
        }
        lightcore_firmware::size_probe_const(&bits)
    };
    acc
}

/// Prints the folded result, so that it is used.
fn report() -> bool {
    print_u32(run());
    true
}

lightcore_firmware::firmware_main!(report);
