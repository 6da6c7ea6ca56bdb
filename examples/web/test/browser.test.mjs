// The demo page in real Chromium (Debian's, driven by playwright-core), served from 127.0.0.1,
// shading through the package; and the package itself, packed and installed into a scratch
// project, used by a page of that project.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { createServer } from 'node:http';
import { readFile, mkdtemp } from 'node:fs/promises';
import { extname, join, normalize } from 'node:path';
import { tmpdir } from 'node:os';
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { scratchProject } from './scratch.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const types = { '.html': 'text/html', '.js': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json' };
let server, browser, page, base, scratch;

before(async () => {
  scratch = scratchProject();
  server = createServer(async (req, res) => {
    const path = normalize(decodeURIComponent(new URL(req.url, 'http://x').pathname)).replace(/^(\.\.[/\\])+/, '');
    // /scratch/...: the scratch project with the package installed from its tarball.
    const [dir, rest] = path.startsWith('/scratch/') ? [scratch.project, path.slice('/scratch'.length)] : [root, path];
    const file = join(dir, rest.endsWith('/') ? rest + 'index.html' : rest);
    try {
      const body = await readFile(file);
      res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream' });
      res.end(body);
    } catch {
      res.writeHead(404);
      res.end();
    }
  });
  await new Promise((ok) => server.listen(0, '127.0.0.1', ok));
  base = `http://127.0.0.1:${server.address().port}/`;
  // A fresh profile each run; the flags are the ones that work on this machine.
  browser = await chromium.launchPersistentContext(await mkdtemp(join(tmpdir(), 'lightcore-chromium-')), {
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run'],
    viewport: { width: 1180, height: 900 },
  });
  page = await browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e));
  await page.goto(base);
  await page.waitForFunction(() => window.demo?.ready || window.demo?.error, null, { timeout: 30000 });
  assert.deepEqual(errors, []);
  assert.equal(await page.evaluate(() => window.demo.error), '');
});

after(async () => {
  await browser?.close();
  await new Promise((ok) => server?.close(ok) ?? ok());
  scratch?.cleanup();
});

test('the installed package in a page of the scratch project: both modules, simd detected, errors thrown', async () => {
  writeFileSync(join(scratch.project, 'index.html'), `<!doctype html><meta charset="utf-8"><script type="module">
    import { load, Scene, LightcoreError, simdSupported } from './node_modules/lightcore-wasm/index.js';
    const scene = new Scene().addPointLight({ position: [0, 2, 0], color: '#ffffff', intensity: 4 }).setMaterial({ diffuse: [0.5, 0.5, 0.5] });
    const up = new Float32Array([0, 0, 0, 0, 1, 0, 0, 1, 0]);
    const out = { simd: simdSupported() };
    for (const module of ['full', 'f32']) {
      const lc = await load({ module });
      out[module] = { file: lc.features.file, f32: Array.from(lc.shade(scene, up).linear) };
      if (lc.features.fixed) out[module].fixed = Array.from(lc.shade(scene, up, { backend: 'fixed' }).linear);
    }
    try { (await load()).check(new Scene().addPointLight({ position: [0, 1, 0], color: [-1, 0, 0] }), 'f32'); }
    catch (e) { out.error = [e instanceof LightcoreError, e.message]; }
    window.result = out;
  </script>`);
  const p = await browser.newPage();
  await p.goto(`${base}scratch/`);
  const out = await p.waitForFunction(() => window.result, null, { timeout: 30000 }).then((h) => h.jsonValue());
  await p.close();
  assert.equal(out.simd, true);
  assert.equal(out.full.file, 'lightcore-simd.wasm');
  assert.equal(out.f32.file, 'lightcore-f32-simd.wasm');
  for (const v of [...out.full.f32, ...out.full.fixed, ...out.f32.f32]) assert.ok(Math.abs(v - 0.5) < 1e-6, String(v));
  assert.deepEqual(out.error, [true, 'f32: light 0: l (light colour): must not be negative']);
});

