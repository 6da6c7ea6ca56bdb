// The npm package as a user gets it: `npm pack`, installed into a scratch project, imported by
// its name in Node (a script of the project's own), type-checked by `tsc --strict` there, and
// its tarball holding what it must.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { copyFileSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { here } from './modules.mjs';
import { scratchProject } from './scratch.mjs';

let scratch;
before(() => { scratch = scratchProject(); });
after(() => scratch?.cleanup());

test('the tarball holds the module, its types, the four wasm modules and the licences', () => {
  const list = execFileSync('tar', ['-tzf', scratch.tarball], { encoding: 'utf8' }).split('\n').filter(Boolean).sort();
  assert.deepEqual(list, [
    'package/LICENSE-APACHE', 'package/LICENSE-MIT', 'package/README.md', 'package/index.d.ts', 'package/index.js',
    'package/package.json', 'package/wasm/lightcore-f32-simd.wasm', 'package/wasm/lightcore-f32.wasm',
    'package/wasm/lightcore-simd.wasm', 'package/wasm/lightcore.wasm',
  ]);
});

test('a script of the scratch project imports it by name and shades, in both backends and both modules', () => {
  const script = `
    import { load, Scene, LightcoreError } from 'lightcore-wasm';
    const scene = new Scene()
      .addPointLight({ position: [0, 2, 0], color: '#ffffff', intensity: 4, beta: 2, g: 1 })
      .setMaterial({ diffuse: [0.5, 0.5, 0.5] });
    const up = new Float32Array([0, 0, 0, 0, 1, 0, 0, 1, 0]);
    const out = {};
    for (const module of ['full', 'f32']) {
      const lc = await load({ module });
      out[module] = { features: lc.features, f32: Array.from(lc.shade(scene, up).linear) };
      if (lc.features.fixed) out[module].fixed = Array.from(lc.shade(scene, up, { backend: 'fixed' }).linear);
    }
    try {
      (await load()).check(new Scene().addSpotLight({ position: [0, 1, 0], aim: [0, -1, 0], cosInner: 0.2, cosOuter: 0.9 }), 'fixed');
    } catch (e) { out.error = [e instanceof LightcoreError, e.message]; }
    console.log(JSON.stringify(out));
  `;
  writeFileSync(join(scratch.project, 'use.mjs'), script);
  const out = JSON.parse(execFileSync('node', ['use.mjs'], { cwd: scratch.project, encoding: 'utf8' }));
  // 4 · (1/2)^2 · 0.5 = 0.5 in every backend.
  for (const v of [...out.full.f32, ...out.full.fixed, ...out.f32.f32]) assert.ok(Math.abs(v - 0.5) < 1e-6, String(v));
  assert.equal(out.full.features.simd, true);
  assert.equal(out.f32.features.fixed, false);
  assert.deepEqual(out.error, [true, 'fixed point: light 0: c_in (cosine of the inner half-angle): must be greater than c_out']);
});

test('tsc --strict accepts a consumer of the installed package (and rejects what the types forbid)', () => {
  copyFileSync(here('../types/consumer.ts'), join(scratch.project, 'consumer.ts'));
  writeFileSync(join(scratch.project, 'tsconfig.json'), JSON.stringify({
    compilerOptions: { strict: true, noEmit: true, target: 'es2022', module: 'es2022', moduleResolution: 'bundler', lib: ['es2022', 'dom'] },
    files: ['consumer.ts'],
  }));
  const tsc = here('../node_modules/typescript/bin/tsc');
  execFileSync('node', [tsc, '-p', 'tsconfig.json'], { cwd: scratch.project, encoding: 'utf8' });
  // And the package's types are what the consumer resolved: not an `any` from a missing file.
  const resolved = execFileSync('node', [tsc, '-p', 'tsconfig.json', '--traceResolution'], { cwd: scratch.project, encoding: 'utf8' });
  assert.match(resolved, /lightcore-wasm' was successfully resolved to '.*node_modules\/lightcore-wasm\/index\.d\.ts'/);
  assert.equal(JSON.parse(readFileSync(join(scratch.project, 'node_modules/lightcore-wasm/package.json'), 'utf8')).version, '0.1.0');
});
