import { expect, test, type Page } from '@playwright/test';
import { readPixels } from './helpers/element-page';
import { openPlayground } from './helpers/playground-page';

// The playground (npm start) as a visitor uses it: it loads cleanly, every stage changes what is
// drawn, and the HTML snippet it shows reproduces the image on a blank page.

async function imageOf(page: Page): Promise<number[]> {
  return (await readPixels(page)).data;
}

function meanDifference(a: number[], b: number[]): number {
  expect(a.length).toBe(b.length);
  let sum = 0;
  for (let i = 0; i < a.length; i++) if (i % 4 !== 3) sum += Math.abs(a[i] - b[i]);
  return sum / ((a.length / 4) * 3);
}

test('the playground loads without errors, walks the stages, and its snippet reproduces the image', async ({ page }) => {
  test.setTimeout(120_000);
  // A smaller element keeps the software rasterizer quick; the clock is frozen for exact frames.
  const problems = await openPlayground(page, 200, 125);

  const stageCount = await page.locator('#stage option').count();
  expect(stageCount).toBeGreaterThanOrEqual(5);
  const images: number[][] = [];
  for (let stage = 0; stage < 5; stage++) {
    await page.selectOption('#stage', String(stage));
    await expect(page.locator('#stage-explanation')).not.toBeEmpty();
    images.push(await imageOf(page));
  }
  for (let stage = 1; stage < 5; stage++) {
    // Stage 4 (oblique clipping) differs from 3 only where something pierces the floor.
    if (stage === 3) continue;
    const difference = meanDifference(images[stage - 1], images[stage]);
    expect(difference, `stage ${stage} -> ${stage + 1} changes the image`).toBeGreaterThan(0.2);
  }

  // A control changes the image: the alpha slider.
  const before = await imageOf(page);
  await page.evaluate(() => document.querySelector('planar-mirror')!.setAttribute('alpha', '0'));
  expect(meanDifference(before, await imageOf(page))).toBeGreaterThan(0.5);

  // The center field: a bad value is marked and not applied; a good one reaches the element
  // and the snippet (which then reproduces the moved mirror below).
  const center = page.locator('#ctl-center');
  await center.fill('1 2');
  await center.press('Enter');
  await expect(center).toHaveAttribute('aria-invalid', 'true');
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.getAttribute('center'))).toBeNull();
  await center.fill('1 0 -1');
  await center.press('Enter');
  await expect(center).not.toHaveAttribute('aria-invalid');
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.center)).toEqual([1, 0, -1]);
  await expect(page.locator('#snippet-code')).toContainText('center="1 0 -1"');

  // The snippet, pasted into a blank page at the same size, renders the same image.
  const snippet = await page.locator('#snippet-code').innerText();
  expect(snippet).toContain('alpha="0"');
  expect(snippet).toContain('paused');
  const original = await imageOf(page);
  // The playground's element has a border (border-box): match its canvas, not its box.
  const canvasSize = await page.evaluate(() => {
    const canvas = document.querySelector('planar-mirror')!.shadowRoot!.querySelector('canvas')!;
    return [canvas.clientWidth, canvas.clientHeight];
  });
  await page.goto('/tests/browser/pages/blank.html');
  await page.waitForFunction(() => (window as unknown as { planarMirrorReady?: boolean }).planarMirrorReady);
  await page.evaluate(
    async ([html, width, height]) => {
      document.body.innerHTML = html;
      const element = document.querySelector('planar-mirror')!;
      element.style.width = `${width}px`;
      element.style.height = `${height}px`;
      await new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
    },
    [snippet, canvasSize[0], canvasSize[1]] as const,
  );
  const copy = await imageOf(page);
  expect(meanDifference(original, copy), 'mean channel difference, snippet vs playground').toBeLessThan(2);
  expect(problems).toEqual([]);
});

test('the playground opens on a glTF model on the floor mirror; the teapot is one choice away', async ({ page }) => {
  const problems = await openPlayground(page, 160, 100, 'model');
  const shown = () =>
    page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      // The preset's objects are the scene's own (the model is `model`).
      const preset = element.scene.objects.filter((object) => object !== (element.model as unknown)).length;
      return { src: element.getAttribute('src'), triangles: element.model ? element.model.parts[0].mesh.indices.length / 3 : 0, objects: preset };
    });
  // The vase (6144 triangles) stands on the mirror, and the picker says so.
  await expect.poll(async () => (await shown()).triangles).toBeGreaterThan(0);
  expect(await shown()).toEqual({ src: 'models/vase.glb', triangles: 6144, objects: 0 });
  await expect(page.locator('#ctl-src')).toHaveValue('models/vase.glb');
  const vase = await imageOf(page);
  // The empty choice is the preset: the teapot, in the model's place.
  await page.selectOption('#ctl-src', '');
  await expect.poll(async () => (await shown()).objects).toBeGreaterThan(0);
  // (The picker writes src="", which names no model.)
  expect(await shown()).toMatchObject({ src: '', triangles: 0 });
  expect(meanDifference(vase, await imageOf(page))).toBeGreaterThan(1);
  expect(problems).toEqual([]);
});
