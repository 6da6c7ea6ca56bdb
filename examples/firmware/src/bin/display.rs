//! The display example on a Cortex-M4F: the lit sphere drawn through embedded-graphics'
//! `DrawTarget` in RGB565, in fixed point and in f32; prints the fixed-point checksum, which
//! must equal the host's (`cargo run -p lightcore-display --example sphere-png`).
#![no_std]
#![no_main]

use lightcore_firmware::{print, print_u32};

fn run() -> bool {
    let fixed = lightcore_display::frames_checksum::<lightcore::Fx>(64, 64);
    let float = lightcore_display::frames_checksum::<f32>(64, 64);
    print(b"display checksum (64x64, frames [0, 16, 32, 48], fixed point): ");
    print_u32(fixed);
    print(b"\ndisplay checksum (f32): ");
    print_u32(float);
    print(b"\n");
    true
}

lightcore_firmware::firmware_main!(run);
