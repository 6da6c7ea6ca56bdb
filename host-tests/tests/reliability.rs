//! The bad-input table of docs/RELIABILITY.md: one test per row (the rows not here name their
//! test in `edges.rs`, the preview's `tests/cli.rs` or the wasm module's Node tests).
//!
//! Every number parameter of every constructor is a "slot": a closure that puts one value
//! into one place of an otherwise valid light or material and builds a small scene from it.
//! The tests feed each slot each class of bad number and assert what RELIABILITY.md says:
//! refused with this parameter and this reason, or accepted, in which case shading the scene
//! at a few points (the light's own position among them) gives finite, non-negative colours.

use lightcore::{
    Blinn, Brdf, Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, DiskLight,
    Error, Fx, Lambert, Light, LightModel, LightSet, Material, Parameter, Phong, PointLight,
    QuadLight, Reason, Rgb, Scalar, SphereLight, SpotLight, SurfacePoint, Vec3,
};

type Scene<S> = (LightSet<S, 2>, Material<S>);

/// What a number in this place means.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    /// A light's position `p`.
    Point,
    /// A direction (toward a directional light, or a spot's aim): any length.
    Direction,
    /// The point a spot is aimed at.
    Target,
    /// A colour or intensity.
    Colour,
    /// The target distance `g`.
    Distance,
    /// `c_in` or `c_out`.
    Cosine,
    /// A point or spot light's range `r`, or an area light's radius `R`: a length.
    Range,
    /// A quad light's edge: a vector whose length matters (zero is refused).
    Edge,
}

struct Slot<S: Scalar> {
    what: &'static str,
    kind: Kind,
    parameter: Parameter,
    build: fn(f32) -> Result<Scene<S>, Error>,
}

const OK: [f32; 3] = [1.0; 3];
const UP: [f32; 3] = [0.0, 1.0, 0.0];
const DOWN: [f32; 3] = [0.0, -1.0, 0.0];
const ABOVE: [f32; 3] = [0.0, 2.0, 0.0];
/// A quad light's edges: `u × v` points down, toward the points shaded.
const QUAD_U: [f32; 3] = [1.0, 0.0, 0.0];
const QUAD_V: [f32; 3] = [0.0, 0.0, 1.0];

fn lit<S: Scalar>(light: Result<impl Into<Light<S>>, Error>) -> Result<Scene<S>, Error> {
    let mut set = LightSet::new();
    set.push(light?).expect("room for one light");
    Ok((set, Material::lambert([0.8; 3])?.with_blinn([0.5; 3], 16)?))
}

fn with_material<S: Scalar>(m: Result<Material<S>, Error>) -> Result<Scene<S>, Error> {
    let mut set = LightSet::new();
    set.push(PointLight::new(ABOVE, OK, Decay::inverse_squared(1.0)?)?)
        .expect("room for one light");
    Ok((set, m?))
}

fn cone<S: Scalar>() -> Cone<S> {
    Cone::new(0.9, -0.75).expect("a valid cone")
}

fn x(v: f32, rest: [f32; 3]) -> [f32; 3] {
    [v, rest[1], rest[2]]
}

