//! The `new_const` constructors (fixed point, `const fn`, for scenes built at compile time)
//! against the run-time ones: the same light or the same error for every input, drawn over
//! and beyond what the constructors accept (NaN, infinities, zero, negative, too large).

use lightcore::{
    Ambient, Blinn, Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, Fx,
    HemisphereAmbient, Lambert, LightSet, Material, Phong, PointLight, RangeWindow, SpotLight,
};

/// A deterministic walk over awkward and ordinary `f32` values.
struct Draws(u64);

impl Draws {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn number(&mut self) -> f32 {
        const EDGES: [f32; 14] = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.5,
            1e-7,
            2047.0,
            2047.5,
            -2048.0,
            1e30,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            1.000_000_1,
        ];
        let r = self.next();
        match r % 4 {
            0 => EDGES[(r >> 8) as usize % EDGES.len()],
            1 => ((r >> 11) as f32 / (1u64 << 53) as f32) * 2.0 - 1.0, // a cosine
            _ => {
                let unit = (r >> 11) as f32 / (1u64 << 53) as f32;
                (unit - 0.3) * f32::powi(2.0, (r >> 4) as i32 % 24 - 12)
            }
        }
    }

    fn triple(&mut self) -> [f32; 3] {
        [self.number(), self.number(), self.number()]
    }
}

#[test]
fn const_constructors_give_what_the_run_time_ones_give() {
    let mut d = Draws(0x9E37_79B9_7F4A_7C15);
    let (mut accepted, mut refused) = (0, 0);
    let (mut area_accepted, mut area_refused) = (0usize, 0usize);
    for _ in 0..20_000 {
        let (a, b, c) = (d.triple(), d.triple(), d.triple());
        let (x, y) = (d.number(), d.number());
        let beta = (d.next() % 4) as u8;
        let gamma = (d.next() % 1100) as u16;

        let decay = Decay::<Fx>::new(beta, x);
        assert_eq!(Decay::new_const(beta, x), decay, "decay {beta} {x}");
        let cone = Cone::<Fx>::new(x, y);
        assert_eq!(Cone::new_const(x, y), cone, "cone {x} {y}");
        assert_eq!(RangeWindow::new_const(x), RangeWindow::<Fx>::new(x), "{x}");
        assert_eq!(
            RangeWindow::gltf_const(x),
            RangeWindow::<Fx>::gltf(x),
            "{x}"
        );
        let (degrees, radians) = (x.abs() * 100.0, y.abs() * 3.0);
        assert_eq!(
            Cone::from_half_angles_degrees_const(degrees, radians * 50.0),
            Cone::<Fx>::from_half_angles_degrees(degrees, radians * 50.0)
        );
        assert_eq!(
            Cone::from_half_angles_const(radians, x),
            Cone::<Fx>::from_half_angles(radians, x)
        );
        let decay = decay.unwrap_or(Decay::CONSTANT);
        let cone = cone.unwrap_or(Cone::new(1.0, 0.0).unwrap());

        let directional = DirectionalLight::<Fx>::new(a, b);
        assert_eq!(
            DirectionalLight::new_const(a, b),
            directional,
            "{a:?} {b:?}"
        );
        let point = PointLight::<Fx>::new(a, b, decay);
        assert_eq!(PointLight::new_const(a, b, decay), point);
        if let Ok(p) = point {
            assert_eq!(p.with_range_const(x), p.with_range(x));
        }
        let spot = SpotLight::<Fx>::new(a, b, c, cone, decay);
        assert_eq!(SpotLight::new_const(a, b, c, cone, decay), spot);
        if let Ok(s) = spot {
            assert_eq!(s.with_range_const(y), s.with_range(y));
        }
        // Aimed at a target: the const and run-time forms agree, and both aim along
        // `target − position` as f32 subtracts it (lightcore subtracts in integers).
        let aimed = SpotLight::<Fx>::aimed_at(a, b, c, cone, decay);
        assert_eq!(SpotLight::aimed_at_const(a, b, c, cone, decay), aimed);
        let aim = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
        if let Ok(aimed) = aimed {
            assert_eq!(
                Ok(aimed),
                SpotLight::new(a, aim, c, cone, decay),
                "{a:?} {b:?}"
            );
        }
        let wide = Cone::<f32>::new(1.0, 0.0).unwrap();
        if let Ok(aimed) = SpotLight::<f32>::aimed_at(a, b, c, wide, Decay::CONSTANT) {
            assert_eq!(Ok(aimed), SpotLight::new(a, aim, c, wide, Decay::CONSTANT));
        }
        assert_eq!(
            CosineLight::aimed_at_const(a, b, c),
            CosineLight::<Fx>::aimed_at(a, b, c)
        );
        assert_eq!(
            DirectionalSpotLight::aimed_at_const(a, b, c, cone),
            DirectionalSpotLight::<Fx>::aimed_at(a, b, c, cone)
        );
        assert_eq!(
            DirectionalSpotLight::new_const(a, b, c, cone),
            DirectionalSpotLight::<Fx>::new(a, b, c, cone)
        );
        assert_eq!(
            CosineLight::new_const(a, b, c),
            CosineLight::<Fx>::new(a, b, c)
        );
        // The sphere and disk lights, where `y` is a radius and `x` a target distance (a
        // counted pair, so that both sides of their checks are exercised too).
        let sphere = lightcore::SphereLight::<Fx>::new(a, y.abs(), c, x.abs());
        assert_eq!(
            lightcore::SphereLight::new_const(a, y.abs(), c, x.abs()),
            sphere,
            "sphere {a:?} {y} {c:?} {x}"
        );
        assert_eq!(
            lightcore::SphereLight::new_const(a, y, c, x),
            lightcore::SphereLight::<Fx>::new(a, y, c, x)
        );
        let disk = lightcore::DiskLight::<Fx>::new(a, b, y.abs(), c, x.abs());
        assert_eq!(
            lightcore::DiskLight::new_const(a, b, y.abs(), c, x.abs()),
            disk,
            "disk {a:?} {b:?} {y} {c:?} {x}"
        );
        assert_eq!(
            lightcore::DiskLight::new_const(a, b, y, c, x),
            lightcore::DiskLight::<Fx>::new(a, b, y, c, x)
        );
        area_accepted += usize::from(sphere.is_ok()) + usize::from(disk.is_ok());
        area_refused += usize::from(sphere.is_err()) + usize::from(disk.is_err());
        assert_eq!(Lambert::new_const(a), Lambert::<Fx>::new(a));
        assert_eq!(Blinn::new_const(a, gamma), Blinn::<Fx>::new(a, gamma));
        assert_eq!(Phong::new_const(a, gamma), Phong::<Fx>::new(a, gamma));
        assert_eq!(
            HemisphereAmbient::new_const(a, b, c),
            HemisphereAmbient::<Fx>::new(a, b, c)
        );
        let material = Material::<Fx>::lambert(a);
        assert_eq!(Material::lambert_const(a), material);
        if let Ok(m) = material {
            assert_eq!(m.with_blinn_const(b, gamma), m.with_blinn(b, gamma));
            assert_eq!(m.with_phong_const(b, gamma), m.with_phong(b, gamma));
            assert_eq!(m.with_emission_const(c), m.with_emission(c));
            assert_eq!(m.with_ambient_const(c), m.with_ambient(c));
        }
        let mut set = LightSet::<Fx, 1>::new();
        let ambient = set.set_ambient(a).map(|()| set.ambient());
        assert_eq!(Ambient::constant_const(a), ambient);

        if point.is_ok() {
            accepted += 1;
        } else {
            refused += 1;
        }
    }
    // Both sides of the checks were exercised.
    assert!(
        accepted > 1000 && refused > 1000,
        "{accepted} accepted, {refused} refused"
    );
    assert!(
        area_accepted > 1000 && area_refused > 1000,
        "area lights: {area_accepted} accepted, {area_refused} refused"
    );
}

