// planar-mirror side of the benchmark as users run it: `<planar-mirror>` driven through its
// public API only (BENCH-SCENE.md, "What users run: the element"): attributes and
// `<mirror-surface>` children (pm-element-scene.ts), `cameraOrbit`, `time` (the teapot preset)
// or the `src` model's rotation, `drawFrames(1, 0)` and a one-pixel read-back of what it shows.
import { benchOrbit, mountElement, pixelReader } from './element-mount.js';
import { elementScene } from './pm-element-scene.js';
import type { Runner } from './pm.js';
import { modelTurn, type Variant } from './scene.js';

/** Mounts the element in the canvas's place; resolves once its `load` event says frame 0 (t = 0) is on screen. */
export async function create(canvas: HTMLCanvasElement, variant: Variant): Promise<Runner> {
  const orbit = benchOrbit([0, 0, 0], 0);
  const element = await mountElement(canvas, elementScene(variant, orbit));
  const model = element.model;
  if (variant.model && !model) throw new Error('the element has no model after load');
  return {
    drewFirstFrame: true,
    frame(t: number): void {
      element.cameraOrbit = benchOrbit(orbit, t);
      // The preset's teapot bobs and turns with the clock as BENCH-SCENE's does (teapotY, teapotTurn).
      if (model) model.rotation[1] = modelTurn(t);
      else element.time = t;
      element.drawFrames(1, 0);
    },
    read: pixelReader(element),
    drawCalls: () => element.stats?.drawCalls ?? 0,
    triangles: () => element.stats?.triangles ?? 0,
  };
}
