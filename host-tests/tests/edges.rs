//! The edge policy: bad parameters are refused with an error naming the parameter and the
//! reason; shading accepts anything and returns a finite, non-negative colour.

use lightcore::{
    Blinn, Brdf, Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, Error, Fx,
    Illumination, Lambert, Light, LightModel, LightSet, Material, Parameter, Phong, PointLight,
    Reason, Rgb, Scalar, SpotLight, SurfacePoint, Vec3,
};
use lightcore_host_tests::domain::seeded;
use proptest::prelude::*;

fn refused<T: std::fmt::Debug>(r: Result<T, Error>, parameter: Parameter, reason: Reason) {
    let e = r.expect_err("must be refused");
    assert_eq!((e.parameter, e.reason), (parameter, reason), "{e}");
    // The message names the parameter and the reason.
    let text = e.to_string();
    assert!(
        text.starts_with(parameter.name()) && text.ends_with(reason.describe()),
        "{text}"
    );
}

fn bad_parameters<S: Scalar>() {
    use Parameter as P;
    use Reason as R;
    let ok = [1.0f32; 3];
    let cone = || Cone::<S>::new(0.9, 0.8).unwrap();
    let nan = f32::NAN;
    let inf = f32::INFINITY;
    // Directional light.
    refused(
        DirectionalLight::<S>::new([nan, 0.0, 1.0], ok),
        P::Direction,
        R::NotFinite,
    );
    refused(
        DirectionalLight::<S>::new([0.0, inf, 1.0], ok),
        P::Direction,
        R::NotFinite,
    );
    refused(
        DirectionalLight::<S>::new([0.0; 3], ok),
        P::Direction,
        R::ZeroLength,
    );
    refused(
        DirectionalLight::<S>::new([0.0, 1.0, 0.0], [1.0, -0.1, 0.0]),
        P::LightColor,
        R::Negative,
    );
    refused(
        DirectionalLight::<S>::new([0.0, 1.0, 0.0], [1.0, nan, 0.0]),
        P::LightColor,
        R::NotFinite,
    );
    refused(
        DirectionalLight::<S>::new([0.0, 1.0, 0.0], [3e6, 0.0, 0.0]),
        P::LightColor,
        R::OutOfRange,
    );
    // Decay.
    refused(Decay::<S>::new(3, 1.0), P::Beta, R::NotADecayExponent);
    refused(Decay::<S>::new(2, 0.0), P::TargetDistance, R::NotPositive);
    refused(Decay::<S>::new(2, -1.0), P::TargetDistance, R::NotPositive);
    refused(Decay::<S>::new(1, nan), P::TargetDistance, R::NotFinite);
    refused(Decay::<S>::new(1, inf), P::TargetDistance, R::NotFinite);
    refused(Decay::<S>::new(1, 3e6), P::TargetDistance, R::OutOfRange);
    // Point light.
    refused(
        PointLight::<S>::new([nan, 0.0, 0.0], ok, Decay::CONSTANT),
        P::Position,
        R::NotFinite,
    );
    refused(
        PointLight::<S>::new([0.0, 0.0, 3e6], ok, Decay::CONSTANT),
        P::Position,
        R::OutOfRange,
    );
    refused(
        PointLight::<S>::new([0.0; 3], [-1.0, 0.0, 0.0], Decay::CONSTANT),
        P::LightColor,
        R::Negative,
    );
    // Cone.
    refused(
        Cone::<S>::new(0.8, 0.8),
        P::InnerCosine,
        R::NotAboveOuterCosine,
    );
    refused(
        Cone::<S>::new(0.5, 0.8),
        P::InnerCosine,
        R::NotAboveOuterCosine,
    );
    refused(Cone::<S>::new(nan, 0.8), P::InnerCosine, R::NotFinite);
    refused(Cone::<S>::new(0.9, nan), P::OuterCosine, R::NotFinite);
    refused(Cone::<S>::new(1.5, 0.8), P::InnerCosine, R::NotACosine);
    refused(Cone::<S>::new(0.9, -1.5), P::OuterCosine, R::NotACosine);
    // Spot lights and the cosine light: aim and target.
    refused(
        SpotLight::<S>::new([0.0; 3], [0.0; 3], ok, cone(), Decay::CONSTANT),
        P::Aim,
        R::ZeroLength,
    );
    refused(
        SpotLight::<S>::new([0.0; 3], [nan, 1.0, 0.0], ok, cone(), Decay::CONSTANT),
        P::Aim,
        R::NotFinite,
    );
    refused(
        SpotLight::<S>::aimed_at([1.0; 3], [1.0; 3], ok, cone(), Decay::CONSTANT),
        P::Target,
        R::TargetAtPosition,
    );
    refused(
        SpotLight::<S>::aimed_at([1.0; 3], [inf, 1.0, 1.0], ok, cone(), Decay::CONSTANT),
        P::Target,
        R::NotFinite,
    );
    refused(
        SpotLight::<S>::new(
            [0.0; 3],
            [0.0, -1.0, 0.0],
            [0.0, 0.0, -2.0],
            cone(),
            Decay::CONSTANT,
        ),
        P::LightColor,
        R::Negative,
    );
    refused(
        DirectionalSpotLight::<S>::new([0.0; 3], [0.0; 3], ok, cone()),
        P::Aim,
        R::ZeroLength,
    );
    refused(
        DirectionalSpotLight::<S>::aimed_at([2.0; 3], [2.0; 3], ok, cone()),
        P::Target,
        R::TargetAtPosition,
    );
    refused(
        CosineLight::<S>::new([0.0; 3], [0.0; 3], ok),
        P::Aim,
        R::ZeroLength,
    );
    refused(
        CosineLight::<S>::new([0.0, nan, 0.0], [0.0, 1.0, 0.0], ok),
        P::Position,
        R::NotFinite,
    );
    // BRDFs and material.
    refused(
        Lambert::<S>::new([-0.5, 0.0, 0.0]),
        P::DiffuseColor,
        R::Negative,
    );
    refused(
        Phong::<S>::new([0.5; 3], 0),
        P::Exponent,
        R::ExponentOutOfRange,
    );
    refused(
        Phong::<S>::new([0.5; 3], 1025),
        P::Exponent,
        R::ExponentOutOfRange,
    );
    refused(Blinn::<S>::new([nan; 3], 8), P::SpecularColor, R::NotFinite);
    refused(
        Blinn::<S>::new([0.5; 3], u16::MAX),
        P::Exponent,
        R::ExponentOutOfRange,
    );
    let m = Material::<S>::lambert([0.5; 3]).unwrap();
    refused(m.with_emission([0.0, -1.0, 0.0]), P::Emission, R::Negative);
    refused(
        m.with_ambient([inf, 0.0, 0.0]),
        P::AmbientColor,
        R::NotFinite,
    );
    refused(
        m.with_blinn([0.5; 3], 0),
        P::Exponent,
        R::ExponentOutOfRange,
    );
    // Light set.
    let mut set = LightSet::<S, 2>::new();
    refused(set.set_ambient([-1.0; 3]), P::AmbientLight, R::Negative);
    let sun = DirectionalLight::<S>::new([0.0, 1.0, 0.0], ok).unwrap();
    set.push(sun).unwrap();
    set.push(sun).unwrap();
    refused(set.push(sun), P::LightSet, R::Full);
    assert_eq!(set.len(), 2);
}

