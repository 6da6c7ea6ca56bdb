// lightcore for the web: the classic light models and BRDFs, shaded by lightcore's wasm
// module in f32 or in fixed point. An ES module for Node and the browser; types in index.d.ts.
//
// const lc = await load();                       // the full module, simd128 where supported
// const scene = new Scene()
//   .addPointLight({ position: [0, 3, 1], color: '#fff2d9', intensity: 2, g: 2 })
//   .setMaterial({ diffuse: [0.6, 0.6, 0.6], specular: { model: 'blinn', color: [0.4, 0.4, 0.4], exponent: 32 } });
// const { rgba, linear } = lc.shade(scene, gbuffer, { backend: 'fixed' });

/** The parameter block's length in numbers (examples/wasm/src/lib.rs documents it). */
export const PARAMS = 18 + 16 * 8 + 10;
/** Most lights in a scene. */
export const MAX_LIGHTS = 8;
const AMBIENT = 18 + 16 * MAX_LIGHTS;

/** An error of lightcore's: a refused parameter (the message names the backend, the light and the parameter). */
export class LightcoreError extends Error {
  constructor(message, code) {
    super(message);
    this.name = 'LightcoreError';
    /** The module's error code: 1 + i for light i, 100 the material or ambient light, 101 the light count, -1 the backend. */
    this.code = code;
  }
}

const isTriple = (v) => Array.isArray(v) || ArrayBuffer.isView(v);

function triple(v, what) {
  if (!isTriple(v) || v.length !== 3 || ![...v].every((x) => typeof x === 'number')) {
    throw new TypeError(`lightcore: ${what} must be 3 numbers, not ${JSON.stringify(v)}`);
  }
  return [v[0], v[1], v[2]];
}

function number(v, what) {
  if (typeof v !== 'number') throw new TypeError(`lightcore: ${what} must be a number, not ${JSON.stringify(v)}`);
  return v;
}

/** An sRGB code (0 to 1) decoded to linear light (IEC 61966-2-1). */
const decode = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

/**
 * A colour as linear RGB: a triple is taken as linear already; a CSS hex string ('#ff8000' or
 * '#f80') is an sRGB colour, as a colour picker gives it, and is decoded (as three.js does).
 */
export function linearColor(value, what = 'colour') {
  if (typeof value === 'string') {
    const m = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(value);
    if (!m) throw new TypeError(`lightcore: ${what} must be '#rgb', '#rrggbb' or 3 numbers, not ${JSON.stringify(value)}`);
    const h = m[1].length === 3 ? [...m[1]].map((c) => c + c).join('') : m[1];
    return [0, 2, 4].map((i) => decode(parseInt(h.slice(i, i + 2), 16) / 255));
  }
  return triple(value, what);
}

/** `color` times `intensity` (default 1), linear. */
const light = (color, intensity = 1) => linearColor(color, 'color').map((c) => c * number(intensity, 'intensity'));

/**
 * The cosines of a cone given by its cosines (`cosInner`, `cosOuter`) or by its half-angles in
 * radians (`innerAngle`, `outerAngle`: glTF's names and defaults, 0 and π/4).
 */
function cone(o) {
  if (o.cosInner !== undefined || o.cosOuter !== undefined) {
    return [number(o.cosInner, 'cosInner'), number(o.cosOuter, 'cosOuter')];
  }
  return [Math.cos(number(o.innerAngle ?? 0, 'innerAngle')), Math.cos(number(o.outerAngle ?? Math.PI / 4, 'outerAngle'))];
}

/** The direction a spot shines in: `aim`, or from `position` toward `target`. */
function aim(o, position) {
  if (o.target !== undefined) {
    const t = triple(o.target, 'target');
    return [t[0] - position[0], t[1] - position[1], t[2] - position[2]];
  }
  return triple(o.aim, 'aim');
}

/**
 * A scene: up to eight lights, the ambient light and the material, built in JavaScript. Any
 * number of scenes can be shaded by one loaded module. Parameters are checked by lightcore when
 * the scene is shaded (or `check`ed), in the backend used, and refused with a LightcoreError
 * naming the backend, the light and the parameter; JavaScript values of the wrong kind throw a
 * TypeError at once. Every `add…`/`set…` returns the scene, so calls chain.
 */
