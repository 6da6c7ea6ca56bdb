//! lightcore on bare metal: the golden cases, what the firmware binaries share, and a panic
//! handler that turns any reachable panic into a link error.
#![no_std]

// The critical section (defmt's logger takes one) for single-core Cortex-M.
#[cfg(target_arch = "arm")]
use cortex_m as _;

pub use lightcore_params::{HemisphereParams, LightParams, MaterialParams, SpecularParams};

use lightcore::{
    Blinn, Brdf, Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, Encoding, Error,
    Fx, Lambert, LedOutput, LightModel, LightSet, Material, Phong, PointLight, Rgb, Scalar, Shader,
    SpotLight, SurfacePoint, SurfacePoints, Vec3,
};

/// One golden case: a scene, a point, and what the host computed for it.
pub struct Case {
    /// The lights.
    pub lights: &'static [LightParams],
    /// `La`.
    pub la: [f32; 3],
    /// A hemisphere ambient light in place of `La`, or `None`.
    pub hemisphere: Option<HemisphereParams>,
    /// The material.
    pub material: MaterialParams,
    /// `x`.
    pub x: [f32; 3],
    /// `n`.
    pub n: [f32; 3],
    /// `wr`.
    pub wr: [f32; 3],
    /// The expected fixed-point result (host-tests/fixtures/golden.json), as raw Q12.20 bits.
    pub fixed: [i32; 3],
    /// The f32 result on the machine that wrote the fixture (x86_64), as bits: compared for
    /// information only, f32 promises its bound.
    pub f32_bits: [u32; 3],
    /// The f64 reference.
    pub want: [f64; 3],
    /// The f32 bound for this case, per channel.
    pub tol: [f64; 3],
    /// Whether the case lies in the domain the f32 bound covers (edge cases check only that
    /// f32 gives a finite, non-negative colour).
    pub in_domain: bool,
}

include!(concat!(env!("OUT_DIR"), "/golden.rs"));

/// The most lights a golden case has.
pub const MAX_LIGHTS: usize = 8;

/// A case's lights and material in backend `S`.
pub fn scene<S: Scalar>(case: &Case) -> Result<(LightSet<S, MAX_LIGHTS>, Material<S>), Error> {
    let mut set = LightSet::new();
    set.set_ambient(case.la)?;
    if let Some(h) = &case.hemisphere {
        h.apply(&mut set)?;
    }
    for l in case.lights {
        set.push(l.build::<S>()?)?;
    }
    Ok((set, case.material.build::<S>()?))
}

/// Every public shading entry point, light model, BRDF and encoder, on one case in `S`,
/// folded into a number so that none of it is optimised away.
pub fn exercise<S: Scalar>(case: &Case) -> u32 {
    let Ok((set, m)) = scene::<S>(case) else {
        return 0;
    };
    let p = SurfacePoint::<S>::from_f32(case.x, case.n, case.wr);
    let mut acc = 0u32;
    let mut fold = |c: Rgb<S>| {
        for e in [Encoding::Linear, Encoding::Srgb, Encoding::Gamma22] {
            let [r, g, b] = c.to_rgb8(e);
            acc = acc.rotate_left(5) ^ (r as u32) ^ ((g as u32) << 8) ^ ((b as u32) << 16);
        }
        acc = acc.wrapping_add(c.to_rgb565(Encoding::Srgb) as u32);
    };
    fold(set.shade(&m, &p));
    fold(lightcore::shade_with(set.lights(), set.ambient(), &m, &p));
    {
        let shader = Shader::new(&set, &m);
        fold(shader.shade(&p));
        // The batch path, over four copies of the point.
        let c = |v: S| [v; 4];
        let (x, n, w) = (p.position, p.normal, p.view);
        let cols = [
            c(x.x),
            c(x.y),
            c(x.z),
            c(n.x),
            c(n.y),
            c(n.z),
            c(w.x),
            c(w.y),
            c(w.z),
        ];
        let points = SurfacePoints {
            positions: [&cols[0], &cols[1], &cols[2]],
            normals: [&cols[3], &cols[4], &cols[5]],
            views: [&cols[6], &cols[7], &cols[8]],
        };
        let (mut r, mut g, mut b) = ([S::ZERO; 4], [S::ZERO; 4], [S::ZERO; 4]);
        let shaded = shader.shade_batch(&points, [&mut r, &mut g, &mut b]);
        fold(Rgb::new(r[3], g[3], b[3]).scale(S::from_f32(shaded as f32)));
    }
    for l in set.lights() {
        let lit = l.illuminate(p.position);
        fold(lit.intensity);
        fold(m.reflectance(lit.direction, p.normal, p.view));
        if let Ok(b) = Lambert::<S>::new([0.5; 3]) {
            fold(b.reflectance(lit.direction, p.normal, p.view));
        }
        if let Ok(b) = Phong::<S>::new([0.5; 3], 16) {
            fold(b.reflectance(lit.direction, p.normal, p.view));
        }
        if let Ok(b) = Blinn::<S>::new([0.5; 3], 16) {
            fold(b.reflectance(lit.direction, p.normal, p.view));
        }
    }
    let _ = Vec3::<S>::from_f32(case.x);
    // The LED output stage over two frames (dithering, brightness, correction, power budget),
    // and a designer's sRGB colour: under the link proof too.
    let mut strip = LedOutput::<2>::new()
        .with_brightness(200)
        .with_correction([255, 176, 240])
        .with_power_budget([20; 3], 30);
    let shaded = set.shade(&m, &p);
    let frame = [shaded, Rgb::<S>::from_srgb8([255, 128, (acc & 0xFF) as u8])];
    let mut codes = [[0u8; 3]; 2];
    for _ in 0..2 {
        strip.write(&frame, &mut codes);
        for [r, g, b] in codes {
            acc = acc.rotate_left(3) ^ (r as u32) ^ ((g as u32) << 8) ^ ((b as u32) << 16);
        }
    }
    acc
}

