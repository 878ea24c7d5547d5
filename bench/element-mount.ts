// What both element-driven bench cases share (pm-element.ts, pm-glossy.ts): BENCH-SCENE's camera
// as the element's camera-orbit, its clear colour and sun, and a <planar-mirror> mounted in the
// bench canvas's place that resolves on `load`.
import '../src/define.js';
import type { PlanarMirrorElement } from '../src/index.js';
import { CAMERA_HEIGHT, CAMERA_RADIUS, CAMERA_TARGET, cameraAzimuth } from './scene.js';

const DEG = 180 / Math.PI;

/** [azimuth°, elevation°, distance] at time t: (6 sin a, 3, 6 cos a) around (0, 0.5, 0), as bench/pm.ts. */
export function benchOrbit(out: [number, number, number], t: number): [number, number, number] {
  const rise = CAMERA_HEIGHT - CAMERA_TARGET[1];
  out[0] = cameraAzimuth(t) * DEG;
  out[1] = Math.atan2(rise, CAMERA_RADIUS) * DEG;
  out[2] = Math.hypot(CAMERA_RADIUS, rise);
  return out;
}

/**
 * BENCH-SCENE's look on the element: its camera, clear colour and sun (three.js's
 * DirectionalLight 2.5; the element's default is 4). Antialiasing, shadows (1024), the studio
 * environment and tone mapping stay the element's defaults.
 */
export function benchLook(orbit: readonly number[]): Record<string, string> {
  return {
    'camera-orbit': orbit.join(' '),
    'camera-target': CAMERA_TARGET.join(' '),
    background: '#202020',
    'sun-intensity': '2.5',
    'sun-direction': '3 8 4',
  };
}

/**
 * Puts a `<planar-mirror>` with `attributes` in the canvas's place, of the canvas's CSS size, and
 * resolves once its `load` event says the first frame is on screen; rejects on an `error` event.
 */
export async function mountElement(
  canvas: HTMLCanvasElement,
  attributes: Record<string, string>,
): Promise<{ element: PlanarMirrorElement; output: CanvasRenderingContext2D }> {
  const element = document.createElement('planar-mirror');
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
  const output = element.shadowRoot?.querySelector('canvas')?.getContext('2d');
  if (!output) throw new Error('the element has no canvas after load');
  return { element, output };
}
