//! Prints how close lightcore's area-light approximations come to the rendering integral:
//! for each light and size class, the median, 90th percentile and largest error of the
//! diffuse part (everywhere, and where the light is wholly above the horizon) and of the
//! specular part, as fractions of what the light gives face on (see
//! `lightcore_host_tests::area::sample::face_on`). The figures README and the light models'
//! docs quote; `tests/area_lights.rs` asserts the bounds.
//!
//! `cargo run -p lightcore-host-tests --release --bin area-report [CONFIGS]`

use lightcore_host_tests::area::sample::{SIZES, Shape, measure, quantile};

fn main() {
    let configs: usize = std::env::args()
        .nth(1)
        .map_or(2000, |c| c.parse().expect("CONFIGS is a number"));
    println!(
        "{configs} seeded configurations per row; quadrature 24 x 24 cells of 8 x 8 Gauss points"
    );
    println!("errors as fractions of the light's face-on value: median / 90% / largest");
    println!();
    println!(
        "| light | size | diffuse | diffuse, wholly above the horizon | specular (Phong, Blinn) |"
    );
    println!("| --- | --- | --- | --- | --- |");
    for shape in Shape::ALL {
        for (i, size) in SIZES.into_iter().enumerate() {
            let e = measure(shape, size, configs, 0x5eed_0000 + i as u64, 24);
            let row = |v: &[f64]| {
                format!(
                    "{:.1e} / {:.1e} / {:.1e}",
                    quantile(v, 0.5),
                    quantile(v, 0.9),
                    quantile(v, 1.0)
                )
            };
            println!(
                "| {shape:?} | {:.2} to {:.2} | {} | {} ({} cases) | {} |",
                size.0,
                size.1,
                row(&e.diffuse),
                row(&e.diffuse_above),
                e.diffuse_above.len(),
                row(&e.specular)
            );
        }
    }
}