#[test]
fn bad_parameters_are_refused_f32() {
    bad_parameters::<f32>();
}

#[test]
fn bad_parameters_are_refused_fixed() {
    bad_parameters::<Fx>();
}

/// What only fixed point refuses: values beyond its range, and cones too narrow for it.
#[test]
fn fixed_point_range_is_enforced() {
    refused(
        PointLight::<Fx>::new([3000.0, 0.0, 0.0], [1.0; 3], Decay::CONSTANT),
        Parameter::Position,
        Reason::OutOfRange,
    );
    refused(
        Lambert::<Fx>::new([2100.0, 0.0, 0.0]),
        Parameter::DiffuseColor,
        Reason::OutOfRange,
    );
    refused(
        Decay::<Fx>::new(2, 2100.0),
        Parameter::TargetDistance,
        Reason::OutOfRange,
    );
    refused(
        Cone::<Fx>::new(0.9, 0.8999),
        Parameter::InnerCosine,
        Reason::ConeTooNarrow,
    );
    // Distinct as f32 numbers, equal once rounded to Q12.20.
    refused(
        Cone::<Fx>::new(0.900_000_1, 0.9),
        Parameter::InnerCosine,
        Reason::ConeTooNarrow,
    );
    // f32 takes them.
    assert!(PointLight::<f32>::new([3000.0, 0.0, 0.0], [1.0; 3], Decay::CONSTANT).is_ok());
    assert!(Cone::<f32>::new(0.9, 0.8999).is_ok());
    // A target distance below fixed point's resolution rounds to zero: refused, not kept as 0.
    refused(
        Decay::<Fx>::new(1, 1e-9),
        Parameter::TargetDistance,
        Reason::NotPositive,
    );
}

