// Types of lightcore.js, the wrapper of lightcore's wasm module (checked by `tsc --strict` on
// test/consumer.ts in scripts/web.sh).

/** The parameter block's length: header, 8 lights, ambient light (examples/wasm/src/lib.rs). */
export declare const PARAMS: number;

/** What `configure` gives: code 0 if the block was accepted, else the code and lightcore's message. */
export interface Configured {
  /** 0: accepted; 1 + i: light i refused; 100 the scene, 101 the light count, 102 the BRDF. */
  code: number;
  /** Names the light and parameter refused, and why; empty when accepted. */
  message: string;
}

/**
 * What `shade` gives: views of the module's memory, which the next call overwrites (copy what
 * you keep).
 */
export interface Shaded {
  /** Nonzero if the scene was not configured. */
  code: number;
  /** 8-bit sRGB with alpha, 4 per pixel (a zero normal: transparent unless `every`). */
  rgba: Uint8ClampedArray;
  /** The linear colour, 3 per pixel. */
  linear: Float32Array;
  /** The raw Q12.20 bits of the linear colour, 3 per pixel, set by the fixed-point backend. */
  fixedBits: Int32Array;
}

/** 0: f32; 1: fixed point (Q12.20). */
export type Backend = 0 | 1;

/** An instantiated module. */
export interface Lightcore {
  module: WebAssembly.Module;
  /** The most pixels one `shade` call takes. */
  maxPixels: number;
  /** Sets the scene; a block of another length than PARAMS throws a RangeError. */
  configure(params: ArrayLike<number>): Configured;
  /** The nine G-buffer columns (px, py, pz, nx, ny, nz, vx, vy, vz), each maxPixels long, to fill in place. */
  gbuffer(): Float32Array[];
  /** Shades n pixels (a whole number from 0 to maxPixels, else a RangeError). */
  shade(n: number, backend: Backend, options?: { every?: boolean }): Shaded;
}

/** Instantiates the module from its bytes. */
export declare function instantiate(bytes: ArrayBuffer | Uint8Array): Promise<Lightcore>;
