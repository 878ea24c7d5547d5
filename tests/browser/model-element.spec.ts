import { expect, test, type Page } from '@playwright/test';
import { countPixels, mountElement, openBlankPage, readPixels, setAttributes, WIDTH, HEIGHT } from './helpers/element-page';

// <planar-mirror src> (#11): a glTF model in place of the preset, standing on the floor mirror,
// centred and framed; progress, load and error events; swapping, removing and aborting.

const BOX = '/models/textured-box.glb';
const HIERARCHY = '/models/hierarchy.glb';

/** Pixels that are not the #202020 background. */
const drawn = ([r, g, b]: [number, number, number]) => Math.abs(r - 32) + Math.abs(g - 32) + Math.abs(b - 32) > 24;

async function sceneState(page: Page) {
  return page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const model = element.model;
    const bounds = model?.worldBounds();
    return {
      objects: element.scene.objects.map((object) => object.constructor.name),
      hasModel: model !== null,
      minY: bounds ? Math.round(bounds.min[1] * 1e5) / 1e5 : null,
      centre: bounds ? [0, 2].map((k) => Math.round(((bounds.min[k] + bounds.max[k]) / 2) * 1e5) / 1e5 + 0) : null,
      footprint: bounds ? Math.max(bounds.max[0] - bounds.min[0], bounds.max[2] - bounds.min[2]) : null,
      orbit: element.cameraOrbit,
      size: element.size,
    };
  });
}

test('src shows the model instead of the teapot: on the floor, centred, framed, its load after progress to 1', async ({ page }) => {
  const problems = await openBlankPage(page);
  await page.evaluate(() => {
    const log: number[] = [];
    const phases: string[] = [];
    Object.assign(window, { progressLog: log, phaseLog: phases });
    document.addEventListener('progress', (event) => {
      const { detail } = event as unknown as CustomEvent;
      log.push(detail.totalProgress);
      phases.push(detail.phase);
    }, true);
  });
  await mountElement(page, `src="${BOX}" background="#202020" paused disable-shadows`);
  const state = await sceneState(page);
  expect(state.hasModel, 'the model is in place when load fires').toBe(true);
  expect(state.objects).toEqual(['GLTFModel']);
  expect(state.minY, 'its lowest point on the floor mirror').toBe(0);
  expect(state.centre, 'its footprint centred on the origin').toEqual([0, 0]);
  expect(state.orbit[2], 'the camera distance frames the model').not.toBe(9);
  expect(state.size[0]).toBeCloseTo(3 * (state.footprint as number), 4);
  const progress = await page.evaluate(() => (window as unknown as { progressLog: number[] }).progressLog);
  expect(progress[0]).toBe(0);
  expect(progress[progress.length - 1]).toBe(1);
  for (let i = 1; i < progress.length; i++) expect(progress[i]).toBeGreaterThanOrEqual(progress[i - 1]);
  // The phases in order: fetch, parse, then (at 1) what the unseen first frame waited for, each once:
  // here at least the lit shader, which compiles unwaited for in the first frame.
  const phases = await page.evaluate(() => (window as unknown as { phaseLog: string[] }).phaseLog);
  const order = ['fetch', 'parse', 'textures', 'shaders'];
  expect(phases[0]).toBe('fetch');
  expect(phases).toContain('parse');
  const waits = phases.slice(phases.lastIndexOf('parse') + 1);
  expect(waits.length, `phases ${phases.join(', ')}`).toBeGreaterThan(0);
  expect(waits.every((phase, i) => order.indexOf(phase) >= 2 && (i === 0 || phase !== waits[i - 1]))).toBe(true);
  expect(progress.slice(phases.lastIndexOf('parse')).every((fraction) => fraction === 1)).toBe(true);
  expect(phases.slice(0, phases.indexOf('parse')).every((phase) => phase === 'fetch')).toBe(true);
  // Framed: the model and its reflection fill a good part of the canvas, not all of it.
  const pixels = await readPixels(page);
  const covered = countPixels(pixels, drawn) / (WIDTH * HEIGHT);
  expect(covered, `drawn fraction ${covered}`).toBeGreaterThan(0.1);
  expect(covered).toBeLessThan(0.95);
  // Its reflection: drawn pixels in the lower and the upper half alike.
  const upper = countPixels(pixels, drawn, (_x, y) => y < HEIGHT / 2);
  const lower = countPixels(pixels, drawn, (_x, y) => y >= HEIGHT / 2);
  expect(upper).toBeGreaterThan(200);
  expect(lower).toBeGreaterThan(200);
  expect(problems).toEqual([]);
});

