// The demo page: a sphere on a floor, lit by a light the user edits, shaded through the npm
// package (examples/web/package: its Scene builder and its wasm modules, f32 or fixed point)
// or by the same formulas in plain JavaScript.
import { load, LightcoreError, Scene } from './package/index.js';
import { scene as jsScene, shade as jsShade, srgb8 } from './reference.js';

const W = 256, H = 256;
const $ = (id) => document.getElementById(id);

// The G-buffer: a pinhole camera looking at a unit sphere on the floor y = 0.
function gbuffer() {
  const data = new Float32Array(9 * W * H);
  const cols = Array.from({ length: 9 }, (_, c) => data.subarray(c * W * H, (c + 1) * W * H));
  const eye = [0, 2.2, 5.5], target = [0, 0.6, 0];
  const f = norm3(sub3(target, eye)), r = norm3(cross3(f, [0, 1, 0])), u = cross3(r, f);
  const half = Math.tan((38 * Math.PI) / 360);
  for (let j = 0; j < H; j++) for (let i = 0; i < W; i++) {
    const k = j * W + i;
    const sx = ((i + 0.5) / W * 2 - 1) * half, sy = (1 - (j + 0.5) / H * 2) * half;
    const d = norm3([f[0] + r[0] * sx + u[0] * sy, f[1] + r[1] * sx + u[1] * sy, f[2] + r[2] * sx + u[2] * sy]);
    let best = Infinity, n = null;
    // Sphere: centre (0, 1, 0), radius 1.
    const oc = sub3(eye, [0, 1, 0]), b = dot3(oc, d), disc = b * b - (dot3(oc, oc) - 1);
    if (disc >= 0) { const t = -b - Math.sqrt(disc); if (t > 0) { best = t; n = sub3(add3(eye, scale3(d, t)), [0, 1, 0]); } }
    if (d[1] < 0) { const t = -eye[1] / d[1]; if (t < best) { best = t; n = [0, 1, 0]; } }
    if (!n) continue; // zero normal: nothing there
    const x = add3(eye, scale3(d, best));
    [x[0], x[1], x[2], n[0], n[1], n[2], -d[0], -d[1], -d[2]].forEach((v, c) => { cols[c][k] = v; });
  }
  return { data, cols };
}
function sub3(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function add3(a, b) { return [a[0] + b[0], a[1] + b[1], a[2] + b[2]]; }
function scale3(a, k) { return [a[0] * k, a[1] * k, a[2] * k]; }
function dot3(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross3(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function norm3(a) { const l = Math.hypot(...a); return scale3(a, 1 / l); }
/** The controls' scene, through the package's builder: colours from the pickers are sRGB. */
function makeScene() {
  const scene = new Scene().setAmbient([0.03, 0.03, 0.04]);
  const md = $('md').value;
  const brdf = Number($('brdf').value);
  scene.setMaterial({
    diffuse: md,
    ambient: md,
    specular: brdf === 0 ? undefined : { model: brdf === 1 ? 'phong' : 'blinn', color: [0.6, 0.6, 0.6], exponent: Number($('gamma').value) },
  });
  const type = Number($('light-type').value);
  const position = [Number($('lx').value), Number($('ly').value), Number($('lz').value)];
  const target = [0, 0.5, 0];
  const light = { color: $('colour').value, intensity: Number($('strength').value) };
  const g = Number($('g').value), size = Number($('size').value);
  const angles = { innerAngle: (Number($('inner').value) * Math.PI) / 180, outerAngle: (Number($('outer').value) * Math.PI) / 180 };
  const decay = { beta: Number($('beta').value), g, range: Number($('range').value) };
  switch (type) {
    case 0: scene.addDirectionalLight({ direction: position, ...light }); break;
    case 1: scene.addPointLight({ position, ...light, ...decay }); break;
    case 2: scene.addSpotLight({ position, target, ...angles, ...light, ...decay }); break;
    case 3: scene.addDirectionalSpotLight({ position, target, ...angles, ...light }); break;
    case 4: scene.addCosineLight({ position, target, ...light }); break;
    case 5: scene.addSphereLight({ center: position, radius: size, g, ...light }); break;
    // A disk facing the point it is aimed at; a quad facing down (u × v = −y).
    case 6: scene.addDiskLight({ center: position, facing: sub3(target, position), radius: size, g, ...light }); break;
    default: scene.addQuadLight({ center: position, u: [2 * size, 0, 0], v: [0, 0, size], g, ...light });
  }
  // A dim blue fill from the left, so that the unlit side is not black.
  scene.addDirectionalLight({ direction: [-1, 0.3, 0.4], color: [0.05, 0.07, 0.12] });
  // The ambient light: the constant La above, or sky and ground blended by the normal.
  if ($('hemisphere').checked) scene.setHemisphere({ sky: $('sky').value, ground: $('ground').value, up: [0, 1, 0] });
  return scene;
}

const state = { ready: false, error: '', times: {}, backend: 'fixed' };
window.demo = state;

async function main() {
  const modules = { plain: await load({ simd: false }), simd: await load({ simd: true }) };
  state.simdSupported = modules.simd.features.simd;
  const { data, cols } = gbuffer();
  const view = $('view').getContext('2d'), diff = $('diff').getContext('2d');
  const AMPLIFY = 4096;
  $('amplify-label').textContent = `×${AMPLIFY} (white: ${(1 / AMPLIFY).toExponential(1)})`;

  function render() {
    const scene = makeScene();
    const p = scene.toBlock();
    const lc = $('simd').checked ? modules.simd : modules.plain;
    try {
      lc.check(scene, 'f32');
      lc.check(scene, 'fixed');
      state.error = '';
    } catch (e) {
      if (!(e instanceof LightcoreError)) throw e;
      state.error = e.message;
    }
    $('error').textContent = state.error;
    if (state.error) return;
    const backend = $('backend').value;
    state.backend = backend;
    $('backend-name').textContent = $('backend').selectedOptions[0].textContent;
    const image = view.createImageData(W, H);
    // Every backend is timed on every frame, so the table compares them side by side.
    const t0 = performance.now();
    // The results are the caller's arrays: nothing to copy.
    const { linear: f32, rgba: f32Rgba } = lc.shade(scene, data, { backend: 'f32' });
    const t1 = performance.now();
    const { linear: fxLinear, rgba: fxRgba } = lc.shade(scene, data, { backend: 'fixed' });
    const t2 = performance.now();
    const s = jsScene(p), jsRgba = new Uint8ClampedArray(4 * W * H);
    for (let k = 0; k < W * H; k++) {
      const n = [cols[3][k], cols[4][k], cols[5][k]];
      if (n[0] === 0 && n[1] === 0 && n[2] === 0) continue;
      const c = jsShade(s, [cols[0][k], cols[1][k], cols[2][k]], n, [cols[6][k], cols[7][k], cols[8][k]]);
      jsRgba.set([srgb8(c[0]), srgb8(c[1]), srgb8(c[2]), 255], 4 * k);
    }
    const t3 = performance.now();
    state.times = { f32: t1 - t0, fixed: t2 - t1, js: t3 - t2 };
    image.data.set(backend === 'fixed' ? fxRgba : backend === 'f32' ? f32Rgba : jsRgba);
    view.putImageData(image, 0, 0);
    const d = diff.createImageData(W, H);
    for (let k = 0; k < W * H; k++) {
      let e = 0;
      for (let c = 0; c < 3; c++) e = Math.max(e, Math.abs(fxLinear[3 * k + c] - f32[3 * k + c]));
      const t = Math.min(1, e * AMPLIFY) * 3;
      d.data.set([255 * Math.min(1, t), 255 * Math.min(1, Math.max(0, t - 1)), 255 * Math.max(0, t - 2), 255], 4 * k);
    }
    diff.putImageData(d, 0, 0);
    state.images = { fixed: fxRgba, f32: f32Rgba, js: jsRgba };
    $('times').innerHTML = Object.entries(state.times)
      .map(([k, v]) => `<tr><td>${k === 'js' ? 'JavaScript' : 'wasm ' + k}</td><td>${v.toFixed(2)} ms / frame</td><td>${(W * H / v / 1000).toFixed(2)} Mpx/s</td></tr>`).join('');
    state.frames = (state.frames ?? 0) + 1;
  }

  $('controls').addEventListener('input', render);
  $('controls').addEventListener('change', render);
  // Drag on the picture to move the light over the floor.
  let dragging = false;
  const move = (e) => {
    if (!dragging) return;
    const rect = $('view').getBoundingClientRect();
    $('lx').value = (((e.clientX - rect.left) / rect.width) * 6 - 3).toFixed(2);
    $('lz').value = (((e.clientY - rect.top) / rect.height) * 6 - 3).toFixed(2);
    render();
  };
  $('view').addEventListener('pointerdown', (e) => { dragging = true; move(e); });
  window.addEventListener('pointerup', () => { dragging = false; });
  window.addEventListener('pointermove', move);
  state.render = render;
  /** The RGBA of pixel (x, y) of a backend's last image. */
  state.pixel = (backend, x, y) => Array.from(state.images[backend].slice(4 * (y * W + x), 4 * (y * W + x) + 4));
  render();
  state.ready = true;
}

main().catch((e) => { state.error = String(e); $('error').textContent = state.error; });
