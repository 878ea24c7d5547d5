import { expect, test, type Page } from '@playwright/test';
import { mountElement, openBlankPage, setAttributes } from './helpers/element-page';

// The built-in teapot draws a coarse mesh (992 triangles instead of 4,032) in colour passes
// where its image is small (COARSE_BELOW_PIXEL_RADIUS); the shadow pass always draws the full one.

const FULL = 4032;
const COARSE = 992;

async function triangles(page: Page): Promise<number> {
  return page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    element.toDataURL();
    return element.stats!.triangles;
  });
}

test('a distant teapot is drawn with the coarse mesh, a close one with the full mesh', async ({ page }) => {
  const problems = await openBlankPage(page);
  // Close: the teapot's image is far above 50 px in radius, in the view and in the floor.
  // Shadows off: the shadow pass (always the full mesh, and kept while nothing moves) is not counted.
  await mountElement(page, 'paused time="1" disable-shadows camera-orbit="30 25 3.2"');
  const near = await triangles(page);
  // Further: still the whole floor mirror in view, the teapot's image now under 50 px in radius.
  await setAttributes(page, { 'camera-orbit': '30 25 12' });
  const far = await triangles(page);
  // Main view and reflection both switch: 2 x (4,032 - 992) fewer triangles.
  expect(near - far).toBe(2 * (FULL - COARSE));
  expect(near).toBeGreaterThanOrEqual(2 * FULL);
  expect(far).toBeLessThan(2 * FULL);
  await setAttributes(page, { 'camera-orbit': '30 25 3.2' });
  expect(await triangles(page)).toBe(near);
  expect(problems).toEqual([]);
});
