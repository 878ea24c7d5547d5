import { expect, test } from '@playwright/test';
import { countPixels, openBlankPage, readPixels, type Pixels } from './helpers/element-page';

// One owner for GPU objects (issue #13): the device's cache counts who uses each mesh, so an
// object that leaves its scene frees what it used, an object two elements share stays until
// both let go, a custom object's own GL objects are released once, and dispose is idempotent.

const isRed = ([r, g, b]: [number, number, number]) => r > 150 && g < 60 && b < 60;

/** Two paused elements side by side, no teapot, shadows on (so the shadow pass draws too). */
async function mountTwo(page: import('@playwright/test').Page): Promise<void> {
  await page.evaluate(async () => {
    document.body.innerHTML = ['a', 'b']
      .map((id) => `<planar-mirror id="${id}" style="display:inline-block;width:160px;height:120px" paused preset="none" alpha="0" camera-orbit="0 30 8"></planar-mirror>`)
      .join('');
    await Promise.all(
      [...document.querySelectorAll('planar-mirror')].map(
        (element) => new Promise((resolve) => element.addEventListener('load', resolve, { once: true })),
      ),
    );
    // The lit program's variants compile on first use (issue #30): one lit object drawn and
    // taken away before any count, so that the counts below are the meshes' alone.
    const warm = new window.planarMirror.Box({ width: 0.2, height: 0.2, depth: 0.2 });
    for (const element of document.querySelectorAll('planar-mirror')) {
      element.scene.add(warm);
      element.toDataURL();
      element.scene.remove(warm);
      element.toDataURL();
    }
  });
}

test('an object two elements share keeps its mesh until both let it go; then it is freed', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountTwo(page);
  const counts = await page.evaluate(() => {
    const { Box } = window.planarMirror;
    const [a, b] = [...document.querySelectorAll('planar-mirror')];
    const debug = () => window.planarMirrorDebug()!;
    const snapshot = () => ({ meshes: debug().meshes, live: debug().live, deleted: debug().deleted });
    a.toDataURL();
    b.toDataURL();
    const before = snapshot();
    const box = new Box({ width: 1.5, height: 1.5, depth: 1.5, position: [0, 1, 0], color: '#ff0000' });
    a.scene.add(box);
    b.scene.add(box);
    a.toDataURL();
    b.toDataURL();
    const shared = snapshot();
    a.scene.remove(box);
    a.toDataURL();
    b.toDataURL();
    const oneLeft = snapshot();
    return { before, shared, oneLeft };
  });
  // A box is one vertex array and four buffers (positions, normals, uvs, indices), uploaded once for both elements.
  expect(counts.shared).toEqual({ meshes: counts.before.meshes + 1, live: counts.before.live + 5, deleted: counts.before.deleted });
  // Not freed and uploaded again: nothing was deleted.
  expect(counts.oneLeft, 'b still draws the box: its mesh stays').toEqual(counts.shared);
  const [redA, redB] = [await readPixels(page, '#a'), await readPixels(page, '#b')].map((pixels: Pixels) => countPixels(pixels, isRed));
  expect(redA, 'a no longer draws the box').toBe(0);
  expect(redB, 'b draws the box and its reflection').toBeGreaterThan(200);
  const last = await page.evaluate(() => {
        const b = document.querySelectorAll('planar-mirror')[1];
    b.scene.clear();
    b.toDataURL();
    const debug = window.planarMirrorDebug()!;
    return { meshes: debug.meshes, live: debug.live, error: debug.gl.getError() };
  });
  expect(last).toEqual({ meshes: counts.before.meshes, live: counts.before.live, error: 0 });
  expect(problems).toEqual([]);
});

