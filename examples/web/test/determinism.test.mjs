// Determinism on wasm32: the golden cases (host-tests/fixtures/golden.json, the one fixture
// of expected fixed-point bits that x86_64, thumbv6m, thumbv7em and riscv32 also reproduce)
// shaded in fixed point by the full modules, plain (point by point) and simd128 (the batch
// path), give exactly the fixture's Q12.20 bits. The test command writes pkg/golden.json from
// the fixture (host-tests' wasm-fixture bin).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { MODULES, here, loaded, onePoint } from './modules.mjs';

const golden = JSON.parse(readFileSync(here('../pkg/golden.json'), 'utf8'));
// NaN and the infinities travel as strings; everything else is the f32's exact value.
const num = (v) => (typeof v === 'string' ? Number(v) : v);

for (const [file, options] of MODULES.filter(([, o]) => o.module === 'full')) {
  test(`${file}: fixed point gives the golden fixture's bits`, async (t) => {
    const lc = await loaded(file, options);
    assert.equal(golden.cases.length, 118);
    let checked = 0;
    let f32Same = 0;
    for (const [k, c] of golden.cases.entries()) {
      const g = onePoint(c.x.map(num), c.n.map(num), c.wr.map(num));
      // { every: true }: a zero normal (one edge case) is a surface point here, not "no pixel".
      const { bits } = lc.shadeBlock(c.params.map(num), g, { backend: 'fixed', every: true });
      assert.deepEqual([...bits], c.fixed_bits, `case ${k}`);
      checked++;
      // For information only: f32 promises its bound, not its bits.
      const f = lc.shadeBlock(c.params.map(num), g, { every: true }).linear;
      const same = (a, b) => Object.is(a, b) || (Number.isNaN(a) && Number.isNaN(b));
      if (c.f32.map(num).every((v, ch) => same(Math.fround(v), f[ch]))) f32Same++;
    }
    assert.equal(checked, 118);
    t.diagnostic(`fixed point bit-identical: ${checked} of ${checked}; f32 bit-identical to x86_64 (information): ${f32Same} of ${checked}`);
  });
}
