import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { differingPixels, readPixels } from './helpers/element-page';
import { openPlayground } from './helpers/playground-page';

// Issue #12, finding 10: the docs as a new user meets them. The CDN snippet pins the version;
// no code block is cut off (1280 px and a 390 px phone); on a phone the tour's viewer does not
// cover the stage text; the playground's "HTML for this scene" keeps the element's size and the
// script for objects added from script, so pasted it draws the OBJ demo's red pyramid.

const { version } = JSON.parse(readFileSync(new URL('../../package.json', import.meta.url), 'utf8')) as { version: string };

/** Code blocks whose text is wider than their box (cut off, or hidden behind a scroll bar). */
async function cutOffBlocks(page: import('@playwright/test').Page): Promise<string[]> {
  return page.evaluate(() =>
    Array.from(document.querySelectorAll('pre'))
      .filter((pre) => pre.scrollWidth > pre.clientWidth + 1)
      .map((pre) => (pre.textContent ?? '').slice(0, 40)),
  );
}

for (const width of [1280, 390]) {
  test(`getting started at ${width} px: the CDN line names version ${version}, and no code block is cut off`, async ({ page }) => {
    await page.setViewportSize({ width, height: 800 });
    await page.goto('/site/getting-started.html');
    await expect(page.locator('#first-code')).toContainText('</planar-mirror>');
    await expect(page.locator('#embed-code')).toContainText(`https://unpkg.com/planar-mirror@${version}/dist/planar-mirror.bundle.js`);
    expect(await cutOffBlocks(page)).toEqual([]);
  });
}

test('the tour on a 390 px phone: the viewer never covers the stage text scrolled under it', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await page.goto('/site/tour.html');
  await page.waitForSelector('planar-mirror');
  const overlaps = await page.evaluate(async () => {
    const view = document.querySelector('.tour-view')!;
    const found: string[] = [];
    for (const stage of Array.from(document.querySelectorAll<HTMLElement>('[data-stage]'))) {
      stage.scrollIntoView({ block: 'start' });
      await new Promise(requestAnimationFrame);
      const a = view.getBoundingClientRect();
      const b = stage.getBoundingClientRect();
      if (a.bottom > b.top && a.top < b.bottom && a.right > b.left && a.left < b.right) found.push(stage.dataset.stage!);
    }
    return found;
  });
  expect(overlaps).toEqual([]);
});

test("the playground's HTML for the OBJ demo keeps the size and the script: pasted, it draws the same image, red pyramid and all", async ({ page }) => {
  await openPlayground(page, 240, 160);
  await page.click('#demo-obj');
  await expect(page.locator('#snippet-code')).toContainText('loadOBJ');
  const snippet = (await page.locator('#snippet-code').textContent()) ?? '';
  // The canvas's size (the playground's element has a border around it).
  const written = /style="width: (\d+)px; height: (\d+)px"/.exec(snippet)?.slice(1).map(Number);
  const canvas = await page.evaluate(() => {
    const canvas = document.querySelector('planar-mirror')!.shadowRoot!.querySelector('canvas')!;
    return [canvas.clientWidth, canvas.clientHeight];
  });
  expect(written).toEqual(canvas);
  expect(snippet).toContain('color: "#c05a50"');
  const original = await readPixels(page);
  // Pasted into a blank page (the script's import pointed at this build instead of the CDN).
  await page.goto('/tests/browser/pages/blank.html');
  await page.waitForFunction(() => (window as unknown as { planarMirrorReady?: boolean }).planarMirrorReady);
  const size = await page.evaluate(async (snippet) => {
    const [markup, script] = snippet.split('<script type="module">');
    document.body.innerHTML = markup;
    const element = document.querySelector('planar-mirror')!;
    await new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
    const body = script.replace('</script>', '').replace(/import \{[^}]*\} from '[^']*';/, 'const { loadOBJ, Box, Sphere } = window.planarMirror;');
    const AsyncFunction = Object.getPrototypeOf(async () => {}).constructor as new (code: string) => () => Promise<void>;
    await new AsyncFunction(body)();
    return [element.clientWidth, element.clientHeight];
  }, snippet);
  expect(size).toEqual(canvas);
  const copy = await readPixels(page);
  test.info().annotations.push({ type: 'pixels', description: `differing by more than 24 levels: ${differingPixels(original, copy, 24)}` });
  // A tan pyramid (the colour left out of the script) differs in 33 pixels at this size.
  expect(differingPixels(original, copy, 24), 'pixels differing by more than 24 levels, pasted snippet vs playground').toBeLessThan(10);
});
