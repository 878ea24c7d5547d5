import { expect, test, type Page } from '@playwright/test';
import { mountElement, openBlankPage } from './helpers/element-page';

// The shadow map is drawn only when the light or a caster changed: a paused scene seen from a
// moving camera keeps it. Elements share one context and one map per size, so an element whose
// map another element drew into since must draw it again.

interface Frame {
  shadowPasses: number;
  drawCalls: number;
  image: string;
}

/**
 * Sets attributes on element `index` and renders it at once, in one task, so that no animation
 * frame (of this element or another) runs in between; returns its stats and image.
 */
async function frame(page: Page, index = 0, attributes: Record<string, string | null> = {}): Promise<Frame> {
  return page.evaluate(
    ([index, attributes]) => {
      const element = document.querySelectorAll('planar-mirror')[index]!;
      for (const [name, value] of Object.entries(attributes)) {
        if (value === null) element.removeAttribute(name);
        else element.setAttribute(name, value);
      }
      const image = element.toDataURL();
      const stats = element.stats!;
      return { shadowPasses: stats.shadowPasses, drawCalls: stats.drawCalls, image };
    },
    [index, attributes] as const,
  );
}

test('a paused scene keeps its shadow map while the camera moves, and redraws it when time moves', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'paused time="1" camera-orbit="30 20 8"');
  const first = await frame(page, 0, { time: '1.5' });
  expect(first.shadowPasses).toBe(1);
  const moved = await frame(page, 0, { 'camera-orbit': '60 25 7' });
  expect(moved.shadowPasses).toBe(0);
  expect(moved.image).not.toBe(first.image);
  const back = await frame(page, 0, { 'camera-orbit': '30 20 8' });
  expect(back.shadowPasses).toBe(0);
  // The kept map gives exactly the frame the drawn one gave (the shadow is still there).
  expect(back.image).toBe(first.image);
  // One draw fewer: the teapot's shadow pass.
  expect(back.drawCalls).toBe(first.drawCalls - 1);
  expect((await frame(page, 0, { time: '2' })).shadowPasses).toBe(1);
  expect((await frame(page, 0)).shadowPasses).toBe(0);
  expect((await frame(page, 0, { 'shadow-map-size': '512' })).shadowPasses).toBe(1);
  expect((await frame(page, 0, { 'disable-shadows': '' })).shadowPasses).toBe(0);
  // Back on, nothing moved, and nobody drew into the map since: still good.
  expect((await frame(page, 0, { 'disable-shadows': null })).shadowPasses).toBe(0);
  expect(problems).toEqual([]);
});

test('an element redraws its map when another element drew into the shared one', async ({ page }) => {
  const problems = await openBlankPage(page);
  await page.evaluate(async () => {
    document.body.innerHTML =
      '<planar-mirror style="width:160px;height:120px" paused time="1" camera-orbit="30 20 8"></planar-mirror>' +
      '<planar-mirror style="width:160px;height:120px" paused time="3" camera-orbit="30 20 8"></planar-mirror>';
    await Promise.all(
      [...document.querySelectorAll('planar-mirror')].map((element) => new Promise((resolve) => element.addEventListener('load', resolve, { once: true }))),
    );
  });
  // In one task, so that neither element's animation frame runs in between.
  const steps = await page.evaluate(() => {
    const [first, second] = document.querySelectorAll('planar-mirror');
    const draw = (element: Element & { toDataURL(): string; stats: { shadowPasses: number } | null }) => {
      const image = element.toDataURL();
      return { image, shadowPasses: element.stats!.shadowPasses };
    };
    const a = draw(first!);
    const aKept = draw(first!);
    // The second element (its teapot elsewhere) draws into the same map...
    const b = draw(second!);
    // ...so the first draws its own again.
    const aAgain = draw(first!);
    return { a, aKept, b, aAgain };
  });
  expect(steps.aKept.shadowPasses).toBe(0);
  expect(steps.aKept.image).toBe(steps.a.image);
  expect(steps.b.shadowPasses).toBe(1);
  expect(steps.aAgain.shadowPasses).toBe(1);
  expect(steps.aAgain.image).toBe(steps.a.image);
  expect(steps.b.image).not.toBe(steps.a.image);
  expect(problems).toEqual([]);
});

test('a glTF model keeps the shadow map while it stands still, and redraws it as it is posed or moved', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'src="/models/walker.glb" paused time="0" camera-orbit="30 20 6"');
  const first = await frame(page);
  // Standing still, the camera moving: the map is kept, and gives the same frame back.
  const moved = await frame(page, 0, { 'camera-orbit': '60 25 5' });
  expect(moved.shadowPasses).toBe(0);
  const back = await frame(page, 0, { 'camera-orbit': '30 20 6' });
  expect(back.shadowPasses).toBe(0);
  expect(back.image).toBe(first.image);
  // Posed at another time of its walk: drawn again, once.
  const posed = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    element.currentTime = 0.4;
    const image = element.toDataURL();
    const passes = element.stats!.shadowPasses;
    element.toDataURL();
    return { passes, image, againPasses: element.stats!.shadowPasses };
  });
  expect(posed.passes).toBe(1);
  expect(posed.againPasses).toBe(0);
  expect(posed.image).not.toBe(first.image);
  // Moved by script (the page's own handle on the model): drawn again.
  const shifted = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const model = element.model!;
    model.position[0] += 0.5;
    element.toDataURL();
    return element.stats!.shadowPasses;
  });
  expect(shifted).toBe(1);
  expect(problems).toEqual([]);
});
