//! lightcore as a WebAssembly module: plain functions over linear memory, no bindings.
//!
//! The page writes a parameter block (lights and material, as `f32`s) and a G-buffer
//! (structure of arrays: positions, normals, view directions), calls [`lc_configure`] and
//! [`lc_shade`], and reads RGBA8 pixels (or linear RGB) back. Parameters lightcore refuses come
//! back as an error code with a message ([`lc_error_message`]); nothing traps. The module
//! imports nothing: a reachable panic would appear as an import, and the tests check there is
//! none.
//!
//! # Parameter block ([`lc_params`], `f32`s)
//! | offset | meaning |
//! | --- | --- |
//! | 0..3 | `La` |
//! | 3..6 | `md` |
//! | 6 | specular BRDF: 0 none, 1 Phong, 2 Blinn |
//! | 7..10 | `ms` |
//! | 10 | `gamma` |
//! | 11..14 | `Le` |
//! | 14..17 | `ma` |
//! | 17 | number of lights, 0 to [`MAX_LIGHTS`] |
//! | 18 + 16 i .. | light i: `type` (0 directional, 1 point, 2 spot, 3 directional spot, 4 cosine), `p` (3), `d` toward the light for a directional light or the aim for the others (3), `l` (3), `c_in`, `c_out`, `beta`, `g`, two unused |
#![no_std]

use core::cell::UnsafeCell;
use lightcore::{
    Cone, CosineLight, Decay, DirectionalLight, DirectionalSpotLight, Encoding, Error, Fx, Light,
    LightSet, Material, PointLight, Rgb, Scalar, SpotLight, SurfacePoint,
};

/// Most lights in a scene.
pub const MAX_LIGHTS: usize = 8;
/// Most pixels shaded by one call (a 256 × 256 canvas).
pub const MAX_PIXELS: usize = 256 * 256;
/// `f32`s in the parameter block.
pub const PARAMS: usize = 18 + 16 * MAX_LIGHTS;

/// The buffers: all zero at start, so they take no space in the module (kept apart from the
/// scenes, whose `None` is not all-zero bytes).
struct Buffers {
    params: [f32; PARAMS],
    /// px, py, pz, nx, ny, nz, vx, vy, vz, each MAX_PIXELS long.
    gbuffer: [f32; 9 * MAX_PIXELS],
    rgba: [u8; 4 * MAX_PIXELS],
    linear: [f32; 3 * MAX_PIXELS],
    message: [u8; 128],
}

struct State {
    f32_scene: Option<(LightSet<f32, MAX_LIGHTS>, Material<f32>)>,
    fx_scene: Option<(LightSet<Fx, MAX_LIGHTS>, Material<Fx>)>,
    message_len: usize,
}

/// One instance of module state. wasm32-unknown-unknown runs one thread, and every exported
/// function takes the state for the length of the call only.
struct Global<T>(UnsafeCell<T>);

// SAFETY: the module is single-threaded (no shared memory), so no two accesses overlap.
unsafe impl<T> Sync for Global<T> {}

static BUFFERS: Global<Buffers> = Global(UnsafeCell::new(Buffers {
    params: [0.0; PARAMS],
    gbuffer: [0.0; 9 * MAX_PIXELS],
    rgba: [0; 4 * MAX_PIXELS],
    linear: [0.0; 3 * MAX_PIXELS],
    message: [0; 128],
}));

static STATE: Global<State> = Global(UnsafeCell::new(State {
    f32_scene: None,
    fx_scene: None,
    message_len: 0,
}));

fn state() -> (&'static mut Buffers, &'static mut State) {
    // SAFETY: single-threaded; each exported function is the only user while it runs, and
    // none calls another.
    unsafe { (&mut *BUFFERS.0.get(), &mut *STATE.0.get()) }
}

/// The parameter block: [`PARAMS`] `f32`s.
#[no_mangle]
pub extern "C" fn lc_params() -> *mut f32 {
    state().0.params.as_mut_ptr()
}

/// The G-buffer: nine arrays of [`MAX_PIXELS`] `f32`s (px, py, pz, nx, ny, nz, vx, vy, vz).
#[no_mangle]
pub extern "C" fn lc_gbuffer() -> *mut f32 {
    state().0.gbuffer.as_mut_ptr()
}

/// [`MAX_PIXELS`].
#[no_mangle]
pub extern "C" fn lc_max_pixels() -> u32 {
    MAX_PIXELS as u32
}

