import { expect, test, type Page } from '@playwright/test';
import { differingPixels, mountElement, openBlankPage, type Pixels } from './helpers/element-page';

// Issue #30: the model's request goes out at once, beside the glTF parser's module, not after
// it. Order, not timing: the parser's module is held at the network until the model has been
// requested (or 10 s have passed, which is what the old order waited for). And while the model
// loads, the element draws its set-up frame unseen once, not the empty stage every frame.

const BOX = '/models/textured-box.glb';
const PARSER = /\/src\/loaders\/gltf\/gltf-pipeline\.ts/;
const HOLD_MS = 10_000;

/** Holds the parser's module until a request for `model` is seen; returns the order of events. */
async function holdParserUntilModel(page: Page, model: string): Promise<string[]> {
  const order: string[] = [];
  let seen!: () => void;
  const requested = new Promise<void>((resolve) => (seen = resolve));
  page.on('request', (request) => {
    if (new URL(request.url()).pathname === model) {
      order.push('model requested');
      seen();
    }
  });
  await page.route(PARSER, async (route) => {
    order.push('parser requested');
    await Promise.race([requested, new Promise((resolve) => setTimeout(resolve, HOLD_MS))]);
    order.push('parser released');
    await route.continue();
  });
  return order;
}

test('the model is requested before the glTF parser module has loaded, and then shown', async ({ page }) => {
  const problems = await openBlankPage(page);
  const order = await holdParserUntilModel(page, BOX);
  await mountElement(page, `src="${BOX}" paused disable-shadows`);
  expect(order.indexOf('model requested'), order.join(', ')).toBeGreaterThanOrEqual(0);
  expect(order.indexOf('model requested'), order.join(', ')).toBeLessThan(order.indexOf('parser released'));
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.model?.parts.length)).toBe(1);
  expect(problems).toEqual([]);
});

test('loadGLTF: the early request is dropped with a refused option or an abort, and reported as before', async ({ page }) => {
  const problems = await openBlankPage(page);
  const order = await holdParserUntilModel(page, BOX);
  const outcome = await page.evaluate(async (url) => {
    const { loadGLTF } = (window as unknown as { planarMirror: typeof import('../../src/bundle') }).planarMirror;
    const refused = await loadGLTF(url, { maxBytes: 0 }).then(() => 'loaded', (error: Error) => error.message);
    const controller = new AbortController();
    const aborted = loadGLTF(url, { signal: controller.signal }).then(() => 'loaded', (error: Error) => error.name);
    controller.abort();
    const tooSmall = await loadGLTF(url, { maxBytes: 100 }).then(() => 'loaded', (error: Error) => error.message);
    return { refused, aborted: await aborted, tooSmall };
  }, BOX);
  expect(order.indexOf('model requested'), order.join(', ')).toBeGreaterThanOrEqual(0);
  expect(order.indexOf('model requested'), order.join(', ')).toBeLessThan(order.indexOf('parser released'));
  expect(outcome.refused).toMatch(/options\.maxBytes must be a whole number of 1 or more, got 0/);
  expect(outcome.aborted).toBe('AbortError');
  // The early request checks the limit it was given: the file's Content-Length is over it.
  expect(outcome.tooSmall).toMatch(/textured-box\.glb.*over the 100-byte limit \(maxBytes\)/);
  expect(problems).toEqual([]);
});

/** Pixels of a PNG (a data URL) over white, as the page shows the element's transparent background. */
function overWhite(page: Page, url: string): Promise<Pixels> {
  return page.evaluate(async (url): Promise<Pixels> => {
    const image = new Image();
    image.src = url;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width;
    canvas.height = image.height;
    const context = canvas.getContext('2d')!;
    context.fillStyle = '#fff';
    context.fillRect(0, 0, image.width, image.height);
    context.drawImage(image, 0, 0);
    return { width: image.width, height: image.height, data: Array.from(context.getImageData(0, 0, image.width, image.height).data) };
  }, url);
}

/** The element's frame on screen (its first, nothing drawn since) is the frame drawn at once with everything (toDataURL). */
async function expectFirstFrameComplete(page: Page): Promise<void> {
  const shown = await overWhite(page, `data:image/png;base64,${(await page.locator('planar-mirror').screenshot()).toString('base64')}`);
  const fresh = await overWhite(page, await page.evaluate(() => document.querySelector('planar-mirror')!.toDataURL()));
  expect([shown.width, shown.height]).toEqual([fresh.width, fresh.height]);
  expect(differingPixels(shown, fresh, 4), 'pixels of the first frame unlike a frame drawn at once').toBeLessThan(fresh.width * fresh.height * 0.005);
}

