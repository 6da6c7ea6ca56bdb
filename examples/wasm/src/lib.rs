//! lightcore as a WebAssembly module: plain functions over linear memory, no bindings, no
//! state but the last error message.
//!
//! The caller (the package's `index.js`) lays out a parameter block (lights and material, as
//! `f32`s), a G-buffer (structure of arrays: positions, normals, view directions) and the
//! output arrays in the module's memory above its initial size, growing it as needed, and
//! calls [`lc_shade`]: the scene is built from the block in the backend asked for and the
//! points shaded through lightcore's batch path. Parameters lightcore refuses come back as an
//! error code with a message naming the backend, the light and the parameter
//! ([`lc_error_message`]); nothing traps. The module imports nothing: a reachable panic would
//! appear as an import, and the tests check there is none.
//!
//! Features: `fixed` (the fixed-point backend) and `area-lights`, both on by default (the
//! small module of the package, `lightcore-f32.wasm`, has neither), and `batch`, shading
//! through lightcore's batch path rather than point by point (the simd128 modules).
//!
//! # Parameter block (`f32`s)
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

pub use block::{scene, Refusal, Scene, AMBIENT, MAX_LIGHTS, PARAMS};
use core::cell::UnsafeCell;
#[cfg(feature = "fixed")]
use lightcore::Fx;
#[cfg(not(feature = "batch"))]
use lightcore::SurfacePoint;
use lightcore::{Encoding, Rgb, Scalar, Shader};

/// The message of the last refusal, and its length.
struct Message {
    text: [u8; 128],
    len: usize,
}

/// The module's one piece of state. wasm32-unknown-unknown runs one thread, and every
/// exported function takes it for the length of the call only.
struct Global<T>(UnsafeCell<T>);

// SAFETY: the module is single-threaded (no shared memory), so no two accesses overlap.
unsafe impl<T> Sync for Global<T> {}

static MESSAGE: Global<Message> = Global(UnsafeCell::new(Message {
    text: [0; 128],
    len: 0,
}));

fn message() -> &'static mut Message {
    // SAFETY: single-threaded; each exported function is the only user while it runs, and
    // none calls another.
    unsafe { &mut *MESSAGE.0.get() }
}

/// The message of the last refusal (UTF-8, [`lc_error_message_len`] bytes).
#[no_mangle]
pub extern "C" fn lc_error_message() -> *const u8 {
    message().text.as_ptr()
}

/// The length of [`lc_error_message`].
#[no_mangle]
pub extern "C" fn lc_error_message_len() -> u32 {
    message().len as u32
}

/// What the module holds: bit 0 the fixed-point backend, bit 1 the area lights.
#[no_mangle]
pub extern "C" fn lc_features() -> u32 {
    u32::from(cfg!(feature = "fixed")) | u32::from(cfg!(feature = "area-lights")) << 1
}

/// [`PARAMS`], the parameter block's length in `f32`s.
#[no_mangle]
pub extern "C" fn lc_params_len() -> u32 {
    PARAMS as u32
}

/// Error code: the backend is not 0 (f32) or 1 (fixed point), or not in this module.
pub const NO_SUCH_BACKEND: i32 = -1;

/// Where one call reads and writes: the caller's regions of linear memory.
struct Regions<'a> {
    gbuffer: &'a [f32],
    rgba: &'a mut [u8],
    linear: &'a mut [f32],
    bits: &'a mut [i32],
}

/// Writes point `i`'s results: sRGB with alpha (transparent black where the normal is zero,
/// unless `every`), the linear colour, and its bits (`raw`).
fn put<S: Scalar>(
    r: &mut Regions<'_>,
    i: usize,
    normal: [f32; 3],
    shaded: Rgb<S>,
    every: bool,
    raw: &impl Fn(Rgb<S>) -> [i32; 3],
) {
    let (colour, alpha) = if normal == [0.0; 3] && !every {
        (Rgb::BLACK, 0)
    } else {
        (shaded, 255)
    };
    let [red, green, blue] = colour.to_rgb8(Encoding::Srgb);
    let slot = |s: &mut [u8], k: usize| {
        s.get_mut(k..k + 4)
            .map(|p| p.copy_from_slice(&[red, green, blue, alpha]))
    };
    let _ = slot(r.rgba, 4 * i);
    if let Some(l) = r.linear.get_mut(3 * i..3 * i + 3) {
        l.copy_from_slice(&colour.to_f32());
    }
    if let Some(b) = r.bits.get_mut(3 * i..3 * i + 3) {
        b.copy_from_slice(&raw(colour));
    }
}

/// Shades the first `n` points of `r.gbuffer` (nine columns of `n`) under `scene`, point by
/// point (the plain modules, built for size: at opt-level "s" rustc does not vectorise, and
/// the batch's loops would cost a third of the module). The same bits as the batch path.
#[cfg(not(feature = "batch"))]
fn shade_into<S: Scalar>(
    scene: &Scene<S>,
    r: &mut Regions<'_>,
    n: usize,
    every: bool,
    raw: impl Fn(Rgb<S>) -> [i32; 3],
) {
    let (lights, material) = scene;
    let shader = Shader::new(lights, material);
    for i in 0..n {
        // Element i of column c, or 0: `get` keeps the loop free of bounds-check panics.
        let at = |c: usize| r.gbuffer.get(c * n + i).copied().unwrap_or(0.0);
        let v = |c: usize| [at(c), at(c + 1), at(c + 2)];
        let normal = v(3);
        let point = SurfacePoint::from_f32(v(0), normal, v(6));
        put(r, i, normal, shader.shade(&point), every, &raw);
    }
}