/// Every number parameter of every constructor (for vectors, their x component).
fn slots<S: Scalar>() -> Vec<Slot<S>> {
    use Kind as K;
    use Parameter as P;
    let slot = |what, kind, parameter, build| Slot {
        what,
        kind,
        parameter,
        build,
    };
    vec![
        slot("directional toward", K::Direction, P::Direction, |v| {
            lit(DirectionalLight::new(x(v, UP), OK))
        }),
        slot("directional colour", K::Colour, P::LightColor, |v| {
            lit(DirectionalLight::new(UP, x(v, OK)))
        }),
        slot("point position", K::Point, P::Position, |v| {
            lit(PointLight::new(x(v, ABOVE), OK, Decay::CONSTANT))
        }),
        slot("point colour", K::Colour, P::LightColor, |v| {
            lit(PointLight::new(ABOVE, x(v, OK), Decay::CONSTANT))
        }),
        slot("point g", K::Distance, P::TargetDistance, |v| {
            lit(PointLight::new(ABOVE, OK, Decay::inverse_squared(v)?))
        }),
        slot("spot position", K::Point, P::Position, |v| {
            lit(SpotLight::new(
                x(v, ABOVE),
                DOWN,
                OK,
                cone(),
                Decay::CONSTANT,
            ))
        }),
        slot("spot aim", K::Direction, P::Aim, |v| {
            lit(SpotLight::new(
                ABOVE,
                x(v, DOWN),
                OK,
                cone(),
                Decay::CONSTANT,
            ))
        }),
        slot("spot target", K::Target, P::Target, |v| {
            lit(SpotLight::aimed_at(
                ABOVE,
                [v, 0.0, 0.0],
                OK,
                cone(),
                Decay::CONSTANT,
            ))
        }),
        slot("spot colour", K::Colour, P::LightColor, |v| {
            lit(SpotLight::new(
                ABOVE,
                DOWN,
                x(v, OK),
                cone(),
                Decay::CONSTANT,
            ))
        }),
        slot("spot c_in", K::Cosine, P::InnerCosine, |v| {
            lit(SpotLight::new(
                ABOVE,
                DOWN,
                OK,
                Cone::new(v, -0.75)?,
                Decay::CONSTANT,
            ))
        }),
        slot("spot c_out", K::Cosine, P::OuterCosine, |v| {
            lit(SpotLight::new(
                ABOVE,
                DOWN,
                OK,
                Cone::new(0.9, v)?,
                Decay::CONSTANT,
            ))
        }),
        slot("spot g", K::Distance, P::TargetDistance, |v| {
            lit(SpotLight::new(
                ABOVE,
                DOWN,
                OK,
                cone(),
                Decay::inverse_linear(v)?,
            ))
        }),
        slot("directional spot position", K::Point, P::Position, |v| {
            lit(DirectionalSpotLight::new(x(v, ABOVE), DOWN, OK, cone()))
        }),
        slot("directional spot aim", K::Direction, P::Aim, |v| {
            lit(DirectionalSpotLight::new(ABOVE, x(v, DOWN), OK, cone()))
        }),
        slot("directional spot target", K::Target, P::Target, |v| {
            lit(DirectionalSpotLight::aimed_at(
                ABOVE,
                [v, 0.0, 0.0],
                OK,
                cone(),
            ))
        }),
        slot("directional spot colour", K::Colour, P::LightColor, |v| {
            lit(DirectionalSpotLight::new(ABOVE, DOWN, x(v, OK), cone()))
        }),
        slot("directional spot c_in", K::Cosine, P::InnerCosine, |v| {
            lit(DirectionalSpotLight::new(
                ABOVE,
                DOWN,
                OK,
                Cone::new(v, -0.75)?,
            ))
        }),
        slot("directional spot c_out", K::Cosine, P::OuterCosine, |v| {
            lit(DirectionalSpotLight::new(
                ABOVE,
                DOWN,
                OK,
                Cone::new(0.9, v)?,
            ))
        }),
        slot("cosine position", K::Point, P::Position, |v| {
            lit(CosineLight::new(x(v, ABOVE), DOWN, OK))
        }),
        slot("cosine aim", K::Direction, P::Aim, |v| {
            lit(CosineLight::new(ABOVE, x(v, DOWN), OK))
        }),
        slot("cosine target", K::Target, P::Target, |v| {
            lit(CosineLight::aimed_at(ABOVE, [v, 0.0, 0.0], OK))
        }),
        slot("cosine colour", K::Colour, P::LightColor, |v| {
            lit(CosineLight::new(ABOVE, DOWN, x(v, OK)))
        }),
        slot("point range r", K::Range, P::Range, |v| {
            lit(PointLight::new(ABOVE, OK, Decay::CONSTANT)?.with_range(v))
        }),
        slot("spot range r", K::Range, P::Range, |v| {
            lit(SpotLight::new(ABOVE, DOWN, OK, cone(), Decay::CONSTANT)?.with_range(v))
        }),
        slot("sphere centre", K::Point, P::Position, |v| {
            lit(SphereLight::new(x(v, ABOVE), 0.5, OK, 1.0))
        }),
        slot("sphere radius R", K::Range, P::Radius, |v| {
            lit(SphereLight::new(ABOVE, v, OK, 1.0))
        }),
        slot("sphere colour", K::Colour, P::LightColor, |v| {
            lit(SphereLight::new(ABOVE, 0.5, x(v, OK), 1.0))
        }),
        slot("sphere g", K::Distance, P::TargetDistance, |v| {
            lit(SphereLight::new(ABOVE, 0.5, OK, v))
        }),
        slot("disk centre", K::Point, P::Position, |v| {
            lit(DiskLight::new(x(v, ABOVE), DOWN, 0.5, OK, 1.0))
        }),
        slot("disk facing", K::Direction, P::Facing, |v| {
            lit(DiskLight::new(ABOVE, x(v, DOWN), 0.5, OK, 1.0))
        }),
        slot("disk radius R", K::Range, P::Radius, |v| {
            lit(DiskLight::new(ABOVE, DOWN, v, OK, 1.0))
        }),
        slot("disk colour", K::Colour, P::LightColor, |v| {
            lit(DiskLight::new(ABOVE, DOWN, 0.5, x(v, OK), 1.0))
        }),
        slot("disk g", K::Distance, P::TargetDistance, |v| {
            lit(DiskLight::new(ABOVE, DOWN, 0.5, OK, v))
        }),
        slot("quad centre", K::Point, P::Position, |v| {
            lit(QuadLight::new(x(v, ABOVE), QUAD_U, QUAD_V, OK, 1.0))
        }),
        slot("quad edge u", K::Edge, P::EdgeU, |v| {
            lit(QuadLight::new(ABOVE, [v, 0.0, 0.0], QUAD_V, OK, 1.0))
        }),
        slot("quad edge v", K::Edge, P::EdgeV, |v| {
            lit(QuadLight::new(ABOVE, QUAD_U, [0.0, 0.0, v], OK, 1.0))
        }),
        slot("quad colour", K::Colour, P::LightColor, |v| {
            lit(QuadLight::new(ABOVE, QUAD_U, QUAD_V, x(v, OK), 1.0))
        }),
        slot("quad g", K::Distance, P::TargetDistance, |v| {
            lit(QuadLight::new(ABOVE, QUAD_U, QUAD_V, OK, v))
        }),
        slot("hemisphere sky", K::Colour, P::SkyColor, |v| {
            let (mut set, m) = with_material(Material::lambert(OK))?;
            set.set_hemisphere_ambient(x(v, OK), OK, UP)?;
            Ok((set, m))
        }),
        slot("hemisphere ground", K::Colour, P::GroundColor, |v| {
            let (mut set, m) = with_material(Material::lambert(OK))?;
            set.set_hemisphere_ambient(OK, x(v, OK), UP)?;
            Ok((set, m))
        }),
        slot("hemisphere up", K::Direction, P::Up, |v| {
            let (mut set, m) = with_material(Material::lambert(OK))?;
            set.set_hemisphere_ambient(OK, OK, x(v, UP))?;
            Ok((set, m))
        }),
        slot("Lambert md", K::Colour, P::DiffuseColor, |v| {
            with_material(Material::lambert(x(v, OK)))
        }),
        slot("Phong ms", K::Colour, P::SpecularColor, |v| {
            with_material(Material::lambert(OK).and_then(|m| m.with_phong(x(v, OK), 8)))
        }),
        slot("Blinn ms", K::Colour, P::SpecularColor, |v| {
            with_material(Material::lambert(OK).and_then(|m| m.with_blinn(x(v, OK), 8)))
        }),
        slot("emission Le", K::Colour, P::Emission, |v| {
            with_material(Material::lambert(OK).and_then(|m| m.with_emission(x(v, OK))))
        }),
        slot("ambient colour ma", K::Colour, P::AmbientColor, |v| {
            with_material(Material::lambert(OK).and_then(|m| m.with_ambient(x(v, OK))))
        }),
        slot("ambient light La", K::Colour, P::AmbientLight, |v| {
            let (mut set, m) = with_material(Material::lambert(OK))?;
            set.set_ambient(x(v, OK))?;
            Ok((set, m))
        }),
    ]
}