/// A whole scene as a `const`: built at compile time, and the same as the one built at
/// run time.
#[test]
fn a_const_scene_is_the_run_time_scene() {
    use lightcore::{PunctualLight, SurfacePoint, unwrap_const};
    const CONE: Cone<Fx> = unwrap_const!(Cone::new_const(0.95, 0.8));
    const SCENE: LightSet<Fx, 3, PunctualLight<Fx>> = LightSet::from_lights(
        [
            PunctualLight::Point(unwrap_const!(PointLight::new_const(
                [0.0, 2.0, 1.0],
                [3.0, 2.5, 2.0],
                unwrap_const!(Decay::new_const(2, 1.0))
            ))),
            PunctualLight::Spot(unwrap_const!(SpotLight::new_const(
                [1.0, 3.0, 0.0],
                [-0.2, -1.0, 0.1],
                [1.0; 3],
                CONE,
                Decay::CONSTANT
            ))),
        ],
        unwrap_const!(Ambient::constant_const([0.02; 3])),
    );
    const PAINT: Material<Fx> = unwrap_const!(
        unwrap_const!(Material::lambert_const([0.6, 0.5, 0.4])).with_blinn_const([0.3; 3], 48)
    );

    let mut built = LightSet::<Fx, 3, PunctualLight<Fx>>::new();
    built
        .push(
            PointLight::new(
                [0.0, 2.0, 1.0],
                [3.0, 2.5, 2.0],
                Decay::inverse_squared(1.0).unwrap(),
            )
            .unwrap(),
        )
        .unwrap();
    let cone = Cone::new(0.95, 0.8).unwrap();
    built
        .push(
            SpotLight::new(
                [1.0, 3.0, 0.0],
                [-0.2, -1.0, 0.1],
                [1.0; 3],
                cone,
                Decay::CONSTANT,
            )
            .unwrap(),
        )
        .unwrap();
    built.set_ambient([0.02; 3]).unwrap();
    let paint = Material::lambert([0.6, 0.5, 0.4])
        .unwrap()
        .with_blinn([0.3; 3], 48)
        .unwrap();
    assert_eq!(PAINT, paint);
    assert_eq!(SCENE.lights(), built.lights());
    assert_eq!(SCENE.ambient(), built.ambient());
    let x = SurfacePoint::<Fx>::from_f32([0.2, 0.0, 0.1], [0.0, 1.0, 0.0], [0.0, 0.6, 0.8]);
    assert_eq!(SCENE.shade(&PAINT, &x), built.shade(&paint, &x));
}