/// Shades the first `n` points of `r.gbuffer` (nine columns of `n`) under `scene` through
/// lightcore's batch path, `BATCH` points at a time (the simd128 modules, built for speed).
#[cfg(feature = "batch")]
fn shade_into<S: Scalar>(
    scene: &Scene<S>,
    r: &mut Regions<'_>,
    n: usize,
    every: bool,
    raw: impl Fn(Rgb<S>) -> [i32; 3],
) {
    use lightcore::SurfacePoints;
    /// Points shaded by one call of the batch path: its columns and results are on the stack.
    const BATCH: usize = 256;
    let (lights, material) = scene;
    let shader = Shader::new(lights, material);
    // Made once, not for every batch: each batch writes the parts it reads (shade_batch sets
    // its outputs).
    let mut columns = [[S::ZERO; BATCH]; 9];
    let mut out = [[S::ZERO; BATCH]; 3];
    let mut start = 0;
    while start < n {
        let count = (n - start).min(BATCH);
        for (c, column) in columns.iter_mut().enumerate() {
            // The column's slice of this batch, converted in one loop (no per-point index).
            let from = c * n + start;
            let part = r.gbuffer.get(from..from + count).unwrap_or(&[]);
            for (v, x) in column.iter_mut().zip(part) {
                *v = S::from_f32(*x);
            }
        }
        let [px, py, pz, nx, ny, nz, vx, vy, vz] = &columns;
        fn first<S>(c: &[S], count: usize) -> &[S] {
            c.get(..count).unwrap_or(&[])
        }
        let points = SurfacePoints {
            positions: [first(px, count), first(py, count), first(pz, count)],
            normals: [first(nx, count), first(ny, count), first(nz, count)],
            views: [first(vx, count), first(vy, count), first(vz, count)],
        };
        let [red, green, blue] = &mut out;
        shader.shade_batch(&points, [red, green, blue]);
        // The normals as given (`put` tells a zero one), from the batch's slices.
        let gbuffer = r.gbuffer;
        let normals = [3, 4, 5].map(|c| {
            let from = c * n + start;
            gbuffer.get(from..from + count).unwrap_or(&[])
        });
        for j in 0..count {
            let get = |o: &[S; BATCH]| o.get(j).copied().unwrap_or(S::ZERO);
            let shaded = Rgb::new(get(red), get(green), get(blue));
            let normal = normals.map(|c| c.get(j).copied().unwrap_or(0.0));
            put(r, start + j, normal, shaded, every, &raw);
        }
        start += count;
    }
}

/// The scene of the block in backend `S`, or the refusal's code (its message set, naming
/// `backend`).
fn build<S: Scalar>(params: &[f32; PARAMS], backend: &str) -> Result<Scene<S>, i32> {
    scene::<S>(params).map_err(|refusal| {
        let m = message();
        let (code, len) = block::describe(&refusal, backend, &mut m.text);
        m.len = len;
        code
    })
}

/// Builds the scene of the parameter block at `params` ([`PARAMS`] `f32`s) in `backend` (0:
/// f32, 1: fixed point) and shades `n` points: the G-buffer at `gbuffer` is nine columns of
/// `n` `f32`s (px, py, pz, nx, ny, nz, vx, vy, vz); the results go to `rgba` (4 bytes a
/// point, sRGB; alpha 0 and black where the normal is zero, unless `every` is 1), `linear` (3
/// `f32`s a point) and `bits` (3 `i32`s a point: the raw Q12.20 bits in fixed point, the
/// `f32` bits in f32). With `n` = 0 it only checks the block.
///
/// Returns 0, [`NO_SUCH_BACKEND`], or the refusal's code: `1 + i` for light `i`, 100 for the
/// ambient light or the material, 101 for the number of lights, 102 for the specular BRDF,
/// 103 for the ambient light's kind, with the reason in [`lc_error_message`] (for example
/// `fixed point: light 1: c_in (cosine of the inner half-angle): must be greater than c_out`).
///
/// # Safety
/// The regions must lie in the module's memory and not overlap: `params` [`PARAMS`] `f32`s,
/// `gbuffer` `9 n` `f32`s, `rgba` `4 n` bytes, `linear` and `bits` `3 n` each, all aligned
/// to 4 bytes. The package's wrapper lays them out so, above the module's initial memory,
/// which nothing in the module uses (it has no allocator).
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn lc_shade(
    params: *const f32,
    backend: u32,
    every: u32,
    n: u32,
    gbuffer: *const f32,
    rgba: *mut u8,
    linear: *mut f32,
    bits: *mut i32,
) -> i32 {
    let n = n as usize;
    // SAFETY: the caller's regions, as documented above.
    let (params, mut r) = unsafe {
        (
            &*(params as *const [f32; PARAMS]),
            Regions {
                gbuffer: core::slice::from_raw_parts(gbuffer, 9 * n),
                rgba: core::slice::from_raw_parts_mut(rgba, 4 * n),
                linear: core::slice::from_raw_parts_mut(linear, 3 * n),
                bits: core::slice::from_raw_parts_mut(bits, 3 * n),
            },
        )
    };
    let every = every != 0;
    message().len = 0;
    match backend {
        0 => match build::<f32>(params, "f32") {
            Ok(s) => shade_into(&s, &mut r, n, every, |c| {
                c.to_f32().map(|v| v.to_bits() as i32)
            }),
            Err(code) => return code,
        },
        #[cfg(feature = "fixed")]
        1 => match build::<Fx>(params, "fixed point") {
            Ok(s) => shade_into(&s, &mut r, n, every, |c| [c.r, c.g, c.b].map(Fx::to_bits)),
            Err(code) => return code,
        },
        _ => return NO_SUCH_BACKEND,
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