test('a removed object frees its meshes, the coarse one too; removing the element frees the rest', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountTwo(page);
  const result = await page.evaluate(() => {
    const { Teapot, Sphere } = window.planarMirror;
    const [a, b] = [...document.querySelectorAll('planar-mirror')];
    const debug = () => window.planarMirrorDebug()!;
    const snapshot = () => ({ meshes: debug().meshes, live: debug().live });
    a.toDataURL();
    b.toDataURL();
    const baseline = snapshot();
    // A teapot this small draws its coarse mesh in colour passes and its full one in the shadow
    // pass: two meshes, both let go of on removal.
    const teapot = new Teapot({ position: [0, 0.5, 0], scale: [0.3, 0.3, 0.3] });
    const sphere = new Sphere({ radius: 0.5, position: [1.5, 0.5, 0] });
    a.scene.add(teapot).add(sphere);
    a.toDataURL();
    const drawn = snapshot();
    a.scene.remove(teapot);
    a.toDataURL();
    const teapotGone = snapshot();
    a.scene.remove(sphere);
    a.toDataURL();
    const bothGone = snapshot();
    // Added again, then the element goes: its renderer lets go of everything it held.
    a.scene.add(sphere);
    a.toDataURL();
    a.remove();
    const elementGone = snapshot();
    return { baseline, drawn, teapotGone, bothGone, elementGone, error: debug().gl.getError() };
  });
  expect(result.drawn.meshes, 'full and coarse teapot, sphere').toBe(result.baseline.meshes + 3);
  // Each mesh: a vertex array and four buffers (positions, normals, uvs, indices).
  expect(result.drawn.live).toBe(result.baseline.live + 15);
  expect(result.teapotGone).toEqual({ meshes: result.baseline.meshes + 1, live: result.baseline.live + 5 });
  expect(result.bothGone).toEqual(result.baseline);
  // Element a's own mirror quad (4 objects: no uvs) went with it; b's stays, and so do the programs.
  expect(result.elementGone).toEqual({ meshes: result.baseline.meshes - 1, live: result.baseline.live - 4 });
  expect(result.error).toBe(0);
  expect(problems).toEqual([]);
});

test("a custom object's releaseGPU(gl) runs once, when the last element drawing it lets go", async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountTwo(page);
  const result = await page.evaluate(() => {
    const [a, b] = [...document.querySelectorAll('planar-mirror')];
    const calls: string[] = [];
    let draws = 0;
    const object = {
      visible: true,
      castsShadow: false,
      getBoundingSphere: () => false,
      draw: () => {
        draws++;
      },
      releaseGPU: (gl: WebGL2RenderingContext) => calls.push(gl instanceof WebGL2RenderingContext ? 'gl' : 'not gl'),
    };
    a.scene.add(object);
    b.scene.add(object);
    a.toDataURL();
    b.toDataURL();
    const drawnBoth = draws > 0;
    a.scene.remove(object);
    const afterA = calls.length;
    b.remove();
    const afterB = calls.length;
    // Drawn again later (a new renderer holds it): released again when that one lets go.
    document.body.append(b);
    b.toDataURL();
    b.scene.remove(object);
    return { drawnBoth, afterA, afterB, calls };
  });
  expect(result.drawnBoth).toBe(true);
  expect(result.afterA, 'b still draws it').toBe(0);
  expect(result.afterB, 'b went: nobody draws it').toBe(1);
  expect(result.calls).toEqual(['gl', 'gl']);
  expect(problems).toEqual([]);
});

test('Renderer.dispose() frees everything it made and may be called twice; render() after it draws nothing', async ({ page }) => {
  const problems = await openBlankPage(page);
  const result = await page.evaluate(async () => {
    const core = await import('/src/core.ts' as string);
    const canvas = document.createElement('canvas');
    canvas.width = 64;
    canvas.height = 48;
    const gl = canvas.getContext('webgl2', { stencil: true })!;
    const counts = { created: 0, deleted: 0 };
    // Count what the renderer creates and deletes on this context.
    for (const kind of ['Buffer', 'VertexArray', 'Texture', 'Framebuffer', 'Program'] as const) {
      const create = `create${kind}` as const;
      const remove = `delete${kind}` as const;
      const original = { create: (gl[create] as () => unknown).bind(gl), remove: (gl[remove] as (o: unknown) => void).bind(gl) };
      (gl as unknown as Record<string, unknown>)[create] = () => {
        counts.created++;
        return original.create();
      };
      (gl as unknown as Record<string, unknown>)[remove] = (object: unknown) => {
        counts.deleted++;
        original.remove(object);
      };
    }
    const scene = new core.Scene().add(new core.Box({ position: [0, 1, 0] }));
    const renderer = new core.Renderer(gl, scene);
    renderer.mirrors = [new core.Mirror()];
    renderer.setSize(64, 48);
    renderer.render();
    const drawCalls = renderer.stats.drawCalls;
    renderer.dispose();
    const afterFirst = { ...counts };
    renderer.dispose();
    const afterSecond = { ...counts };
    renderer.render();
    return { drawCalls, afterFirst, afterSecond, afterRender: { ...counts }, error: gl.getError() };
  });
  expect(result.drawCalls).toBeGreaterThan(0);
  expect(result.afterFirst.created).toBeGreaterThan(0);
  expect(result.afterFirst.deleted, 'every GPU object made is deleted').toBe(result.afterFirst.created);
  expect(result.afterSecond, 'the second dispose deletes nothing twice').toEqual(result.afterFirst);
  expect(result.afterRender, 'a disposed renderer makes nothing again').toEqual(result.afterFirst);
  expect(result.error).toBe(0);
  expect(problems).toEqual([]);
});
