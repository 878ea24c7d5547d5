import { expect, test, type Page } from '@playwright/test';
import { differingPixels, frameStats, mountElement, openBlankPage, readPixels } from './helpers/element-page';

// Static batching: still MeshObjects merged by material into a few world-space meshes, each
// piece culled on its own. The same objects drawn one by one and as a StaticBatch give the same
// frame (view, floor and wall mirrors, shadows), in far fewer draws.

const VIEW = 'paused preset="none" plane="0 1 0 0" size="12 12" alpha="0.4" camera-orbit="35 25 9" camera-target="0 0.5 0" sun-direction="0.4 1 0.3"';

/** Adds 120 objects (boxes and spheres, 4 colours, turned, some mirrored) one by one, or as one StaticBatch of small pieces. */
async function addObjects(page: Page, batched: boolean): Promise<void> {
  await page.evaluate((batched) => {
    const { Box, Sphere, StaticBatch } = window.planarMirror;
    const element = document.querySelector('planar-mirror')!;
    const colours = ['#d04030', '#30a050', '#3060d0', '#c0a020'];
    const objects = [];
    for (let i = 0; i < 120; i++) {
      const x = (i % 12) - 5.5, z = Math.floor(i / 12) - 4.5;
      // Full detail one by one too: a batch's pieces are never simplified (mesh-detail.spec.ts tests the levels).
      const options = { color: colours[i % 4], metalness: i % 4 === 3 ? 1 : 0, roughness: 0.4, position: [x * 0.9, 0.3 + (i % 3) * 0.15, z * 0.9] as [number, number, number], levelOfDetail: false };
      const object = i % 5 === 0 ? new Sphere({ ...options, radius: 0.3, segments: 12 }) : new Box({ ...options, width: 0.5, height: 0.35, depth: 0.25 });
      object.rotation[1] = i * 0.7;
      // Every seventh mirrored: merged, its triangles are drawn as the object's draw would draw them.
      if (i % 7 === 0) object.scale[0] = -1;
      objects.push(object);
    }
    if (batched) element.scene.add(new StaticBatch(objects, { maxTriangles: 400 }));
    else for (const object of objects) element.scene.add(object);
  }, batched);
}

for (const multiDraw of [true, false]) {
  test(`StaticBatch: the same frame as its objects one by one, in a third of the draws and no more triangles${multiDraw ? '' : ', without WEBGL_multi_draw'}`, async ({ page }) => {
    // Without the extension a partly visible piece draws its runs one call each.
    if (!multiDraw) {
      await page.addInitScript(() => {
        const getExtension = WebGL2RenderingContext.prototype.getExtension;
        WebGL2RenderingContext.prototype.getExtension = function (this: WebGL2RenderingContext, name: string) {
          return name === 'WEBGL_multi_draw' ? null : getExtension.call(this, name);
        } as typeof getExtension;
      });
    }
    const problems = await openBlankPage(page);
    await mountElement(page, VIEW, '<mirror-surface plane="0 0 1 5" size="12 3" center="0 1.5 -5" up="0 1 0"></mirror-surface>');
    // One by one means each object alone: equal boxes would otherwise be gathered into instanced
    // draws (gathered-draws.spec.ts), which is not what the batch is compared with here.
    await page.evaluate(() => {
      window.planarMirrorRenderer(document.querySelector('planar-mirror')!)!.settings.instancing = false;
    });
    await addObjects(page, false);
    const separate = await readPixels(page);
    const separateStats = await frameStats(page);
    await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      for (const object of [...element.scene.objects]) element.scene.remove(object);
    });
    await addObjects(page, true);
    const batched = await readPixels(page);
    const batchedStats = await frameStats(page);
    expect(separateStats.drawCalls, 'draw calls, objects one by one').toBeGreaterThan(200);
    expect(batchedStats.drawCalls, 'draw calls, batched').toBeLessThan(separateStats.drawCalls / 3);
    // A piece partly in view draws only its objects in view: the triangles of one by one
    // (before, a piece was drawn whole once any of it showed: 1.7x the triangles in the showroom).
    expect(batchedStats.triangles, 'triangles, batched').toBeLessThanOrEqual(separateStats.triangles * 1.02);
    let coloured = 0;
    for (let i = 0; i < batched.data.length; i += 4) {
      const [r, g, b] = [batched.data[i], batched.data[i + 1], batched.data[i + 2]];
      if (Math.max(r, g, b) - Math.min(r, g, b) > 60) coloured++;
    }
    expect(coloured, 'coloured pixels (the objects and their reflections)').toBeGreaterThan(2000);
    // Vertices placed on the CPU instead of the GPU: last-bit differences in the shadow map move
    // a few shadow-edge pixels on the floor by a few levels (seen: 62 of 19,200 by more than 12, none by more than 30).
    expect(differingPixels(separate, batched, 12), 'pixels that differ').toBeLessThan(separate.width * separate.height * 0.006);
    expect(differingPixels(separate, batched, 40), 'pixels that differ much').toBe(0);
    expect(problems).toEqual([]);
  });
}
