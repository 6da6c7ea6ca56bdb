//! The checksum of the strip's first 240 frames on the host, to compare with the firmware's
//! (`scripts/firmware.sh` runs both).
fn main() {
    println!(
        "led strip checksum (240 frames): {}",
        lightcore_led_strip::checksum(240)
    );
}