const pixel = (backend, x, y) => page.evaluate(([b, x, y]) => window.demo.pixel(b, x, y), [backend, x, y]);
const brightness = async (backend, x0, y0, w, h) => page.evaluate(([b, x0, y0, w, h]) => {
  let s = 0;
  for (let y = y0; y < y0 + h; y++) for (let x = x0; x < x0 + w; x++) { const p = window.demo.pixel(b, x, y); s += p[0] + p[1] + p[2]; }
  return s / (w * h * 3);
}, [backend, x0, y0, w, h]);

test('pixels at known places: sky empty, sphere lit, fixed and f32 within a code of f64', async () => {
  assert.equal((await pixel('fixed', 2, 2))[3], 0, 'the sky has no surface: transparent');
  const centre = await pixel('fixed', 128, 110);
  assert.equal(centre[3], 255);
  assert.ok(centre[0] + centre[1] + centre[2] > 150, `the sphere facing the light is lit: ${centre}`);
  // Outside the spot's cone (the floor's near left corner) only the dim fill remains: far
  // darker than the floor inside the cone, in front of the sphere.
  const corner = await pixel('fixed', 4, 250);
  const inCone = await pixel('fixed', 128, 175);
  assert.ok(corner[0] < 80 && inCone[0] > corner[0] + 80, `outside the cone ${corner}, inside ${inCone}`);
  // The wasm backends against the JavaScript f64 formulas, pixel by pixel on a grid.
  for (let y = 8; y < 256; y += 16) for (let x = 8; x < 256; x += 16) {
    const want = await pixel('js', x, y);
    for (const b of ['fixed', 'f32']) {
      const got = await pixel(b, x, y);
      for (let c = 0; c < 4; c++) assert.ok(Math.abs(got[c] - want[c]) <= 1, `${b} at (${x}, ${y}): ${got} vs f64 ${want}`);
    }
  }
});

test('moving the light through the controls moves the light in the picture', async () => {
  const set = async (id, v) => page.$eval(`#${id}`, (el, v) => { el.value = v; el.dispatchEvent(new Event('input', { bubbles: true })); }, v);
  await set('light-type', '1'); // a point light, to light the whole floor
  await set('lx', '-2.5');
  const leftLit = await brightness('fixed', 10, 200, 60, 40);
  const rightDim = await brightness('fixed', 186, 200, 60, 40);
  await set('lx', '2.5');
  const leftDim = await brightness('fixed', 10, 200, 60, 40);
  const rightLit = await brightness('fixed', 186, 200, 60, 40);
  assert.ok(leftLit > leftDim + 5 && rightLit > rightDim + 5, `left ${leftLit} → ${leftDim}, right ${rightDim} → ${rightLit}`);
  // Dragging on the picture moves it too.
  const box = await page.locator('#view').boundingBox();
  await page.mouse.move(box.x + box.width * 0.1, box.y + box.height * 0.8);
  await page.mouse.down();
  await page.mouse.up();
  assert.ok(Number(await page.$eval('#lx', (el) => el.value)) < -1.5);
  // A refused parameter is shown, not thrown: an inner cone wider than the outer one.
  await set('light-type', '2');
  await set('inner', '60');
  await set('outer', '30');
  assert.match(await page.$eval('#error', (el) => el.textContent), /c_in .*must be greater than c_out/);
  await set('inner', '18');
  await set('outer', '28');
  assert.equal(await page.$eval('#error', (el) => el.textContent), '');
});

