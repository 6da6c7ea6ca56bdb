// wasm against JavaScript in Node on the same G-buffer: 1024 × 1024 points (16 calls of 65536
// through the package's `shadeBlock`), one point light (beta 2), Lambert + Blinn (32), in each
// of the package's modules. Prints `figure NAME VALUE UNIT` lines. `node bench.mjs [--smoke]`
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';
import { load, PARAMS } from './package/index.js';
import { scene, shade } from './reference.js';

const smoke = process.argv.includes('--smoke');
const CHUNK = 256 * 256, CHUNKS = smoke ? 1 : 16, RUNS = smoke ? 1 : 7, PROCESSES = smoke ? 1 : 3;

// Each measurement's best time (ms) in one Node process.
async function measure() {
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

  // Every measurement once per round, the rounds interleaved, the best round of each kept: a
  // slow spell of the machine then falls on every module alike, not on one of two modules
  // whose ratio is a figure.
  const measurements = [];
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
      measurements.push([`${key}_${backend}`, () => { for (let c = 0; c < CHUNKS; c++) lc.shadeBlock(p, gbuffer, { backend }); }]);
    }
  }
  const s = scene(p), out = new Float64Array(3 * CHUNK);
  measurements.push(['javascript', () => {
    for (let c = 0; c < CHUNKS; c++) for (let k = 0; k < CHUNK; k++) {
      const rgb = shade(s, [cols[0][k], cols[1][k], cols[2][k]], [cols[3][k], cols[4][k], cols[5][k]], [cols[6][k], cols[7][k], cols[8][k]]);
      out[3 * k] = rgb[0]; out[3 * k + 1] = rgb[1]; out[3 * k + 2] = rgb[2];
    }
  }]);
  const best = new Map(measurements.map(([name]) => [name, Infinity]));
  for (let r = 0; r < RUNS; r++) {
    for (const [name, f] of measurements) {
      const t0 = performance.now();
      f();
      best.set(name, Math.min(best.get(name), performance.now() - t0));
    }
  }
  return Object.fromEntries(best);
}

// The best of each measurement over a few processes: how fast one process runs a module
// varies more than its runs do (the plain full module 6.8 to 8.3 million shades per second
// in four processes, the simd128 one 19.9 to 20.1, 2026-12-23), so one process could
// decide the simd128 over plain ratio by chance.
if (process.argv.includes('--child')) {
  console.log(JSON.stringify(await measure()));
} else {
  const args = [fileURLToPath(import.meta.url), '--child', ...(smoke ? ['--smoke'] : [])];
  const best = {};
  for (let i = 0; i < PROCESSES; i++) {
    const times = JSON.parse(execFileSync(process.execPath, args, { encoding: 'utf8' }));
    for (const [name, ms] of Object.entries(times)) best[name] = Math.min(best[name] ?? Infinity, ms);
  }
  const figures = {};
  for (const [name, ms] of Object.entries(best)) figures[name] = (CHUNK * CHUNKS) / (ms / 1000);
  for (const [k, v] of Object.entries(figures)) console.log(`figure node_${k} ${v.toFixed(0)} shades/s`);
  console.log(`figure node_wasm_simd128_f32_over_wasm_f32 ${(figures.wasm_simd128_f32 / figures.wasm_f32).toFixed(2)} times`);
  console.log(`figure node_wasm_simd128_f32_over_javascript ${(figures.wasm_simd128_f32 / figures.javascript).toFixed(2)} times`);
}
