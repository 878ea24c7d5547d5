// What every element-driven bench case shares (pm-element.ts, many-elements.ts, idle-element.ts):
// BENCH-SCENE's camera as the element's camera-orbit, its clear colour and sun, a
// <planar-mirror> (with <mirror-surface> children) that resolves on `load`, and the one-pixel
// read-back of what the element shows.
import '../src/define.js';
import { debugInfo } from '../src/element/debug-info.js';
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
 * DirectionalLight 2.5; the element's default is 4). Shadows (1024), the studio environment and
 * tone mapping stay the element's defaults; antialiasing is each case's (pm-element-scene.ts).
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

/** Attributes of a `<planar-mirror>` and of its `<mirror-surface>` children. */
export interface ElementMarkup {
  attributes: Record<string, string>;
  surfaces: readonly Record<string, string>[];
}

/**
 * A `<planar-mirror>` of `markup`, `width` x `height` CSS px, not yet in the page; `loaded`
 * resolves once its `load` event says the first frame is on screen and rejects on `error`.
 */
export function makeElement(markup: ElementMarkup, width: number, height: number): { element: PlanarMirrorElement; loaded: Promise<void> } {
  const element = document.createElement('planar-mirror');
  for (const [name, value] of Object.entries(markup.attributes)) element.setAttribute(name, value);
  for (const surface of markup.surfaces) {
    const child = document.createElement('mirror-surface');
    for (const [name, value] of Object.entries(surface)) child.setAttribute(name, value);
    element.append(child);
  }
  element.style.display = 'block';
  element.style.width = `${width}px`;
  element.style.height = `${height}px`;
  const loaded = new Promise<void>((resolve, reject) => {
    element.addEventListener('load', () => resolve(), { once: true });
    element.addEventListener('error', (event) => reject(new Error(`planar-mirror error: ${JSON.stringify((event as unknown as CustomEvent).detail)}`)), { once: true });
  });
  return { element, loaded };
}

/**
 * Puts a `<planar-mirror>` of `markup` in the canvas's place, of the canvas's size, and resolves
 * after its `load`; `populate` fills its scene first (a page's own objects), so the first frame has them.
 */
export async function mountElement(canvas: HTMLCanvasElement, markup: ElementMarkup, populate?: (element: PlanarMirrorElement) => void): Promise<PlanarMirrorElement> {
  const { element, loaded } = makeElement(markup, canvas.width, canvas.height);
  populate?.(element);
  canvas.replaceWith(element);
  await loaded;
  return element;
}

/**
 * Reads one pixel of what `element` shows, which waits for its frame to be finished: with the
 * page's shared WebGL canvas in the element's shadow root (one visible element draws straight
 * into it) a `readPixels` on that context, else `getImageData` on the element's own 2D canvas
 * (the frame copied into it). Asked at every read: an element changes between the two when
 * others on the page become visible or leave.
 */
export function pixelReader(element: PlanarMirrorElement): () => void {
  const pixel = new Uint8Array(4);
  let canvas: HTMLCanvasElement | null = null;
  let output: CanvasRenderingContext2D | null = null;
  return () => {
    const gl = debugInfo()?.gl;
    if (gl && (gl.canvas as HTMLCanvasElement).getRootNode() === element.shadowRoot) {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      return;
    }
    const own = element.shadowRoot?.querySelector('canvas') ?? null;
    if (own !== canvas) {
      canvas = own;
      output = own?.getContext('2d') ?? null;
    }
    if (!output) throw new Error('the element shows neither the shared WebGL canvas nor a 2D canvas of its own');
    output.getImageData(0, 0, 1, 1);
  };
}