test('a range ends the light on the floor, and the hemisphere ambient light tints by the normal', async () => {
  const set = async (id, v) => page.$eval(`#${id}`, (el, v) => { el.value = v; el.dispatchEvent(new Event('input', { bubbles: true })); }, v);
  const check = async (id, on) => page.$eval(`#${id}`, (el, on) => { el.checked = on; el.dispatchEvent(new Event('change', { bubbles: true })); }, on);
  const ids = ['light-type', 'lx', 'ly', 'lz', 'range', 'strength'];
  const saved = await Promise.all(ids.map((id) => page.$eval(`#${id}`, (el) => el.value)));
  await set('light-type', '1'); // a point light over the floor
  await set('lx', '0'); await set('ly', '1'); await set('lz', '2.5');
  const far = () => brightness('fixed', 10, 150, 40, 10); // the floor left of the sphere, beyond r
  const near = () => brightness('fixed', 100, 240, 56, 10); // the floor in front
  const [farBefore, nearBefore] = [await far(), await near()];
  await set('range', '3');
  const [farAfter, nearAfter] = [await far(), await near()];
  assert.ok(farAfter < farBefore - 5, `far floor ${farBefore} → ${farAfter}`);
  assert.ok(nearAfter > 0.5 * nearBefore, `near floor ${nearBefore} → ${nearAfter}`);
  assert.equal(await page.$eval('#error', (el) => el.textContent), '');
  await set('range', '0');
  await set('strength', '0'); // only the fill light and the ambient light remain
  // Hemisphere: the floor (facing up) turns toward the sky colour, blue.
  const blue = async () => { const p = await pixel('fixed', 128, 250); return p[2] - p[0]; };
  const before = await blue();
  await check('hemisphere', true);
  assert.ok((await blue()) > before + 5, `floor blueness ${before} → ${await blue()}`);
  // The JavaScript f64 baseline computes the same: within a code of fixed point.
  const [fx, js] = [await pixel('fixed', 128, 250), await pixel('js', 128, 250)];
  for (let c = 0; c < 3; c++) assert.ok(Math.abs(fx[c] - js[c]) <= 1, `${fx} vs ${js}`);
  await check('hemisphere', false);
  for (const [k, id] of ids.entries()) await set(id, saved[k]); // as the other tests left it
});

test('area lights: each lights the scene, larger is softer, and wasm matches the JavaScript f64', async () => {
  const set = async (id, v) => page.$eval(`#${id}`, (el, v) => { el.value = v; el.dispatchEvent(new Event('input', { bubbles: true })); }, v);
  const ids = ['light-type', 'lx', 'ly', 'lz', 'size', 'strength'];
  const saved = await Promise.all(ids.map((id) => page.$eval(`#${id}`, (el) => el.value)));
  await set('lx', '0.6'); await set('ly', '3'); await set('lz', '1');
  for (const type of ['5', '6', '7']) {
    await set('light-type', type);
    assert.equal(await page.$eval('#error', (el) => el.textContent), '', `type ${type}`);
    const lit = await brightness('fixed', 110, 90, 20, 20); // the top of the sphere
    assert.ok(lit > 60, `type ${type}: the sphere's top ${lit}`);
    for (let y = 8; y < 256; y += 24) for (let x = 8; x < 256; x += 24) {
      const want = await pixel('js', x, y);
      for (const b of ['fixed', 'f32']) {
        const got = await pixel(b, x, y);
        for (let c = 0; c < 4; c++) assert.ok(Math.abs(got[c] - want[c]) <= 1, `type ${type}, ${b} at (${x}, ${y}): ${got} vs f64 ${want}`);
      }
    }
  }
  // A large sphere light softens the terminator: the sphere's side away from the light gets
  // more light from a large sphere than from a small one of the same power.
  await set('light-type', '5');
  await set('size', '0.1');
  const small = await brightness('fixed', 70, 120, 12, 12);
  await set('size', '1.4');
  const large = await brightness('fixed', 70, 120, 12, 12);
  assert.ok(large > small, `terminator: small ${small}, large ${large}`);
  for (const [k, id] of ids.entries()) await set(id, saved[k]); // as the other tests left it
});

test('switching backend shows that backend, and every backend has a frame time', async () => {
  for (const b of ['f32', 'js', 'fixed']) {
    await page.selectOption('#backend', b);
    assert.equal(await page.evaluate(() => window.demo.backend), b);
    const times = await page.evaluate(() => window.demo.times);
    for (const k of ['f32', 'fixed', 'js']) assert.ok(times[k] > 0, `${k}: ${times[k]}`);
  }
  const shot = process.env.LIGHTCORE_SCREENSHOT ?? join(await mkdtemp(join(tmpdir(), 'lightcore-shot-')), 'web-demo.png');
  await page.screenshot({ path: shot });
  console.log(`screenshot: ${shot}`);
});
