// planar-mirror side of the benchmark as users run it: `<planar-mirror src>` at its defaults,
// driven through its public API only (BENCH-SCENE.md, "What users run: the element"), except the
// bench scene's camera, mirror size, sun intensity and background. The glTF case only.
import { benchLook, benchOrbit, mountElement } from './element-mount.js';
import type { Runner } from './pm.js';
import { MODEL_URL, modelTurn, type Variant } from './scene.js';

/**
 * Puts a `<planar-mirror>` in the canvas's place, of the canvas's CSS size, and resolves once
 * its `load` event says the model's first frame (t = 0) is on screen; rejects on an `error` event.
 */
export async function create(canvas: HTMLCanvasElement, variant: Variant): Promise<Runner> {
  if (!variant.model || !variant.mirrors.includes('floor')) throw new Error(`the element runner has the glTF floor case only, not ${variant.id}`);
  const orbit = benchOrbit([0, 0, 0], 0);
  const { element, output } = await mountElement(canvas, {
    src: MODEL_URL,
    paused: '',
    // The element's own floor mirror, as BENCH-SCENE's (the model would get 3 x its footprint).
    plane: '0 1 0 0',
    size: '8 8',
    alpha: '0.4',
    // BENCH-SCENE's camera (the model would be framed otherwise), clear colour and sun.
    ...benchLook(orbit),
  });
  const model = element.model;
  if (!model) throw new Error('the element has no model after load');
  return {
    drewFirstFrame: true,
    frame(t: number): void {
      element.cameraOrbit = benchOrbit(orbit, t);
      model.rotation[1] = modelTurn(t);
      element.drawFrames(1, 0);
    },
    read(): void {
      // One pixel of the element's own (2D) canvas: waits for the frame and its copy into it.
      output.getImageData(0, 0, 1, 1);
    },
    drawCalls: () => element.stats?.drawCalls ?? 0,
    triangles: () => element.stats?.triangles ?? 0,
  };
}
