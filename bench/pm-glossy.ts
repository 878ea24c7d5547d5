// The glossy-floor case (issue #15) through `<planar-mirror>` itself: the teapot preset on the
// BENCH-SCENE floor mirror, sharp (roughness 0) or glossy (variant.roughness), driven by its
// public API. BENCH-SCENE's camera, clear colour and sun; the rest is the element's defaults.
import { benchLook, benchOrbit, mountElement } from './element-mount.js';
import type { Runner } from './pm.js';
import type { Variant } from './scene.js';

export async function create(canvas: HTMLCanvasElement, variant: Variant): Promise<Runner> {
  const orbit = benchOrbit([0, 0, 0], 0);
  const { element, output } = await mountElement(canvas, {
    paused: '',
    time: '0',
    plane: '0 1 0 0',
    size: '8 8',
    alpha: '0.4',
    roughness: String(variant.roughness ?? 0),
    ...benchLook(orbit),
  });
  return {
    drewFirstFrame: true,
    frame(t: number): void {
      element.cameraOrbit = benchOrbit(orbit, t);
      // The preset's teapot bobs and turns with the clock as BENCH-SCENE's does (teapotY, teapotTurn).
      element.time = t;
      element.drawFrames(1, 0);
    },
    read(): void {
      output.getImageData(0, 0, 1, 1);
    },
    drawCalls: () => element.stats?.drawCalls ?? 0,
    triangles: () => element.stats?.triangles ?? 0,
  };
}
