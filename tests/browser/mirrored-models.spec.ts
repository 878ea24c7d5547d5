import { expect, test, type Page } from '@playwright/test';
import { differingPixels, mountElement, openBlankPage, readPixels, type Pixels } from './helpers/element-page';

// A model matrix that mirrors (a negative scale, a node mirrored in a glTF file) turns the
// winding of its draw over, as glTF's rule and three.js do: the front faces of a mirrored mesh
// stay front faces, in the view, in the floor mirror (an odd number of reflections) and in the
// shadow map. A box centred on its origin, and the glTF fixture's square pyramid, are the same
// shape mirrored in x or z, so each mirrored frame must be the unmirrored one; drawn inside
// out, the near faces are culled and the far ones show.

const VIEW = 'paused preset="none" plane="0 1 0 0" size="8 8" alpha="0.4" camera-orbit="30 25 5" camera-target="0 0.6 0" sun-direction="0.4 1 0.3"';

/** The frame with one object (a built-in box, or the untextured glTF pyramid) scaled by `scale`. */
async function frameWith(page: Page, kind: 'box' | 'gltf', scale: [number, number, number]): Promise<Pixels> {
  await page.evaluate(
    async ([kind, scale]) => {
      const { Box, loadGLTF } = window.planarMirror;
      const element = document.querySelector('planar-mirror')!;
      for (const object of [...element.scene.objects]) element.scene.remove(object);
      const object = kind === 'box' ? new Box({ width: 1, height: 0.8, depth: 0.6, color: '#c06030', position: [0, 0.6, 0] }) : await loadGLTF('/models/non-indexed.glb');
      for (let k = 0; k < 3; k++) object.scale[k] = scale[k];
      element.scene.add(object);
    },
    [kind, scale] as const,
  );
  return readPixels(page);
}

for (const kind of ['box', 'gltf'] as const) {
  test(`a mirrored ${kind === 'box' ? 'MeshObject' : 'glTF model'} keeps its front faces (view, floor mirror, shadow)`, async ({ page }) => {
    const problems = await openBlankPage(page);
    await mountElement(page, VIEW);
    const plain = await frameWith(page, kind, [1, 1, 1]);
    let object = 0;
    for (let i = 0; i < plain.data.length; i += 4) if (Math.max(plain.data[i], plain.data[i + 1], plain.data[i + 2]) - Math.min(plain.data[i], plain.data[i + 1], plain.data[i + 2]) > 40) object++;
    expect(object, 'coloured pixels of the object and its reflection').toBeGreaterThan(800);
    for (const scale of [[-1, 1, 1], [1, 1, -1]] as [number, number, number][]) {
      const mirrored = await frameWith(page, kind, scale);
      // Vertices placed by a different matrix: last-bit differences at edges only.
      expect(differingPixels(plain, mirrored, 24), `pixels that differ, scale ${scale.join(' ')}`).toBeLessThan(plain.width * plain.height * 0.004);
    }
    // Two mirrorings are a turn: the winding is kept (and the frame is the same again).
    const twice = await frameWith(page, kind, [-1, 1, -1]);
    expect(differingPixels(plain, twice, 24), 'pixels that differ, scale -1 1 -1').toBeLessThan(plain.width * plain.height * 0.004);
    expect(problems).toEqual([]);
  });
}
