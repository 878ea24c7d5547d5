import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { encodeHDR } from '../../scripts/rgbe.mjs';
import { stageModel } from '../../src/element/model-stage';
import { linearToSRGB } from '../../src/math/brdf';
import { toneMap, TONE_MAPPINGS } from '../../src/math/tone-mapping';
import { OrbitCamera } from '../../src/render/orbit-camera';
import { differingPixels, HEIGHT, openBlankPage, pixelAt, readPixels, WIDTH, type Pixels } from './helpers/element-page';

// A model-viewer page with its tag renamed (#29): model-viewer's syntax puts the camera where
// model-viewer's docs say, the hotspots sit over their points and hide behind the model, nothing
// fires `error`; two elements keep their own environment-image; tone-mapping's curves on screen.

type RGB = [number, number, number];
const BACKGROUND: RGB = [32, 48, 64];
// textured-box.glb: a unit cube whose node stands at y 0.75, so its model space spans y 0.25..1.25;
// the stage stands it on the floor (y 0): world = model - (0, 0.25, 0).
const BOUNDS = { min: [-0.5, 0.25, -0.5], max: [0.5, 1.25, 0.5] } as const;

const MODEL_VIEWER_MARKUP = `<model-viewer src="/models/textured-box.glb" alt="A box" camera-controls
  camera-orbit="0deg 75deg 105%" field-of-view="30deg" exposure="1.1" shadow-intensity="1" shadow-softness="0.5"
  environment-image="neutral" tone-mapping="neutral" interaction-prompt="none" ar ar-modes="webxr scene-viewer"
  background="rgb(${BACKGROUND.join(', ')})" style="width: ${WIDTH}px; height: ${HEIGHT}px">
  <button slot="hotspot-front" data-position="0m 0.75m 0.5m" data-normal="0m 0m 1m">front</button>
  <button slot="hotspot-back" data-position="0 0.75 -0.5" data-normal="0 0 -1">back, facing away</button>
  <button slot="hotspot-behind" data-position="0 0.75 -0.5">back, behind the box</button>
</model-viewer>`;

/** Pixel coordinates (top-left origin) of a world point seen by an orbit camera of field of view `fov`. */
function projector(orbit: readonly number[], target: readonly number[], fov: number): (p: readonly number[]) => [number, number] {
  const camera = new OrbitCamera();
  [camera.azimuth, camera.elevation, camera.distance] = orbit;
  camera.fov = fov;
  vec3.set(camera.target, target[0], target[1], target[2]);
  camera.update(WIDTH / HEIGHT);
  const viewProjection = mat4.multiply(mat4.create(), camera.projection, camera.view);
  return (p) => {
    const clip = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], viewProjection);
    return [(clip[0] / clip[3] * 0.5 + 0.5) * WIDTH, (0.5 - clip[1] / clip[3] * 0.5) * HEIGHT];
  };
}

const differs = (p: RGB) => Math.abs(p[0] - BACKGROUND[0]) + Math.abs(p[1] - BACKGROUND[1]) + Math.abs(p[2] - BACKGROUND[2]) > 30;

