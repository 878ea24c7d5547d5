import { expect, test, type Page } from '@playwright/test';
import { mountElement, openBlankPage, pixelAt, readPixels, ScreenProjector } from './helpers/element-page';

// Base colour textures (#10): loadTexture, the material's `map`, texture coordinates on the
// built-in shapes, and the texture freed with its object.

const ORBIT: [number, number, number] = [0, 15, 7];
const TARGET: [number, number, number] = [0, 0.5, 0];

/** A 2 x 2 wall at z = -1 facing the camera, its bottom edge 0.5 above the floor mirror, showing a 64² canvas: red left, blue right, a green band on top. */
async function texturedWall(page: Page): Promise<void> {
  await mountElement(page, `background="#202020" paused preset="none" alpha="0" disable-shadows camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`);
  await page.evaluate(async () => {
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = 64;
    const context = canvas.getContext('2d')!;
    context.fillStyle = '#ff0000';
    context.fillRect(0, 0, 32, 64);
    context.fillStyle = '#0000ff';
    context.fillRect(32, 0, 32, 64);
    context.fillStyle = '#00ff00';
    context.fillRect(0, 0, 64, 16);
    const { Quad, loadTexture } = window.planarMirror;
    const map = await loadTexture(canvas);
    // The quad faces +y; turned 90° about x it faces +z, the image upright.
    const wall = new Quad({ width: 2, height: 2, position: [0, 1.5, -1], rotation: [Math.PI / 2, 0, 0], color: '#ffffff', roughness: 1, map });
    document.querySelector('planar-mirror')!.scene.add(wall);
  });
}

const red = ([r, g, b]: number[]) => r > g + 60 && r > b + 60;
const blue = ([r, g, b]: number[]) => b > r + 60 && b > g + 40;
const green = ([r, g, b]: number[]) => g > r + 60 && g > b + 60;

test('a texture with an asymmetric pattern shows on the object, and mirrored in its reflection', async ({ page }) => {
  const problems = await openBlankPage(page);
  await texturedWall(page);
  const pixels = await readPixels(page);
  const projector = new ScreenProjector(ORBIT, TARGET);
  const at = (point: [number, number, number]) => {
    const [x, y] = projector.project(point);
    return pixelAt(pixels, x, y);
  };
  // The wall spans y 0.5..2.5; the band is its top quarter (y 2..2.5).
  const checks: [string, [number, number, number], (rgb: number[]) => boolean][] = [
    ['left half', [-0.5, 1.2, -1], red],
    ['right half', [0.5, 1.2, -1], blue],
    ['top band', [0, 2.25, -1], green],
    // The floor mirror (y = 0) shows it upside down: the band at the bottom, left still left.
    ['reflected left half', [-0.5, -1.2, -1], red],
    ['reflected right half', [0.5, -1.2, -1], blue],
    ['reflected band', [0, -2.25, -1], green],
  ];
  for (const [name, point, test] of checks) expect(test(at(point)), `${name} at ${point}: ${at(point)}`).toBe(true);
  expect(problems).toEqual([]);
});