/// Points to shade an accepted scene at: the light's position, under it, far away.
fn points<S: Scalar>() -> [SurfacePoint<S>; 4] {
    let v = |x: [f32; 3], n: [f32; 3], wr: [f32; 3]| SurfacePoint::from_f32(x, n, wr);
    [
        v(ABOVE, UP, UP),
        v([0.0; 3], UP, UP),
        v([0.3, 0.0, -0.2], [0.0, 0.6, 0.8], [0.0, 0.8, 0.6]),
        v([1e6, -1e6, 0.0], UP, DOWN),
    ]
}

fn finite_non_negative<S: Scalar>(c: Rgb<S>) -> bool {
    [c.r, c.g, c.b].iter().all(|v| {
        let x = v.to_f64();
        x.is_finite() && x >= 0.0
    })
}

/// Feeds `value` to every slot; `expect` says, per kind, refused with which reason (`Some`)
/// or accepted (`None`). Accepted scenes must shade to finite, non-negative colours.
fn feed<S: Scalar>(value: f32, expect: impl Fn(Kind) -> Option<Reason>) {
    for slot in slots::<S>() {
        let got = (slot.build)(value);
        match (expect(slot.kind), got) {
            (Some(reason), Err(e)) => {
                assert_eq!(
                    (e.parameter, e.reason),
                    (slot.parameter, reason),
                    "{} = {value:e}: {e}",
                    slot.what
                );
                let text = e.to_string();
                assert!(
                    text.starts_with(slot.parameter.name()) && text.ends_with(reason.describe())
                );
            }
            (None, Ok((set, m))) => {
                for p in points::<S>() {
                    let c = set.shade(&m, &p);
                    assert!(finite_non_negative(c), "{} = {value:e}: {c:?}", slot.what);
                }
            }
            (want, got) => panic!(
                "{} = {value:e}: wanted {want:?}, got {:?}",
                slot.what,
                got.map(|_| "accepted")
            ),
        }
    }
}

