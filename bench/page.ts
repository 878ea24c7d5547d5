// One benchmark run per page load: ?impl=pm|three&variant=<json>&warm=20&frames=150&mode=time|heap|profile[&lead=N]
// BENCH-SCENE.md "Measuring": after load, in one task, warm-up frames each followed by a
// 1-pixel readPixels, then timed frames from before the scene update to after the readPixels.
// Two pages measure otherwise: several elements drawn by their animation frames (variant.many,
// bench/many-elements.ts) and an idle element's draw calls (variant.idle, bench/idle-element.ts).
import type { IdleCounts } from './idle-element.js';
import type { Runner } from './pm.js';
import { FPS, HEIGHT, WIDTH, type Variant } from './scene.js';

interface Result {
  impl: string;
  variant: string;
  mode: string;
  frames: number;
  times: number[];
  drawCalls: number;
  triangles: number;
  /** Module loaded -> context, shaders, geometry (a model: fetched and decoded) and the first frame read back (ms). */
  setupToFirstFrame: number;
  /** Navigation start -> first frame read back (ms; dev server, unminified modules). */
  navigationToFirstFrame: number;
  heap?: { before: number; afterFrames: number; afterGC: number; frames: number; frameMs: number };
  /** The animated case: the animation's CPU cost a frame (ms), measured before the timed frames. */
  animationMs?: number;
  /** Each timed frame's JS time in ms (the synchronous draw call alone), where the runner measures it. */
  jsTimes?: number[];
  /** Shadow-map passes over the frames after the first (warm-up and timed), and how many frames those were. */
  shadowPasses?: { passes: number; frames: number };
  /** mode 'profile': per pass kind, ms and scissored pixels a frame (src/render/pass-profile.ts). */
  profile?: { milliseconds: Record<string, number>; pixels: Record<string, number> };
  idle?: IdleCounts;
  error?: string;
}

declare global {
  interface Window {
    __bench?: Result;
    gc?: () => void;
  }
  interface Performance {
    memory?: { usedJSHeapSize: number };
  }
}

const params = new URLSearchParams(location.search);
const impl = params.get('impl') ?? 'pm';
const variant = JSON.parse(params.get('variant') ?? '{}') as Variant;
const warm = Number(params.get('warm') ?? 20);
const frames = Number(params.get('frames') ?? 150);
const mode = params.get('mode') ?? 'time';
/** Heap mode: frames drawn before the baseline (default as many as are measured). */
const lead = Number(params.get('lead') ?? frames);
// The heap run measures JS allocations, not pixels: a small canvas keeps it short.
const scale = mode === 'heap' ? 0.1 : (variant.scale ?? 1);