test("a model-viewer page renamed: no error, the camera where its syntax says, hotspots over their points", async ({ page }) => {
  const problems = await openBlankPage(page);
  const warnings: string[] = [];
  page.on('console', (message) => {
    if (message.type() === 'warning') warnings.push(message.text());
  });
  const result = await page.evaluate(async (markup) => {
    const errors: string[] = [];
    const visibility: boolean[] = [];
    document.body.innerHTML = markup.replace(/model-viewer/g, 'planar-mirror');
    const element = document.querySelector('planar-mirror')!;
    element.addEventListener('error', (event) => errors.push(event.detail.message));
    element.addEventListener('model-visibility', (event) => visibility.push(event.detail.visible));
    await new Promise<void>((resolve, reject) => {
      element.addEventListener('load', () => resolve(), { once: true });
      setTimeout(() => reject(new Error('no load within 20 s')), 20_000);
    });
    element.drawFrames(1, 0);
    const frame = element.getBoundingClientRect();
    const hotspots = [...element.querySelectorAll('button')].map((button) => {
      const box = button.getBoundingClientRect();
      return { name: button.slot, x: box.left + box.width / 2 - frame.left, y: box.top + box.height / 2 - frame.top, visible: button.hasAttribute('data-visible') };
    });
    const picked = element.positionAndNormalFromPoint(hotspots[0].x, hotspots[0].y);
    return { errors, visibility, hotspots, picked, orbit: element.cameraOrbit, target: element.cameraTarget, fov: element.fieldOfView, environment: element.environmentImage };
  }, MODEL_VIEWER_MARKUP);
  const pixels = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: 'test-results/model-viewer-parity-page.png' });
  await checkDocsPicture(page, pixels);

  expect(result.errors).toEqual([]);
  expect(problems).toEqual([]);
  expect(warnings.filter((w) => w.includes('not supported'))).toEqual([expect.stringContaining('<planar-mirror> ar: not supported'), expect.stringContaining('<planar-mirror> ar-modes: not supported')]);
  expect(result.visibility).toEqual([true]);
  expect(result.environment).toBe('neutral');
  expect(result.fov).toBe(30);

  // 105% of the distance the element frames the box (and its reflection) from at 30°: theta 0,
  // phi 75° (elevation 15°).
  const framed = stageModel({ min: [...BOUNDS.min], max: [...BOUNDS.max] }, 0, (30 * Math.PI) / 180, WIDTH / HEIGHT, true);
  expect(result.orbit[0]).toBeCloseTo(0, 9);
  expect(result.orbit[1]).toBeCloseTo(15, 9);
  expect(result.orbit[2]).toBeCloseTo(framed.distance * 1.05, 6);
  expect(result.target).toEqual(framed.target.map((v) => expect.closeTo(v, 9)));

  // The drawn box where that orbit projects it: its top edge and its horizontal extent.
  const project = projector([0, 15, framed.distance * 1.05], framed.target, 30);
  const corners: [number, number][] = [];
  for (const x of [-0.5, 0.5]) for (const y of [0, 1]) for (const z of [-0.5, 0.5]) corners.push(project([x, y, z]));
  const top = Math.min(...corners.map((c) => c[1]));
  const [left, right] = [Math.min(...corners.map((c) => c[0])), Math.max(...corners.map((c) => c[0]))];
  const drawnTop = firstRow(pixels, differs);
  expect(Math.abs(drawnTop - top), `top edge drawn at ${drawnTop}, projected at ${top.toFixed(1)}`).toBeLessThanOrEqual(2);
  const row = Math.round(top + 4);
  const across = columnsOf(pixels, row, differs);
  // A column is drawn when its centre (x + 0.5) is inside.
  const [edgeLeft, edgeRight] = outlineAt(corners, row + 0.5);
  expect(edgeLeft).toBeGreaterThanOrEqual(left - 1e-9);
  expect(edgeRight).toBeLessThanOrEqual(right + 1e-9);
  expect(Math.abs(across[0] + 0.5 - edgeLeft), `left edge drawn at ${across[0]}, projected at ${edgeLeft.toFixed(1)}`).toBeLessThanOrEqual(2);
  expect(Math.abs(across[1] + 0.5 - edgeRight), `right edge drawn at ${across[1]}, projected at ${edgeRight.toFixed(1)}`).toBeLessThanOrEqual(2);

  // Hotspots: the front one over the projection of its point and on the box; the back ones hidden
  // (one faces away, the other is behind the box); picking under the front one finds its point.
  const [front, back, behind] = result.hotspots;
  const at = project([0, 0.5, 0.5]);
  expect(Math.hypot(front.x - at[0], front.y - at[1]), 'front hotspot over its point').toBeLessThan(1);
  expect(differs(pixelAt(pixels, front.x, front.y))).toBe(true);
  expect([front.visible, back.visible, behind.visible]).toEqual([true, false, false]);
  expect(result.picked?.position).toEqual({ x: expect.closeTo(0, 1), y: expect.closeTo(0.75, 1), z: expect.closeTo(0.5, 4) });
  expect(result.picked?.normal).toEqual({ x: expect.closeTo(0, 6), y: expect.closeTo(0, 6), z: expect.closeTo(1, 6) });
});

/**
 * The docs' picture of this page (docs/pictures/model-viewer-page.png, shown by the README and
 * docs/MODEL-VIEWER.md) against this fresh render: at most 2% of its pixels may differ by more
 * than 8/255 (renderer drift). PLANAR_MIRROR_WRITE_PICTURES=1 (`npm run docs:pictures`) writes it.
 */
