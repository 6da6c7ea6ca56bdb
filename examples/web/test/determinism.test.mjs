// Determinism on wasm32: the golden cases (host-tests/fixtures/golden.json, the one fixture
// of expected fixed-point bits that x86_64, thumbv6m, thumbv7em and riscv32 also reproduce)
// shaded by the module's fixed-point backend give exactly the fixture's Q12.20 bits. The
// test command writes pkg/golden.json from the fixture (host-tests' wasm-fixture bin).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { instantiate } from '../lightcore.js';

const here = (p) => fileURLToPath(new URL(p, import.meta.url));
const golden = JSON.parse(readFileSync(here('../pkg/golden.json'), 'utf8'));
// NaN and the infinities travel as strings; everything else is the f32's exact value.
const num = (v) => (typeof v === 'string' ? Number(v) : v);

for (const file of ['lightcore.wasm', 'lightcore-simd.wasm']) {
  test(`${file}: fixed point gives the golden fixture's bits`, async (t) => {
    const lc = await instantiate(readFileSync(here(`../pkg/${file}`)));
    const g = lc.gbuffer();
    assert.equal(golden.cases.length, 117);
    let checked = 0;
    let f32Same = 0;
    for (const [k, c] of golden.cases.entries()) {
      const n = c.n.map(num);
      assert.equal(lc.configure(c.params.map(num)).code, 0, `case ${k}`);
      [...c.x.map(num), ...n, ...c.wr.map(num)].forEach((v, col) => { g[col][0] = v; });
      // { every: true }: a zero normal (one edge case) is a surface point here, not "no pixel".
      const { code, fixedBits } = lc.shade(1, 1, { every: true });
      assert.equal(code, 0);
      assert.deepEqual([...fixedBits], c.fixed_bits, `case ${k}`);
      checked++;
      // For information only: f32 promises its bound, not its bits.
      const f = lc.shade(1, 0, { every: true }).linear;
      const same = (a, b) => Object.is(a, b) || (Number.isNaN(a) && Number.isNaN(b));
      if (c.f32.map(num).every((v, ch) => same(Math.fround(v), f[ch]))) f32Same++;
    }
    assert.equal(checked, 117);
    t.diagnostic(`fixed point bit-identical: ${checked} of ${checked}; f32 bit-identical to x86_64 (information): ${f32Same} of ${checked}`);
  });
}