/// The RGBA8 output: 4 bytes a pixel, sRGB; alpha 0 where the normal is zero (no surface).
#[no_mangle]
pub extern "C" fn lc_rgba() -> *const u8 {
    state().0.rgba.as_ptr()
}

/// The linear RGB output of the last [`lc_shade`]: 3 `f32`s a pixel.
#[no_mangle]
pub extern "C" fn lc_linear() -> *const f32 {
    state().0.linear.as_ptr()
}

/// The message of the last refused configuration (UTF-8, [`lc_error_message_len`] bytes).
#[no_mangle]
pub extern "C" fn lc_error_message() -> *const u8 {
    state().0.message.as_ptr()
}

/// The length of [`lc_error_message`].
#[no_mangle]
pub extern "C" fn lc_error_message_len() -> u32 {
    state().1.message_len as u32
}

fn v3(p: &[f32; PARAMS], at: usize) -> [f32; 3] {
    let g = |i: usize| p.get(at + i).copied().unwrap_or(0.0);
    [g(0), g(1), g(2)]
}

/// Why a configuration was refused: which light (or the material), and lightcore's error.
enum Refusal {
    Light(usize, Error),
    Scene(Error),
    Count,
    UnknownType(usize),
}

fn light<S: Scalar>(p: &[f32; PARAMS], i: usize) -> Result<Light<S>, Refusal> {
    let at = 18 + 16 * i;
    let kind = p.get(at).copied().unwrap_or(-1.0);
    let (pos, dir, l) = (v3(p, at + 1), v3(p, at + 4), v3(p, at + 7));
    let c = |k: usize| p.get(at + k).copied().unwrap_or(0.0);
    let (c_in, c_out, g) = (c(10), c(11), c(13));
    let beta = c(12);
    let beta = if (0.0..=255.0).contains(&beta) {
        beta as u8
    } else {
        255
    };
    let e = |err| Refusal::Light(i, err);
    let built: Result<Light<S>, Error> = match kind as i32 {
        0 => DirectionalLight::new(dir, l).map(Light::from),
        1 => Decay::new(beta, g)
            .and_then(|d| PointLight::new(pos, l, d))
            .map(Light::from),
        2 => Cone::new(c_in, c_out)
            .and_then(|cone| SpotLight::new(pos, dir, l, cone, Decay::new(beta, g)?))
            .map(Light::from),
        3 => Cone::new(c_in, c_out)
            .and_then(|cone| DirectionalSpotLight::new(pos, dir, l, cone))
            .map(Light::from),
        4 => CosineLight::new(pos, dir, l).map(Light::from),
        _ => return Err(Refusal::UnknownType(i)),
    };
    built.map_err(e)
}

fn scene<S: Scalar>(p: &[f32; PARAMS]) -> Result<(LightSet<S, MAX_LIGHTS>, Material<S>), Refusal> {
    let count = p[17];
    if !(0.0..=MAX_LIGHTS as f32).contains(&count) {
        return Err(Refusal::Count);
    }
    let mut set = LightSet::new();
    set.set_ambient(v3(p, 0)).map_err(Refusal::Scene)?;
    for i in 0..count as usize {
        set.push(light::<S>(p, i)?).map_err(Refusal::Scene)?;
    }
    let gamma = p[10];
    let gamma = if (0.0..=65535.0).contains(&gamma) {
        gamma as u16
    } else {
        0
    };
    let base = Material::lambert(v3(p, 3)).map_err(Refusal::Scene)?;
    let m = match p[6] as i32 {
        1 => base.with_phong(v3(p, 7), gamma),
        2 => base.with_blinn(v3(p, 7), gamma),
        _ => Ok(base),
    }
    .and_then(|m| m.with_emission(v3(p, 11)))
    .and_then(|m| m.with_ambient(v3(p, 14)))
    .map_err(Refusal::Scene)?;
    Ok((set, m))
}

/// A fixed-size text buffer for the error message, filled without `core::fmt` (which would
/// more than double the module).
struct Message<'a> {
    buf: &'a mut [u8; 128],
    len: usize,
}