fn both(value: f32, expect: impl Fn(Kind) -> Option<Reason> + Copy) {
    feed::<f32>(value, expect);
    feed::<Fx>(value, expect);
}

#[test]
fn nan_in_every_parameter_is_refused_as_not_finite() {
    both(f32::NAN, |_| Some(Reason::NotFinite));
    both(-f32::NAN, |_| Some(Reason::NotFinite));
}

#[test]
fn infinities_in_every_parameter_are_refused_as_not_finite() {
    both(f32::INFINITY, |_| Some(Reason::NotFinite));
    both(f32::NEG_INFINITY, |_| Some(Reason::NotFinite));
}

#[test]
fn huge_numbers_in_every_parameter_are_refused_or_normalised() {
    for huge in [1e7, 1e30, f32::MAX] {
        both(huge, |kind| match kind {
            Kind::Point | Kind::Colour | Kind::Distance | Kind::Range | Kind::Edge => {
                Some(Reason::OutOfRange)
            }
            Kind::Cosine => Some(Reason::NotACosine),
            // A direction may have any length; a far target is a direction too.
            Kind::Direction | Kind::Target => None,
        });
    }
    // Negative: a position out of range, a direction fine, a colour negative.
    both(-1e30, |kind| match kind {
        Kind::Point | Kind::Distance | Kind::Range | Kind::Edge => Some(Reason::OutOfRange),
        Kind::Colour => Some(Reason::Negative),
        Kind::Cosine => Some(Reason::NotACosine),
        Kind::Direction | Kind::Target => None,
    });
    // A huge direction normalises exactly (it is scaled to a largest component of 1 first).
    for h in [1e30f32, f32::MAX] {
        let f = DirectionalLight::<f32>::new([h, h, 0.0], OK).unwrap();
        let x = Fx::from_f32(std::f32::consts::FRAC_1_SQRT_2);
        assert!((f.direction().x - std::f32::consts::FRAC_1_SQRT_2).abs() < 1e-7);
        let d = DirectionalLight::<Fx>::new([h, h, 0.0], OK)
            .unwrap()
            .direction();
        assert!((d.x.to_f64() - x.to_f64()).abs() < 4e-6, "{d:?}");
    }
}

#[test]
fn subnormal_numbers_in_every_parameter_are_accepted_as_the_tiny_values_they_are() {
    for sub in [1e-40f32, f32::MIN_POSITIVE / 4.0, f32::from_bits(1)] {
        assert!(sub.is_subnormal());
        // f32 keeps a subnormal target distance (the light then fades at once); fixed point
        // rounds it to 0, which is refused as not positive rather than kept as a zero.
        // A range below the smallest distance is refused as out of range in both.
        // A quad's edge that short has no direction: zero length.
        feed::<f32>(sub, |kind| match kind {
            Kind::Range => Some(Reason::OutOfRange),
            Kind::Edge => Some(Reason::ZeroLength),
            _ => None,
        });
        feed::<Fx>(sub, |kind| match kind {
            Kind::Distance => Some(Reason::NotPositive),
            Kind::Range => Some(Reason::OutOfRange),
            Kind::Edge => Some(Reason::ZeroLength),
            _ => None,
        });
        // Negative subnormals: colours are negative, distances and ranges not positive.
        both(-sub, |kind| match kind {
            Kind::Colour => Some(Reason::Negative),
            Kind::Distance | Kind::Range => Some(Reason::NotPositive),
            Kind::Edge => Some(Reason::ZeroLength),
            _ => None,
        });
    }
    // A direction made only of subnormals still normalises (scaled before squaring).
    let d = DirectionalLight::<f32>::new([1e-40, 0.0, 0.0], OK)
        .unwrap()
        .direction();
    assert_eq!(d, Vec3::new(1.0, 0.0, 0.0));
    let d = DirectionalLight::<Fx>::new([0.0, 0.0, -1e-40], OK)
        .unwrap()
        .direction();
    assert_eq!(d, Vec3::new(Fx::ZERO, Fx::ZERO, -Fx::ONE));
}

