// The glossy-floor case (issue #15) through `<planar-mirror>` itself: the teapot preset on the
// BENCH-SCENE floor mirror, sharp (roughness 0) or glossy (variant.roughness), driven by its
// public API. BENCH-SCENE's camera, clear colour and sun; the rest is the element's defaults.
import '../src/define.js';
import type { Runner } from './pm.js';
import { CAMERA_HEIGHT, CAMERA_RADIUS, CAMERA_TARGET, cameraAzimuth, type Variant } from './scene.js';

const DEG = 180 / Math.PI;

export async function create(canvas: HTMLCanvasElement, variant: Variant): Promise<Runner> {
  const element = document.createElement('planar-mirror');
  const rise = CAMERA_HEIGHT - CAMERA_TARGET[1];
  const orbit: [number, number, number] = [cameraAzimuth(0) * DEG, Math.atan2(rise, CAMERA_RADIUS) * DEG, Math.hypot(CAMERA_RADIUS, rise)];
  const attributes: Record<string, string> = {
    paused: '',
    time: '0',
    plane: '0 1 0 0',
    size: '8 8',
    alpha: '0.4',
    roughness: String(variant.roughness ?? 0),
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
  const output = element.shadowRoot?.querySelector('canvas')?.getContext('2d');
  if (!output) throw new Error('the element has no canvas after load');
  return {
    drewFirstFrame: true,
    frame(t: number): void {
      orbit[0] = cameraAzimuth(t) * DEG;
      element.cameraOrbit = orbit;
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
