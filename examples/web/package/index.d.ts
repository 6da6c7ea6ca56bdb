// Types of lightcore-wasm (index.js). Checked by `tsc --strict` on a consumer in the tests.

/** A colour: linear RGB as three numbers, or an sRGB CSS hex string ('#ff8000', '#f80'), decoded. */
export type Color = readonly [number, number, number] | Float32Array | string;
/** A point or direction: three numbers. */
export type Vector = readonly [number, number, number] | Float32Array;
/** The number type lightcore shades in. */
export type Backend = 'f32' | 'fixed';

/** The parameter block's length in numbers. */
export declare const PARAMS: number;
/** Most lights in a scene (8). */
export declare const MAX_LIGHTS: number;

/** A refused parameter: the message is lightcore's, naming the backend, the light and the parameter. */
export declare class LightcoreError extends Error {
  readonly name: 'LightcoreError';
  /** 1 + i for light i, 100 the material or ambient light, 101 the light count, 102 the BRDF, 103 the ambient kind, -1 the backend. */
  readonly code: number;
}

/** A colour as linear RGB: a triple as it is, an sRGB hex string decoded (IEC 61966-2-1). */
export declare function linearColor(value: Color, what?: string): [number, number, number];
/** Whether this engine runs simd128. */
export declare function simdSupported(): boolean;

/** A light's colour: `color` (default white) times `intensity` (default 1). */
export interface Emitter {
  color?: Color;
  intensity?: number;
}
/** A decay `(g / d)^beta`, beta 0, 1 or 2 (default 2, g = 1), and a range (0: none). */
export interface Decaying {
  beta?: 0 | 1 | 2;
  g?: number;
  range?: number;
}
/** A spot's direction: `aim`, the direction it shines in, or `target`, the point it is aimed at. */
export type Aimed = { aim: Vector; target?: never } | { target: Vector; aim?: never };
/** A cone: half-angles in radians (glTF's; default 0 and π/4), or the cosines of the half-angles. */
export type Cone =
  | { innerAngle?: number; outerAngle?: number; cosInner?: never; cosOuter?: never }
  | { cosInner: number; cosOuter: number; innerAngle?: never; outerAngle?: never };

/** The material's specular part. */
export interface Specular {
  model: 'phong' | 'blinn';
  color?: Color;
  /** 1 to 1024. */
  exponent: number;
}

/** A scene: up to eight lights, the ambient light and the material. Each method returns the scene. */
export declare class Scene {
  constructor();
  addDirectionalLight(light: { direction: Vector } & Emitter): this;
  addPointLight(light: { position: Vector } & Emitter & Decaying): this;
  addSpotLight(light: { position: Vector } & Aimed & Cone & Emitter & Decaying): this;
  addDirectionalSpotLight(light: { position: Vector } & Aimed & Cone & Emitter): this;
  addCosineLight(light: { position: Vector } & Aimed & Emitter): this;
  /** The full module only. */
  addSphereLight(light: { center: Vector; radius: number; g?: number } & Emitter): this;
  /** The full module only. */
  addDiskLight(light: { center: Vector; facing: Vector; radius: number; g?: number } & Emitter): this;
  /** The full module only. */
  addQuadLight(light: { center: Vector; u: Vector; v: Vector; g?: number } & Emitter): this;
  setAmbient(color: Color): this;
  setHemisphere(ambient: { sky: Color; ground: Color; up?: Vector }): this;
  setMaterial(material?: { diffuse?: Color; specular?: Specular; emission?: Color; ambient?: Color }): this;
  readonly lightCount: number;
  /** The module's parameter block (PARAMS numbers). */
  toBlock(): Float32Array;
}

/** What `shade` gives: new arrays, the caller's to keep. */
export interface Shaded {
  /** 8-bit sRGB with alpha, 4 a point (alpha 0 where the normal is zero, unless `every`). */
  rgba: Uint8ClampedArray;
  /** The linear colour, 3 a point. */
  linear: Float32Array;
  /** 3 a point: the Q12.20 bits in fixed point, the f32 bits in f32. */
  bits: Int32Array;
}

export interface ShadeOptions {
  /** Default 'f32'. */
  backend?: Backend;
  /** Shade points with a zero normal too, rather than leave them transparent. */
  every?: boolean;
}

/** A loaded module; any number of scenes and G-buffer sizes. */
export declare class Lightcore {
  private constructor();
  readonly module: WebAssembly.Module;
  /** `file`: the module's file name, or 'source' when given as `source`. */
  readonly features: { readonly module: 'full' | 'f32'; readonly simd: boolean; readonly file: string; readonly fixed: boolean; readonly areaLights: boolean };
  /** Throws a LightcoreError if lightcore refuses the scene in `backend`. */
  check(scene: Scene, backend?: Backend): void;
  /** `gbuffer`: nine columns of n numbers (px, py, pz, nx, ny, nz, vx, vy, vz). */
  shade(scene: Scene, gbuffer: Float32Array, options?: ShadeOptions): Shaded;
  /** `shade` from a parameter block of PARAMS numbers. */
  shadeBlock(block: ArrayLike<number>, gbuffer: Float32Array, options?: ShadeOptions): Shaded;
}

export interface LoadOptions {
  /** 'full' (default): both backends, every light model; 'f32': f32 and punctual lights only, small. */
  module?: 'full' | 'f32';
  /** 'auto' (default): simd128 where the engine has it. */
  simd?: 'auto' | boolean;
  /** The module's bytes, or its URL. */
  source?: BufferSource | string | URL;
}

export declare function load(options?: LoadOptions): Promise<Lightcore>;
