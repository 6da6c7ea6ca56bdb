// The package's modules in Node against the f64 reference of host-tests (a fixture the test
// command generates), within the documented bounds, through the package's API; refused
// parameters throw lightcore's messages; and the JavaScript baseline against the same fixture.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { LightcoreError, PARAMS, Scene, load } from '../package/index.js';
import { scene, shade } from '../reference.js';
import { MODULES, here, loaded, onePoint } from './modules.mjs';

const fixture = JSON.parse(readFileSync(process.env.LIGHTCORE_FIXTURE ?? here('../pkg/fixture.json'), 'utf8'));
const hasAreaLight = (p) => Array.from({ length: p[17] }, (_, i) => p[18 + 16 * i]).some((t) => t >= 5);

for (const [file, options] of MODULES) {
  const full = options.module === 'full';

  test(`${file}: imports nothing (no reachable panic, no trap), holds what it says`, async () => {
    const lc = await loaded(file, options);
    assert.deepEqual(WebAssembly.Module.imports(lc.module), []);
    assert.deepEqual({ ...lc.features }, { module: options.module, simd: options.simd, file, fixed: full, areaLights: full });
    // The same module from its bytes.
    const same = await load({ ...options, source: readFileSync(here(`../package/wasm/${file}`)) });
    assert.equal(same.features.file, 'source');
    assert.deepEqual(WebAssembly.Module.exports(same.module), WebAssembly.Module.exports(lc.module));
  });

  test(`${file}: ${full ? 'f32 and fixed point' : 'f32'} within their bounds of the f64 reference`, async () => {
    const lc = await loaded(file, options);
    assert.ok(fixture.cases.length >= 100);
    let checked = 0;
    for (const [k, c] of fixture.cases.entries()) {
      if (!full && hasAreaLight(c.params)) {
        assert.throws(() => lc.shadeBlock(c.params, onePoint(c.x, c.n, c.wr)), (e) => e instanceof LightcoreError && /type must be 0 to 4 \(this module has no area lights\)/.test(e.message));
        continue;
      }
      for (const [backend, tol] of full ? [['f32', c.tol_f32], ['fixed', c.tol_fixed]] : [['f32', c.tol_f32]]) {
        const { linear } = lc.shadeBlock(c.params, onePoint(c.x, c.n, c.wr), { backend });
        for (let ch = 0; ch < 3; ch++) {
          const err = Math.abs(linear[ch] - c.want[ch]);
          assert.ok(err <= tol[ch], `case ${k} ${backend} channel ${ch}: ${linear[ch]} vs ${c.want[ch]} (bound ${tol[ch]})`);
        }
      }
      checked++;
    }
    assert.ok(checked >= 90, `${checked} cases`);
  });

  test(`${file}: refused parameters throw lightcore's message, naming the backend; nothing traps`, async () => {
    const lc = await loaded(file, options);
    const spot = new Scene().addSpotLight({ position: [0, 3, 0], aim: [0, -1, 0], cosInner: 0.5, cosOuter: 0.8 });
    for (const backend of full ? ['f32', 'fixed'] : ['f32']) {
      const name = backend === 'f32' ? 'f32' : 'fixed point';
      assert.throws(() => lc.check(spot, backend), (e) => e instanceof LightcoreError && e.code === 1
        && e.message === `${name}: light 0: c_in (cosine of the inner half-angle): must be greater than c_out`);
    }
    // A scene within f32's range but not fixed point's: refused in fixed point only, saying so.
    const bright = new Scene().addPointLight({ position: [0, 1, 0], color: [3000, 3000, 3000] });
    lc.check(bright, 'f32');
    if (full) {
      assert.throws(() => lc.check(bright, 'fixed'), (e) => e.message === 'fixed point: light 0: l (light colour): is out of range for this backend');
    } else {
      assert.throws(() => lc.check(bright, 'fixed'), (e) => e instanceof LightcoreError && /fixed point: not in this module/.test(e.message));
    }
    const nan = new Float32Array(PARAMS).fill(NaN);
    assert.throws(() => lc.shadeBlock(nan, new Float32Array(9)), LightcoreError);
    // Any G-buffer values are accepted, and give finite, non-negative colours.
    const g = new Float32Array(9 * 16).fill(NaN);
    g.fill(1, 3 * 16, 4 * 16);
    const { linear } = lc.shade(new Scene().addPointLight({ position: [0, 1, 0] }), g, { backend: 'f32' });
    assert.ok(linear.every((v) => Number.isFinite(v) && v >= 0));
  });

  test(`${file}: many scenes and G-buffer sizes in one instance; the results are copies`, async () => {
    const lc = await loaded(file, options);
    const a = new Scene().addDirectionalLight({ direction: [0, 1, 0], color: [0.5, 0.5, 0.5] });
    const b = new Scene().addPointLight({ position: [0, 2, 0], color: '#ffffff', intensity: 4, beta: 2, g: 1 });
    const up = onePoint([0, 0, 0], [0, 1, 0], [0, 1, 0]);
    const first = lc.shade(a, up);
    // A G-buffer of 300 000 points (more than the old module's 65 536): memory grows.
    const big = new Float32Array(9 * 300_000);
    big.fill(1, 4 * 300_000, 5 * 300_000); // ny = 1
    big.fill(1, 7 * 300_000, 8 * 300_000); // vy = 1
    const many = lc.shade(b, big);
    assert.equal(many.linear.length, 3 * 300_000);
    assert.ok(Math.abs(many.linear[0] - 1) < 1e-6, `${many.linear[0]}`); // 4 · (1/2)^2 at distance 2
    assert.ok(Math.abs(first.linear[0] - 0.5) < 1e-7, 'earlier results are untouched');
    assert.deepEqual([...lc.shade(a, up).linear], [...first.linear]);
  });

  test(`${file}: a block or G-buffer of the wrong shape, or a bad JavaScript value, throws`, async () => {
    const lc = await loaded(file, options);
    for (const bad of [[], new Float32Array(PARAMS - 1), new Float32Array(PARAMS + 1), null]) {
      assert.throws(() => lc.shadeBlock(bad, new Float32Array(9)), (e) => e instanceof RangeError && /must hold \d+ numbers/.test(e.message));
    }
    for (const bad of [new Float32Array(10), [0, 0, 0, 0, 1, 0, 0, 1, 0], null]) {
      assert.throws(() => lc.shade(new Scene(), bad), (e) => e instanceof RangeError && /nine columns/.test(e.message));
    }
    assert.throws(() => lc.shade(new Scene(), new Float32Array(9), { backend: 'f64' }), TypeError);
    assert.throws(() => new Scene().addPointLight({ position: [0, 1] }), (e) => e instanceof TypeError && /position must be 3 numbers/.test(e.message));
    assert.throws(() => new Scene().setAmbient('#12345'), TypeError);
    const nine = new Scene();
    for (let i = 0; i < 8; i++) nine.addDirectionalLight({ direction: [0, 1, 0] });
    assert.throws(() => nine.addDirectionalLight({ direction: [0, 1, 0] }), (e) => e instanceof LightcoreError && e.message === 'light set: is full (at most 8 lights)');
  });

  test(`${file}: malformed parameter blocks are refused, each naming what is wrong`, async () => {
    const lc = await loaded(file, options);
    // One point light, Lambert + Blinn: accepted.
    const good = new Array(PARAMS).fill(0);
    good.splice(0, 18, 0.1, 0.1, 0.1, 0.8, 0.8, 0.8, 2, 0.5, 0.5, 0.5, 16, 0, 0, 0, 1, 1, 1, 1);
    good.splice(18, 16, 1, 0, 2, 0, 0, 0, 0, 1, 1, 1, 0, 0, 2, 1, 0, 0);
    lc.shadeBlock(good, new Float32Array(9));
    const types = full ? 'type must be 0 to 7' : 'type must be 0 to 4 (this module has no area lights)';
    const rows = [
      // [what, field, value, code, message]
      ['number of lights: a fraction', 17, 0.5, 101, 'the number of lights must be a whole number from 0 to 8'],
      ['number of lights: NaN', 17, NaN, 101, 'the number of lights must be a whole number from 0 to 8'],
      ['number of lights: more than 8', 17, 9, 101, 'the number of lights must be a whole number from 0 to 8'],
      ['specular BRDF: unknown', 6, 3, 102, 'specular BRDF must be 0 (none), 1 (Phong) or 2 (Blinn)'],
      ['exponent: a fraction', 10, 16.5, 100, 'gamma (specular exponent): must lie in 1..=1024'],
      ['light type: unknown', 18, 8, 1, `light 0: ${types}`],
      ['light type: NaN', 18, NaN, 1, `light 0: ${types}`],
      ...(full ? [
        ['sphere light: zero radius', 18, 5, 1, 'light 0: R (radius of the light): must be greater than zero'],
        ['disk light: zero facing', 18, 6, 1, 'light 0: facing (direction the light emits toward): must not have zero length'],
        ['quad light: zero edge', 18, 7, 1, 'light 0: u (first edge of the quad light): must not have zero length'],
      ] : [['sphere light', 18, 5, 1, `light 0: ${types}`]]),
      ['beta: a fraction', 18 + 12, 1.5, 1, 'light 0: beta (decay exponent): must be 0, 1 or 2'],
      ['target distance: zero', 18 + 13, 0, 1, 'light 0: g (target distance): must be greater than zero'],
      ['light colour: negative', 18 + 7, -1, 1, 'light 0: l (light colour): must not be negative'],
      ['light position: NaN', 18 + 1, NaN, 1, 'light 0: p (light position): must be finite (got NaN or infinity)'],
      ['ambient light: infinite', 0, Infinity, 100, 'La (ambient light colour): must be finite (got NaN or infinity)'],
      ['range: negative', 18 + 14, -1, 1, 'light 0: r (light range): must be greater than zero'],
      ['ambient kind: unknown', 146, 2, 103, 'ambient light must be 0 (constant La) or 1 (hemisphere)'],
      ['hemisphere: zero up', 146, 1, 100, 'up (direction of the sky): must not have zero length'],
    ];
    for (const [what, field, value, code, message] of rows) {
      const bad = [...good];
      bad[field] = value;
      assert.throws(() => lc.shadeBlock(bad, new Float32Array(9)), (e) => e instanceof LightcoreError
        && e.code === code && e.message === `f32: ${message}`, what);
    }
  });
}

test('load refuses an unknown module; simd is detected', async () => {
  await assert.rejects(load({ module: 'small' }), TypeError);
  const { simdSupported } = await import('../package/index.js');
  assert.equal(simdSupported(), true, 'Node 20 runs simd128');
});

test('sRGB hex colours are decoded to linear light, as three.js does', async () => {
  const { linearColor } = await import('../package/index.js');
  assert.deepEqual(linearColor('#ffffff'), [1, 1, 1]);
  assert.deepEqual(linearColor('#000'), [0, 0, 0]);
  assert.ok(Math.abs(linearColor('#808080')[0] - 0.21586) < 1e-5);
  assert.deepEqual(linearColor([0.5, 0.25, 2]), [0.5, 0.25, 2]);
});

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
