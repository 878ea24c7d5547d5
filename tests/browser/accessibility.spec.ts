import { expect, test } from '@playwright/test';
import { mountElement, openBlankPage, readPixels, type Pixels } from './helpers/element-page';

// The image is announced by its alt text; camera-controls make the element focusable, with a
// visible ring, orbiting with the arrow keys and zooming with + and -; reduced motion stops the clock.

function meanDifference(a: Pixels, b: Pixels): number {
  let total = 0;
  for (let i = 0; i < a.data.length; i++) total += Math.abs(a.data[i] - b.data[i]);
  return total / a.data.length;
}

test('the canvas is an image named by alt', async ({ page }) => {
  await openBlankPage(page);
  await mountElement(page, 'paused alt="A gold teapot over a mirror"');
  await expect(page.getByRole('img', { name: 'A gold teapot over a mirror' })).toBeVisible();
  await page.evaluate(() => document.querySelector('planar-mirror')!.setAttribute('alt', 'Changed'));
  await expect(page.getByRole('img', { name: 'Changed' })).toBeVisible();
});

test('camera-controls: focusable with a visible ring; arrows orbit and +/- zoom, changing the image', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'paused time="1" camera-controls camera-orbit="30 25 9"');
  await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    (window as unknown as { changes: number }).changes = 0;
    element.addEventListener('camera-change', () => (window as unknown as { changes: number }).changes++);
  });
  const before = await readPixels(page);
  await page.keyboard.press('Tab');
  const focus = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const style = getComputedStyle(element);
    return { focused: document.activeElement === element, tabIndex: element.tabIndex, visible: element.matches(':focus-visible'), outline: `${style.outlineStyle} ${style.outlineWidth}` };
  });
  expect(focus).toEqual({ focused: true, tabIndex: 0, visible: true, outline: 'solid 2px' });

  const orbit = () => page.evaluate(() => document.querySelector('planar-mirror')!.cameraOrbit);
  await page.keyboard.press('ArrowLeft');
  expect(await orbit()).toEqual([25, 25, 9]);
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowUp');
  expect(await orbit()).toEqual([35, 30, 9]);
  await page.keyboard.press('ArrowDown');
  await page.keyboard.press('+');
  const zoomedIn = await orbit();
  expect(zoomedIn[2]).toBeCloseTo(9 / 1.1, 6);
  await page.keyboard.press('-');
  await page.keyboard.press('-');
  expect((await orbit())[2]).toBeCloseTo(9 * 1.1, 6);
  for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowLeft');
  expect((await orbit())[0]).toBe(5);
  const after = await readPixels(page);
  expect(meanDifference(before, after), 'the view moved').toBeGreaterThan(1);
  expect(await page.evaluate(() => (window as unknown as { changes: number }).changes)).toBe(14);
  // Without camera-controls the keys do nothing and the element leaves the tab order.
  await page.evaluate(() => document.querySelector('planar-mirror')!.removeAttribute('camera-controls'));
  await page.keyboard.press('ArrowLeft');
  expect((await orbit())[0]).toBe(5);
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.hasAttribute('tabindex'))).toBe(false);
  expect(problems).toEqual([]);
});

test('prefers-reduced-motion: reduce stops the animation clock; no-preference starts it', async ({ page }) => {
  await page.emulateMedia({ reducedMotion: 'reduce' });
  await openBlankPage(page);
  await mountElement(page, 'shadow-map-size="256"');
  const clock = () => page.evaluate(() => document.querySelector('planar-mirror')!.time);
  const start = await clock();
  await page.waitForTimeout(600);
  expect(await clock(), 'reduced motion: the clock stands still').toBe(start);
  await page.emulateMedia({ reducedMotion: 'no-preference' });
  await expect.poll(clock, { timeout: 10_000 }).toBeGreaterThan(start);
});
