import { expect, test } from '@playwright/test';
import { differingPixels, frameStats, mountElement, openBlankPage, readPixels } from './helpers/element-page';

// Culling removes only what cannot be seen: a 12 x 12 grid of boxes (one glTF node each, 144
// parts) seen from near one corner, on a floor mirror with a wall mirror, shadows on. Most parts
// are outside the view, outside each reflection's frustum (narrowed to its mirror) or outside the
// light's; the frame is the same with culling on and off.

test('a glTF model\'s parts outside a pass\'s frustum are skipped, and the image is the same', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(
    page,
    'src="/models/box-grid.glb" paused plane="0 1 0 0" size="30 30" alpha="0.5" camera-orbit="20 15 7" camera-target="-9 0.5 -9" sun-direction="0.3 1 0.2"',
    '<mirror-surface plane="0 0 1 12" size="24 4" center="0 2 -12" up="0 1 0"></mirror-surface>',
  );
  const culled = await readPixels(page);
  const on = await frameStats(page);
  await page.evaluate(() => {
    window.planarMirrorRenderer(document.querySelector('planar-mirror')!)!.settings.culling = false;
  });
  const drawn = await readPixels(page);
  const off = await frameStats(page);
  expect(off.partsCulled + off.objectsCulled, 'nothing culled with culling off').toBe(0);
  // Over the view, two reflections and the shadow map, most of the 144 parts are skipped.
  expect(on.partsCulled, 'parts culled').toBeGreaterThan(144 * 2);
  expect(on.drawCalls, 'draw calls with culling').toBeLessThan(off.drawCalls / 2);
  expect(differingPixels(culled, drawn, 0), 'pixels changed by culling').toBe(0);
  // The boxes are there: the frame is not the background alone.
  let colourful = 0;
  for (let i = 0; i < culled.data.length; i += 4) if (Math.max(culled.data[i], culled.data[i + 1], culled.data[i + 2]) - Math.min(culled.data[i], culled.data[i + 1], culled.data[i + 2]) > 60) colourful++;
  expect(colourful, 'saturated pixels (the boxes and their reflections)').toBeGreaterThan(500);
  expect(problems).toEqual([]);
});
