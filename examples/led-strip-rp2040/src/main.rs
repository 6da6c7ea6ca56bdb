//! A spot light sweeping along a 60-LED WS2812 strip on GPIO16 of an RP2040 board (a
//! Raspberry Pi Pico, say), shaded in fixed point by lightcore: the Cortex-M0+ has no FPU.
//! The frames come from `lightcore-led-strip`; the driver is ws2812-pio, through the
//! `smart-leds` trait.
#![no_std]
#![no_main]

use embedded_hal::timer::CountDown;
use fugit::ExtU32;
use hal::{clocks::Clock, pac, pio::PIOExt};
use panic_halt as _;
use rp2040_hal as hal;
use ws2812_pio::Ws2812;

/// The second-stage bootloader for the Pico's W25Q080 flash.
#[link_section = ".boot2"]
#[used]
pub static BOOT2_FIRMWARE: [u8; 256] = rp2040_boot2::BOOT_LOADER_W25Q080;

/// The Pico's crystal.
const XTAL_FREQ_HZ: u32 = 12_000_000;

/// Stops here for good (the peripherals or the clocks could not be had).
fn halt() -> ! {
    loop {
        cortex_m::asm::wfi();
    }
}

#[hal::entry]
fn main() -> ! {
    let Some(mut pac) = pac::Peripherals::take() else {
        halt()
    };
    let mut watchdog = hal::Watchdog::new(pac.WATCHDOG);
    let Ok(clocks) = hal::clocks::init_clocks_and_plls(
        XTAL_FREQ_HZ,
        pac.XOSC,
        pac.CLOCKS,
        pac.PLL_SYS,
        pac.PLL_USB,
        &mut pac.RESETS,
        &mut watchdog,
    ) else {
        halt()
    };
    let sio = hal::Sio::new(pac.SIO);
    let pins = hal::gpio::Pins::new(
        pac.IO_BANK0,
        pac.PADS_BANK0,
        sio.gpio_bank0,
        &mut pac.RESETS,
    );
    let timer = hal::Timer::new(pac.TIMER, &mut pac.RESETS, &clocks);
    let (mut pio, sm0, _, _, _) = pac.PIO0.split(&mut pac.RESETS);
    let mut strip = Ws2812::new(
        pins.gpio16.into_function(),
        &mut pio,
        sm0,
        clocks.peripheral_clock.freq(),
        timer.count_down(),
    );
    let mut frame_timer = timer.count_down();
    let mut t = 0u32;
    let mut output = lightcore_led_strip::output();
    loop {
        // 50 frames per second.
        frame_timer.start(20.millis());
        let _ = lightcore_led_strip::show(&mut strip, &mut output, t);
        t = t.wrapping_add(1);
        let _ = nb::block!(frame_timer.wait());
    }
}