#[test]
fn every_reason_and_parameter_has_a_message() {
    use Parameter as P;
    use Reason as R;
    let parameters = [
        P::Direction,
        P::Position,
        P::Target,
        P::Aim,
        P::LightColor,
        P::TargetDistance,
        P::Beta,
        P::InnerCosine,
        P::OuterCosine,
        P::DiffuseColor,
        P::SpecularColor,
        P::Exponent,
        P::Emission,
        P::AmbientColor,
        P::AmbientLight,
        P::LightSet,
        P::Range,
        P::Up,
        P::SkyColor,
        P::GroundColor,
    ];
    let reasons = [
        R::NotFinite,
        R::Negative,
        R::ZeroLength,
        R::OutOfRange,
        R::NotPositive,
        R::NotADecayExponent,
        R::NotAboveOuterCosine,
        R::NotACosine,
        R::ConeTooNarrow,
        R::ExponentOutOfRange,
        R::TargetAtPosition,
        R::Full,
    ];
    let mut names: Vec<_> = parameters.iter().map(|p| p.name()).collect();
    names.sort();
    names.dedup();
    assert_eq!(
        names.len(),
        parameters.len(),
        "parameter names are distinct"
    );
    for r in reasons {
        assert!(!r.describe().is_empty());
    }
}

/// Numbers a sensor or a bug might hand the shader.
fn nasty() -> impl Strategy<Value = f32> {
    prop_oneof![
        Just(f32::NAN),
        Just(f32::INFINITY),
        Just(f32::NEG_INFINITY),
        Just(0.0),
        Just(-0.0),
        Just(f32::MIN_POSITIVE / 4.0), // subnormal
        Just(f32::MAX),
        Just(f32::MIN),
        Just(1e30),
        Just(-1e30),
        Just(5000.0), // beyond fixed point's range
        -3000.0f32..3000.0,
        -2.0f32..2.0,
    ]
}

fn nasty3() -> impl Strategy<Value = [f32; 3]> {
    [nasty(), nasty(), nasty()]
}

/// A light set with one light of each model, strong and close together.
fn every_light<S: Scalar>() -> LightSet<S, 8> {
    let mut set = LightSet::new();
    let cone = Cone::new(0.9, 0.5).unwrap();
    set.set_ambient([0.1; 3]).unwrap();
    set.push(DirectionalLight::new([0.3, 1.0, 0.2], [1.0; 3]).unwrap())
        .unwrap();
    set.push(
        PointLight::new(
            [0.0, 1.0, 0.0],
            [50.0; 3],
            Decay::inverse_squared(10.0).unwrap(),
        )
        .unwrap(),
    )
    .unwrap();
    set.push(
        PointLight::new(
            [0.5, 0.5, 0.0],
            [5.0; 3],
            Decay::inverse_linear(1.0).unwrap(),
        )
        .unwrap(),
    )
    .unwrap();
    set.push(
        SpotLight::aimed_at(
            [0.0, 2.0, 0.0],
            [0.0; 3],
            [20.0; 3],
            cone,
            Decay::inverse_squared(5.0).unwrap(),
        )
        .unwrap(),
    )
    .unwrap();
    set.push(DirectionalSpotLight::aimed_at([0.0, 2.0, 1.0], [0.0; 3], [2.0; 3], cone).unwrap())
        .unwrap();
    set.push(CosineLight::aimed_at([1.0, 2.0, 0.0], [0.0; 3], [3.0; 3]).unwrap())
        .unwrap();
    set
}

fn materials<S: Scalar>() -> [Material<S>; 3] {
    let base = Material::lambert([0.8; 3])
        .unwrap()
        .with_emission([0.05; 3])
        .unwrap()
        .with_ambient([1.0; 3])
        .unwrap();
    [
        base,
        base.with_phong([1.0; 3], 1024).unwrap(),
        base.with_blinn([1.0; 3], 7).unwrap(),
    ]
}

fn finite_non_negative<S: Scalar>(c: Rgb<S>) -> bool {
    [c.r, c.g, c.b].iter().all(|v| {
        let v = v.to_f64();
        v.is_finite() && v >= 0.0
    })
}