#[test]
fn zero_length_directions_are_refused() {
    fn check<S: Scalar>() {
        for zero in [[0.0f32; 3], [-0.0, 0.0, -0.0]] {
            let e = DirectionalLight::<S>::new(zero, OK).unwrap_err();
            assert_eq!(
                (e.parameter, e.reason),
                (Parameter::Direction, Reason::ZeroLength)
            );
            let e = SpotLight::<S>::new(ABOVE, zero, OK, cone(), Decay::CONSTANT).unwrap_err();
            assert_eq!(
                (e.parameter, e.reason),
                (Parameter::Aim, Reason::ZeroLength)
            );
            let e = DirectionalSpotLight::<S>::new(ABOVE, zero, OK, cone()).unwrap_err();
            assert_eq!(
                (e.parameter, e.reason),
                (Parameter::Aim, Reason::ZeroLength)
            );
            let e = CosineLight::<S>::new(ABOVE, zero, OK).unwrap_err();
            assert_eq!(
                (e.parameter, e.reason),
                (Parameter::Aim, Reason::ZeroLength)
            );
        }
        // Aimed at its own position: no direction at all.
        let e = CosineLight::<S>::aimed_at(ABOVE, ABOVE, OK).unwrap_err();
        assert_eq!(
            (e.parameter, e.reason),
            (Parameter::Target, Reason::TargetAtPosition)
        );
    }
    check::<f32>();
    check::<Fx>();
}

#[test]
fn non_unit_directions_are_normalised_and_non_unit_normals_are_clamped() {
    fn check<S: Scalar>() {
        let near = |a: Vec3<S>, b: [f64; 3]| {
            let a = [a.x.to_f64(), a.y.to_f64(), a.z.to_f64()];
            (0..3).all(|i| (a[i] - b[i]).abs() < 4e-6)
        };
        // Light directions of any length are normalised by the constructors.
        let d = DirectionalLight::<S>::new([0.0, 5.0, 0.0], OK).unwrap();
        assert!(near(d.direction(), [0.0, 1.0, 0.0]));
        let s = SpotLight::<S>::new(ABOVE, [3.0, -4.0, 0.0], OK, cone(), Decay::CONSTANT).unwrap();
        assert!(near(s.axis(), [-0.6, 0.8, 0.0]), "{:?}", s.axis());
        let c = CosineLight::<S>::new(ABOVE, [0.0, -0.001, 0.0], OK).unwrap();
        assert!(near(c.axis(), [0.0, 1.0, 0.0]));
        // Surface normals are taken as given (normalising is the caller's; see
        // `Vec3::normalize_or_zero`): a long normal cannot lift the cosine above 1, and a
        // short one only dims, so the colour stays finite, non-negative and bounded by md.
        let lambert = Lambert::<S>::new([0.8; 3]).unwrap();
        let lx = Vec3::<S>::from_f32([0.0, 0.6, 0.8]);
        let long = Vec3::<S>::from_f32([0.0, 30.0, 0.0]);
        let r = lambert.reflectance(lx, long, lx);
        assert_eq!(r, lambert.color(), "clamp(lx . n) = 1");
        let short = Vec3::<S>::from_f32([0.0, 0.5, 0.0]);
        let r = lambert.reflectance(lx, short, lx);
        assert!((r.r.to_f64() - 0.8 * 0.3).abs() < 1e-5, "{r:?}");
        let unit = long.normalize_or_zero();
        assert!(near(unit, [0.0, 1.0, 0.0]));
    }
    check::<f32>();
    check::<Fx>();
}

#[test]
fn negative_colours_are_refused_in_every_colour_parameter() {
    both(-0.5, |kind| match kind {
        Kind::Colour => Some(Reason::Negative),
        Kind::Distance | Kind::Range => Some(Reason::NotPositive),
        _ => None,
    });
    // Minus zero is zero, not negative: accepted everywhere but as a target distance, a
    // range or radius, or a quad's edge (then of zero length). A negative edge flips the quad.
    both(-0.0, |kind| match kind {
        Kind::Distance | Kind::Range => Some(Reason::NotPositive),
        Kind::Edge => Some(Reason::ZeroLength),
        _ => None,
    });
}