test('changing src swaps the model and fires load again; removing it brings back the teapot and the default camera', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, `src="${BOX}" background="#202020" paused disable-shadows`);
  const first = await sceneState(page);
  const loads = page.evaluate(() => new Promise<void>((resolve) => document.querySelector('planar-mirror')!.addEventListener('load', () => resolve(), { once: true })));
  await setAttributes(page, { src: HIERARCHY });
  await loads;
  const second = await sceneState(page);
  expect(second.objects).toEqual(['GLTFModel']);
  expect(second.minY).toBe(0);
  expect(second.orbit[2]).not.toBe(first.orbit[2]);
  await setAttributes(page, { src: null });
  const preset = await sceneState(page);
  expect(preset.objects).toEqual(['BobbingTeapot']);
  expect(preset.orbit).toEqual([30, 25, 9]);
  expect(preset.size).toEqual([8, 8]);
  // A camera the page set is the page's: a model does not reframe it.
  await setAttributes(page, { 'camera-orbit': '10 20 30', src: BOX });
  await page.waitForFunction(() => document.querySelector('planar-mirror')!.model !== null);
  expect((await sceneState(page)).orbit).toEqual([10, 20, 30]);
  expect(problems).toEqual([]);
});

test('a src that fails fires error (type model, with its URL); the teapot stays and load still comes', async ({ page }) => {
  const problems = await openBlankPage(page);
  await page.route('**/models/missing.glb', (route) => route.fulfill({ status: 404, body: 'not found' }));
  const detail = page.evaluate(
    () => new Promise<{ type: string; url: string; message: string }>((resolve) => {
      document.addEventListener('error', (event) => resolve((event as unknown as CustomEvent).detail), { capture: true, once: true });
    }),
  );
  await mountElement(page, 'src="/models/missing.glb" background="#202020" paused disable-shadows');
  const error = await detail;
  expect(error.type).toBe('model');
  expect(error.url).toBe('/models/missing.glb');
  expect(error.message).toContain('404');
  const state = await sceneState(page);
  expect(state.objects).toEqual(['BobbingTeapot']);
  expect(countPixels(await readPixels(page), drawn)).toBeGreaterThan(500);
  // The browser logs the 404 itself; nothing else goes wrong.
  expect(problems.filter((problem) => !problem.includes('status of 404'))).toEqual([]);
});

test('a newer src, or the element leaving the page, aborts a slow load', async ({ page }) => {
  const problems = await openBlankPage(page);
  const aborted: string[] = [];
  page.on('requestfailed', (request) => aborted.push(new URL(request.url()).pathname));
  let release: () => void = () => {};
  await page.route('**/models/slow.glb', async (route) => {
    await new Promise<void>((resolve) => (release = resolve));
    await route.fulfill({ status: 200, body: 'never used' }).catch(() => {});
  });
  await mountElement(page, 'background="#202020" paused disable-shadows');
  // Waits for the request itself: on a loaded machine the parser's chunk may take longer than a fixed delay.
  const slow = page.waitForRequest('**/models/slow.glb');
  await setAttributes(page, { src: '/models/slow.glb' });
  await slow;
  await setAttributes(page, { src: BOX });
  await page.waitForFunction(() => document.querySelector('planar-mirror')!.model !== null);
  expect(aborted).toContain('/models/slow.glb');
  // Leaving the page mid-load aborts too, and nothing is reported afterwards.
  const again = page.waitForRequest('**/models/slow.glb?again');
  await setAttributes(page, { src: '/models/slow.glb?again' });
  await again;
  const events = await page.evaluate(async () => {
    const element = document.querySelector('planar-mirror')!;
    const seen: string[] = [];
    // With what it says: a failure here names its cause.
    for (const type of ['error', 'load']) element.addEventListener(type, (event) => seen.push(`${type} ${JSON.stringify((event as CustomEvent).detail ?? null)}`));
    element.remove();
    await new Promise((resolve) => setTimeout(resolve, 300));
    return seen;
  });
  release();
  expect(aborted.filter((path) => path === '/models/slow.glb')).toHaveLength(2);
  expect(events).toEqual([]);
  expect(problems).toEqual([]);
});