proptest! {
    #![proptest_config(seeded(3000))]

    #[test]
    fn shading_accepts_anything_f32(x in nasty3(), n in nasty3(), wr in nasty3()) {
        let set = every_light::<f32>();
        for m in materials::<f32>() {
            let c = set.shade(&m, &SurfacePoint::from_f32(x, n, wr));
            prop_assert!(finite_non_negative(c), "{c:?}");
        }
        for light in set.lights() {
            let lit = light.illuminate(Vec3::from_f32(x));
            prop_assert!(finite_non_negative(lit.intensity));
        }
    }

    #[test]
    fn shading_accepts_anything_fixed(x in nasty3(), n in nasty3(), wr in nasty3()) {
        let set = every_light::<Fx>();
        for m in materials::<Fx>() {
            let c = set.shade(&m, &SurfacePoint::from_f32(x, n, wr));
            prop_assert!(finite_non_negative(c), "{c:?}");
        }
    }
}

/// A point at a positional light's position receives nothing from it, in both backends.
#[test]
fn point_at_the_light_position_receives_nothing() {
    fn check<S: Scalar>() {
        let p = [0.25f32, 1.0, -0.5];
        let cone = Cone::new(0.9, 0.5).unwrap();
        let lights: [Light<S>; 4] = [
            PointLight::new(p, [1.0; 3], Decay::CONSTANT)
                .unwrap()
                .into(),
            SpotLight::new(
                p,
                [0.0, -1.0, 0.0],
                [1.0; 3],
                cone,
                Decay::inverse_squared(1.0).unwrap(),
            )
            .unwrap()
            .into(),
            DirectionalSpotLight::new(p, [0.0, -1.0, 0.0], [1.0; 3], cone)
                .unwrap()
                .into(),
            CosineLight::new(p, [0.0, -1.0, 0.0], [1.0; 3])
                .unwrap()
                .into(),
        ];
        for l in lights {
            assert_eq!(l.illuminate(Vec3::from_f32(p)), Illumination::NONE);
        }
    }
    check::<f32>();
    check::<Fx>();
}

/// A zero normal: Lambert and Blinn give 0; Phong reflects to r = −lx, as documented.
#[test]
fn zero_normal() {
    fn check<S: Scalar>() {
        let zero = Vec3::<S>::ZERO;
        let lx = Vec3::<S>::from_f32([0.0, 0.6, 0.8]);
        let wr = -lx;
        assert_eq!(
            Lambert::<S>::new([1.0; 3])
                .unwrap()
                .reflectance(lx, zero, wr),
            Rgb::BLACK
        );
        assert_eq!(
            Blinn::<S>::new([1.0; 3], 4)
                .unwrap()
                .reflectance(lx, zero, lx),
            Rgb::BLACK
        );
        let phong = Phong::<S>::new([1.0; 3], 4)
            .unwrap()
            .reflectance(lx, zero, wr);
        assert!((phong.r.to_f64() - 1.0).abs() < 1e-5, "{phong:?}");
    }
    check::<f32>();
    check::<Fx>();
}

/// Fixed point saturates rather than wraps: a strong light very close gives the largest value.
#[test]
fn fixed_point_saturates() {
    let mut set = LightSet::<Fx, 4>::new();
    for _ in 0..4 {
        set.push(
            PointLight::new(
                [0.0, 0.01, 0.0],
                [2000.0; 3],
                Decay::inverse_squared(100.0).unwrap(),
            )
            .unwrap(),
        )
        .unwrap();
    }
    let m = Material::<Fx>::lambert([1.0; 3])
        .unwrap()
        .with_blinn([1.0; 3], 1)
        .unwrap();
    let c = set.shade(
        &m,
        &SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
    );
    assert_eq!(c, Rgb::new(Fx::MAX, Fx::MAX, Fx::MAX));
    // Coordinates beyond the range saturate too; the result is still a colour.
    let far = set.shade(
        &m,
        &SurfacePoint::from_f32([1e9, -1e9, 0.0], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
    );
    assert!(finite_non_negative(far));
}

/// f32 saturates its sum at f32::MAX instead of returning infinity.
#[test]
fn f32_sum_saturates_at_max() {
    let mut set = LightSet::<f32, 64>::new();
    for _ in 0..64 {
        set.push(
            PointLight::new(
                [0.0, 1e-6, 0.0],
                [1e6; 3],
                Decay::inverse_squared(1e6).unwrap(),
            )
            .unwrap(),
        )
        .unwrap();
    }
    let m = Material::<f32>::lambert([1e6; 3]).unwrap();
    let c = set.shade(
        &m,
        &SurfacePoint::from_f32([0.0; 3], [0.0, 1.0, 0.0], [0.0, 1.0, 0.0]),
    );
    assert!(finite_non_negative(c));
    assert!(c.r > 1e30, "{c:?}");
}
