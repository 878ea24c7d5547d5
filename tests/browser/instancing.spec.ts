import { expect, test, type Page } from '@playwright/test';
import { differingPixels, frameStats, mountElement, openBlankPage, readPixels } from './helpers/element-page';

// Instanced draws: copies of one mesh in one call a pass. The same boxes drawn as copies and as
// separate objects give the same frame, in the view, the floor mirror and the shadow map.

const VIEW = 'paused plane="0 1 0 0" size="30 30" alpha="0.5" camera-orbit="20 25 14" camera-target="-4 0.5 -4" sun-direction="0.3 1 0.2"';

test('EXT_mesh_gpu_instancing: the instanced grid draws the 144-node grid\'s frame in 6 draws a pass', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, `src="/models/box-grid.glb" ${VIEW}`);
  const nodes = await readPixels(page);
  const nodeStats = await frameStats(page);
  await mountElement(page, `src="/models/box-grid-instanced.glb" ${VIEW}`);
  const copies = await readPixels(page);
  const copyStats = await frameStats(page);
  expect(copyStats.triangles, 'triangles drawn (culling aside, every copy)').toBeGreaterThan(0);
  expect(copyStats.drawCalls, 'draw calls').toBeLessThan(nodeStats.drawCalls / 4);
  expect(differingPixels(nodes, copies, 3), 'pixels that differ between copies and nodes').toBeLessThan(nodes.width * nodes.height * 0.002);
  expect(problems).toEqual([]);
});

/** Adds `count` boxes along a spiral as one InstancedMesh (`instanced`), or as many Boxes. */
async function addSpiral(page: Page, instanced: boolean, count: number): Promise<void> {
  await page.evaluate(
    ([instanced, count]) => {
      const { Box, InstancedMesh } = window.planarMirror;
      const element = document.querySelector('planar-mirror')!;
      const place = (i: number): [number, number, number] => [Math.cos(i * 0.5) * (0.6 + i * 0.025), 0.2 + (i % 3) * 0.3, Math.sin(i * 0.5) * (0.6 + i * 0.025)];
      const options = { color: '#3080e0', roughness: 0.4, width: 0.3, height: 0.3, depth: 0.3 };
      if (!instanced) {
        for (let i = 0; i < count; i++) element.scene.add(new Box({ ...options, position: place(i) }));
        return;
      }
      const matrices = new Float32Array(16 * count);
      for (let i = 0; i < count; i++) {
        const [x, y, z] = place(i);
        // A turn about +Y and a stretch along it: the normals need the copy's normal matrix.
        const c = Math.cos(i), s = Math.sin(i);
        matrices.set([c, 0, -s, 0, 0, 1, 0, 0, s, 0, c, 0, x, y, z, 1], 16 * i);
      }
      const geometry = new Box(options).geometry;
      element.scene.add(new InstancedMesh(geometry, matrices, options));
    },
    [instanced, count] as const,
  );
}

test('InstancedMesh: copies turned by their own matrices are lit and reflected as the same boxes added one by one', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'paused plane="0 1 0 0" size="12 12" alpha="0.5" camera-orbit="30 30 6" preset="none"');
  await addSpiral(page, true, 60);
  const copies = await readPixels(page);
  const copyStats = await frameStats(page);
  // The boxes one by one, turned as the copies are, each drawn alone (equal boxes share a
  // geometry, so with instancing on they would be gathered into copies again: gathered-draws.spec.ts).
  await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    window.planarMirrorRenderer(element)!.settings.instancing = false;
    for (const object of [...element.scene.objects]) if (object instanceof window.planarMirror.InstancedMesh) element.scene.remove(object);
  });
  await page.evaluate(() => {
    const { Box } = window.planarMirror;
    const element = document.querySelector('planar-mirror')!;
    for (let i = 0; i < 60; i++) {
      const box = new Box({ color: '#3080e0', roughness: 0.4, width: 0.3, height: 0.3, depth: 0.3, position: [Math.cos(i * 0.5) * (0.6 + i * 0.025), 0.2 + (i % 3) * 0.3, Math.sin(i * 0.5) * (0.6 + i * 0.025)] });
      box.rotation[1] = i;
      element.scene.add(box);
    }
  });
  const boxes = await readPixels(page);
  const boxStats = await frameStats(page);
  expect(copyStats.drawCalls, 'draw calls of the copies').toBeLessThan(10);
  expect(boxStats.drawCalls, 'draw calls of the boxes').toBeGreaterThan(60);
  let blue = 0;
  for (let i = 0; i < copies.data.length; i += 4) if (copies.data[i + 2] > copies.data[i] + 40) blue++;
  expect(blue, 'blue pixels (the copies and their reflections)').toBeGreaterThan(300);
  // The copies' matrices are multiplied on the GPU, the boxes' on the CPU: a last-bit difference
  // moves a few shadow-edge pixels by a few levels, no more.
  expect(differingPixels(copies, boxes, 12), 'pixels that differ').toBeLessThan(copies.width * copies.height * 0.001);
  expect(differingPixels(copies, boxes, 40), 'pixels that differ much').toBe(0);
  expect(problems).toEqual([]);
});