/// How one case went.
pub struct Outcome {
    /// The fixed-point result equals the golden fixture's, bit for bit.
    pub fixed_exact: bool,
    /// The f32 result is within the bound of the f64 reference (or, outside the domain,
    /// finite and non-negative).
    pub f32_within: bool,
    /// The f32 result has the same bits as on the machine that wrote the fixture.
    pub f32_same_bits: bool,
}

/// Shades one case in both backends and compares with the golden fixture.
pub fn check(case: &Case) -> Outcome {
    let p_fx = SurfacePoint::<Fx>::from_f32(case.x, case.n, case.wr);
    let fixed_exact = match scene::<Fx>(case) {
        Ok((set, m)) => {
            let c = set.shade(&m, &p_fx);
            [c.r.to_bits(), c.g.to_bits(), c.b.to_bits()] == case.fixed
        }
        Err(_) => false,
    };
    let p = SurfacePoint::<f32>::from_f32(case.x, case.n, case.wr);
    let (f32_within, f32_same_bits) = match scene::<f32>(case) {
        Ok((set, m)) => {
            let c = set.shade(&m, &p);
            let got = [c.r as f64, c.g as f64, c.b as f64];
            let within = (0..3).all(|i| {
                let finite = got[i] >= 0.0 && got[i] <= f32::MAX as f64;
                if case.in_domain {
                    finite && abs(got[i] - case.want[i]) <= case.tol[i]
                } else {
                    finite
                }
            });
            (
                within,
                [c.r.to_bits(), c.g.to_bits(), c.b.to_bits()] == case.f32_bits,
            )
        }
        Err(_) => (false, false),
    };
    Outcome {
        fixed_exact,
        f32_within,
        f32_same_bits,
    }
}

fn abs(v: f64) -> f64 {
    if v < 0.0 {
        -v
    } else {
        v
    }
}

/// Writes bytes to the host's stdout through semihosting.
pub fn print(bytes: &[u8]) {
    if let Ok(mut out) = semihosting::io::stdout() {
        let _ = semihosting::io::Write::write_all(&mut out, bytes);
    }
}

/// Writes a number in decimal (without `core::fmt`, whose machinery may keep panic paths).
pub fn print_u32(mut v: u32) {
    let mut digits = [0u8; 10];
    let mut i = digits.len();
    loop {
        i -= 1;
        digits[i] = b'0' + (v % 10) as u8;
        v /= 10;
        if v == 0 || i == 0 {
            break;
        }
    }
    print(digits.get(i..).unwrap_or(&[]));
}

/// The entry point of a firmware binary, on Cortex-M or RISC-V: runs `$run` (a `fn() -> bool`)
/// and exits through semihosting with its verdict.
#[macro_export]
macro_rules! firmware_main {
    ($run:path) => {
        #[cfg(target_arch = "arm")]
        #[cortex_m_rt::entry]
        fn main() -> ! {
            $crate::exit($run())
        }

        #[cfg(target_arch = "riscv32")]
        #[riscv_rt::entry]
        fn main() -> ! {
            $crate::exit($run())
        }
    };
}

/// Ends the run: QEMU exits with 0 if `ok`, 1 otherwise.
pub fn exit(ok: bool) -> ! {
    semihosting::process::exit(if ok { 0 } else { 1 })
}

/// Any panic the firmware can reach calls this symbol, which is defined nowhere: a build whose
/// code can panic does not link. That is the proof that what the firmware calls cannot panic.
/// (Not in the `defmt` build, nor with `exit-on-panic`: see below.)
#[cfg(not(any(feature = "defmt", feature = "exit-on-panic")))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    extern "Rust" {
        fn lightcore_firmware_has_a_reachable_panic() -> !;
    }
    // SAFETY: never called in a build that links; the symbol does not exist.
    unsafe { lightcore_firmware_has_a_reachable_panic() }
}