impl Message<'_> {
    fn put(&mut self, s: &str) -> &mut Self {
        for &b in s.as_bytes() {
            if let Some(slot) = self.buf.get_mut(self.len) {
                *slot = b;
                self.len += 1;
            }
        }
        self
    }

    fn light(&mut self, i: usize) -> &mut Self {
        let digit = [b'0' + (i % 10) as u8];
        self.put("light ")
            .put(core::str::from_utf8(&digit).unwrap_or("?"))
            .put(": ")
    }

    fn error(&mut self, e: Error) -> &mut Self {
        self.put(e.parameter.name())
            .put(": ")
            .put(e.reason.describe())
    }
}

/// Builds the scene of the parameter block in both backends. Returns 0, or an error code
/// `1 + 64 · light + 8 · parameter-class` … in practice: nonzero, with the reason in
/// [`lc_error_message`] (for example `light 1: c_in (cosine of the inner half-angle): must be
/// greater than c_out`). On error the previous scene is kept.
#[no_mangle]
pub extern "C" fn lc_configure() -> i32 {
    let (buf, st) = state();
    let result = scene::<f32>(&buf.params).and_then(|a| Ok((a, scene::<Fx>(&buf.params)?)));
    match result {
        Ok((a, b)) => {
            st.f32_scene = Some(a);
            st.fx_scene = Some(b);
            st.message_len = 0;
            0
        }
        Err(refusal) => {
            let mut m = Message {
                buf: &mut buf.message,
                len: 0,
            };
            let code = match refusal {
                Refusal::Light(i, e) => {
                    m.light(i).error(e);
                    1 + i as i32
                }
                Refusal::Scene(e) => {
                    m.error(e);
                    100
                }
                Refusal::Count => {
                    m.put("the number of lights must be 0 to 8");
                    101
                }
                Refusal::UnknownType(i) => {
                    m.light(i).put("type must be 0 to 4");
                    1 + i as i32
                }
            };
            st.message_len = m.len;
            code
        }
    }
}

fn shade_into<S: Scalar>(
    scene: &(LightSet<S, MAX_LIGHTS>, Material<S>),
    g: &[f32; 9 * MAX_PIXELS],
    rgba: &mut [u8; 4 * MAX_PIXELS],
    linear: &mut [f32; 3 * MAX_PIXELS],
    n: usize,
) {
    let (lights, material) = scene;
    // Element k of column c, or 0: `get` keeps the loop free of bounds-check panics.
    let at = |c: usize, i: usize| g.get(c * MAX_PIXELS + i).copied().unwrap_or(0.0);
    let pixels = rgba
        .chunks_exact_mut(4)
        .zip(linear.chunks_exact_mut(3))
        .take(n);
    for (i, (out, lin)) in pixels.enumerate() {
        let normal = [at(3, i), at(4, i), at(5, i)];
        let (colour, alpha) = if normal == [0.0; 3] {
            (Rgb::BLACK, 0)
        } else {
            let p = SurfacePoint::<S>::from_f32(
                [at(0, i), at(1, i), at(2, i)],
                normal,
                [at(6, i), at(7, i), at(8, i)],
            );
            (lights.shade(material, &p), 255)
        };
        let [r, gg, b] = colour.to_rgb8(Encoding::Srgb);
        for (slot, v) in out.iter_mut().zip([r, gg, b, alpha]) {
            *slot = v;
        }
        for (slot, v) in lin.iter_mut().zip(colour.to_f32()) {
            *slot = v;
        }
    }
}

/// Shades the first `n` pixels of the G-buffer with `backend` (0: f32, 1: fixed point) into
/// [`lc_rgba`] and [`lc_linear`]. Returns 0, or −1 before a successful [`lc_configure`] or for
/// an unknown backend.
#[no_mangle]
pub extern "C" fn lc_shade(n: u32, backend: u32) -> i32 {
    let (buf, st) = state();
    let n = n as usize;
    match (backend, &st.f32_scene, &st.fx_scene) {
        (0, Some(s), _) => shade_into(s, &buf.gbuffer, &mut buf.rgba, &mut buf.linear, n),
        (1, _, Some(s)) => shade_into(s, &buf.gbuffer, &mut buf.rgba, &mut buf.linear, n),
        _ => return -1,
    }
    0
}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    // Made an import (and so a visible, failing check in the tests) if any panic is reachable.
    extern "C" {
        fn lightcore_wasm_has_a_reachable_panic() -> !;
    }
    // SAFETY: never called when the module has no imports, which the tests check.
    unsafe { lightcore_wasm_has_a_reachable_panic() }
}
