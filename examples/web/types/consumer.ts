// A consumer of the package as a TypeScript page would write it: `tsc --strict --noEmit` must
// accept it (scripts/web.sh, against package/index.d.ts; and test/package.test.mjs, against the
// package installed from its tarball as `lightcore-wasm`), and reject what the types forbid
// (the @ts-expect-error lines).
import { load, LightcoreError, Scene, type Lightcore, type Shaded } from "lightcore-wasm";

export async function render(gbuffer: Float32Array): Promise<Uint8ClampedArray> {
  const lc: Lightcore = await load({ module: "full", simd: "auto" });
  const scene = new Scene()
    .addPointLight({ position: [0, 3, 1], color: "#fff2d9", intensity: 2, beta: 2, g: 2, range: 10 })
    .addSpotLight({ position: [2, 4, 0], target: [0, 0, 0], innerAngle: 0.3, outerAngle: 0.5 })
    .addSpotLight({ position: [2, 4, 0], aim: [0, -1, 0], cosInner: 0.95, cosOuter: 0.85 })
    .setHemisphere({ sky: "#87ceeb", ground: [0.1, 0.08, 0.05] })
    .setMaterial({ diffuse: "#999", specular: { model: "blinn", color: [0.4, 0.4, 0.4], exponent: 32 } });
  try {
    lc.check(scene, "fixed");
  } catch (e) {
    if (e instanceof LightcoreError) console.error(e.code, e.message);
    throw e;
  }
  const shaded: Shaded = lc.shade(scene, gbuffer, { backend: "fixed", every: true });
  const keep: Float32Array = shaded.linear;
  void keep;
  // @ts-expect-error: the backend is 'f32' or 'fixed'
  lc.shade(scene, gbuffer, { backend: "f64" });
  // @ts-expect-error: a spot has an aim or a target, not both
  scene.addSpotLight({ position: [0, 1, 0], aim: [0, -1, 0], target: [0, 0, 0] });
  // @ts-expect-error: beta is 0, 1 or 2
  scene.addPointLight({ position: [0, 1, 0], beta: 3 });
  // @ts-expect-error: a position is three numbers
  scene.addPointLight({ position: [0, 1] });
  return shaded.rgba;
}