test("an object's texture is freed with it; loadTexture and map refuse bad input with errors that name it", async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'paused preset="none" disable-shadows');
  // The dev server answers unknown paths with its index page: a real 404 for this one.
  await page.route('**/textures/missing.png', (route) => route.fulfill({ status: 404, body: 'not found' }));
  const result = await page.evaluate(async () => {
    const { Box, Texture, loadTexture } = window.planarMirror;
    const element = document.querySelector('planar-mirror')!;
    const live = () => window.planarMirrorDebug()!.live;
    const canvas = document.createElement('canvas');
    canvas.width = 8;
    canvas.height = 4;
    // The lit program's variants compile on first use (issue #30), and a textured draw runs
    // another variant than a bare one (#26): one textured box drawn and taken away first (its
    // texture freed with it), so that the counts are the box's and its texture's alone.
    const warm = new Box({ map: await loadTexture(canvas.toDataURL('image/png')) });
    element.scene.add(warm);
    element.toDataURL();
    element.scene.remove(warm);
    element.toDataURL();
    const baseline = live();
    const map = await loadTexture(canvas.toDataURL('image/png'));
    const box = new Box({ map });
    element.scene.add(box);
    element.toDataURL();
    const withBox = live();
    element.scene.remove(box);
    element.toDataURL();
    const removed = live();
    const failure = async (run: () => unknown) => {
      try {
        await run();
        return 'no error';
      } catch (error) {
        return String(error);
      }
    };
    return {
      size: [map.width, map.height],
      baseline,
      withBox,
      removed,
      missing: await failure(() => loadTexture('/textures/missing.png')),
      notImage: await failure(() => loadTexture('/models/pyramid.obj')),
      badWrap: await failure(() => new Texture(canvas, { wrap: 'tile' as 'repeat' })),
      empty: await failure(() => new Texture(new OffscreenCanvas(0, 0))),
      badMap: await failure(() => new Box({ map: 'wood.png' as unknown as InstanceType<typeof Texture> })),
      glError: window.planarMirrorDebug()!.gl.getError(),
    };
  });
  expect(result.size).toEqual([8, 4]);
  // A box: a vertex array and four buffers (positions, normals, uvs, indices); its texture: 1.
  expect(result.withBox - result.baseline, 'GPU objects of the box and its texture').toBe(6);
  expect(result.removed, 'all freed with the object').toBe(result.baseline);
  expect(result.missing).toMatch(/PlanarMirrorError: .*loadTexture: "\/textures\/missing.png": could not fetch it: HTTP 404/);
  // Refused from its first bytes: no decoder is asked.
  expect(result.notImage).toMatch(/loadTexture: "\/models\/pyramid.obj" \(\d+ bytes\) is not a PNG, JPEG, WebP, AVIF, GIF or BMP image whose size can be read from its header/);
  expect(result.badWrap).toMatch(/texture wrap "tile" is not one of "repeat", "clamp", "mirror"/);
  expect(result.empty).toMatch(/a texture image must have pixels/);
  expect(result.badMap).toMatch(/map must be a Texture/);
  expect(result.glError).toBe(0);
  expect(problems.filter((p) => !p.includes('404'))).toEqual([]);
});

