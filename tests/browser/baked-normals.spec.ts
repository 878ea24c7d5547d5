import { expect, test, type Page } from '@playwright/test';
import { differingPixels, mountElement, openBlankPage, readPixels } from './helpers/element-page';
import { changesBeyondEdges, settledTriangles } from './helpers/detail-levels';

// A glTF primitive without a normal map of its own draws levels chosen by their positions alone
// (within half a pixel of the full surface) and shades them with the full mesh's normals, baked
// over its uvs into an object-space normal map (src/geometry/normal-bake.ts): the bumps of the
// benchmark's knot (100,800 triangles in two primitives, a striped base colour map, no normal
// map) keep their light on a level of half the triangles.

const KNOT_TRIANGLES = 100_800;
/** Large enough that the knot's bumps span several pixels (at 160 x 120 they alias: every pixel's sample is a coin toss). */
const WIDTH = 400;
const HEIGHT = 300;

/**
 * Draws the paused scene with its shadow map drawn again (the model nudged and put back: the
 * map is otherwise kept from the first frame) and answers that frame's stats.
 */
function redrawnWithShadow(page: Page) {
  return page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    element.model!.position[0] += 0.01;
    element.toDataURL();
    element.model!.position[0] -= 0.01;
    element.toDataURL();
    return element.stats!;
  });
}

function setModelDetail(page: Page, on: boolean): Promise<void> {
  return page.evaluate((on) => {
    document.querySelector('planar-mirror')!.model!.levelOfDetail = on;
  }, on);
}

test('a level chosen by positions shades with the full mesh\'s baked normals, and the shadow map casts a level: half the triangles, the same pixels within a tolerance', async ({ page }, testInfo) => {
  test.setTimeout(120_000);
  const problems = await openBlankPage(page);
  // The knot on the floor mirror, its image about 130 pixels in radius (the benchmark's is 88 to 154).
  await mountElement(page, 'src="/bench/models/bench-knot.glb" paused alpha="0.4" sun-intensity="2.5" camera-orbit="30 15 4.5" camera-target="0 0.6 0"', '', WIDTH, HEIGHT);
  await setModelDetail(page, false);
  const full = await settledTriangles(page);
  await redrawnWithShadow(page);
  const fullImage = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: testInfo.outputPath('knot-full.png') });
  // The view and the reflection each draw the whole knot (the still scene's shadow map was drawn before).
  expect(full).toBeGreaterThanOrEqual(2 * KNOT_TRIANGLES);

  await setModelDetail(page, true);
  const simplified = await settledTriangles(page);
  const simplifiedImage = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: testInfo.outputPath('knot-simplified.png') });
  // Levels weighing their normals (a primitive with a normal map of its own) draw this view whole.
  expect(simplified, 'triangles with levels of detail').toBeLessThanOrEqual(full * 0.5 + 6);
  // 303 pixels of 120,000 change by more than 24/255 here, 97 to no neighbour's colour (the
  // stripes of the base colour slide a little over the level's larger triangles). The same
  // level shaded with its own vertex normals changes 638 and 121: the first bound fails then.
  const pixels = fullImage.width * fullImage.height;
  expect(differingPixels(fullImage, simplifiedImage, 24), 'pixels changed by more than 24 of 255').toBeLessThan(pixels * 0.0035);
  expect(changesBeyondEdges(fullImage, simplifiedImage, 24), 'changed pixels that took no neighbour\'s colour').toBeLessThan(pixels * 0.001);

  // The shadow map, drawn again, casts each primitive's level within half a texel (the map is
  // 1024 texels over about 10 units: the knot's half-triangle level, 0.36 texels out). Its
  // depth offset and the receivers' bias cover that: no pixel changes by more than 8 of 255
  // against the map of the full knot (a level 10 times coarser, 3.6 texels out, changes 325).
  const shadowed = await redrawnWithShadow(page);
  expect(shadowed.shadowPasses).toBe(1);
  expect(shadowed.triangles, 'the view, the reflection and the shadow map each draw the level').toBeLessThanOrEqual(1.5 * KNOT_TRIANGLES + 6);
  const levelShadowImage = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: testInfo.outputPath('knot-level-shadow.png') });
  expect(differingPixels(simplifiedImage, levelShadowImage, 8), 'pixels the level\'s shadow map changed by more than 8 of 255').toBeLessThan(40);
  expect(problems).toEqual([]);
});
