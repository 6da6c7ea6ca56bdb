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
    lights.push({ type: p[at], p: v3(at + 1), d: v3(at + 4), l: v3(at + 7), cIn: p[at + 10], cOut: p[at + 11], beta: p[at + 12], g: p[at + 13], r: p[at + 14], q: v3(at + 10) });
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

const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

/** The specular lobe at lx (ms = 1) and 1/Ω_lobe (Phong 2π/(γ+1); Blinn 8π (n . wr)/(γ+2)). */
function lobe(s, lx, n, wr) {
  if (s.spec === 1) return Math.pow(clamp(dot(wr, sub(scale(n, 2 * dot(lx, n)), lx))), s.gamma);
  if (s.spec === 2) { const h = norm(add(lx, wr)); return h ? Math.pow(clamp(dot(n, h)), s.gamma) : 0; }
  return 0;
}
function inverseLobe(s, n, wr) {
  if (s.spec === 1) return (s.gamma + 1) / (2 * Math.PI);
  if (s.spec === 2) return (s.gamma + 2) / (8 * Math.PI) / Math.min(1, Math.max(dot(n, wr), 0.0625));
  return 0;
}

/** The sphere and disk lights' horizon: cos θ while wholly above, UE4's wrap across it. */
const wrap = (c, s) => (c >= s ? c : c > -s ? (c + s) ** 2 / (4 * s) : 0);

/** Lambert's formula over a polygon of directions from x: ½ Σ θ_i ĉ_i (unclipped), and
 * ∫ clamp(lx . n) dω over it clipped to the horizon of n. */
function lambertPolygon(corners, n) {
  const half = (ring) => {
    let sum = [0, 0, 0];
    ring.forEach((a, i) => {
      const b = ring[(i + 1) % ring.length], c = cross(a, b), sn = len(c);
      if (sn > 0) sum = add(sum, scale(c, Math.acos(Math.max(-1, Math.min(1, dot(a, b)))) / sn));
    });
    return scale(sum, 0.5);
  };
  const units = corners.map(norm);
  const clipped = [];
  corners.forEach((a, i) => {
    const b = corners[(i + 1) % corners.length], da = dot(a, n), db = dot(b, n);
    if (da >= 0) clipped.push(norm(a));
    if ((da >= 0) !== (db >= 0)) clipped.push(norm(add(a, scale(sub(b, a), da / (da - db)))));
  });
  return { phi: half(units), cosine: Math.max(0, dot(half(clipped.filter((v) => v)), n)) };
}

/** An area light's (kd, ks) per unit colour at x (lightcore's docs; host-tests' area.rs), or
 * null where it gives nothing. The block: 5 sphere, 6 disk, 7 quad; radius in slot 10, a
 * quad's second edge in 10..13. */
function areaFactors(L, s, x, n, wr) {
  const offset = sub(L.p, x), d = len(offset), r = sub(scale(n, 2 * dot(wr, n)), wr);
  if (d === 0) return null;
  let kd, strength, omega, toward;
  if (L.type === 5) {
    const R = L.cIn, dd = Math.max(d, R), sine = R / dd, lx = scale(offset, 1 / d);
    strength = (L.g / dd) ** 2;
    omega = Math.PI * sine * sine;
    kd = strength * wrap(dot(lx, n), sine);
    const onRay = scale(r, Math.max(0, dot(offset, r))), toRay = sub(onRay, offset);
    toward = norm(len(toRay) > R ? add(offset, scale(norm(toRay), R)) : onRay) ?? [0, 0, 0];
  } else if (L.type === 6) {
    const f = norm(L.d), R = L.cIn, height = -dot(offset, f);
    if (!(height > 0)) return null;
    const inPlane = add(offset, scale(f, height)), h = Math.sqrt(d * d + R * R);
    const a = height / h, b = len(inPlane) / h, rr = R / h, q = Math.sqrt(1 - 4 * rr * rr * b * b);
    const v = sub(scale(inPlane, 2 * a / (q * (1 + q)) / h), scale(f, (1 - 2 * b * b / (1 + q)) / q));
    const vLen = len(v), sine = rr * Math.sqrt(vLen);
    strength = (L.g / h) ** 2 * vLen;
    omega = Math.PI * sine * sine;
    kd = strength * wrap(dot(scale(v, 1 / vLen), n), sine);
    const rim = (w) => (len(w) > R ? scale(norm(w), R) : w);
    const bf = dot(r, f);
    const hit = bf < 0 ? sub(scale(r, dot(offset, f) / bf), offset) : (() => { const q2 = sub(scale(r, d), offset); return sub(q2, scale(f, dot(q2, f))); })();
    toward = norm(add(offset, rim(hit))) ?? [0, 0, 0];
  } else {
    const u = L.d, v = L.q, f = norm(cross(u, v));
    if (!(dot(offset, f) < 0)) return null;
    const hu = scale(u, 0.5), hv = scale(v, 0.5);
    const corners = [sub(sub(offset, hu), hv), add(sub(offset, hu), hv), add(add(offset, hu), hv), sub(add(offset, hu), hv)];
    const { phi, cosine } = lambertPolygon(corners, n);
    const radiance = L.g * L.g / (len(u) * len(v));
    kd = radiance * cosine;
    omega = len(phi);
    strength = radiance * omega;
    const eu = norm(u), ev = norm(v), w = len(u) / 2, hh = len(v) / 2, bf = dot(r, f);
    const hit = bf < 0 ? sub(scale(r, dot(offset, f) / bf), offset) : sub(scale(r, d), offset);
    const cu = Math.max(-w, Math.min(w, dot(hit, eu))), cv = Math.max(-hh, Math.min(hh, dot(hit, ev)));
    toward = norm(add(offset, add(scale(eu, cu), scale(ev, cv)))) ?? [0, 0, 0];
  }
  const ks = s.spec === 0 ? 0 : strength * lobe(s, toward, n, wr) / (1 + omega * inverseLobe(s, n, wr));
  return { kd, ks };
}

/** L(x, wr) = Le + La(n) * ma + sum over lights of L(l, lx) * fr(x, lx, wr), linear RGB. */
export function shade(s, x, n, wr) {
  // The hemisphere ambient light: ground (1 - k) + sky k, k = clamp(0.5 (n . up) + 0.5).
  const h = s.hemisphere, k = h ? clamp(0.5 * dot(n, h.up) + 0.5) : 0;
  const la = h ? [0, 1, 2].map((c) => h.ground[c] * (1 - k) + h.sky[c] * k) : s.la;
  const out = [0, 1, 2].map((c) => s.le[c] + la[c] * s.ma[c]);
  for (const L of s.lights) {
    if (L.type >= 5) {
      const a = areaFactors(L, s, x, n, wr);
      if (a) for (let c = 0; c < 3; c++) out[c] += L.l[c] * (s.md[c] * a.kd + s.ms[c] * a.ks);
      continue;
    }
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