/// What a typical firmware links of lightcore, for the size figures: one light of each
/// punctual model built at run time in a light set of `L` (`PunctualLight`, which links no
/// area-light code, or `Light`, which links every model), the cosine light aimed at a target,
/// a Lambert + Blinn material, one shaded point, gamma-corrected to 8 bits. `inputs` are read at run time so that nothing is
/// computed at compile time.
pub fn size_probe<S: Scalar, L>(inputs: &[f32; 16]) -> u32
where
    L: lightcore::SceneLight<S>
        + From<DirectionalLight<S>>
        + From<PointLight<S>>
        + From<SpotLight<S>>
        + From<DirectionalSpotLight<S>>
        + From<CosineLight<S>>,
{
    let v = |i: usize| inputs.get(i).copied().unwrap_or(0.0);
    let p = [v(0), v(1), v(2)];
    let l = [v(3), v(4), v(5)];
    let build = || -> Result<(LightSet<S, 5, L>, Material<S>), Error> {
        let mut set = LightSet::new();
        let cone = Cone::new(v(6), v(7))?;
        set.push(DirectionalLight::new(p, l)?)?;
        set.push(PointLight::new(p, l, Decay::new(2, v(8))?)?)?;
        set.push(SpotLight::new(p, l, l, cone, Decay::new(1, v(8))?)?)?;
        set.push(DirectionalSpotLight::new(p, l, l, cone)?)?;
        set.push(CosineLight::aimed_at(p, [v(9), v(10), v(11)], l)?)?;
        let m = Material::lambert(l)?.with_blinn(l, 32)?;
        Ok((set, m))
    };
    let Ok((set, m)) = build() else { return 0 };
    let point = SurfacePoint::<S>::from_f32(
        [v(9), v(10), v(11)],
        [v(12), v(13), v(14)],
        [v(12), v(13), v(15)],
    );
    let [r, g, b] = set.shade(&m, &point).to_rgb8(Encoding::Gamma22);
    r as u32 | (g as u32) << 8 | (b as u32) << 16
}

/// The size probe with the scene made at compile time (`new_const`): the same five punctual
/// lights and material as [`size_probe`], in a `const`, so no float is linked; the shaded
/// point is read at run time as fixed-point bits, and the result encoded to 8 bits.
pub fn size_probe_const(bits: &[i32; 9]) -> u32 {
    use lightcore::{unwrap_const, Ambient, PunctualLight};
    const CONE: Cone<Fx> = unwrap_const!(Cone::new_const(0.95, 0.85));
    const P: [f32; 3] = [0.0, 3.0, 0.0];
    const L: [f32; 3] = [1.0, 0.9, 0.8];
    const SCENE: LightSet<Fx, 5, PunctualLight<Fx>> = LightSet::from_lights(
        [
            PunctualLight::Directional(unwrap_const!(DirectionalLight::new_const(P, L))),
            PunctualLight::Point(unwrap_const!(PointLight::new_const(
                P,
                L,
                unwrap_const!(Decay::new_const(2, 2.0))
            ))),
            PunctualLight::Spot(unwrap_const!(SpotLight::new_const(
                P,
                L,
                L,
                CONE,
                unwrap_const!(Decay::new_const(1, 2.0))
            ))),
            PunctualLight::DirectionalSpot(unwrap_const!(DirectionalSpotLight::new_const(
                P, L, L, CONE
            ))),
            PunctualLight::Cosine(unwrap_const!(CosineLight::aimed_at_const(
                P,
                [0.1, 0.0, 0.2],
                L
            ))),
        ],
        Ambient::Constant(Rgb::BLACK),
    );
    const PAINT: Material<Fx> =
        unwrap_const!(unwrap_const!(Material::lambert_const(L)).with_blinn_const(L, 32));
    let v = |i: usize| Fx::from_bits(bits.get(i).copied().unwrap_or(0));
    let point = SurfacePoint::new(
        Vec3::new(v(0), v(1), v(2)),
        Vec3::new(v(3), v(4), v(5)),
        Vec3::new(v(6), v(7), v(8)),
    );
    let [r, g, b] = SCENE.shade(&PAINT, &point).to_rgb8(Encoding::Gamma22);
    r as u32 | (g as u32) << 8 | (b as u32) << 16
}

/// With defmt, the logging stack itself (defmt 1 over defmt-semihosting) keeps a reachable
/// panic, so the defmt build cannot carry the link-time proof: it exits with status 101. So
/// does `exit-on-panic`, for builds without LTO (the benchmark with the compiler's default
/// release profile), where the proof does not hold: without whole-program optimisation,
/// bounds checks the optimiser would remove stay in.
#[cfg(any(feature = "defmt", feature = "exit-on-panic"))]
#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    semihosting::process::exit(101)
}
