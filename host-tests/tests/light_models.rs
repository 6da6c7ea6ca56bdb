//! Every light model in both backends against the f64 reference, over the domain.

use lightcore::{Fx, Scalar};
use lightcore_host_tests::domain::{Model, light_case, light_case_with, seeded};
use lightcore_host_tests::measure::{Bound, light_values};
use lightcore_host_tests::reference::{Amplified, amplification};
use lightcore_host_tests::{F32_BOUND, F32_PLAIN, FX_BOUND, FX_PLAIN};
use proptest::prelude::*;

const CASES: u32 = 4000;

/// Directions are held to a tighter bound than intensities, per component.
const F32_DIRECTION: Bound = Bound {
    base: 5e-7,
    per_unit: 0.0,
};
/// See [`F32_DIRECTION`].
const FX_DIRECTION: Bound = Bound {
    base: 2e-5,
    per_unit: 0.0,
};

fn check<S: Scalar>(model: Model, bound: Bound, direction_bound: Bound) {
    let mut runner = proptest::test_runner::TestRunner::new(seeded(CASES));
    runner
        .run(&light_case(model), |(light, x)| {
            let v = light_values::<S>(&light, x);
            let a = amplification(Amplified::Light(&light, x));
            let used = bound.ratio(v.intensity, v.want_intensity, a);
            prop_assert!(
                used <= 1.0,
                "intensity {:?} vs f64 {:?}: {used:.2} of the bound",
                v.intensity,
                v.want_intensity
            );
            let used = direction_bound.ratio(v.direction, v.want_direction, 0.0);
            prop_assert!(
                used <= 1.0,
                "direction {:?} vs f64 {:?}: {used:.2} of the bound",
                v.direction,
                v.want_direction
            );
            // Directions stay unit vectors, intensities non-negative.
            let len2: f64 = v.direction.iter().map(|c| c * c).sum();
            prop_assert!((len2 - 1.0).abs() < 1e-4, "|lx|^2 = {len2}");
            prop_assert!(v.intensity.iter().all(|&c| c >= 0.0));
            Ok(())
        })
        .unwrap();
}

macro_rules! light_tests {
    ($($name:ident: $model:expr, $backend:ty, $bound:expr, $direction:expr;)*) => {$(
        #[test]
        fn $name() {
            check::<$backend>($model, $bound, $direction);
        }
    )*};
}

light_tests! {
    directional_f32: Model::Directional, f32, F32_BOUND, F32_DIRECTION;
    directional_fixed: Model::Directional, Fx, FX_BOUND, FX_DIRECTION;
    point_constant_f32: Model::Point(0), f32, F32_BOUND, F32_DIRECTION;
    point_constant_fixed: Model::Point(0), Fx, FX_BOUND, FX_DIRECTION;
    point_inverse_linear_f32: Model::Point(1), f32, F32_BOUND, F32_DIRECTION;
    point_inverse_linear_fixed: Model::Point(1), Fx, FX_BOUND, FX_DIRECTION;
    point_inverse_squared_f32: Model::Point(2), f32, F32_BOUND, F32_DIRECTION;
    point_inverse_squared_fixed: Model::Point(2), Fx, FX_BOUND, FX_DIRECTION;
    spot_f32: Model::Spot, f32, F32_BOUND, F32_DIRECTION;
    spot_fixed: Model::Spot, Fx, FX_BOUND, FX_DIRECTION;
    directional_spot_f32: Model::DirectionalSpot, f32, F32_BOUND, F32_DIRECTION;
    directional_spot_fixed: Model::DirectionalSpot, Fx, FX_BOUND, FX_DIRECTION;
    cosine_f32: Model::Cosine, f32, F32_BOUND, F32_DIRECTION;
    cosine_fixed: Model::Cosine, Fx, FX_BOUND, FX_DIRECTION;
}

/// The plain f32 bound, without the amplification allowance, holds for every light whose
/// intensity does not hang on a cone.
#[test]
fn f32_plain_bound_without_cones() {
    let plain = F32_PLAIN;
    for model in [
        Model::Directional,
        Model::Point(0),
        Model::Point(1),
        Model::Point(2),
        Model::Cosine,
    ] {
        let mut runner = proptest::test_runner::TestRunner::new(seeded(2000));
        runner
            .run(&light_case(model), |(light, x)| {
                let v = light_values::<f32>(&light, x);
                prop_assert!(plain.ratio(v.intensity, v.want_intensity, 0.0) <= 1.0);
                Ok(())
            })
            .unwrap();
    }
}

/// The plain 2^-9 holds in fixed point for every model over the domain when the light
/// reaching the point is at most 1 before its cone (so `A ≤ 100` for the narrowest cone).
#[test]
fn fixed_plain_bound_for_unit_lights() {
    for model in Model::ALL {
        let mut runner = proptest::test_runner::TestRunner::new(seeded(2000));
        runner
            .run(&light_case_with(model, 1.0), |(light, x)| {
                let v = light_values::<Fx>(&light, x);
                let used = FX_PLAIN.ratio(v.intensity, v.want_intensity, 0.0);
                prop_assert!(used <= 1.0, "{:?} vs {:?}", v.intensity, v.want_intensity);
                Ok(())
            })
            .unwrap();
    }
}
