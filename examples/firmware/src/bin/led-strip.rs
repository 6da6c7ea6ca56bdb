//! The LED strip example (`lightcore-led-strip`) on a Cortex-M0: a scene made at compile time
//! (`new_const`), animated and shaded in integers, written to linear, dithered PWM codes.
//! Prints the checksum of 240 frames, which must equal the host's
//! (`cargo run -p lightcore-led-strip --example checksum`); `scripts/firmware.sh` also checks
//! that this firmware links no soft-float routine.
#![no_std]
#![no_main]

use lightcore_firmware::{print, print_u32};

fn run() -> bool {
    print(b"led strip checksum (240 frames): ");
    print_u32(lightcore_led_strip::checksum(240));
    print(b"\n");
    true
}

lightcore_firmware::firmware_main!(run);
