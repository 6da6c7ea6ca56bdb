// The package's four modules, loaded through its own `load` (from the files web.sh built).
import { fileURLToPath } from 'node:url';
import { load } from '../package/index.js';

export const here = (p) => fileURLToPath(new URL(p, import.meta.url));

/** [file, load options] of every module the package ships. */
export const MODULES = [
  ['lightcore.wasm', { module: 'full', simd: false }],
  ['lightcore-simd.wasm', { module: 'full', simd: true }],
  ['lightcore-f32.wasm', { module: 'f32', simd: false }],
  ['lightcore-f32-simd.wasm', { module: 'f32', simd: true }],
];

/** The module `file` of the package, loaded by `load` from the options that choose it. */
export async function loaded(file, options) {
  const lc = await load(options);
  if (lc.features.file !== file) throw new Error(`load(${JSON.stringify(options)}) loaded ${lc.features.file}, not ${file}`);
  return lc;
}

/** A G-buffer of one point. */
export const onePoint = (x, n, wr) => new Float32Array([...x, ...n, ...wr]);
