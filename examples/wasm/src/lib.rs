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
//! | 18 + 16 i .. | light i: `type` (0 directional, 1 point, 2 spot, 3 directional spot, 4 cosine, 5 sphere, 6 disk, 7 quad), `p` (3; an area light's centre), `d` toward the light for a directional light, the aim for the others, a disk's facing or a quad's edge `u` (3), `l` (3), `c_in` (an area light's radius), `c_out`, `beta`, `g`, `r` the range of a point or spot light (0: none), one unused; a quad's edge `v` is in the `c_in`, `c_out`, `beta` slots |
//! | 146 ([`AMBIENT`]) | ambient light: 0 the constant `La` above, 1 a hemisphere |
//! | 147..150, 150..153, 153..156 | the hemisphere's sky colour, ground colour, and `up` (any length) |
//!
//! The fields that hold a choice or a count (specular BRDF, `gamma`, number of lights, light
//! type, `beta`, ambient kind) must be whole numbers: a fraction, NaN or an out-of-range
//! value is refused, never rounded to a neighbouring good value.
#![no_std]

pub mod block;

pub use block::{scene, Refusal, AMBIENT, MAX_LIGHTS, PARAMS};
use core::cell::UnsafeCell;
use lightcore::{Encoding, Fx, LightSet, Material, Rgb, Scalar, Shader, SurfacePoints};

/// Most pixels shaded by one call (a 256 × 256 canvas).
pub const MAX_PIXELS: usize = 256 * 256;

/// The buffers: all zero at start, so they take no space in the module (kept apart from the
/// scenes, whose `None` is not all-zero bytes).
struct Buffers {
    params: [f32; PARAMS],
    /// px, py, pz, nx, ny, nz, vx, vy, vz, each MAX_PIXELS long.
    gbuffer: [f32; 9 * MAX_PIXELS],
    rgba: [u8; 4 * MAX_PIXELS],
    linear: [f32; 3 * MAX_PIXELS],
    /// Raw Q12.20 bits of the last fixed-point shade (the determinism check reads them).
    fixed_bits: [i32; 3 * MAX_PIXELS],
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
    fixed_bits: [0; 3 * MAX_PIXELS],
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

/// The raw Q12.20 bits (`i32`, value × 2^20) of the linear RGB output of the last fixed-point
/// [`lc_shade`]: 3 a pixel. These are the bits the golden fixture
/// (host-tests/fixtures/golden.json) holds, the same on every target.
#[no_mangle]
pub extern "C" fn lc_fixed_bits() -> *const i32 {
    state().0.fixed_bits.as_ptr()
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

/// Builds the scene of the parameter block in both backends. Returns 0, or an error code:
/// `1 + i` for a refused light `i`, 100 for the ambient light or the material, 101 for the
/// number of lights, 102 for the specular BRDF, 103 for the ambient light's kind; the reason
/// is in [`lc_error_message`] (for example `light 1: c_in (cosine of the inner half-angle):
/// must be greater than c_out`). On error the previous scene is kept.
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
            let (code, len) = block::describe(&refusal, &mut buf.message);
            st.message_len = len;
            code
        }
    }
}

/// Points shaded by one call of the batch path: its columns and results are on the stack.
const BATCH: usize = 256;

fn shade_into<S: Scalar>(
    scene: &(LightSet<S, MAX_LIGHTS>, Material<S>),
    g: &[f32; 9 * MAX_PIXELS],
    rgba: &mut [u8; 4 * MAX_PIXELS],
    linear: &mut [f32; 3 * MAX_PIXELS],
    n: usize,
    every: bool,
    mut raw: impl FnMut(usize, Rgb<S>),
) {
    let (lights, material) = scene;
    let shader = Shader::new(lights, material);
    // Element k of column c, or 0: `get` keeps the loop free of bounds-check panics.
    let at = |c: usize, i: usize| g.get(c * MAX_PIXELS + i).copied().unwrap_or(0.0);
    let n = n.min(MAX_PIXELS);
    let mut start = 0;
    while start < n {
        let count = (n - start).min(BATCH);
        let mut columns = [[S::ZERO; BATCH]; 9];
        for (c, column) in columns.iter_mut().enumerate() {
            for (j, v) in column.iter_mut().take(count).enumerate() {
                *v = S::from_f32(at(c, start + j));
            }
        }
        let mut out = [[S::ZERO; BATCH]; 3];
        let [px, py, pz, nx, ny, nz, vx, vy, vz] = &columns;
        fn first<S>(c: &[S], count: usize) -> &[S] {
            c.get(..count).unwrap_or(&[])
        }
        let points = SurfacePoints {
            positions: [first(px, count), first(py, count), first(pz, count)],
            normals: [first(nx, count), first(ny, count), first(nz, count)],
            views: [first(vx, count), first(vy, count), first(vz, count)],
        };
        let [r, gg, b] = &mut out;
        shader.shade_batch(&points, [r, gg, b]);
        let pixels = rgba
            .chunks_exact_mut(4)
            .zip(linear.chunks_exact_mut(3))
            .skip(start)
            .take(count);
        for (j, (px, lin)) in pixels.enumerate() {
            let i = start + j;
            let normal = [at(3, i), at(4, i), at(5, i)];
            let get = |o: &[S; BATCH]| o.get(j).copied().unwrap_or(S::ZERO);
            let shaded = Rgb::new(get(&out[0]), get(&out[1]), get(&out[2]));
            let (colour, alpha) = if normal == [0.0; 3] && !every {
                (Rgb::BLACK, 0)
            } else {
                (shaded, 255)
            };
            let [r, gg, b] = colour.to_rgb8(Encoding::Srgb);
            for (slot, v) in px.iter_mut().zip([r, gg, b, alpha]) {
                *slot = v;
            }
            for (slot, v) in lin.iter_mut().zip(colour.to_f32()) {
                *slot = v;
            }
            raw(i, colour);
        }
        start += count;
    }
}

/// Shades the first `n` pixels of the G-buffer with `backend` (0: f32, 1: fixed point) into
/// [`lc_rgba`] and [`lc_linear`] (and, for fixed point, [`lc_fixed_bits`]); a pixel whose
/// normal is zero has no surface and is left transparent black. Returns 0, or −1 before a
/// successful [`lc_configure`] or for an unknown backend.
#[no_mangle]
pub extern "C" fn lc_shade(n: u32, backend: u32) -> i32 {
    shade(n, backend, false)
}

/// As [`lc_shade`], but every pixel is a surface point, a zero normal too (lightcore shades
/// it as it does any point): for checking lightcore's results on any input.
#[no_mangle]
pub extern "C" fn lc_shade_every(n: u32, backend: u32) -> i32 {
    shade(n, backend, true)
}

fn shade(n: u32, backend: u32, every: bool) -> i32 {
    let (buf, st) = state();
    let n = n as usize;
    match (backend, &st.f32_scene, &st.fx_scene) {
        (0, Some(s), _) => {
            shade_into(
                s,
                &buf.gbuffer,
                &mut buf.rgba,
                &mut buf.linear,
                n,
                every,
                |_, _| {},
            );
        }
        (1, _, Some(s)) => {
            let bits = &mut buf.fixed_bits;
            let raw = |i: usize, c: Rgb<Fx>| {
                for (k, v) in [c.r, c.g, c.b].into_iter().enumerate() {
                    if let Some(slot) = bits.get_mut(3 * i + k) {
                        *slot = v.to_bits();
                    }
                }
            };
            let (g, rgba, linear) = (&buf.gbuffer, &mut buf.rgba, &mut buf.linear);
            shade_into(s, g, rgba, linear, n, every, raw);
        }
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