#[test]
fn cones_with_c_in_not_above_c_out_are_refused() {
    fn check<S: Scalar>() {
        for (c_in, c_out) in [(0.8, 0.8), (0.5, 0.8), (-1.0, 1.0), (0.0, -0.0)] {
            let e = Cone::<S>::new(c_in, c_out).unwrap_err();
            assert_eq!(
                (e.parameter, e.reason),
                (Parameter::InnerCosine, Reason::NotAboveOuterCosine),
                "({c_in}, {c_out})"
            );
        }
    }
    check::<f32>();
    check::<Fx>();
}

#[test]
fn cones_too_narrow_for_the_backend_are_refused_and_narrow_ones_stay_bounded() {
    // 1 / (c_in - c_out) must fit the backend: up to 2^20 in f32, 2047 in fixed point.
    let one_ulp = f32::from_bits(0.9f32.to_bits() - 1);
    let e = Cone::<f32>::new(0.9, one_ulp).unwrap_err();
    assert_eq!(
        (e.parameter, e.reason),
        (Parameter::InnerCosine, Reason::ConeTooNarrow)
    );
    let e = Cone::<Fx>::new(0.9, 0.9 - 4e-4).unwrap_err();
    assert_eq!(
        (e.parameter, e.reason),
        (Parameter::InnerCosine, Reason::ConeTooNarrow)
    );
    fn bounded<S: Scalar>(width: f32) {
        let cone = Cone::<S>::new(0.9, 0.9 - width).expect("wide enough for the backend");
        for k in 0..=2000 {
            let c = -1.0 + k as f32 / 1000.0;
            let f = cone.factor(S::from_f32(c)).to_f64();
            assert!((0.0..=1.0).contains(&f), "width {width}, cos {c}: {f}");
        }
        let spot = SpotLight::<S>::new(ABOVE, DOWN, [100.0; 3], cone, Decay::CONSTANT).unwrap();
        for p in points::<S>() {
            let lit = spot.illuminate(p.position);
            assert!(finite_non_negative(lit.intensity));
            assert!(lit.intensity.r.to_f64() <= 100.0);
        }
    }
    bounded::<f32>(2e-6);
    bounded::<Fx>(1e-3);
}

#[test]
fn target_distances_not_positive_are_refused() {
    fn check<S: Scalar>() {
        for g in [0.0, -0.0, -1.0, -1e-40] {
            for beta in 0..=2 {
                let e = Decay::<S>::new(beta, g).unwrap_err();
                assert_eq!(
                    (e.parameter, e.reason),
                    (Parameter::TargetDistance, Reason::NotPositive),
                    "g = {g}"
                );
            }
        }
    }
    check::<f32>();
    check::<Fx>();
}

#[test]
fn decay_and_specular_exponents_out_of_range_are_refused() {
    fn check<S: Scalar>() {
        for beta in 0..=u8::MAX {
            match Decay::<S>::new(beta, 1.0) {
                Ok(d) => assert!(beta <= 2 && d.beta() == beta),
                Err(e) => {
                    assert!(beta > 2);
                    assert_eq!(
                        (e.parameter, e.reason),
                        (Parameter::Beta, Reason::NotADecayExponent)
                    );
                }
            }
        }
        for gamma in 0..=u16::MAX {
            let ok = (1..=lightcore::MAX_EXPONENT).contains(&gamma);
            for r in [
                Phong::<S>::new([0.5; 3], gamma).map(|b| b.exponent()),
                Blinn::<S>::new([0.5; 3], gamma).map(|b| b.exponent()),
            ] {
                match r {
                    Ok(g) => assert!(ok && g == gamma),
                    Err(e) => {
                        assert!(!ok, "gamma {gamma}");
                        assert_eq!(
                            (e.parameter, e.reason),
                            (Parameter::Exponent, Reason::ExponentOutOfRange)
                        );
                    }
                }
            }
        }
    }
    check::<f32>();
    check::<Fx>();
}

