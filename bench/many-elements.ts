// Several `<planar-mirror>`s on one page (issue #14: "8 elements, each 320x240, one floor mirror:
// frame of all / 8 x one alone"), timed as a page runs them: no drawFrames, the elements draw in
// their animation frame. Each frame sets every element's `cameraOrbit` (a property set asks for
// a render); a requestAnimationFrame callback registered before the sets takes t0, one registered
// after them takes t1 once it has read one pixel of each element, so t1 - t0 is the page's whole
// pass (the callbacks of one frame run in registration order). The elements are `paused` at a
// fixed `time`: only the camera changes. The one-alone case is this page with one element.
import type { PlanarMirrorElement } from '../src/index.js';
import { benchOrbit, makeElement, pixelReader } from './element-mount.js';
import { elementScene } from './pm-element-scene.js';
import { FPS, type Variant } from './scene.js';

/** Each element's CSS size; run.mjs gives these pages a 1280 x 480 viewport, so 8 fit on screen (4 x 2). */
const ELEMENT_WIDTH = 320;
const ELEMENT_HEIGHT = 240;

export interface ManyTimes {
  /** ms from t0 to t1 of each timed frame. */
  times: number[];
  /** Summed over the elements, last frame. */
  drawCalls: number;
  triangles: number;
}

/** Mounts `variant.many` elements side by side and resolves after every one's `load`. */
export async function mountMany(variant: Variant): Promise<PlanarMirrorElement[]> {
  const grid = document.createElement('div');
  grid.style.display = 'flex';
  grid.style.flexWrap = 'wrap';
  grid.style.width = `${4 * ELEMENT_WIDTH}px`;
  document.body.append(grid);
  const orbit = benchOrbit([0, 0, 0], 0);
  const elements: PlanarMirrorElement[] = [];
  const loads: Promise<void>[] = [];
  for (let k = 0; k < (variant.many ?? 1); k++) {
    const { element, loaded } = makeElement(elementScene(variant, orbit), ELEMENT_WIDTH, ELEMENT_HEIGHT);
    grid.append(element);
    elements.push(element);
    loads.push(loaded);
  }
  await Promise.all(loads);
  return elements;
}

/** Times `warm` untimed then `frames` timed animation frames (frame i at t = i / 60, as the other cases). */
export async function timeMany(elements: readonly PlanarMirrorElement[], warm: number, frames: number): Promise<ManyTimes> {
  const reads = elements.map(pixelReader);
  const orbit: [number, number, number] = [0, 0, 0];
  let t0 = 0;
  let finish: (ms: number) => void = () => {};
  const begin = (): void => {
    t0 = performance.now();
  };
  const end = (): void => {
    for (let k = 0; k < reads.length; k++) reads[k]();
    finish(performance.now() - t0);
  };
  const frame = (i: number): Promise<number> =>
    new Promise((resolve) => {
      finish = resolve;
      requestAnimationFrame(begin);
      benchOrbit(orbit, i / FPS);
      for (let k = 0; k < elements.length; k++) elements[k].cameraOrbit = orbit;
      requestAnimationFrame(end);
    });
  const times: number[] = [];
  for (let i = 0; i < warm + frames; i++) {
    const ms = await frame(i);
    if (i >= warm) times.push(ms);
  }
  let drawCalls = 0;
  let triangles = 0;
  for (const element of elements) {
    drawCalls += element.stats?.drawCalls ?? 0;
    triangles += element.stats?.triangles ?? 0;
  }
  return { times, drawCalls, triangles };
}