export class Scene {
  #lights = [];
  #ambient = { kind: 0, la: [0, 0, 0] };
  #material = { md: [1, 1, 1], spec: 0, ms: [0, 0, 0], gamma: 1, le: [0, 0, 0], ma: [0, 0, 0] };

  #add(type, p, d, l, rest = []) {
    if (this.#lights.length >= MAX_LIGHTS) {
      throw new LightcoreError(`light set: is full (at most ${MAX_LIGHTS} lights)`, 101);
    }
    const slot = new Array(16).fill(0);
    slot.splice(0, 10, type, ...p, ...d, ...l);
    rest.forEach((v, k) => { slot[10 + k] = v; });
    this.#lights.push(slot);
    return this;
  }

  /** A directional light: `direction` points toward the light (any length). */
  addDirectionalLight({ direction, color = [1, 1, 1], intensity }) {
    return this.#add(0, [0, 0, 0], triple(direction, 'direction'), light(color, intensity));
  }

  /** A point light: `(g / d)^beta` decay (beta 0, 1 or 2), and an optional range with Filament's window. */
  addPointLight({ position, color = [1, 1, 1], intensity, beta = 2, g = 1, range = 0 }) {
    const p = triple(position, 'position');
    return this.#add(1, p, [0, 0, 0], light(color, intensity), [0, 0, number(beta, 'beta'), number(g, 'g'), number(range, 'range')]);
  }

  /** A spot light on a point light: `aim` (the direction it shines in) or `target`; the cone by half-angles (radians) or cosines. */
  addSpotLight(o) {
    const p = triple(o.position, 'position');
    const [cIn, cOut] = cone(o);
    return this.#add(2, p, aim(o, p), light(o.color ?? [1, 1, 1], o.intensity), [cIn, cOut, number(o.beta ?? 2, 'beta'), number(o.g ?? 1, 'g'), number(o.range ?? 0, 'range')]);
  }

  /** A spot light on a directional light: parallel rays along its axis, shaped by its cone. */
  addDirectionalSpotLight(o) {
    const p = triple(o.position, 'position');
    const [cIn, cOut] = cone(o);
    return this.#add(3, p, aim(o, p), light(o.color ?? [1, 1, 1], o.intensity), [cIn, cOut]);
  }

  /** The cosine light: a spot whose falloff is the cosine to its axis. */
  addCosineLight(o) {
    const p = triple(o.position, 'position');
    return this.#add(4, p, aim(o, p), light(o.color ?? [1, 1, 1], o.intensity));
  }

  /** A sphere light (the full module only). */
  addSphereLight({ center, radius, color = [1, 1, 1], intensity, g = 1 }) {
    return this.#add(5, triple(center, 'center'), [0, 0, 0], light(color, intensity), [number(radius, 'radius'), 0, 0, number(g, 'g')]);
  }

  /** A one-sided disk light facing `facing` (the full module only). */
  addDiskLight({ center, facing, radius, color = [1, 1, 1], intensity, g = 1 }) {
    return this.#add(6, triple(center, 'center'), triple(facing, 'facing'), light(color, intensity), [number(radius, 'radius'), 0, 0, number(g, 'g')]);
  }

  /** A one-sided rectangle with perpendicular edges `u`, `v`, emitting toward u × v (the full module only). */
  addQuadLight({ center, u, v, color = [1, 1, 1], intensity, g = 1 }) {
    return this.#add(7, triple(center, 'center'), triple(u, 'u'), light(color, intensity), [...triple(v, 'v'), number(g, 'g')]);
  }

  /** The constant ambient light `La` (multiplied by the material's ambient colour). */
  setAmbient(color) {
    this.#ambient = { kind: 0, la: linearColor(color, 'ambient') };
    return this;
  }

  /** A hemisphere ambient light: `sky` above, `ground` below, blended by 0.5 (n · up) + 0.5. */
  setHemisphere({ sky, ground, up = [0, 1, 0] }) {
    this.#ambient = { kind: 1, la: [0, 0, 0], sky: linearColor(sky, 'sky'), ground: linearColor(ground, 'ground'), up: triple(up, 'up') };
    return this;
  }

  /**
   * The material: `diffuse` (md), an optional `specular` { model: 'phong' | 'blinn', color, exponent },
   * `emission` (Le) and `ambient` (ma). Colours as linear triples or sRGB hex strings.
   */
  setMaterial({ diffuse = [1, 1, 1], specular, emission = [0, 0, 0], ambient = [0, 0, 0] } = {}) {
    let spec = 0, ms = [0, 0, 0], gamma = 1;
    if (specular !== undefined) {
      spec = { phong: 1, blinn: 2 }[specular.model];
      if (spec === undefined) throw new TypeError(`lightcore: specular.model must be 'phong' or 'blinn', not ${JSON.stringify(specular.model)}`);
      ms = linearColor(specular.color ?? [1, 1, 1], 'specular colour');
      gamma = number(specular.exponent, 'specular exponent');
    }
    this.#material = { md: linearColor(diffuse, 'diffuse'), spec, ms, gamma, le: linearColor(emission, 'emission'), ma: linearColor(ambient, 'ambient') };
    return this;
  }

  /** How many lights the scene holds. */
  get lightCount() {
    return this.#lights.length;
  }

  /** The scene as the module's parameter block (PARAMS numbers). */
  toBlock() {
    const p = new Float32Array(PARAMS);
    const m = this.#material;
    p.set(this.#ambient.la, 0);
    p.set(m.md, 3);
    p[6] = m.spec;
    p.set(m.ms, 7);
    p[10] = m.gamma;
    p.set(m.le, 11);
    p.set(m.ma, 14);
    p[17] = this.#lights.length;
    this.#lights.forEach((slot, i) => p.set(slot, 18 + 16 * i));
    if (this.#ambient.kind === 1) p.set([1, ...this.#ambient.sky, ...this.#ambient.ground, ...this.#ambient.up], AMBIENT);
    return p;
  }
}

// The smallest module that uses a simd128 instruction: `WebAssembly.validate` accepts it
// only where simd128 is supported (the check of wasm-feature-detect).
const SIMD_PROBE = new Uint8Array([0, 97, 115, 109, 1, 0, 0, 0, 1, 5, 1, 96, 0, 1, 123, 3, 2, 1, 0, 10, 10, 1, 8, 0, 65, 0, 253, 15, 253, 98, 11]);

/** Whether this engine runs simd128. */
export function simdSupported() {
  return typeof WebAssembly === 'object' && WebAssembly.validate(SIMD_PROBE);
}

const FILES = { full: 'lightcore', f32: 'lightcore-f32' };

async function bytesOf(url) {
  if (url.protocol === 'file:') {
    const { readFile } = await import('node:fs/promises');
    return readFile(url);
  }
  const response = await fetch(url);
  if (!response.ok) throw new Error(`lightcore: could not load ${url} (${response.status})`);
  return response.arrayBuffer();
}

/**
 * Loads a module: `module` 'full' (both backends, every light model) or 'f32' (the small one:
 * f32, punctual lights only, at most 16 KiB); `simd` 'auto' (simd128 where the engine has it),
 * true or false; `source`, the module's bytes or URL, to load it from elsewhere (a bundler's
 * asset URL, say). Resolves to a Lightcore.
 */
export async function load({ module = 'full', simd = 'auto', source } = {}) {
  const name = FILES[module];
  if (!name) throw new TypeError(`lightcore: module must be 'full' or 'f32', not ${JSON.stringify(module)}`);
  const useSimd = simd === 'auto' ? simdSupported() : Boolean(simd);
  let bytes = source;
  let file = 'source';
  if (bytes === undefined || typeof bytes === 'string' || bytes instanceof URL) {
    const url = bytes === undefined ? new URL(`./wasm/${name}${useSimd ? '-simd' : ''}.wasm`, import.meta.url) : new URL(bytes, import.meta.url);
    file = url.pathname.slice(url.pathname.lastIndexOf('/') + 1);
    bytes = await bytesOf(url);
  }
  const { instance, module: compiled } = await WebAssembly.instantiate(bytes, {});
  return new Lightcore(instance, compiled, { module, simd: useSimd, file });
}

/**
 * A loaded module. It keeps no scene: each `shade` builds its scene's lights in the backend
 * asked for (a few microseconds), so any number of scenes and G-buffer sizes can share it.
 * The module's memory grows as a G-buffer needs.
 */
export class Lightcore {
  #x;
  #base;

  constructor(instance, module, { module: kind, simd, file }) {
    this.#x = instance.exports;
    // Nothing in the module uses memory beyond its initial size (it has no allocator): the
    // parameter block, the G-buffer and the results go there.
    this.#base = this.#x.memory.buffer.byteLength;
    const features = this.#x.lc_features();
    /** The WebAssembly.Module. */
    this.module = module;
    /** What this module holds. */
    this.features = Object.freeze({ module: kind, simd, file, fixed: (features & 1) !== 0, areaLights: (features & 2) !== 0 });
  }

  #backend(backend) {
    if (backend === 'f32') return 0;
    if (backend === 'fixed') {
      if (!this.features.fixed) throw new LightcoreError("fixed point: not in this module (load({ module: 'full' }) has it)", -1);
      return 1;
    }
    throw new TypeError(`lightcore: backend must be 'f32' or 'fixed', not ${JSON.stringify(backend)}`);
  }

  /** Throws a LightcoreError if lightcore refuses the scene in `backend` ('f32' or 'fixed'). */
  check(scene, backend = 'f32') {
    this.shadeBlock(scene.toBlock(), new Float32Array(0), { backend });
  }

  /**
   * Shades the points of `gbuffer`, a Float32Array of nine columns of n numbers each (px, py,
   * pz, nx, ny, nz, vx, vy, vz: positions, unit normals, unit view directions), under `scene`.
   * Returns new arrays, the caller's to keep: `rgba` (4 bytes a point, sRGB, alpha 0 where the
   * normal is zero unless `every`), `linear` (3 numbers a point) and `bits` (3 a point: the
   * Q12.20 bits in fixed point, the f32 bits in f32). Throws a LightcoreError for a refused
   * scene.
   */
  shade(scene, gbuffer, options = {}) {
    return this.shadeBlock(scene.toBlock(), gbuffer, options);
  }

  /** `shade` from a parameter block (PARAMS numbers) rather than a Scene. */
  shadeBlock(block, gbuffer, { backend = 'f32', every = false } = {}) {
    if (block == null || block.length !== PARAMS) {
      throw new RangeError(`lightcore: the parameter block must hold ${PARAMS} numbers, not ${block == null ? block : block.length}`);
    }
    if (!(gbuffer instanceof Float32Array) || gbuffer.length % 9 !== 0) {
      throw new RangeError('lightcore: the G-buffer must be a Float32Array of nine columns of equal length');
    }
    const b = this.#backend(backend);
    const n = gbuffer.length / 9;
    const x = this.#x;
    // The layout above the initial memory: block, G-buffer, rgba, linear, bits (4-byte aligned).
    const at = [PARAMS * 4, 36 * n, 4 * n, 12 * n, 12 * n].reduce((offsets, size) => {
      offsets.push(offsets[offsets.length - 1] + size);
      return offsets;
    }, [this.#base]);
    const end = at[5];
    if (end > x.memory.buffer.byteLength) x.memory.grow(Math.ceil((end - x.memory.buffer.byteLength) / 65536));
    const buffer = x.memory.buffer;
    new Float32Array(buffer, at[0], PARAMS).set(block);
    new Float32Array(buffer, at[1], 9 * n).set(gbuffer);
    const code = x.lc_shade(at[0], b, every ? 1 : 0, n, at[1], at[2], at[3], at[4]);
    if (code !== 0) {
      const text = new Uint8Array(buffer, x.lc_error_message(), x.lc_error_message_len());
      throw new LightcoreError(new TextDecoder().decode(text) || `lightcore: error ${code}`, code);
    }
    return {
      rgba: new Uint8ClampedArray(buffer.slice(at[2], at[2] + 4 * n)),
      linear: new Float32Array(buffer.slice(at[3], at[3] + 12 * n)),
      bits: new Int32Array(buffer.slice(at[4], at[4] + 12 * n)),
    };
  }
}
