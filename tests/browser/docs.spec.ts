import { expect, test, type Page } from '@playwright/test';
import { installFrameReader } from './helpers/frame-reader';

// The docs site (npm start; npm run build:site) as a visitor meets it: every page loads with no
// console error, links the others, and its live elements draw; the reference lists every
// attribute the elements observe; the technique tour's switch changes what is drawn.

const PAGES = ['/site/getting-started.html', '/site/reference.html', '/index.html', '/site/tour.html', '/site/examples.html'];

/** Records console errors and page errors, and every `<planar-mirror>` that fired `load`. */
async function watch(page: Page): Promise<string[]> {
  const problems: string[] = [];
  page.on('pageerror', (error) => problems.push(`pageerror: ${error.message}`));
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console.error: ${message.text()}`);
  });
  // `load` does not bubble, but a capturing listener on the document sees it.
  await page.addInitScript(() => {
    const loaded = new Set<EventTarget>();
    (window as unknown as { docsLoaded: Set<EventTarget> }).docsLoaded = loaded;
    document.addEventListener('load', (event) => {
      if ((event.target as Element).localName === 'planar-mirror') loaded.add(event.target!);
    }, true);
  });
  // Frozen clocks: the views draw only when something changes, which keeps the software rasterizer free.
  await page.emulateMedia({ reducedMotion: 'reduce' });
  return problems;
}

/** Waits until every `<planar-mirror>` on the page has fired `load`; returns how many there are. */
async function waitForViews(page: Page): Promise<number> {
  const handle = await page.waitForFunction(() => {
    const loaded = (window as unknown as { docsLoaded: Set<EventTarget> }).docsLoaded;
    const views = Array.from(document.querySelectorAll('planar-mirror'));
    // A string, so that a page with no view (0) still counts as done.
    return views.every((view) => loaded.has(view)) ? String(views.length) : false;
  }, undefined, { timeout: 30_000 });
  return Number(await handle.jsonValue());
}

/** Reads the view's pixels (helpers/frame-reader.ts) and keeps them in the page under `key`: comparing there spares sending the images to the test. */
async function keepFrame(page: Page, key: string): Promise<void> {
  await installFrameReader(page);
  await page.evaluate(async (key) => {
    const frame = await window.planarMirrorFrame!(document.querySelector('planar-mirror')!);
    const store = ((window as unknown as { docsFrames?: Record<string, Uint8ClampedArray> }).docsFrames ??= {});
    store[key] = frame.data;
  }, key);
}

/** The mean absolute difference per colour channel (0..255) between two kept frames. */
async function meanDifference(page: Page, a: string, b: string): Promise<number> {
  return page.evaluate(([a, b]) => {
    const store = (window as unknown as { docsFrames: Record<string, Uint8ClampedArray> }).docsFrames;
    const [x, y] = [store[a], store[b]];
    if (x.length !== y.length) throw new Error(`frames ${a} and ${b} differ in size`);
    let sum = 0;
    for (let i = 0; i < x.length; i++) if (i % 4 !== 3) sum += Math.abs(x[i] - y[i]);
    return sum / ((x.length / 4) * 3);
  }, [a, b] as const);
}

test('every docs page loads cleanly, links every other page, and its live views draw', async ({ page, baseURL }) => {
  test.setTimeout(90_000);
  const problems = await watch(page);
  await page.setViewportSize({ width: 900, height: 600 });
  const expectedLinks = PAGES.map((path) => new URL(path, baseURL).href).sort();
  for (const path of PAGES) {
    await page.goto(path);
    const links = await page.locator('nav.site-nav a').evaluateAll((anchors) => anchors.map((a) => (a as HTMLAnchorElement).href));
    expect([...new Set(links)].sort(), `${path}: the nav links every page`).toEqual(expectedLinks);
    await expect(page.locator('nav.site-nav a[aria-current="page"]')).toHaveCount(1);
    const views = await waitForViews(page);
    if (path !== '/site/reference.html') expect(views, `${path} has a live view`).toBeGreaterThan(0);
    if (path === '/site/examples.html') {
      // Every example's script part is in: the custom object, the OBJ model, the glTF models.
      await expect(page.locator('planar-mirror[data-example-ready]')).toHaveCount(8);
      await expect(page.locator('#react-code')).toContainText('addEventListener(\'error\'');
      await expect(page.locator('#vue-code')).toContainText('isCustomElement');
      await expect(page.locator('#custom-code')).toContainText('implements SceneObject');
    }
    expect(problems, `${path} logs no errors`).toEqual([]);
  }
});

test('the reference lists every attribute each element observes, and its events', async ({ page }) => {
  const problems = await watch(page);
  await page.goto('/site/reference.html');
  for (const tag of ['planar-mirror', 'mirror-surface']) {
    const { observed, listed } = await page.evaluate((tag) => {
      const constructor = customElements.get(tag) as unknown as { observedAttributes: string[] };
      const table = document.getElementById(`${tag}-attributes`)?.parentElement;
      const rows = Array.from(table?.querySelectorAll<HTMLElement>('tbody tr') ?? []);
      return {
        observed: [...new Set(constructor.observedAttributes)].sort(),
        listed: rows.filter((row) => (row.lastElementChild?.textContent ?? '').trim() !== '').map((row) => row.dataset.name!).sort(),
      };
    }, tag);
    expect(observed.length, `<${tag}> observes attributes`).toBeGreaterThan(0);
    expect(listed, `<${tag}>: every observed attribute has a described row`).toEqual(expect.arrayContaining(observed));
    await expect(page.locator(`#${tag}-events`)).toBeAttached();
  }
  const events = await page.locator('#planar-mirror-events + .table-wrap tbody tr').evaluateAll((rows) => rows.map((row) => (row as HTMLElement).dataset.name));
  expect(events).toEqual(expect.arrayContaining(['load', 'error', 'camera-change']));
  await expect(page.locator('#planar-mirror-properties + .table-wrap tr[data-name="scene"]')).toHaveCount(1);
  await expect(page.locator('#planar-mirror-methods + .table-wrap tr[data-name="addMirror"]')).toHaveCount(1);
  expect(problems).toEqual([]);
});

