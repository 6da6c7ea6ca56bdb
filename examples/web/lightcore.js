// Loads the lightcore wasm module and wraps its exports (plain functions over linear memory).

// The parameter block's length (examples/wasm/src/lib.rs): header, 8 lights, ambient light.
export const PARAMS = 18 + 16 * 8 + 10;

/** Instantiates the module from its bytes (an ArrayBuffer or a Uint8Array). */
export async function instantiate(bytes) {
  const { instance, module } = await WebAssembly.instantiate(bytes, {});
  const x = instance.exports;
  const maxPixels = x.lc_max_pixels();
  const f32 = (ptr, n) => new Float32Array(x.memory.buffer, ptr, n);
  return {
    module,
    maxPixels,
    /**
     * Sets the scene from a parameter block of exactly PARAMS numbers; returns { code, message }
     * (code 0: accepted). A block of another length throws a RangeError: a short one would
     * leave the previous block's tail in place.
     */
    configure(params) {
      if (params == null || params.length !== PARAMS) {
        throw new RangeError(`lightcore: the parameter block must hold ${PARAMS} numbers, not ${params == null ? params : params.length}`);
      }
      f32(x.lc_params(), PARAMS).set(params);
      const code = x.lc_configure();
      const bytes = new Uint8Array(x.memory.buffer, x.lc_error_message(), x.lc_error_message_len());
      return { code, message: new TextDecoder().decode(bytes) };
    },
    /** The nine G-buffer columns (px, py, pz, nx, ny, nz, vx, vy, vz), to fill in place. */
    gbuffer() {
      const base = x.lc_gbuffer();
      return Array.from({ length: 9 }, (_, k) => f32(base + 4 * k * maxPixels, maxPixels));
    },
    /**
     * Shades n pixels with backend 0 (f32) or 1 (fixed), leaving pixels with a zero normal
     * empty (unless { every: true }); returns { code, rgba, linear, fixedBits }
     * (fixedBits: the raw Q12.20 bits of the linear colour, set by the fixed-point backend).
     * n must be a whole number from 0 to maxPixels (else a RangeError). The arrays returned are
     * views of the module's memory: the next call overwrites them (copy what you keep).
     */
    shade(n, backend, { every = false } = {}) {
      if (!Number.isInteger(n) || n < 0 || n > maxPixels) {
        throw new RangeError(`lightcore: n must be a whole number from 0 to ${maxPixels}, not ${n}`);
      }
      // every: shade zero normals too (lc_shade_every) rather than leave them empty.
      const code = (every ? x.lc_shade_every : x.lc_shade)(n, backend);
      const m = n;
      return {
        code,
        rgba: new Uint8ClampedArray(x.memory.buffer, x.lc_rgba(), 4 * m),
        linear: f32(x.lc_linear(), 3 * m),
        fixedBits: new Int32Array(x.memory.buffer, x.lc_fixed_bits(), 3 * m),
      };
    },
  };
}
