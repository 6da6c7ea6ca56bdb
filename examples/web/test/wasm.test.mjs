// The wasm module in Node against the f64 reference of host-tests (a fixture the test command
// generates), within the documented bounds; and the JavaScript baseline against the same.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { instantiate, PARAMS } from '../lightcore.js';
import { scene, shade } from '../reference.js';

const here = (p) => fileURLToPath(new URL(p, import.meta.url));
const fixture = JSON.parse(readFileSync(process.env.LIGHTCORE_FIXTURE ?? here('../pkg/fixture.json'), 'utf8'));

for (const file of ['lightcore.wasm', 'lightcore-simd.wasm']) {
  test(`${file}: imports nothing (no reachable panic, no trap)`, async () => {
    const lc = await instantiate(readFileSync(here(`../pkg/${file}`)));
    assert.deepEqual(WebAssembly.Module.imports(lc.module), []);
  });

  test(`${file}: f32 and fixed point within their bounds of the f64 reference`, async () => {
    const lc = await instantiate(readFileSync(here(`../pkg/${file}`)));
    const g = lc.gbuffer();
    assert.ok(fixture.cases.length >= 100);
    for (const [k, c] of fixture.cases.entries()) {
      assert.equal(lc.configure(c.params).code, 0, `case ${k}`);
      [...c.x, ...c.n, ...c.wr].forEach((v, col) => { g[col][0] = v; });
      for (const [backend, tol] of [[0, c.tol_f32], [1, c.tol_fixed]]) {
        const { code, linear } = lc.shade(1, backend);
        assert.equal(code, 0);
        for (let ch = 0; ch < 3; ch++) {
          const err = Math.abs(linear[ch] - c.want[ch]);
          assert.ok(err <= tol[ch], `case ${k} backend ${backend} channel ${ch}: ${linear[ch]} vs ${c.want[ch]} (bound ${tol[ch]})`);
        }
      }
    }
  });

  test(`${file}: refused parameters give an error code and a message, never a trap`, async () => {
    const lc = await instantiate(readFileSync(here(`../pkg/${file}`)));
    const good = fixture.cases[0].params;
    assert.equal(lc.shade(1, 0).code, -1, 'nothing to shade before a scene is accepted');
    assert.equal(lc.configure(good).code, 0);
    const bad = [...good];
    bad[17] = 1;
    bad.splice(18, 16, 2, 0, 3, 0, 0, -1, 0, 1, 1, 1, 0.5, 0.8, 0, 1, 0, 0); // spot with c_in < c_out
    const r = lc.configure(bad);
    assert.equal(r.code, 1);
    assert.equal(r.message, 'light 0: c_in (cosine of the inner half-angle): must be greater than c_out');
    const nan = new Array(PARAMS).fill(NaN);
    assert.notEqual(lc.configure(nan).code, 0);
    const tooMany = [...good];
    tooMany[17] = 9;
    assert.equal(lc.configure(tooMany).code, 101);
    // Shading still works with the last accepted scene, and any G-buffer values are accepted.
    const g = lc.gbuffer();
    for (const col of g) col.fill(NaN, 0, 16);
    g[3].fill(1, 0, 16);
    const { code, linear } = lc.shade(16, 1);
    assert.equal(code, 0);
    assert.ok(linear.every((v) => Number.isFinite(v) && v >= 0));
    assert.equal(lc.shade(lc.maxPixels, 0).code, 0);
  });

  test(`${file}: a block of the wrong length and a pixel count out of range throw`, async () => {
    const lc = await instantiate(readFileSync(here(`../pkg/${file}`)));
    for (const bad of [[], new Float32Array(PARAMS - 1), new Float32Array(PARAMS + 1), null]) {
      assert.throws(() => lc.configure(bad), (e) => e instanceof RangeError && /must hold \d+ numbers/.test(e.message));
    }
    const good = new Float32Array(PARAMS);
    good.set([0.5, 0.5, 0.5], 3);
    assert.equal(lc.configure(good).code, 0);
    for (const n of [-1, 1.5, NaN, Infinity, lc.maxPixels + 1, '16', undefined]) {
      assert.throws(() => lc.shade(n, 0), (e) => e instanceof RangeError && /whole number/.test(e.message), String(n));
    }
    assert.equal(lc.shade(0, 0).code, 0);
  });

  test(`${file}: malformed parameter blocks are refused, each naming what is wrong`, async () => {
    const lc = await instantiate(readFileSync(here(`../pkg/${file}`)));
    // One point light, Lambert + Blinn: accepted.
    const good = new Array(PARAMS).fill(0);
    good.splice(0, 18, 0.1, 0.1, 0.1, 0.8, 0.8, 0.8, 2, 0.5, 0.5, 0.5, 16, 0, 0, 0, 1, 1, 1, 1);
    good.splice(18, 16, 1, 0, 2, 0, 0, 0, 0, 1, 1, 1, 0, 0, 2, 1, 0, 0);
    assert.equal(lc.configure(good).code, 0);
    const rows = [
      // [what, field, value, code, message]
      ['number of lights: a fraction', 17, 0.5, 101, 'the number of lights must be a whole number from 0 to 8'],
      ['number of lights: NaN', 17, NaN, 101, 'the number of lights must be a whole number from 0 to 8'],
      ['number of lights: negative', 17, -1, 101, 'the number of lights must be a whole number from 0 to 8'],
      ['number of lights: more than 8', 17, 9, 101, 'the number of lights must be a whole number from 0 to 8'],
      ['specular BRDF: unknown', 6, 3, 102, 'specular BRDF must be 0 (none), 1 (Phong) or 2 (Blinn)'],
      ['specular BRDF: a fraction', 6, 1.5, 102, 'specular BRDF must be 0 (none), 1 (Phong) or 2 (Blinn)'],
      ['exponent: a fraction', 10, 16.5, 100, 'gamma (specular exponent): must lie in 1..=1024'],
      ['exponent: infinite', 10, Infinity, 100, 'gamma (specular exponent): must lie in 1..=1024'],
      ['light type: unknown', 18, 8, 1, 'light 0: type must be 0 to 7'],
      ['light type: NaN', 18, NaN, 1, 'light 0: type must be 0 to 7'],
      // The same slots read as an area light: its radius (slot 10) or its edge u (4..7) is 0.
      ['sphere light: zero radius', 18, 5, 1, 'light 0: R (radius of the light): must be greater than zero'],
      ['disk light: zero facing', 18, 6, 1, 'light 0: facing (direction the light emits toward): must not have zero length'],
      ['quad light: zero edge', 18, 7, 1, 'light 0: u (first edge of the quad light): must not have zero length'],
      ['beta: a fraction', 18 + 12, 1.5, 1, 'light 0: beta (decay exponent): must be 0, 1 or 2'],
      ['target distance: zero', 18 + 13, 0, 1, 'light 0: g (target distance): must be greater than zero'],
      ['light colour: negative', 18 + 7, -1, 1, 'light 0: l (light colour): must not be negative'],
      ['light position: NaN', 18 + 1, NaN, 1, 'light 0: p (light position): must be finite (got NaN or infinity)'],
      ['ambient light: infinite', 0, Infinity, 100, 'La (ambient light colour): must be finite (got NaN or infinity)'],
      ['diffuse colour: NaN', 3, NaN, 100, 'md (diffuse colour): must be finite (got NaN or infinity)'],
      ['range: negative', 18 + 14, -1, 1, 'light 0: r (light range): must be greater than zero'],
      ['range: NaN', 18 + 14, NaN, 1, 'light 0: r (light range): must be finite (got NaN or infinity)'],
      ['ambient kind: a fraction', 146, 0.5, 103, 'ambient light must be 0 (constant La) or 1 (hemisphere)'],
      ['ambient kind: unknown', 146, 2, 103, 'ambient light must be 0 (constant La) or 1 (hemisphere)'],
      ['hemisphere: zero up', 146, 1, 100, 'up (direction of the sky): must not have zero length'],
    ];
    for (const [what, field, value, code, message] of rows) {
      const bad = [...good];
      bad[field] = value;
      const r = lc.configure(bad);
      assert.deepEqual([r.code, r.message], [code, message], what);
    }
    // A refused block keeps the last accepted scene.
    const g = lc.gbuffer();
    [0, 0, 0, 0, 1, 0, 0, 1, 0].forEach((v, col) => { g[col][0] = v; });
    assert.equal(lc.shade(1, 1).code, 0);
  });
}

test('the JavaScript baseline computes the same formulas as the f64 reference', () => {
  for (const [k, c] of fixture.cases.entries()) {
    // The fixture's numbers are f32 values: round them back to f32 as the module reads them.
    const f = (v) => v.map(Math.fround);
    const got = shade(scene(f(c.params)), f(c.x), f(c.n), f(c.wr));
    for (let ch = 0; ch < 3; ch++) {
      assert.ok(Math.abs(got[ch] - c.want[ch]) <= 1e-9 * Math.max(1, Math.abs(c.want[ch])), `case ${k}: ${got} vs ${c.want}`);
    }
  }
});