test('the technique tour: each stage\'s switch turns its fix off and on, visibly', async ({ page }) => {
  test.setTimeout(90_000);
  const problems = await watch(page);
  await page.setViewportSize({ width: 900, height: 600 });
  await page.goto('/site/tour.html');
  await waitForViews(page);
  // Smaller than the page's 320 x 200: the software rasterizer draws 18 frames here.
  await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    element.style.width = '200px';
    element.style.height = '125px';
  });
  const stages = await page.locator('[data-show]').evaluateAll((buttons) => buttons.map((b) => (b as HTMLElement).dataset.show!));
  expect(stages).toEqual(['reflection', 'blending', 'stencil', 'clipping', 'shadows', 'glossy', 'recursion']);
  for (const stage of stages) {
    await page.click(`[data-show="${stage}"]`);
    await expect(page.locator(`[data-stage="${stage}"]`)).toHaveAttribute('aria-current', 'step');
    await expect(page.locator('#fix')).toBeChecked();
    await keepFrame(page, 'on');
    const onCaption = await page.locator('#caption').innerText();
    await page.locator('#fix').uncheck();
    await keepFrame(page, 'off');
    await expect(page.locator('#caption')).not.toHaveText(onCaption);
    // Measured at 200 x 125: 28 (reflection), 10, 3.4, 0.68 (clipping: only the buried parts'
    // reflections change), 0.56 (shadows: a small area), 16 (recursion).
    expect(await meanDifference(page, 'on', 'off'), `${stage}: fix on vs off (mean channel difference)`).toBeGreaterThan(0.25);
    await page.locator('#fix').check();
    await keepFrame(page, 'again');
    expect(await meanDifference(page, 'on', 'again'), `${stage}: back on draws the same image`).toBeLessThan(0.05);
  }
  expect(problems).toEqual([]);
});
