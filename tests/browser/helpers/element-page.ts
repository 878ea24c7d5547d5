import type { Page } from '@playwright/test';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { OrbitCamera } from '../../../src/render/orbit-camera';
import { installFrameReader } from './frame-reader';

/** Test canvases are small: the software rasterizer is slow. */
export const WIDTH = 160;
export const HEIGHT = 120;

/** An RGBA image read back from the element, rows top to bottom. */
export interface Pixels {
  width: number;
  height: number;
  data: number[];
}

/** Opens the blank test page (the package's source loaded by Vite) and records page errors. */
export async function openBlankPage(page: Page): Promise<string[]> {
  const problems: string[] = [];
  page.on('pageerror', (error) => problems.push(`pageerror: ${error.message}`));
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console.error: ${message.text()}`);
  });
  await page.goto('/tests/browser/pages/blank.html');
  await page.waitForFunction(() => (window as unknown as { planarMirrorReady?: boolean }).planarMirrorReady);
  return problems;
}

/** Puts one `<planar-mirror>` with these attributes (and inner HTML) on the page and waits for `load`. */
export async function mountElement(page: Page, attributes: string, inner = '', width = WIDTH, height = HEIGHT): Promise<void> {
  await page.evaluate(
    async ([attributes, inner, width, height]) => {
      document.body.innerHTML = `<planar-mirror style="width:${width}px;height:${height}px" ${attributes}>${inner}</planar-mirror>`;
      const element = document.querySelector('planar-mirror')!;
      await new Promise<void>((resolve, reject) => {
        element.addEventListener('load', () => resolve(), { once: true });
        setTimeout(() => reject(new Error('no load event within 20 s')), 20_000);
      });
    },
    [attributes, inner, width, height] as const,
  );
}

/** Sets attributes on the mounted element (null removes one). */
export async function setAttributes(page: Page, attributes: Record<string, string | null>): Promise<void> {
  await page.evaluate((attributes) => {
    const element = document.querySelector('planar-mirror')!;
    for (const [name, value] of Object.entries(attributes)) {
      if (value === null) element.removeAttribute(name);
      else element.setAttribute(name, value);
    }
  }, attributes);
}

/** Draws a frame now and reads it back through the element's `toDataURL()`. */
export async function readPixels(page: Page, selector = 'planar-mirror'): Promise<Pixels> {
  await installFrameReader(page);
  return page.evaluate(async (selector) => {
    const frame = await window.planarMirrorFrame!(document.querySelector(selector)!);
    return { width: frame.width, height: frame.height, data: Array.from(frame.data) };
  }, selector);
}

export function pixelAt(pixels: Pixels, x: number, y: number): [number, number, number] {
  const i = (Math.round(y) * pixels.width + Math.round(x)) * 4;
  return [pixels.data[i], pixels.data[i + 1], pixels.data[i + 2]];
}

/** The teapot's gold (#c8a060 lit): clearly warmer than grey. */
export function isWarm([r, g, b]: [number, number, number]): boolean {
  return r > 60 && r - b > 35 && g - b > 10;
}

export function isRed([r, g, b]: [number, number, number]): boolean {
  return r > 60 && r > 2 * g + 20 && r > 2 * b + 20;
}

export function luminance([r, g, b]: [number, number, number]): number {
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

/** Counts pixels satisfying `test`, optionally only where `where(x, y)` holds. */
export function countPixels(
  pixels: Pixels,
  test: (rgb: [number, number, number]) => boolean,
  where: (x: number, y: number) => boolean = () => true,
): number {
  let count = 0;
  for (let y = 0; y < pixels.height; y++) {
    for (let x = 0; x < pixels.width; x++) if (where(x, y) && test(pixelAt(pixels, x, y))) count++;
  }
  return count;
}

/**
 * Projects world points to pixel coordinates (top-left origin) exactly as the element's camera
 * does, so tests can find where a point or its mirror image lands.
 */
export class ScreenProjector {
  private readonly viewProjection = mat4.create();

  constructor(orbit: [number, number, number], target: [number, number, number] = [0, 0.5, 0]) {
    const camera = new OrbitCamera();
    [camera.azimuth, camera.elevation, camera.distance] = orbit;
    vec3.set(camera.target, ...target);
    camera.update(WIDTH / HEIGHT);
    mat4.multiply(this.viewProjection, camera.projection, camera.view);
  }

  project(point: readonly [number, number, number]): [number, number] {
    const clip = vec4.transformMat4(vec4.create(), [point[0], point[1], point[2], 1], this.viewProjection);
    return [(clip[0] / clip[3] * 0.5 + 0.5) * WIDTH, (0.5 - clip[1] / clip[3] * 0.5) * HEIGHT];
  }

  /** Whether pixel (x, y) lies inside the projected convex polygon (in order). */
  insidePolygon(corners: readonly (readonly [number, number, number])[], x: number, y: number, margin = 0): boolean {
    const points = corners.map((c) => this.project(c));
    let sign = 0;
    for (let i = 0; i < points.length; i++) {
      const [ax, ay] = points[i];
      const [bx, by] = points[(i + 1) % points.length];
      const length = Math.hypot(bx - ax, by - ay);
      const cross = ((bx - ax) * (y - ay) - (by - ay) * (x - ax)) / length;
      if (Math.abs(cross) <= margin) return true;
      const s = Math.sign(cross);
      if (sign === 0) sign = s;
      else if (s !== sign) return false;
    }
    return true;
  }
}

/** The package's modules (the bundle's names: the elements and the engine), as the blank test page exposes them. */
type PlanarMirrorModule = typeof import('../../../src/bundle');
declare global {
  interface Window {
    planarMirror: PlanarMirrorModule;
    /** The shared context's diagnostics (src/element/debug-info.ts), which the blank page exposes. */
    planarMirrorDebug: typeof import('../../../src/element/debug-info').debugInfo;
    /** An element's renderer (src/element/debug-info.ts), for tests that switch its settings or read its camera. */
    planarMirrorRenderer: typeof import('../../../src/element/debug-info').rendererOf;
    /**
     * Waits until the simplified levels asked for so far are made (src/element/debug-info.ts): the
     * helpers that draw a frame wait on it first, so that a frame never changes because levels
     * arrived between two of a test's frames. Absent on pages other than the blank one.
     */
    planarMirrorDetailSettled?: typeof import('../../../src/element/debug-info').detailLevelsSettled;
  }
}

type TextureOptionName = 'map' | 'metalnessRoughnessMap' | 'normalMap' | 'occlusionMap' | 'emissiveMap';

/** Adds a built-in shape (e.g. a red Box) to the mounted element's scene. */
export async function addShape(
  page: Page,
  shape: 'Box' | 'Sphere',
  // Without the maps: a Texture holds an image, which cannot cross into the page.
  options: Omit<import('../../../src/bundle').MeshObjectOptions, TextureOptionName> & { radius?: number },
): Promise<void> {
  await page.evaluate(
    ([shape, options]) => {
      const Shape = window.planarMirror[shape];
      document.querySelector('planar-mirror')!.scene.add(new Shape(options));
    },
    [shape, options] as const,
  );
}

/** Draws a frame of the mounted element now and returns its `stats`. */
export async function frameStats(page: Page): Promise<NonNullable<HTMLElementTagNameMap['planar-mirror']['stats']>> {
  return page.evaluate(async () => {
    await window.planarMirrorDetailSettled?.();
    const element = document.querySelector('planar-mirror')!;
    element.toDataURL();
    return element.stats!;
  });
}

/** Pixels (where `where` holds) whose colours differ by more than `tolerance` in some channel. */
export function differingPixels(a: Pixels, b: Pixels, tolerance: number, where: (x: number, y: number) => boolean = () => true): number {
  let count = 0;
  for (let y = 0; y < a.height; y++) {
    for (let x = 0; x < a.width; x++) {
      if (!where(x, y)) continue;
      const p = pixelAt(a, x, y);
      const q = pixelAt(b, x, y);
      if (Math.max(Math.abs(p[0] - q[0]), Math.abs(p[1] - q[1]), Math.abs(p[2] - q[2])) > tolerance) count++;
    }
  }
  return count;
}