test('while the model loads: one unseen set-up frame, not a frame per animation frame; then the model is shown', async ({ page }) => {
  const problems = await openBlankPage(page);
  let release!: () => void;
  const released = new Promise<void>((resolve) => (release = resolve));
  await page.route((url) => url.pathname === BOX, async (route) => {
    await released;
    await route.continue();
  });
  const frames = () => page.evaluate(() => new Promise<number>((resolve) => {
    // Draw calls on every WebGL2 context, counted over 30 animation frames from now.
    const gl = WebGL2RenderingContext.prototype as unknown as Record<string, (...args: unknown[]) => unknown> & { __counted?: boolean };
    const counter = window as unknown as { draws: number };
    if (!gl.__counted) {
      gl.__counted = true;
      counter.draws = 0;
      for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced']) {
        const original = gl[name];
        gl[name] = function (this: unknown, ...args: unknown[]) {
          counter.draws++;
          return original.apply(this, args);
        };
      }
    }
    let n = 0;
    const step = () => (++n >= 30 ? resolve(counter.draws) : requestAnimationFrame(step));
    requestAnimationFrame(step);
  }));
  await frames();
  await page.evaluate((src) => {
    document.body.innerHTML = `<planar-mirror style="width:160px;height:120px" src="${src}" disable-shadows></planar-mirror>`;
    const element = document.querySelector('planar-mirror')!;
    (window as unknown as { loaded: Promise<void> }).loaded = new Promise((resolve) => element.addEventListener('load', () => resolve(), { once: true }));
  }, BOX);
  // The set-up frame is drawn within these frames; none after it while the model is held.
  const first = await frames();
  const second = await frames();
  expect(first, 'the set-up frame was drawn').toBeGreaterThan(0);
  expect(second, 'draw calls during 30 more animation frames of loading').toBe(first);
  release();
  await page.evaluate(() => (window as unknown as { loaded: Promise<void> }).loaded);
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.model?.parts.length)).toBe(1);
  // Shown: the shared canvas, in the element's box, is visible again.
  const hidden = await page.evaluate(() => [...document.querySelector('planar-mirror')!.shadowRoot!.querySelectorAll('canvas')].some((c) => c.style.visibility === 'hidden'));
  expect(hidden).toBe(false);
  expect(problems).toEqual([]);
});

test('before the first frame: at most one texture uploaded per animation frame; the frame shown is the scene as drawn at once', async ({ page }) => {
  const problems = await openBlankPage(page);
  await page.evaluate(() => {
    // Each image upload, with the animation frame it ran in (the timeline's time is that frame's).
    const gl = WebGL2RenderingContext.prototype as unknown as { texImage2D: (...args: unknown[]) => void };
    const log: (number | null)[] = [];
    (window as unknown as { uploads: (number | null)[] }).uploads = log;
    const original = gl.texImage2D;
    gl.texImage2D = function (this: unknown, ...args: unknown[]) {
      if (args[5] instanceof ImageBitmap) log.push(document.timeline.currentTime as number | null);
      return original.apply(this, args);
    };
  });
  // The vase has four textures (base colour, normal, occlusion-roughness-metalness, emissive).
  await mountElement(page, 'src="/models/vase.glb" paused disable-shadows');
  const uploads = await page.evaluate(() => (window as unknown as { uploads: (number | null)[] }).uploads);
  const perFrame = new Map<number | null, number>();
  for (const frame of uploads) perFrame.set(frame, (perFrame.get(frame) ?? 0) + 1);
  expect(uploads.length, 'image uploads before load').toBeGreaterThanOrEqual(3);
  expect(Math.max(...perFrame.values()), `uploads by frame: ${[...perFrame.values()].join(', ')}`).toBe(1);
  // What is on screen now is the first frame; a frame drawn at once (toDataURL) has everything.
  await expectFirstFrameComplete(page);
  expect(problems).toEqual([]);
});

test('before the first frame a large image goes up a strip an animation frame; the frame shown has all of it', async ({ page }) => {
  const problems = await openBlankPage(page);
  // The lit program compiled first (an element drawing a box at once), so that the first frame
  // waits for the image's strips alone, and a frame drawn without them would be the one shown.
  await mountElement(page, 'paused preset="none" disable-shadows');
  await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    element.scene.add(new window.planarMirror.Box());
    element.toDataURL();
  });
  const strips = await page.evaluate(async () => {
    // Each strip of an image (texSubImage2D from a canvas), with the animation frame it ran in.
    const gl = WebGL2RenderingContext.prototype as unknown as { texSubImage2D: (...args: unknown[]) => void };
    const log: (number | null)[] = [];
    const original = gl.texSubImage2D;
    gl.texSubImage2D = function (this: unknown, ...args: unknown[]) {
      if (args[8] instanceof OffscreenCanvas) log.push(document.timeline.currentTime as number | null);
      return original.apply(this, args);
    };
    // 2048 x 1024: four strips; stripes of colour, so that a row left out shows.
    const image = new OffscreenCanvas(2048, 1024);
    const context = image.getContext('2d')!;
    for (let i = 0; i < 16; i++) {
      context.fillStyle = `hsl(${i * 22}, 80%, 50%)`;
      context.fillRect(0, i * 64, 2048, 64);
    }
    const { Box, Texture } = window.planarMirror;
    document.body.innerHTML = '<planar-mirror style="width:160px;height:120px" paused preset="none" disable-shadows camera-orbit="20 20 6"></planar-mirror>';
    const element = document.querySelector('planar-mirror')!;
    const loaded = new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
    element.scene.add(new Box({ width: 2, height: 2, depth: 2, position: [0, 1, 0], map: new Texture(image) }));
    await loaded;
    return log;
  });
  const perFrame = new Map<number | null, number>();
  for (const frame of strips) perFrame.set(frame, (perFrame.get(frame) ?? 0) + 1);
  expect(strips.length, 'strips before load').toBe(4);
  expect(Math.max(...perFrame.values()), 'strips in one animation frame').toBe(1);
  await expectFirstFrameComplete(page);
  expect(problems).toEqual([]);
});
