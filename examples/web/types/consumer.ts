// A consumer of lightcore.js as a TypeScript page would write it: `tsc --strict --noEmit`
// must accept it (scripts/web.sh), and reject what the types forbid (the @ts-expect-error lines).
import { instantiate, PARAMS, type Lightcore, type Shaded } from "../lightcore.js";

export async function render(bytes: ArrayBuffer): Promise<Uint8ClampedArray> {
  const lc: Lightcore = await instantiate(bytes);
  const block = new Float32Array(PARAMS);
  const { code, message } = lc.configure(block);
  if (code !== 0) throw new Error(message);
  const [px, , , nx, ny] = lc.gbuffer();
  px[0] = 0;
  nx[0] = 0;
  ny[0] = 1;
  const shaded: Shaded = lc.shade(1, 1, { every: true });
  const keep: Float32Array = shaded.linear.slice();
  void keep;
  // @ts-expect-error: the backend is 0 (f32) or 1 (fixed point)
  lc.shade(1, 2);
  // @ts-expect-error: configure takes numbers
  lc.configure(["a"]);
  return shaded.rgba;
}