#[test]
fn points_behind_a_spot_or_a_cosine_light_receive_nothing() {
    fn check<S: Scalar>() {
        let cone = Cone::<S>::new(0.9, 0.5).unwrap();
        let lights: [Light<S>; 3] = [
            SpotLight::new(ABOVE, DOWN, [5.0; 3], cone, Decay::CONSTANT)
                .unwrap()
                .into(),
            DirectionalSpotLight::new(ABOVE, DOWN, [5.0; 3], cone)
                .unwrap()
                .into(),
            CosineLight::new(ABOVE, DOWN, [5.0; 3]).unwrap().into(),
        ];
        // Above the light (behind it) and level with it; for the spots, also in front but
        // just outside the cone (cos = 0.447 < c_out = 0.5).
        let behind = [[0.0, 3.0, 0.0], [0.1, 50.0, -0.1], [1.0, 2.0, 0.0]];
        let outside = [2.0, 1.0, 0.0];
        for (k, l) in lights.into_iter().enumerate() {
            let is_spot = k < 2;
            for x in behind.into_iter().chain(is_spot.then_some(outside)) {
                let lit = l.illuminate(Vec3::from_f32(x));
                assert_eq!(lit.intensity, Rgb::BLACK, "{l:?} at {x:?}");
            }
            // In front of it, it does light.
            assert!(l.illuminate(Vec3::ZERO).intensity.r > S::ZERO);
        }
    }
    check::<f32>();
    check::<Fx>();
}

#[test]
fn points_beyond_the_fixed_point_range_saturate_to_a_finite_colour() {
    let mut set = LightSet::<Fx, 2>::new();
    set.push(PointLight::new([2000.0, 0.0, 0.0], [1.0; 3], Decay::CONSTANT).unwrap())
        .unwrap();
    set.push(DirectionalLight::new(UP, [0.5; 3]).unwrap())
        .unwrap();
    let m = Material::<Fx>::lambert([0.8; 3])
        .unwrap()
        .with_phong([0.5; 3], 8)
        .unwrap();
    for x in [
        [5000.0, 0.0, 0.0],
        [-2000.0, 0.0, 0.0], // p − x = 4000: beyond ±2048 in the difference
        [1e30, -1e30, 1e30],
        [f32::MAX, f32::MIN, 0.0],
        [f32::INFINITY, f32::NAN, f32::NEG_INFINITY],
    ] {
        let p = SurfacePoint::<Fx>::from_f32(x, UP, UP);
        // Coordinates saturate to the ends of Q12.20, [-2048, 2048) (NaN reads as 0).
        for c in [p.position.x, p.position.y, p.position.z] {
            assert!(c.to_f64().abs() <= 2048.0);
        }
        let c = set.shade(&m, &p);
        assert!(finite_non_negative(c), "{x:?}: {c:?}");
        // The directional light reaches every point: 0.5 · 0.8 at least.
        assert!(c.g.to_f64() >= 0.4 - 1e-5, "{x:?}: {c:?}");
    }
}

#[test]
fn zero_and_nan_normals_shade_to_finite_colours_and_nan_reads_as_zero() {
    fn check<S: Scalar>() {
        let mut set = LightSet::<S, 2>::new();
        set.set_ambient([0.1; 3]).unwrap();
        set.push(
            PointLight::new(
                [0.5, 1.0, 0.0],
                [2.0; 3],
                Decay::inverse_squared(1.0).unwrap(),
            )
            .unwrap(),
        )
        .unwrap();
        let m = Material::<S>::lambert([0.8; 3])
            .unwrap()
            .with_blinn([0.5; 3], 8)
            .unwrap()
            .with_ambient([1.0; 3])
            .unwrap();
        let at = |n: [f32; 3]| set.shade(&m, &SurfacePoint::from_f32([0.0; 3], n, UP));
        // A zero normal: no diffuse or Blinn light, only the ambient term.
        let zero = at([0.0; 3]);
        assert!(finite_non_negative(zero));
        assert_eq!(zero, set.ambient().at(Vec3::ZERO), "La · ma with ma = 1");
        // NaN components read as 0, in both backends alike.
        assert_eq!(at([f32::NAN, 1.0, 0.0]), at([0.0, 1.0, 0.0]));
        assert_eq!(at([f32::NAN; 3]), zero);
    }
    check::<f32>();
    check::<Fx>();
}

#[test]
fn an_over_full_light_set_refuses_the_extra_light_and_keeps_the_rest() {
    fn check<S: Scalar>() {
        let mut set = LightSet::<S, 3>::new();
        let sun = |k: f32| DirectionalLight::<S>::new(UP, [k; 3]).unwrap();
        for k in 1..=3 {
            set.push(sun(k as f32)).unwrap();
        }
        let e = set.push(sun(9.0)).unwrap_err();
        assert_eq!((e.parameter, e.reason), (Parameter::LightSet, Reason::Full));
        assert_eq!(e.to_string(), "light set: is full");
        assert_eq!(set.len(), 3);
        let colours: Vec<f64> = set.lights().iter().map(|l| l.color().r.to_f64()).collect();
        assert_eq!(colours, [1.0, 2.0, 3.0]);
    }
    check::<f32>();
    check::<Fx>();
}

