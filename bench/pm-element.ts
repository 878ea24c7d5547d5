// planar-mirror side of the benchmark as users run it: `<planar-mirror src>` at its defaults,
// driven through its public API only (BENCH-SCENE.md, "What users run: the element"), except the
// bench scene's camera, mirror size, sun intensity and background. The glTF case only.
import '../src/define.js';
import type { Runner } from './pm.js';
import { CAMERA_HEIGHT, CAMERA_RADIUS, CAMERA_TARGET, MODEL_URL, cameraAzimuth, modelTurn, type Variant } from './scene.js';

const DEG = 180 / Math.PI;

/**
 * Puts a `<planar-mirror>` in the canvas's place, of the canvas's CSS size, and resolves once
 * its `load` event says the model's first frame (t = 0) is on screen; rejects on an `error` event.
 */
export async function create(canvas: HTMLCanvasElement, variant: Variant): Promise<Runner> {
  if (!variant.model || !variant.mirrors.includes('floor')) throw new Error(`the element runner has the glTF floor case only, not ${variant.id}`);
  const element = document.createElement('planar-mirror');
  const rise = CAMERA_HEIGHT - CAMERA_TARGET[1];
  // [azimuth°, elevation°, distance]: (6 sin a, 3, 6 cos a) around (0, 0.5, 0), as bench/pm.ts.
  const orbit: [number, number, number] = [cameraAzimuth(0) * DEG, Math.atan2(rise, CAMERA_RADIUS) * DEG, Math.hypot(CAMERA_RADIUS, rise)];
  const attributes: Record<string, string> = {
    src: MODEL_URL,
    paused: '',
    // The element's own floor mirror, as BENCH-SCENE's (the model would get 3 x its footprint).
    plane: '0 1 0 0',
    size: '8 8',
    alpha: '0.4',
    // BENCH-SCENE's camera (the model would be framed otherwise), clear colour and sun (three.js's
    // DirectionalLight 2.5; the element's default is 4). Antialiasing, shadows (1024), the studio
    // environment and tone mapping stay the element's defaults.
    'camera-orbit': orbit.join(' '),
    'camera-target': CAMERA_TARGET.join(' '),
    background: '#202020',
    'sun-intensity': '2.5',
    'sun-direction': '3 8 4',
  };
  for (const [name, value] of Object.entries(attributes)) element.setAttribute(name, value);
  element.style.display = 'block';
  element.style.width = canvas.style.width;
  element.style.height = canvas.style.height;
  const loaded = new Promise<void>((resolve, reject) => {
    element.addEventListener('load', () => resolve(), { once: true });
    element.addEventListener('error', (event) => reject(new Error(`planar-mirror error: ${JSON.stringify((event as unknown as CustomEvent).detail)}`)), { once: true });
  });
  canvas.replaceWith(element);
  await loaded;
  const model = element.model;
  const output = element.shadowRoot?.querySelector('canvas')?.getContext('2d');
  if (!model || !output) throw new Error('the element has no model or no canvas after load');
  return {
    drewFirstFrame: true,
    frame(t: number): void {
      orbit[0] = cameraAzimuth(t) * DEG;
      element.cameraOrbit = orbit;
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