async function main(): Promise<void> {
  const canvas = document.createElement('canvas');
  canvas.width = WIDTH * scale;
  canvas.height = HEIGHT * scale;
  canvas.style.width = `${canvas.width}px`;
  canvas.style.height = `${canvas.height}px`;
  document.body.append(canvas);
  // 'pmbase': the same planar-mirror page over a snapshot of src/ taken before the optimizations
// (bench/out/base, made by run.mjs --ab), for before/after ratios within one run.
  // The snapshot's path is not a literal: without bench/out/base (no --ab run) Vite must not try
  // to resolve it, or it refuses to serve this page at all.
  const basePath = './out/base/bench/pm.js';
  if (variant.many || variant.idle) {
    window.__bench = await measureElementPage(canvas);
    return;
  }
  // 'pm' with variant.element: `<planar-mirror>` itself (bench/pm-element.ts) in the canvas's place.
  // variant.built: the generated scenes (bench/built-scenes.ts), through the element or three.js.
  const module: { create(canvas: HTMLCanvasElement, variant: Variant): Runner | Promise<Runner> } =
    impl === 'pm'
      ? variant.built ? await import('./pm-element-built.js') : variant.element ? await import('./pm-element.js') : await import('./pm.js')
      : impl === 'pmbase' ? await import(/* @vite-ignore */ basePath) : variant.built ? await import('./three-built.js') : await import('./three.js');
  const start = performance.now();
  // Loading a model makes create() asynchronous; the other cases resolve at once.
  const runner: Runner = await module.create(canvas, variant);
  if (!runner.drewFirstFrame) runner.frame(0);
  runner.read();
  const firstFrame = performance.now();
  const result: Result = {
    impl,
    variant: variant.id,
    mode,
    frames,
    times: [],
    drawCalls: 0,
    triangles: 0,
    setupToFirstFrame: firstFrame - start,
    navigationToFirstFrame: firstFrame,
  };
  if (document.readyState !== 'complete') await new Promise((resolve) => addEventListener('load', resolve, { once: true }));
  await new Promise((resolve) => setTimeout(resolve, 0));
  await runner.settled?.();
  // The animation's CPU cost, measured on its own before the frames (which then pose it again).
  if (runner.animationCost) result.animationMs = runner.animationCost();
  // From here on: one task.
  const shadows = { passes: 0, frames: 0 };
  const countShadows = () => {
    shadows.passes += runner.shadowPasses?.() ?? 0;
    shadows.frames++;
  };
  for (let i = 0; i < warm; i++) {
    runner.frame(i / FPS);
    runner.read();
    countShadows();
  }
  if (mode === 'heap') {
    // Steady state: as many frames again first (or `lead`), so that what V8 keeps once (optimised code, its
    // feedback) is there before the baseline; then the 1,000 measured frames.
    const heapFrame = (i: number) => {
      // Time wraps so the teapot stays above the floor (frames at or under 188).
      runner.frame(((i % 150) + warm) / FPS);
      runner.read();
    };
    for (let i = 0; i < lead; i++) heapFrame(i);
    window.gc?.();
    const before = performance.memory?.usedJSHeapSize ?? 0;
    const t0 = performance.now();
    for (let i = 0; i < frames; i++) heapFrame(i);
    const frameMs = (performance.now() - t0) / frames;
    const afterFrames = performance.memory?.usedJSHeapSize ?? 0;
    window.gc?.();
    const afterGC = performance.memory?.usedJSHeapSize ?? 0;
    result.heap = { before, afterFrames, afterGC, frames, frameMs };
  } else if (mode === 'profile') {
    // Timed first as usual, then the same frames again with the per-pass profile on (its
    // gl.finish() calls serialise the frame, so its total is a little over the timed one).
    const times = result.times;
    for (let i = warm; i < warm + frames; i++) {
      const t0 = performance.now();
      runner.frame(i / FPS);
      runner.read();
      times.push(performance.now() - t0);
    }
    const { passProfile } = await import('../src/render/pass-profile.js');
    passProfile.reset();
    passProfile.enabled = true;
    for (let i = warm; i < warm + frames; i++) {
      runner.frame(i / FPS);
      runner.read();
    }
    passProfile.enabled = false;
    const per = (map: Map<string, number>) => Object.fromEntries([...map].map(([k, v]) => [k, v / frames]));
    result.profile = { milliseconds: per(passProfile.milliseconds), pixels: per(passProfile.pixels), triangles: per(passProfile.triangles) };
  } else {
    const times = result.times;
    const jsTimes: number[] = [];
    for (let i = warm; i < warm + frames; i++) {
      const t0 = performance.now();
      runner.frame(i / FPS);
      runner.read();
      times.push(performance.now() - t0);
      if (runner.jsTime) jsTimes.push(runner.jsTime());
      countShadows();
    }
    if (runner.jsTime) result.jsTimes = jsTimes;
    if (runner.shadowPasses) result.shadowPasses = shadows;
  }
  result.drawCalls = runner.drawCalls();
  result.triangles = runner.triangles();
  window.__bench = result;
}

/** The many-elements page (timed animation frames) or the idle page (draw calls counted), after load. */
async function measureElementPage(canvas: HTMLCanvasElement): Promise<Result> {
  const start = performance.now();
  const result: Result = { impl, variant: variant.id, mode, frames, times: [], drawCalls: 0, triangles: 0, setupToFirstFrame: 0, navigationToFirstFrame: 0 };
  if (variant.idle) {
    const { countIdle } = await import('./idle-element.js');
    result.idle = await countIdle(canvas, variant);
    result.drawCalls = result.idle.drawCalls;
    return result;
  }
  const { mountMany, timeMany } = await import('./many-elements.js');
  canvas.remove();
  const elements = await mountMany(variant);
  result.setupToFirstFrame = performance.now() - start;
  result.navigationToFirstFrame = performance.now();
  if (document.readyState !== 'complete') await new Promise((resolve) => addEventListener('load', resolve, { once: true }));
  Object.assign(result, await timeMany(elements, warm, frames));
  return result;
}

main().catch((error: unknown) => {
  window.__bench = {
    impl,
    variant: variant.id,
    mode,
    frames: 0,
    times: [],
    drawCalls: 0,
    triangles: 0,
    setupToFirstFrame: 0,
    navigationToFirstFrame: 0,
    error: String(error instanceof Error ? error.stack : error),
  };
});