/// Found by the fuzz target `constructors` (its input is kept in
/// host-tests/fuzz/regressions/constructors/): `f32::from_f32` kept NaN and the infinities,
/// so `Vec3::<f32>::from_f32` could hold a NaN although `Scalar::from_f32` promises 0.
#[test]
fn fuzz_regression_from_f32_maps_nan_to_zero_and_saturates_in_both_backends() {
    for (v, want) in [
        (f32::NAN, 0.0),
        (-f32::NAN, 0.0),
        (f32::INFINITY, f32::MAX),
        (f32::NEG_INFINITY, f32::MIN),
        (1.5, 1.5),
    ] {
        assert_eq!(f32::from_f32(v).to_bits(), want.to_bits(), "{v}");
    }
    let v = Vec3::<f32>::from_f32([f32::NAN, f32::INFINITY, -0.0]);
    assert_eq!(v, Vec3::new(0.0, f32::MAX, -0.0));
    let v = Vec3::<Fx>::from_f32([f32::NAN, f32::INFINITY, f32::NEG_INFINITY]);
    assert_eq!(v, Vec3::new(Fx::ZERO, Fx::MAX, Fx::MIN));
}

#[test]
fn quad_edges_must_be_perpendicular_and_its_radiance_must_fit_the_backend() {
    fn check<S: Scalar>() {
        let e = QuadLight::<S>::new(ABOVE, QUAD_U, [0.1, 0.0, 1.0], OK, 1.0).unwrap_err();
        assert_eq!(
            (e.parameter, e.reason),
            (Parameter::EdgeV, Reason::NotPerpendicular)
        );
        // Parallel edges too (no area).
        let e = QuadLight::<S>::new(ABOVE, QUAD_U, [2.0, 0.0, 0.0], OK, 1.0).unwrap_err();
        assert_eq!(e.reason, Reason::NotPerpendicular);
        // Within 1e-3 of perpendicular is a rectangle.
        assert!(QuadLight::<S>::new(ABOVE, QUAD_U, [0.0005, 0.0, 1.0], OK, 1.0).is_ok());
    }
    check::<f32>();
    check::<Fx>();
    // Le/l = g²/A must fit: a tiny quad with a far target distance does not in fixed point.
    let tiny = [0.01, 0.0, 0.0];
    let e = QuadLight::<Fx>::new(ABOVE, tiny, [0.0, 0.0, 0.01], OK, 10.0).unwrap_err();
    assert_eq!(
        (e.parameter, e.reason),
        (Parameter::TargetDistance, Reason::OutOfRange)
    );
    assert!(QuadLight::<f32>::new(ABOVE, tiny, [0.0, 0.0, 0.01], OK, 10.0).is_ok());
}

/// A range or radius at the backend's smallest distance is accepted and one below it refused,
/// in both backends alike, as the docs and `Scalar::inv_length` say ("below"): fixed point
/// refused 2^-11 itself, which f32 accepts at its own smallest distance.
#[test]
fn a_range_or_radius_at_the_smallest_distance_is_accepted_and_below_it_refused() {
    fn check<S: lightcore::Scalar>(below: f32) {
        let at = S::MIN_DISTANCE;
        assert!(lightcore::RangeWindow::<S>::new(at).is_ok());
        assert!(lightcore::SphereLight::<S>::new([0.0; 3], at, [1.0; 3], 1.0).is_ok());
        let e = lightcore::RangeWindow::<S>::new(below).unwrap_err();
        assert_eq!(
            (e.parameter, e.reason),
            (Parameter::Range, Reason::OutOfRange)
        );
        let e = lightcore::SphereLight::<S>::new([0.0; 3], below, [1.0; 3], 1.0).unwrap_err();
        assert_eq!(
            (e.parameter, e.reason),
            (Parameter::Radius, Reason::OutOfRange)
        );
    }
    // Below: the next f32 down in f32, one unit of 2^-20 down in fixed point.
    check::<f32>(f32::from_bits(f32::MIN_DISTANCE.to_bits() - 1));
    check::<Fx>(Fx::MIN_DISTANCE - 1.0 / 1_048_576.0);
}