async function checkDocsPicture(page: Page, pixels: Pixels): Promise<void> {
  const path = 'docs/pictures/model-viewer-page.png';
  if (process.env.PLANAR_MIRROR_WRITE_PICTURES === '1') {
    const url = await page.evaluate(() => document.querySelector('planar-mirror')!.toDataURL());
    mkdirSync(dirname(path), { recursive: true });
    writeFileSync(path, Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
    return;
  }
  const stored = await page.evaluate(async (url) => {
    const bitmap = await createImageBitmap(await (await fetch(url)).blob());
    const canvas = new OffscreenCanvas(bitmap.width, bitmap.height);
    const context = canvas.getContext('2d')!;
    context.drawImage(bitmap, 0, 0);
    return { width: bitmap.width, height: bitmap.height, data: Array.from(context.getImageData(0, 0, bitmap.width, bitmap.height).data) };
  }, `/${path}`);
  expect([stored.width, stored.height]).toEqual([pixels.width, pixels.height]);
  const stale = differingPixels(stored, pixels, 8);
  expect(stale, `${path}: ${stale} pixels differ from a fresh render (npm run docs:pictures redraws it)`).toBeLessThanOrEqual(0.02 * pixels.width * pixels.height);
}

/** The first row (from the top) with a pixel that passes. */
function firstRow(pixels: Pixels, pass: (p: RGB) => boolean): number {
  for (let y = 0; y < pixels.height; y++) for (let x = 0; x < pixels.width; x++) if (pass(pixelAt(pixels, x, y))) return y;
  return -1;
}

/** The first and last columns of `row` whose pixels pass. */
function columnsOf(pixels: Pixels, row: number, pass: (p: RGB) => boolean): [number, number] {
  const xs: number[] = [];
  for (let x = 0; x < pixels.width; x++) if (pass(pixelAt(pixels, x, row))) xs.push(x);
  return [xs[0] ?? -1, xs[xs.length - 1] ?? -1];
}

/**
 * Where the box's projected outline crosses the line at height `y`: a box's silhouette is the
 * convex hull of its corners, so its edges there are the outermost crossings of segments between
 * corners.
 */
function outlineAt(corners: readonly [number, number][], y: number): [number, number] {
  let left = Infinity;
  let right = -Infinity;
  for (const a of corners) {
    for (const b of corners) {
      if (a[1] === b[1] || (a[1] - y) * (b[1] - y) > 0) continue;
      const x = a[0] + ((y - a[1]) / (b[1] - a[1])) * (b[0] - a[0]);
      left = Math.min(left, x);
      right = Math.max(right, x);
    }
  }
  return [left, right];
}

/** Serves a uniform .hdr of radiance `value` as /generated/<name>.hdr. */
async function serveUniformHDR(page: Page, name: string, rgb: RGB): Promise<string> {
  const bytes = encodeHDR(name, 32, 16, () => rgb);
  await page.route(`**/generated/${name}.hdr`, (route) => route.fulfill({ status: 200, contentType: 'image/vnd.radiance', body: Buffer.from(bytes) }));
  return `/generated/${name}.hdr`;
}

/** Mean colour of an element's frame. */
function meanOf(pixels: Pixels): RGB {
  const sum = [0, 0, 0];
  for (let i = 0; i < pixels.data.length; i += 4) for (let c = 0; c < 3; c++) sum[c] += pixels.data[i + c];
  return sum.map((s) => s / (pixels.width * pixels.height)) as RGB;
}

test('two elements with two environment images each show their own light; tone-mapping curves on screen', async ({ page }) => {
  await openBlankPage(page);
  const red = await serveUniformHDR(page, 'uniform-red', [0.6, 0.05, 0.05]);
  const blue = await serveUniformHDR(page, 'uniform-blue', [0.05, 0.05, 0.6]);
  const scene = 'paused preset="none" plane="none" floor="none" background="environment" style="width: 64px; height: 48px"';
  const changes = await page.evaluate(async ([scene, red, blue]) => {
    document.body.innerHTML = `<planar-mirror id="a" ${scene} environment-image="${red}"></planar-mirror><planar-mirror id="b" ${scene} environment-image="${blue}"></planar-mirror>`;
    const lit = (id: string) => new Promise<string | null>((resolve, reject) => {
      document.getElementById(id)!.addEventListener('environment-change', (event) => resolve((event as CustomEvent<{ url: string | null }>).detail.url), { once: true });
      setTimeout(() => reject(new Error(`no environment-change on #${id}`)), 20_000);
    });
    return Promise.all([lit('a'), lit('b')]);
  }, [scene, red, blue] as const);
  expect(changes).toEqual([red, blue]);
  const [a, b] = [meanOf(await readPixels(page, '#a')), meanOf(await readPixels(page, '#b'))];
  // Each sky is its own image: red on a, blue on b (one shared cube would show the last loaded on both).
  expect(a[0] - a[2], `a ${a.map(Math.round)}`).toBeGreaterThan(100);
  expect(b[2] - b[0], `b ${b.map(Math.round)}`).toBeGreaterThan(100);

  // The sky of a uniform image is its radiance through the curve: each curve's pixel as the curve says.
  const white = await serveUniformHDR(page, 'uniform-white', [1, 1, 1]);
  await page.evaluate(async (white) => {
    const element = document.getElementById('a')!;
    document.getElementById('b')!.remove();
    const changed = new Promise((resolve) => element.addEventListener('environment-change', resolve, { once: true }));
    element.setAttribute('environment-image', white);
    element.setAttribute('exposure', '1.6');
    await changed;
  }, white);
  const found: Record<string, number> = {};
  for (const mapping of TONE_MAPPINGS) {
    await page.evaluate((mapping) => document.getElementById('a')!.setAttribute('tone-mapping', mapping), mapping);
    found[mapping] = meanOf(await readPixels(page, '#a'))[1];
    const expected = 255 * linearToSRGB(toneMap(mapping, [1.6, 1.6, 1.6])[1]);
    expect(Math.abs(found[mapping] - expected), `${mapping}: ${found[mapping].toFixed(1)} drawn, ${expected.toFixed(1)} by the curve`).toBeLessThan(3);
  }
  // The four are told apart on screen (linear clamps at white).
  expect(new Set(Object.values(found).map(Math.round)).size).toBe(4);

  // skybox-image: the sky shows its own image (red) over environment-image's white, and
  // background="transparent" does not hide it.
  await page.evaluate((red) => {
    const element = document.getElementById('a')!;
    element.setAttribute('tone-mapping', 'linear');
    element.setAttribute('background', 'transparent');
    element.setAttribute('skybox-image', red);
  }, red);
  // skybox-image fires no environment-change: the frames are read until the sky turns (20 s at most).
  let skyMean: RGB = [0, 0, 0];
  for (let i = 0; i < 40 && !(skyMean[0] - skyMean[2] > 100); i++) {
    await page.waitForTimeout(500);
    skyMean = meanOf(await readPixels(page, '#a'));
  }
  expect(skyMean[0] - skyMean[2], `sky ${skyMean.map(Math.round)}`).toBeGreaterThan(100);
});

test('shadow-softness, camera-change with its source, the interaction prompt, toBlob', async ({ page }) => {
  await openBlankPage(page);
  // A small canvas: the teapot's shadow on the floor, close up.
  await page.evaluate(async () => {
    document.body.innerHTML = '<planar-mirror style="width: 96px; height: 72px" paused time="1" camera-orbit="30 40 5" shadow-map-size="256" camera-controls interaction-prompt-threshold="0" shadow-softness="0"></planar-mirror>';
    const element = document.querySelector('planar-mirror')!;
    await new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
  });
  const hard = await readPixels(page);
  await page.evaluate(() => document.querySelector('planar-mirror')!.removeAttribute('shadow-softness'));
  const soft = await readPixels(page);
  // Softness 1 (the default) spreads the shadow lookup over its 3 x 3 box; 0 reads one texel.
  expect(differingPixels(hard, soft, 8), 'pixels the softer shadow edge changed').toBeGreaterThan(10);

  const result = await page.evaluate(async () => {
    const element = document.querySelector('planar-mirror')!;
    const sources: string[] = [];
    element.addEventListener('camera-change', (event) => sources.push(event.detail.source));
    await new Promise((resolve) => setTimeout(resolve, 50));
    const prompt = element.shadowRoot!.querySelector('.interaction-prompt')!;
    const promptShown = !prompt.hasAttribute('hidden');
    element.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft' }));
    await element.updateComplete;
    const promptAfterMove = !prompt.hasAttribute('hidden');
    element.setAttribute('camera-orbit', '0deg 60deg 8m');
    element.drawFrames(1, 0);
    element.setAttribute('auto-rotate-delay', '0');
    element.setAttribute('auto-rotate', '');
    element.drawFrames(2, 0.1);
    const orbit = element.cameraOrbit;
    element.removeAttribute('auto-rotate');
    const png = await element.toBlob();
    const jpeg = await element.toBlob({ mimeType: 'image/jpeg', qualityArgument: 0.5 });
    return { sources, promptShown, promptAfterMove, orbit, png: [png.type, png.size > 100], jpeg: [jpeg.type, jpeg.size > 100] };
  });
  expect(result.promptShown).toBe(true);
  expect(result.promptAfterMove).toBe(false);
  // The user's move at once, the attribute's with its frame, then each auto-rotated frame (the
  // frame loop may have drawn more before auto-rotate was removed).
  expect(result.sources.slice(0, 4)).toEqual(['user-interaction', 'none', 'automatic', 'automatic']);
  expect(new Set(result.sources.slice(2))).toEqual(new Set(['automatic']));
  // auto-rotate at 32° a second for 0.2 s from 0deg.
  expect(result.orbit[0]).toBeCloseTo(6.4, 6);
  expect(result.png).toEqual(['image/png', true]);
  expect(result.jpeg).toEqual(['image/jpeg', true]);
});
