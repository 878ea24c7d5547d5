import { expect, test } from '@playwright/test';
import { mountElement, openBlankPage } from './helpers/element-page';

// Hotspots hide behind the scene's own meshes, not only the `src` model: the teapot preset and
// the shapes a page adds. Without a model, data-position is in world space.

const HOTSPOTS = `
  <button slot="hotspot-behind-teapot" data-position="0 0.6 -2.5">behind the teapot</button>
  <button slot="hotspot-aside" data-position="-3 0.6 -2.5">beside it</button>
  <button slot="hotspot-behind-box" data-position="3 0.6 -4">behind the page's box</button>`;

/** Which hotspots are shown (data-visible), after a frame. */
async function shown(page: import('@playwright/test').Page): Promise<Record<string, boolean>> {
  return page.evaluate(async () => {
    const element = document.querySelector('planar-mirror')!;
    element.requestRender();
    await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
    const out: Record<string, boolean> = {};
    for (const button of element.querySelectorAll('button')) out[button.slot] = button.hasAttribute('data-visible');
    return out;
  });
}

test('hotspots hide behind the teapot preset and behind a page\'s own shapes', async ({ page }) => {
  const problems = await openBlankPage(page);
  // The camera on +z, level with the target: the view line runs through the teapot to (0, 0.6, -2.5).
  await mountElement(page, 'paused camera-orbit="0deg 90deg 6m" camera-target="0m 0.6m 0m"', HOTSPOTS);
  expect(await shown(page)).toEqual({ 'hotspot-behind-teapot': false, 'hotspot-aside': true, 'hotspot-behind-box': true });
  // A box the page adds on the line from the camera (0, 0.6, 6) to the third hotspot (at z = -1: x = 2.1)
  // hides it; moved away, it shows again.
  await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const box = new window.planarMirror.Box({ width: 1, height: 1, depth: 1, position: [2.1, 0.6, -1], color: '#4080c0' });
    (window as unknown as { box: typeof box }).box = box;
    element.scene.add(box);
  });
  expect(await shown(page)).toEqual({ 'hotspot-behind-teapot': false, 'hotspot-aside': true, 'hotspot-behind-box': false });
  await page.evaluate(() => {
    (window as unknown as { box: { position: Float32Array } }).box.position[0] = 6;
  });
  expect(await shown(page)).toEqual({ 'hotspot-behind-teapot': false, 'hotspot-aside': true, 'hotspot-behind-box': true });
  expect(problems).toEqual([]);
});
