import { expect, test, type Page } from '@playwright/test';
import { openPlayground } from './helpers/playground-page';
import { differingPixels, frameStats, mountElement, openBlankPage, readPixels } from './helpers/element-page';
import { changesBeyondEdges, settledTriangles } from './helpers/detail-levels';

// MeshObjects whose images are small draw simplified levels of their geometry (made once per
// geometry, off the frame), within half a pixel of the full surface: far fewer triangles, the
// same picture. A 9 x 9 field of 1,840-triangle spheres receding from a low camera, on a floor
// mirror, shadows on (the shadow map always draws the full meshes).

const SPHERES = 81;
const FULL_TRIANGLES = 1840;

async function addField(page: Page): Promise<void> {
  await page.evaluate((count) => {
    const element = document.querySelector('planar-mirror')!;
    const side = Math.sqrt(count);
    for (let i = 0; i < count; i++) {
      const x = (i % side) - (side - 1) / 2;
      const z = -Math.floor(i / side) * 1.5;
      const hue = (i * 47) % 360;
      element.scene.add(new window.planarMirror.Sphere({ radius: 0.35, segments: 40, position: [x, 0.4, z], color: `hsl(${hue} 70% 55%)`, roughness: 0.3 }));
    }
  }, SPHERES);
}

function setLevelOfDetail(page: Page, on: boolean): Promise<void> {
  return page.evaluate((on) => {
    window.planarMirrorRenderer(document.querySelector('planar-mirror')!)!.settings.levelOfDetail = on;
  }, on);
}

test('small images of meshes draw simplified levels: far fewer triangles, the same pixels within a tolerance', async ({ page }, testInfo) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'preset="none" paused plane="0 1 0 0" size="12 16" center="0 0 -6" alpha="0.5" camera-orbit="0 8 4" camera-target="0 0.5 -4"');
  await addField(page);
  await setLevelOfDetail(page, false);
  const full = await settledTriangles(page, 40, 100);
  const fullImage = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: testInfo.outputPath('full.png') });
  // Every sphere is drawn whole, at least in the view or its reflection.
  expect(full).toBeGreaterThanOrEqual(SPHERES * FULL_TRIANGLES);

  await setLevelOfDetail(page, true);
  const simplified = await settledTriangles(page, 40, 100);
  const simplifiedImage = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: testInfo.outputPath('simplified.png') });
  expect(simplified, 'triangles with levels of detail').toBeLessThan(full * 0.5);
  // Edges move by under half a pixel: without antialiasing a pixel whose centre an edge crosses
  // flips from one side's colour to the other's, so a few pixels along silhouettes change
  // (each to a colour next to it); shading inside a surface changes by little. At 2 pixels of
  // error instead, 328 pixels change (319 with levels chosen by positions alone): this test fails.
  const pixels = fullImage.width * fullImage.height;
  const changed = differingPixels(fullImage, simplifiedImage, 24);
  const beyondEdges = changesBeyondEdges(fullImage, simplifiedImage, 24);
  expect(changed, 'pixels changed by more than 24 of 255').toBeLessThan(pixels * 0.01);
  expect(beyondEdges, 'changed pixels that took no neighbour\'s colour').toBeLessThan(pixels * 0.001);

  // An object can opt out: its own levelOfDetail = false draws it whole again.
  await page.evaluate(() => {
    for (const object of document.querySelector('planar-mirror')!.scene.objects) if (object instanceof window.planarMirror.MeshObject) object.levelOfDetail = false;
  });
  expect((await frameStats(page)).triangles).toBe(full);
  expect(problems).toEqual([]);
});

test('a glTF model\'s primitives draw simplified levels where small: fewer triangles, the same pixels within a tolerance', async ({ page }, testInfo) => {
  const problems = await openBlankPage(page);
  // The vase (one primitive of 6,144 triangles) from afar, on the floor mirror, shadows on.
  await mountElement(page, 'src="/models/vase.glb" paused alpha="0.5" camera-orbit="20 12 9" camera-target="0 0.6 0"');
  const setModelDetail = (on: boolean) => page.evaluate((on) => {
    document.querySelector('planar-mirror')!.model!.levelOfDetail = on;
  }, on);
  await setModelDetail(false);
  const full = await settledTriangles(page, 40, 100);
  const fullImage = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: testInfo.outputPath('vase-full.png') });
  // The view and the reflection each draw the whole primitive (the still scene's shadow map
  // was drawn once, before: a paused frame keeps it).
  expect(full).toBeGreaterThanOrEqual(2 * 6144);
  await setModelDetail(true);
  const simplified = await settledTriangles(page, 40, 100);
  const simplifiedImage = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: testInfo.outputPath('vase-simplified.png') });
  // The view and the reflection draw a level of it, under a quarter of its triangles here.
  expect(simplified, 'triangles with levels of detail').toBeLessThan(full * 0.25);
  const pixels = fullImage.width * fullImage.height;
  expect(differingPixels(fullImage, simplifiedImage, 24), 'pixels changed by more than 24 of 255').toBeLessThan(pixels * 0.01);
  expect(changesBeyondEdges(fullImage, simplifiedImage, 24), 'changed pixels that took no neighbour\'s colour').toBeLessThan(pixels * 0.001);
  expect(problems).toEqual([]);
});

test('the playground\'s sphere field: 160 spheres whose far ones draw simplified levels', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = await openPlayground(page, 240, 150);
  const before = await page.evaluate(() => document.querySelector('planar-mirror')!.scene.objects.length);
  await page.click('#demo-field');
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.scene.objects.length)).toBe(before + 160);
  const simplified = await settledTriangles(page, 40, 100);
  // The playground's "Levels of detail" switch: every object's and the model's levelOfDetail.
  await page.uncheck('#demo-detail');
  expect(await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    return [element.model?.levelOfDetail, ...element.scene.objects.map((object) => ('levelOfDetail' in object ? object.levelOfDetail : false))].filter(Boolean).length;
  }), 'objects still simplifying after the switch').toBe(0);
  const full = await frameStats(page);
  // The 160 equal spheres share one geometry and equal materials: whole, each pass draws them as
  // a few instanced draws (gathered draws), and the stats line says how many were gathered.
  expect(full.gatheredDraws, 'sphere draws gathered into copies').toBeGreaterThan(160);
  await expect(page.locator('#stats')).toContainText('draws gathered into copies', { timeout: 5_000 });
  // The field alone is 294,400 triangles in each of the view and the floor's reflection, less what either culls.
  expect(simplified, 'triangles with levels of detail').toBeLessThan(full.triangles * 0.6);
  await expect(page.locator('#snippet-code')).toContainText('element.scene.add(new Sphere({ position: [(i % 16)');
  await expect(page.locator('#snippet-code')).toContainText('size="12 12"');
  await page.locator('planar-mirror').screenshot({ path: test.info().outputPath('playground-field.png') });
  expect(problems).toEqual([]);
});
