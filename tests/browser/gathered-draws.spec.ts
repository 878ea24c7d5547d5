import { expect, test, type Page } from '@playwright/test';
import { differingPixels, frameStats, mountElement, openBlankPage, readPixels, type Pixels } from './helpers/element-page';

// Gathered draws (RendererSettings.instancing): MeshObjects that share a geometry and have equal
// materials but for colour, metalness and roughness (which each copy carries), each its own
// material object, are drawn as one instanced draw a pass. The frame is the one drawn object by
// object, in the view, the floor and wall mirrors and the shadow map; a colour edited in place
// shows; another field edited takes that object out of its group; removing the object that drew
// a group first leaves its mesh to the rest.

const VIEW = 'paused preset="none" plane="0 1 0 0" size="12 12" alpha="0.4" camera-orbit="35 25 9" camera-target="0 0.5 0" sun-direction="0.4 1 0.3"';
const WALL = '<mirror-surface plane="0 0 1 5" size="12 3" center="0 1.5 -5" up="0 1 0"></mirror-surface>';

/** 96 objects over two shared geometries in three colours (turned, some stretched, one mirrored, one see-through), added one by one. */
async function addObjects(page: Page): Promise<void> {
  await page.evaluate(() => {
    const { Box, MeshObject, Sphere } = window.planarMirror;
    const element = document.querySelector('planar-mirror')!;
    const box = new Box({ width: 0.5, height: 0.35, depth: 0.25 }).geometry;
    const sphere = new Sphere({ radius: 0.3, segments: 12 }).geometry;
    const colours = ['#d04030', '#30a050', '#3060d0'];
    for (let i = 0; i < 96; i++) {
      const x = (i % 12) - 5.5, z = Math.floor(i / 12) - 3.5;
      // A new options object (and so a new material) for each: equal by value only.
      const options = { color: colours[i % 3], roughness: 0.4, metalness: i % 3 === 2 ? 1 : 0, position: [x * 0.9, 0.3 + (i % 3) * 0.15, z * 0.9] as [number, number, number], levelOfDetail: false };
      if (i === 40) Object.assign(options, { opacity: 0.5 });
      const object = new MeshObject(i % 4 === 0 ? sphere : box, options);
      object.rotation[1] = i * 0.7;
      // A stretch the normals must follow, and one mirrored copy (drawn alone: it turns the winding).
      if (i % 5 === 0) object.scale[1] = 1.6;
      if (i === 13) object.scale[0] = -1;
      element.scene.add(object);
    }
  });
}

async function frameWith(page: Page, instancing: boolean): Promise<{ pixels: Pixels; stats: Awaited<ReturnType<typeof frameStats>> }> {
  await page.evaluate((instancing) => {
    window.planarMirrorRenderer(document.querySelector('planar-mirror')!)!.settings.instancing = instancing;
  }, instancing);
  const pixels = await readPixels(page);
  return { pixels, stats: await frameStats(page) };
}

test('equal objects on a shared geometry draw as one instanced draw a pass, and the frame is the one drawn object by object', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, VIEW, WALL);
  await addObjects(page);
  const gathered = await frameWith(page, true);
  const alone = await frameWith(page, false);
  expect(alone.stats.gatheredDraws, 'nothing gathered with instancing off').toBe(0);
  // Two groups (two geometries; the copies carry their colours) in each of the view, two reflections and the map.
  expect(gathered.stats.gatheredDraws, 'draws gathered').toBeGreaterThan(96 * 2);
  expect(gathered.stats.drawCalls, 'draw calls').toBeLessThan(alone.stats.drawCalls / 4);
  expect(gathered.stats.triangles, 'triangles').toBe(alone.stats.triangles);
  let coloured = 0;
  const data = gathered.pixels.data;
  for (let i = 0; i < data.length; i += 4) if (Math.max(data[i], data[i + 1], data[i + 2]) - Math.min(data[i], data[i + 1], data[i + 2]) > 60) coloured++;
  expect(coloured, 'saturated pixels (the objects and their reflections)').toBeGreaterThan(1500);
  // The copies' normals are turned on the GPU (a cofactor matrix), the objects' by the CPU's
  // inverse: a last-bit difference moves a shade by a level here and there, no more.
  expect(differingPixels(gathered.pixels, alone.pixels, 2), 'pixels that differ').toBeLessThan(20);
  expect(differingPixels(gathered.pixels, alone.pixels, 12), 'pixels that differ much').toBe(0);
  expect(problems).toEqual([]);
});

test('a colour edited in place shows in its copy; another field edited leaves the group; removing the object that drew a group first keeps the mesh for the rest', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, VIEW, WALL);
  await addObjects(page);
  const before = await frameWith(page, true);
  // Object 1 (a box in green) turns yellow, in place, as a page would animate it: a copy carries
  // its own colour, so it stays gathered. Object 2 starts to glow: that is the class's, so it leaves.
  await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const [, yellow, glowing] = element.scene.objects as InstanceType<typeof window.planarMirror.MeshObject>[];
    yellow.setColor('#f0e020');
    (glowing.material.emissive as Float32Array).set([0.6, 0.6, 0.6]);
    element.requestRender();
  });
  const edited = await frameWith(page, true);
  const editedAlone = await frameWith(page, false);
  expect(differingPixels(before.pixels, edited.pixels, 40), 'pixels the edits changed').toBeGreaterThan(40);
  expect(differingPixels(edited.pixels, editedAlone.pixels, 12), 'edited: gathered against alone').toBe(0);
  expect(edited.stats.gatheredDraws, 'the glowing box is drawn alone').toBeLessThan(before.stats.gatheredDraws);
  // The first objects of the groups leave: their meshes are still held by the others.
  await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    for (const object of element.scene.objects.slice(0, 6)) element.scene.remove(object);
  });
  const removed = await frameWith(page, true);
  const removedAlone = await frameWith(page, false);
  expect(removed.stats.gatheredDraws, 'still gathered').toBeGreaterThan(0);
  expect(differingPixels(removed.pixels, removedAlone.pixels, 12), 'after removal: gathered against alone').toBe(0);
  expect(differingPixels(removed.pixels, edited.pixels, 40), 'pixels the removal changed').toBeGreaterThan(20);
  expect(problems).toEqual([]);
});

