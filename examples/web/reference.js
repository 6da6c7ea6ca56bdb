// The formulas of CONVENTIONS.md in plain JavaScript (f64), reading the same parameter block
// as the wasm module: the baseline the demo compares the module with.

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (a, k) => [a[0] * k, a[1] * k, a[2] * k];
const len = (a) => Math.sqrt(dot(a, a));
const norm = (a) => { const l = len(a); return l > 0 ? scale(a, 1 / l) : null; };
const clamp = (y) => (y > 0 ? (y < 1 ? y : 1) : 0);

/** Reads the parameter block (see examples/wasm/src/lib.rs) into a scene. */
export function scene(p) {
  const v3 = (at) => [p[at], p[at + 1], p[at + 2]];
  const lights = [];
  for (let i = 0; i < p[17]; i++) {
    const at = 18 + 16 * i;
    lights.push({ type: p[at], p: v3(at + 1), d: v3(at + 4), l: v3(at + 7), cIn: p[at + 10], cOut: p[at + 11], beta: p[at + 12], g: p[at + 13], r: p[at + 14] });
  }
  const A = 18 + 16 * 8;
  const hemisphere = p[A] === 1 ? { sky: v3(A + 1), ground: v3(A + 4), up: norm(v3(A + 7)) } : null;
  return { la: v3(0), md: v3(3), spec: p[6], ms: v3(7), gamma: p[10], le: v3(11), ma: v3(14), lights, hemisphere };
}

/** One light's direction toward it and intensity at x, or null where it gives nothing. */
function illuminate(L, x) {
  if (L.type === 0) return { lx: norm(L.d), k: 1 };
  const v = sub(L.p, x);
  const d = len(v);
  if (d === 0) return null;
  const lx = scale(v, 1 / d);
  const axis = scale(norm(L.d) ?? [0, 0, 0], -1);
  const cone = (c) => clamp((c - L.cOut) / (L.cIn - L.cOut));
  // The range window (clamp(1 - (d/r)^4))^2 of point and spot lights; r = 0: none.
  const t = L.r > 0 && (L.type === 1 || L.type === 2) ? d / L.r : 0;
  const decay = Math.pow(L.g / d, L.beta) * clamp(1 - t * t * t * t) ** 2;
  switch (L.type) {
    case 1: return { lx, k: decay };
    case 2: return { lx, k: decay * cone(dot(lx, axis)) };
    case 3: return { lx: axis, k: cone(dot(lx, axis)) };
    default: return { lx, k: clamp(dot(lx, axis)) };
  }
}

/** L(x, wr) = Le + La(n) * ma + sum over lights of L(l, lx) * fr(x, lx, wr), linear RGB. */
export function shade(s, x, n, wr) {
  // The hemisphere ambient light: ground (1 - k) + sky k, k = clamp(0.5 (n . up) + 0.5).
  const h = s.hemisphere, k = h ? clamp(0.5 * dot(n, h.up) + 0.5) : 0;
  const la = h ? [0, 1, 2].map((c) => h.ground[c] * (1 - k) + h.sky[c] * k) : s.la;
  const out = [0, 1, 2].map((c) => s.le[c] + la[c] * s.ma[c]);
  for (const L of s.lights) {
    const lit = illuminate(L, x);
    if (!lit) continue;
    const { lx, k } = lit;
    const diffuse = clamp(dot(lx, n));
    let specular = 0;
    if (s.spec === 1) {
      const r = sub(scale(n, 2 * dot(lx, n)), lx);
      specular = Math.pow(clamp(dot(wr, r)), s.gamma);
    } else if (s.spec === 2) {
      const h = norm(add(lx, wr));
      specular = h ? Math.pow(clamp(dot(n, h)), s.gamma) : 0;
    }
    for (let c = 0; c < 3; c++) out[c] += L.l[c] * k * (s.md[c] * diffuse + s.ms[c] * specular);
  }
  return out;
}

/** sRGB encoding to an 8-bit code, after clamping. */
export function srgb8(v) {
  const c = clamp(v);
  const e = c <= 0.0031308 ? 12.92 * c : 1.055 * Math.pow(c, 1 / 2.4) - 0.055;
  return Math.round(255 * e);
}
