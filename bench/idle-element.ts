// "Nothing drawn twice" (issue #14): what an element draws while nothing changes. Every draw call
// on any WebGL2 context is counted (the prototype's draw methods wrapped before the element
// mounts), and so is every requestAnimationFrame callback, with those that drew; a frame is an
// animation frame in which some callback drew. Counted over IDLE_MS after `load` for a `paused`
// element with an unchanged camera and scene, or, for `idle: 'offscreen'`, an element that is not
// paused (its clock would run) scrolled out of view, counted from when the page's own
// IntersectionObserver says it is out.
import { benchOrbit, mountElement } from './element-mount.js';
import { elementScene } from './pm-element-scene.js';
import type { Variant } from './scene.js';

const IDLE_MS = 2000;
const DRAWS = ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements'] as const;

export interface IdleCounts {
  seconds: number;
  drawCalls: number;
  /** requestAnimationFrame callbacks run, and those that made a draw call. */
  callbacks: number;
  drawingCallbacks: number;
  /** Animation frames with a draw call in them, and per second. */
  frames: number;
  framesPerSecond: number;
}

/** Wraps the draw calls and requestAnimationFrame of this page with counters; `reset()` zeroes them. */
function installCounters(): { counts: IdleCounts; reset(): void } {
  const counts: IdleCounts = { seconds: 0, drawCalls: 0, callbacks: 0, drawingCallbacks: 0, frames: 0, framesPerSecond: 0 };
  const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => void>;
  for (const name of DRAWS) {
    const draw = proto[name];
    proto[name] = function (this: WebGL2RenderingContext, ...args: unknown[]) {
      counts.drawCalls++;
      draw.apply(this, args);
    };
  }
  const request = window.requestAnimationFrame.bind(window);
  let lastDrawingFrame = Number.NaN;
  window.requestAnimationFrame = (callback: FrameRequestCallback): number =>
    request((now) => {
      const before = counts.drawCalls;
      callback(now);
      counts.callbacks++;
      if (counts.drawCalls === before) return;
      counts.drawingCallbacks++;
      if (now !== lastDrawingFrame) counts.frames++;
      lastDrawingFrame = now;
    });
  return {
    counts,
    reset() {
      counts.drawCalls = counts.callbacks = counts.drawingCallbacks = counts.frames = 0;
      lastDrawingFrame = Number.NaN;
    },
  };
}

/** Resolves once an IntersectionObserver of the page's says `element` is out of view. */
function outOfView(element: Element): Promise<void> {
  return new Promise((resolve) => {
    const observer = new IntersectionObserver((entries) => {
      if (entries[entries.length - 1].isIntersecting) return;
      observer.disconnect();
      resolve();
    });
    observer.observe(element);
  });
}

/** Mounts the element of `variant` in the canvas's place and counts what it draws while idle. */
export async function countIdle(canvas: HTMLCanvasElement, variant: Variant): Promise<IdleCounts> {
  const { counts, reset } = installCounters();
  const markup = elementScene(variant, benchOrbit([0, 0, 0], 0));
  const offscreen = variant.idle === 'offscreen';
  if (offscreen) delete markup.attributes.paused;
  const element = await mountElement(canvas, markup);
  reset();
  if (offscreen) {
    // Room to scroll the element out of view, then the count starts once it is out.
    const spacer = document.createElement('div');
    spacer.style.height = `${3 * innerHeight}px`;
    document.body.append(spacer);
    const out = outOfView(element);
    scrollTo(0, 2 * innerHeight);
    await out;
    reset();
  }
  const start = performance.now();
  await new Promise((resolve) => setTimeout(resolve, IDLE_MS));
  counts.seconds = (performance.now() - start) / 1000;
  counts.framesPerSecond = counts.frames / counts.seconds;
  return { ...counts };
}