test("alphaMode 'mask' cuts holes where the map's alpha is below the cutoff, in the reflection too; 'blend' sees through, far to near", async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, `background="#4080c0" paused preset="none" alpha="0" disable-shadows camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`);
  const projector = new ScreenProjector(ORBIT, TARGET);
  const colours = await page.evaluate(async () => {
    // Left half transparent, right half opaque white.
    const canvas = document.createElement('canvas');
    canvas.width = canvas.height = 64;
    const context = canvas.getContext('2d')!;
    context.fillStyle = '#ffffff';
    context.fillRect(32, 0, 32, 64);
    const { Quad, loadTexture } = window.planarMirror;
    const map = await loadTexture(canvas);
    const element = document.querySelector('planar-mirror')!;
    const wall = (alphaMode: 'mask' | 'opaque') =>
      new Quad({ width: 2, height: 2, position: [0, 1.5, -1], rotation: [Math.PI / 2, 0, 0], color: '#ffffff', roughness: 1, map, alphaMode });
    const frames: Record<string, string> = {};
    for (const mode of ['mask', 'opaque'] as const) {
      const object = wall(mode);
      element.scene.add(object);
      frames[mode] = element.toDataURL();
      element.scene.remove(object);
    }
    return frames;
  });
  const decode = async (url: string) =>
    page.evaluate(async (url) => {
      const image = new Image();
      image.src = url;
      await image.decode();
      const canvas = new OffscreenCanvas(image.width, image.height);
      const context = canvas.getContext('2d')!;
      context.drawImage(image, 0, 0);
      return { width: image.width, height: image.height, data: Array.from(context.getImageData(0, 0, image.width, image.height).data) };
    }, url);
  const mask = await decode(colours.mask);
  const opaque = await decode(colours.opaque);
  // #4080c0 = (64, 128, 192).
  const sky = ([r, g, b]: number[]) => b > r + 60 && Math.abs(r - 64) < 12 && Math.abs(g - 128) < 12;
  const at = (pixels: { width: number; data: number[] }, point: [number, number, number]) => {
    const [x, y] = projector.project(point);
    const i = (Math.round(y) * pixels.width + Math.round(x)) * 4;
    return pixels.data.slice(i, i + 3);
  };
  for (const [name, point] of [['hole', [-0.5, 1.5, -1]], ['reflected hole', [-0.5, -1.5, -1]]] as [string, [number, number, number]][]) {
    expect(sky(at(mask, point)), `mask, ${name}: the background ${at(mask, point)}`).toBe(true);
    expect(sky(at(opaque, point)), `opaque, ${name}: the wall ${at(opaque, point)}`).toBe(false);
  }
  for (const point of [[0.5, 1.5, -1], [0.5, -1.5, -1]] as [number, number, number][]) {
    const [r, g, b] = at(mask, point);
    expect(Math.min(r, g, b), `the kept half at ${point}: ${[r, g, b]}`).toBeGreaterThan(150);
  }

  // Blend: two half-opaque boxes, red behind green, in either order in the scene: the same
  // image (drawn far to near), and over the transparent page the canvas's alpha is their cover.
  const blended = await page.evaluate(async () => {
    const { Box } = window.planarMirror;
    const element = document.querySelector('planar-mirror')!;
    element.setAttribute('background', 'transparent');
    const far = new Box({ width: 1.5, height: 1, depth: 0.2, position: [0, 1.5, -2], color: '#ff0000', opacity: 0.5, roughness: 1 });
    const near = new Box({ width: 1, height: 1, depth: 0.2, position: [0, 1.5, 0], color: '#00ff00', opacity: 0.5, roughness: 1 });
    element.scene.clear().add(far).add(near);
    const farFirst = element.toDataURL();
    element.scene.clear().add(near).add(far);
    const nearFirst = element.toDataURL();
    return { farFirst, nearFirst, modes: [far.material.alphaMode, near.material.alphaMode] };
  });
  expect(blended.modes).toEqual(['blend', 'blend']);
  const a = await decode(blended.farFirst);
  const b = await decode(blended.nearFirst);
  let differing = 0;
  for (let i = 0; i < a.data.length; i++) if (Math.abs(a.data[i] - b.data[i]) > 2) differing++;
  expect(differing, 'channel values differing between the two scene orders').toBe(0);
  const [x, y] = projector.project([0, 1.5, 0]);
  const i = (Math.round(y) * a.width + Math.round(x)) * 4;
  // Green over red, each half covering: alpha 1 - 0.5 · 0.5 = 0.75 of 255, green leading.
  expect(Math.abs(a.data[i + 3] - 191), `alpha where both cover: ${a.data[i + 3]}`).toBeLessThan(6);
  expect(a.data[i + 1], `green over red: ${a.data.slice(i, i + 4)}`).toBeGreaterThan(a.data[i]);
  expect(problems).toEqual([]);
});

test('vertex colours multiply the base colour, in the main view and the reflection', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, `background="#202020" paused preset="none" alpha="0" disable-shadows camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`);
  await page.evaluate(() => {
    const { Mesh } = window.planarMirror;
    // A 2 x 2 wall at z = -1, y 0.5..2.5, facing +z: red corners on the left, green on the right.
    const positions = [-1, 0.5, -1, 1, 0.5, -1, 1, 2.5, -1, -1, 2.5, -1];
    const colors = [1, 0, 0, 0, 1, 0, 0, 1, 0, 1, 0, 0];
    const wall = new Mesh({ positions, indices: [0, 1, 2, 0, 2, 3], colors }, { color: '#ffffff', roughness: 1 });
    document.querySelector('planar-mirror')!.scene.add(wall);
  });
  const pixels = await readPixels(page);
  const projector = new ScreenProjector(ORBIT, TARGET);
  const at = (point: [number, number, number]) => {
    const [x, y] = projector.project(point);
    return pixelAt(pixels, x, y);
  };
  for (const y of [1.5, -1.5]) {
    expect(red(at([-0.8, y, -1])), `left at y ${y}: ${at([-0.8, y, -1])}`).toBe(true);
    expect(green(at([0.8, y, -1])), `right at y ${y}: ${at([0.8, y, -1])}`).toBe(true);
  }
  expect(problems).toEqual([]);
});
