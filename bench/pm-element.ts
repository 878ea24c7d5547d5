// planar-mirror side of the benchmark as users run it: `<planar-mirror>` driven through its
// public API only (BENCH-SCENE.md, "What users run: the element"): attributes and
// `<mirror-surface>` children (pm-element-scene.ts), `cameraOrbit`, `time` (the teapot preset)
// or the `src` model's rotation, `drawFrames(1, 0)` and a one-pixel read-back of what it shows.
import { benchOrbit, mountElement, pixelReader } from './element-mount.js';
import { elementScene } from './pm-element-scene.js';
import type { Runner } from './pm.js';
import { modelTurn, type Variant } from './scene.js';
import type { GLTFModel } from '../src/index.js';
import { detailLevelsSettled } from '../src/scene/detail-library.js';

/**
 * The animation's CPU cost a frame (ms): sampling "Walk" and the joint matrices of its skin, as
 * the element does before each frame (GLTFModel.pose, then each skin's jointMatrices), over 2,000
 * frames of 1/60 s, after 200 to warm up.
 */
function animationCost(model: GLTFModel): number {
  const out = new Float32Array(16 * model.skins[0].jointCount);
  const frame = (i: number) => {
    model.pose('Walk', (i / 60) % 1);
    for (const skin of model.skins) skin.jointMatrices(out, model.nodes);
  };
  for (let i = 0; i < 200; i++) frame(i);
  const t0 = performance.now();
  for (let i = 0; i < 2000; i++) frame(i);
  return (performance.now() - t0) / 2000;
}

/** Mounts the element in the canvas's place; resolves once its `load` event says frame 0 (t = 0) is on screen. */
export async function create(canvas: HTMLCanvasElement, variant: Variant): Promise<Runner> {
  const orbit = benchOrbit([0, 0, 0], 0);
  const element = await mountElement(canvas, elementScene(variant, orbit));
  const model = element.model;
  if ((variant.model || variant.walker) && !model) throw new Error('the element has no model after load');
  let js = 0;
  return {
    drewFirstFrame: true,
    frame(t: number): void {
      element.cameraOrbit = benchOrbit(orbit, t);
      // The preset's teapot bobs and turns with the clock as BENCH-SCENE's does (teapotY, teapotTurn);
      // the walker walks on it (autoplay); the glTF model turns, unless it stands still.
      if (model && !variant.walker) {
        if (!variant.still) model.rotation[1] = modelTurn(t);
      } else {
        element.time = t;
      }
      const t0 = performance.now();
      element.drawFrames(1, 0);
      js = performance.now() - t0;
    },
    jsTime: () => js,
    shadowPasses: () => element.stats?.shadowPasses ?? 0,
    read: pixelReader(element),
    animationCost: variant.walker && model ? () => animationCost(model) : undefined,
    drawCalls: () => element.stats?.drawCalls ?? 0,
    triangles: () => element.stats?.triangles ?? 0,
    settled: detailLevelsSettled,
  };
}
