import { expect, test, type Page } from '@playwright/test';
import { mountElement, openBlankPage } from './helpers/element-page';

// Issue #30: the model's request goes out at once, beside the glTF parser's module, not after
// it. Order, not timing: the parser's module is held at the network until the model has been
// requested (or 10 s have passed, which is what the old order waited for).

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