test('objects only ever drawn gathered each hold the mesh (one that left and came back too): removing the one that drew it first uploads nothing again, the last frees it', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, VIEW);
  await addObjects(page);
  await readPixels(page);
  const result = await page.evaluate(() => {
    const { Box, MeshObject } = window.planarMirror;
    const element = document.querySelector('planar-mirror')!;
    const debug = () => window.planarMirrorDebug()!;
    const snapshot = () => ({ meshes: debug().meshes, created: debug().created, live: debug().live });
    const baseline = snapshot();
    // A new geometry, drawn by eight equal objects from their first frame: never one alone.
    const geometry = new Box({ width: 0.2, height: 1.2, depth: 0.2 }).geometry;
    const posts = Array.from({ length: 8 }, (_, i) => new MeshObject(geometry, { color: '#f0f0f0', position: [-4 + i, 0.6, 3], levelOfDetail: false }));
    for (const post of posts) element.scene.add(post);
    element.toDataURL();
    const drawn = snapshot();
    const gathered = element.stats!.gatheredDraws;
    element.scene.remove(posts[0]);
    element.toDataURL();
    const firstGone = snapshot();
    // The last post leaves (letting go of its hold) and comes back, drawn gathered from then on:
    // it must hold the mesh again, or removing the others would free it and upload it anew.
    element.scene.remove(posts[7]);
    element.scene.add(posts[7]);
    element.toDataURL();
    element.toDataURL();
    const returned = snapshot();
    for (const post of posts.slice(1, 7)) element.scene.remove(post);
    element.toDataURL();
    const lastLeft = snapshot();
    element.scene.remove(posts[7]);
    element.toDataURL();
    return { baseline, drawn, gathered, firstGone, returned, lastLeft, allGone: snapshot(), error: debug().gl.getError() };
  });
  expect(result.drawn.meshes, 'the posts\' one mesh').toBe(result.baseline.meshes + 1);
  expect(result.gathered, 'draws gathered with the posts').toBeGreaterThan(8);
  // Nothing deleted and made again: the other seven held the mesh.
  expect(result.firstGone).toEqual(result.drawn);
  expect(result.returned.created, 'GPU objects made while the last post left and came back').toBe(result.drawn.created);
  expect(result.lastLeft.created, 'GPU objects made after the others left').toBe(result.drawn.created);
  expect(result.allGone.meshes, 'the last post frees the mesh').toBe(result.baseline.meshes);
  expect(result.allGone.live, 'GPU objects live after the last post').toBe(result.baseline.live);
  expect(result.error).toBe(0);
  expect(problems).toEqual([]);
});

test('copies past the copy table\'s first row draw where they are, after a move and after a removal shifts every slot', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, VIEW);
  // 520 hidden objects first: the 30 drawn ones sit in slots 520 and up, the table texture's second row.
  await page.evaluate(() => {
    const { Box, MeshObject } = window.planarMirror;
    const element = document.querySelector('planar-mirror')!;
    const box = new Box({ width: 0.5, height: 0.35, depth: 0.25 }).geometry;
    for (let i = 0; i < 520; i++) element.scene.add(new MeshObject(box, { visible: false }));
    const colours = ['#d04030', '#30a050', '#3060d0'];
    for (let i = 0; i < 30; i++) {
      const object = new MeshObject(box, { color: colours[i % 3], position: [((i % 6) - 2.5) * 1.1, 0.3, (Math.floor(i / 6) - 2) * 1.1], levelOfDetail: false });
      object.rotation[1] = i * 0.7;
      element.scene.add(object);
    }
  });
  const matches = async (label: string): Promise<Pixels> => {
    const gathered = await frameWith(page, true);
    const alone = await frameWith(page, false);
    expect(gathered.stats.gatheredDraws, `${label}: draws gathered`).toBeGreaterThan(30);
    expect(differingPixels(gathered.pixels, alone.pixels, 2), `${label}: pixels that differ`).toBeLessThan(20);
    expect(differingPixels(gathered.pixels, alone.pixels, 12), `${label}: pixels that differ much`).toBe(0);
    return gathered.pixels;
  };
  const first = await matches('slots 520-549');
  await page.evaluate(() => {
    const moving = document.querySelector('planar-mirror')!.scene.objects[535] as unknown as { position: Float32Array };
    moving.position[0] += 0.6;
  });
  const moved = await matches('one moved');
  expect(differingPixels(moved, first, 12), 'pixels the move changed').toBeGreaterThan(50);
  await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    element.scene.remove(element.scene.objects[0]);
  });
  const shifted = await matches('every slot one down');
  expect(differingPixels(shifted, moved, 2), 'pixels the shift changed').toBeLessThan(20);
  expect(problems).toEqual([]);
});
