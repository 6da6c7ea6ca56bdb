// wasm against JavaScript in Node on the same G-buffer: 1024 × 1024 points (16 calls of 65536
// through the package's `shadeBlock`), one point light (beta 2), Lambert + Blinn (32), in each
// of the package's modules. Prints `figure NAME VALUE UNIT` lines. `node bench.mjs [--smoke]`
import { load, PARAMS } from './package/index.js';
import { scene, shade } from './reference.js';

const smoke = process.argv.includes('--smoke');
const CHUNK = 256 * 256, CHUNKS = smoke ? 1 : 16, RUNS = smoke ? 1 : 5;

const p = new Float32Array(PARAMS);
p.set([0.7, 0.7, 0.7], 3); p[6] = 2; p.set([0.4, 0.4, 0.4], 7); p[10] = 32; p[17] = 1;
p.set([1, 1.5, 1.0, 1.5, 0, 0, 0, 0.8, 0.7, 0.6, 0, 0, 2, 1.5], 18);
// A curved floor seen from above, as in the host benchmark.
const gbuffer = new Float32Array(9 * CHUNK);
const cols = Array.from({ length: 9 }, (_, c) => gbuffer.subarray(c * CHUNK, (c + 1) * CHUNK));
for (let k = 0; k < CHUNK; k++) {
  const u = (k % 256) / 64 - 2, v = Math.floor(k / 256) / 64 - 2;
  const n = [-0.1 * u, 1, -0.1 * v], nl = Math.hypot(...n);
  const x = [u, 0.05 * (u * u + v * v), v];
  const w = [-x[0], 4 - x[1], 3 - x[2]], wl = Math.hypot(...w);
  [x[0], x[1], x[2], n[0] / nl, n[1] / nl, n[2] / nl, w[0] / wl, w[1] / wl, w[2] / wl].forEach((val, c) => { cols[c][k] = val; });
}

const best = (f) => { let t = Infinity; for (let r = 0; r < RUNS; r++) { const t0 = performance.now(); f(); t = Math.min(t, performance.now() - t0); } return t; };
const figures = {};
const modules = [
  [{ module: 'full', simd: false }, 'wasm', ['f32', 'fixed']],
  [{ module: 'full', simd: true }, 'wasm_simd128', ['f32', 'fixed']],
  [{ module: 'f32', simd: false }, 'wasm_small', ['f32']],
  [{ module: 'f32', simd: true }, 'wasm_small_simd128', ['f32']],
];
for (const [options, key, backends] of modules) {
  const lc = await load(options);
  for (const backend of backends) {
    // Each call builds the scene, copies the G-buffer in, shades and encodes to sRGB, and
    // copies the results out: what a page pays.
    const ms = best(() => { for (let c = 0; c < CHUNKS; c++) lc.shadeBlock(p, gbuffer, { backend }); });
    figures[`${key}_${backend}`] = (CHUNK * CHUNKS) / (ms / 1000);
  }
}
const s = scene(p), out = new Float64Array(3 * CHUNK);
const ms = best(() => {
  for (let c = 0; c < CHUNKS; c++) for (let k = 0; k < CHUNK; k++) {
    const rgb = shade(s, [cols[0][k], cols[1][k], cols[2][k]], [cols[3][k], cols[4][k], cols[5][k]], [cols[6][k], cols[7][k], cols[8][k]]);
    out[3 * k] = rgb[0]; out[3 * k + 1] = rgb[1]; out[3 * k + 2] = rgb[2];
  }
});
figures.javascript = (CHUNK * CHUNKS) / (ms / 1000);
for (const [k, v] of Object.entries(figures)) console.log(`figure node_${k} ${v.toFixed(0)} shades/s`);
console.log(`figure node_wasm_simd128_f32_over_wasm_f32 ${(figures.wasm_simd128_f32 / figures.wasm_f32).toFixed(2)} times`);
console.log(`figure node_wasm_simd128_f32_over_javascript ${(figures.wasm_simd128_f32 / figures.javascript).toFixed(2)} times`);
