import { expect, test, type Page } from '@playwright/test';
import { differingPixels, luminance, mountElement, openBlankPage, pixelAt, readPixels, ScreenProjector, type Pixels } from './helpers/element-page';

// The material's other textures (#10): metalness-roughness, normal, occlusion and emissive maps,
// texture coordinate sets and transforms, double-sided materials, alpha-mask shadows, unlit.

const ORBIT: [number, number, number] = [0, 15, 7];
const TARGET: [number, number, number] = [0, 0.5, 0];
const LOOK = 'background="#202020" paused preset="none" alpha="0" disable-shadows';

/** A rectangle of a 64² texture canvas: x, y, width, height, CSS colour. */
type Rect = [number, number, number, number, string];
type Slot = 'map' | 'metalnessRoughnessMap' | 'normalMap' | 'occlusionMap' | 'emissiveMap';

/**
 * Adds a 2 x 2 wall at z = -1 facing the camera (its bottom edge 0.5 above the floor mirror),
 * with a 64² canvas painted with `rects` as its `slot` texture and the other options given.
 */
async function addWall(page: Page, slot: Slot | null, rects: Rect[], options: Record<string, unknown>, texture: Record<string, unknown> = {}): Promise<void> {
  await page.evaluate(
    async ([slot, rects, options, textureOptions]) => {
      const { Quad, loadTexture } = window.planarMirror;
      const wall: Record<string, unknown> = { width: 2, height: 2, position: [0, 1.5, -1], rotation: [Math.PI / 2, 0, 0], ...options };
      if (slot !== null) {
        const canvas = document.createElement('canvas');
        canvas.width = canvas.height = 64;
        const context = canvas.getContext('2d')!;
        for (const [x, y, w, h, colour] of rects) {
          context.fillStyle = colour;
          context.fillRect(x, y, w, h);
        }
        wall[slot] = await loadTexture(canvas, textureOptions);
      }
      document.querySelector('planar-mirror')!.scene.add(new Quad(wall));
    },
    [slot, rects, options, texture] as const,
  );
}

function sampler(pixels: Pixels): (point: [number, number, number]) => [number, number, number] {
  const projector = new ScreenProjector(ORBIT, TARGET);
  return (point) => {
    const [x, y] = projector.project(point);
    return pixelAt(pixels, x, y);
  };
}

// Normal-map texels for a normal tilted 45° along the tangent (+u), against it, along the
// bitangent ("up" the image, +Y) and against it: n * 0.5 + 0.5 per channel.
const TILT_RIGHT = 'rgb(218 128 218)';
const TILT_LEFT = 'rgb(37 128 218)';
const TILT_UP = 'rgb(128 218 218)';
const TILT_DOWN = 'rgb(128 37 218)';
// Top half: up / down; bottom half: right / left.
const TILTS: Rect[] = [
  [0, 0, 32, 32, TILT_UP],
  [32, 0, 32, 32, TILT_DOWN],
  [0, 32, 32, 32, TILT_RIGHT],
  [32, 32, 32, 32, TILT_LEFT],
];
// Wall points (world) inside each quadrant, and their images in the floor mirror (y = 0).
const TOP_LEFT: [number, number, number] = [-0.5, 2.0, -1];
const TOP_RIGHT: [number, number, number] = [0.5, 2.0, -1];
const BOTTOM_LEFT: [number, number, number] = [-0.5, 1.0, -1];
const BOTTOM_RIGHT: [number, number, number] = [0.5, 1.0, -1];
const mirrored = ([x, y, z]: [number, number, number]): [number, number, number] => [x, -y, z];

test('a normal map bends the light in its tangent frame, the same way in the reflection', async ({ page }) => {
  const problems = await openBlankPage(page);
  // The sun up, right and in front: normals tilted up or right face it, down or left turn away.
  await mountElement(page, `${LOOK} environment-intensity="0" sun-direction="1 1 1" camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`);
  await addWall(page, 'normalMap', TILTS, { color: '#ffffff', roughness: 1 }, { colorSpace: 'linear' });
  const at = sampler(await readPixels(page));
  const report = (name: string, a: [number, number, number], b: [number, number, number]) => `${name}: ${a} vs ${b}`;
  for (const [name, view] of [['direct', (p: [number, number, number]) => p], ['reflected', mirrored]] as const) {
    const up = luminance(at(view(TOP_LEFT)));
    const down = luminance(at(view(TOP_RIGHT)));
    const right = luminance(at(view(BOTTOM_LEFT)));
    const left = luminance(at(view(BOTTOM_RIGHT)));
    expect(up - down, report(`${name} up vs down`, at(view(TOP_LEFT)), at(view(TOP_RIGHT)))).toBeGreaterThan(40);
    expect(right - left, report(`${name} right vs left`, at(view(BOTTOM_LEFT)), at(view(BOTTOM_RIGHT)))).toBeGreaterThan(40);
  }
  // normalScale 0 flattens the map: the four quadrants shade alike.
  await page.evaluate(() => {
    const wall = document.querySelector('planar-mirror')!.scene.objects[0] as InstanceType<typeof window.planarMirror.Quad>;
    wall.material.normalScale = 0;
  });
  const flat = sampler(await readPixels(page));
  const values = [TOP_LEFT, TOP_RIGHT, BOTTOM_LEFT, BOTTOM_RIGHT].map((p) => luminance(flat(p)));
  expect(Math.max(...values) - Math.min(...values), `flat: ${values}`).toBeLessThan(12);
  expect(problems).toEqual([]);
});

test("the metalness-roughness map's B channel is the metalness and G the roughness", async ({ page }) => {
  const problems = await openBlankPage(page);
  const attributes = `${LOOK} sun-direction="0.3 0.5 1" camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`;
  await mountElement(page, attributes);
  // Left: B 0 (a dielectric), G 255 (rough). Right: B 255 (a metal), G 77 (roughness 0.3).
  const map: Rect[] = [[0, 0, 32, 64, 'rgb(0 255 0)'], [32, 0, 32, 64, 'rgb(0 77 255)']];
  await addWall(page, 'metalnessRoughnessMap', map, { color: '#4080ff', metalness: 1, roughness: 1 }, { colorSpace: 'linear' });
  const mapped = sampler(await readPixels(page));
  // The same wall with the factors the map stands for, one half at a time.
  const plain = async (metalness: number, roughness: number) => {
    await mountElement(page, attributes);
    await addWall(page, null, [], { color: '#4080ff', metalness, roughness });
    return sampler(await readPixels(page));
  };
  const dielectric = await plain(0, 1);
  const metal = await plain(1, 0.3);
  const left: [number, number, number] = [-0.5, 1.5, -1];
  const right: [number, number, number] = [0.5, 1.5, -1];
  const distance = (a: number[], b: number[]) => Math.max(...a.map((v, i) => Math.abs(v - b[i])));
  expect(distance(mapped(left), dielectric(left)), `left ${mapped(left)} vs dielectric ${dielectric(left)}`).toBeLessThanOrEqual(8);
  expect(distance(mapped(right), metal(right)), `right ${mapped(right)} vs metal ${metal(right)}`).toBeLessThanOrEqual(8);
  // The two materials look clearly different, so the comparison above can fail.
  expect(distance(dielectric(left), metal(left))).toBeGreaterThan(30);
  expect(problems).toEqual([]);
});

test('the occlusion map darkens the environment light by its strength; the emissive map glows', async ({ page }) => {
  const problems = await openBlankPage(page);
  const attributes = `${LOOK} sun-intensity="0" camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`;
  const halves: Rect[] = [[0, 0, 32, 64, '#000000'], [32, 0, 32, 64, '#ffffff']];
  const left: [number, number, number] = [-0.5, 1.5, -1];
  const right: [number, number, number] = [0.5, 1.5, -1];
  await mountElement(page, attributes);
  await addWall(page, 'occlusionMap', halves, { color: '#ffffff', roughness: 1 }, { colorSpace: 'linear' });
  let at = sampler(await readPixels(page));
  expect(luminance(at(left)), `occluded ${at(left)}`).toBeLessThan(8);
  expect(luminance(at(right)), `open ${at(right)}`).toBeGreaterThan(100);
  await page.evaluate(() => {
    const wall = document.querySelector('planar-mirror')!.scene.objects[0] as InstanceType<typeof window.planarMirror.Quad>;
    wall.material.occlusionStrength = 0.5;
  });
  at = sampler(await readPixels(page));
  const half = luminance(at(left)) / luminance(at(right));
  expect(half, `strength 0.5: ${at(left)} vs ${at(right)}`).toBeGreaterThan(0.5);
  expect(half).toBeLessThan(0.9);

  // Emissive: no light at all, only what the map lets glow (its right half), in the mirror too.
  await mountElement(page, `${attributes} environment-intensity="0"`);
  await addWall(page, 'emissiveMap', halves, { color: '#000000', emissive: '#606060' });
  at = sampler(await readPixels(page));
  expect(luminance(at(left)), `dark half ${at(left)}`).toBeLessThan(4);
  const glow = luminance(at(right));
  expect(glow, `glowing half ${at(right)}`).toBeGreaterThan(60);
  expect(luminance(at(mirrored(right))), `reflected glow ${at(mirrored(right))}`).toBeGreaterThan(30);
  await page.evaluate(() => {
    const wall = document.querySelector('planar-mirror')!.scene.objects[0] as InstanceType<typeof window.planarMirror.Quad>;
    wall.material.emissiveIntensity = 2;
  });
  at = sampler(await readPixels(page));
  expect(luminance(at(right)), `emissiveIntensity 2: ${at(right)} vs ${glow}`).toBeGreaterThan(glow + 30);
  expect(problems).toEqual([]);
});

test('a texture reads the uv set and the transform it names (KHR_texture_transform)', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, `${LOOK} camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`);
  const read = async (uvSet: 0 | 1, transform: Record<string, unknown>) => {
    await page.evaluate(
      async ([uvSet, transform]) => {
        const { Mesh, loadTexture } = window.planarMirror;
        const scene = document.querySelector('planar-mirror')!.scene;
        for (const object of [...scene.objects]) scene.remove(object);
        const canvas = document.createElement('canvas');
        canvas.width = canvas.height = 64;
        const context = canvas.getContext('2d')!;
        context.fillStyle = '#ff0000';
        context.fillRect(0, 0, 32, 64);
        context.fillStyle = '#0000ff';
        context.fillRect(32, 0, 32, 64);
        const map = await loadTexture(canvas, { uvSet, ...transform });
        // A wall facing +z: set 0 maps the image upright, set 1 mirrored left to right.
        const positions = [-1, 0.5, -1, 1, 0.5, -1, 1, 2.5, -1, -1, 2.5, -1];
        const uvs = [0, 1, 1, 1, 1, 0, 0, 0];
        const uvs1 = [1, 1, 0, 1, 0, 0, 1, 0];
        scene.add(new Mesh({ positions, normals: [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1], uvs, uvs1, indices: [0, 1, 2, 0, 2, 3] }, { color: '#ffffff', roughness: 1, map }));
      },
      [uvSet, transform] as const,
    );
    const at = sampler(await readPixels(page));
    return [at([-0.5, 1.5, -1]), at([0.5, 1.5, -1])];
  };
  const isRed = ([r, g, b]: number[]) => r > g + 60 && r > b + 60;
  const isBlue = ([r, g, b]: number[]) => b > r + 60 && b > g + 40;
  let [left, right] = await read(0, {});
  expect(isRed(left) && isBlue(right), `set 0: ${left} | ${right}`).toBe(true);
  [left, right] = await read(1, {});
  expect(isBlue(left) && isRed(right), `set 1: ${left} | ${right}`).toBe(true);
  // Offset half the image along u: the halves swap.
  [left, right] = await read(0, { offset: [0.5, 0] });
  expect(isBlue(left) && isRed(right), `offset: ${left} | ${right}`).toBe(true);
  expect(problems).toEqual([]);
});

test('a textured mesh without vertex colours or a normal map shades as one with white vertex colours (its lean variant)', async ({ page }) => {
  const problems = await openBlankPage(page);
  // Shadows on: the lean variant passes the shadow coordinate on as the full one does.
  await mountElement(page, `background="#202020" paused preset="none" alpha="0.5" camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`);
  const draw = async (white: boolean) => {
    await page.evaluate(async (white) => {
      const { Mesh, Sphere, loadTexture } = window.planarMirror;
      const scene = document.querySelector('planar-mirror')!.scene;
      for (const object of [...scene.objects]) scene.remove(object);
      const canvas = document.createElement('canvas');
      canvas.width = canvas.height = 64;
      const context = canvas.getContext('2d')!;
      const gradient = context.createLinearGradient(0, 0, 64, 64);
      gradient.addColorStop(0, '#ff3000');
      gradient.addColorStop(1, '#0060ff');
      context.fillStyle = gradient;
      context.fillRect(0, 0, 64, 64);
      context.fillStyle = '#ffffff';
      context.fillRect(0, 28, 64, 8);
      const map = await loadTexture(canvas);
      const { positions, normals, uvs, indices } = new Sphere({ segments: 24 }).geometry;
      // White vertex colours change no colour but take the variant that passes every input on.
      const colors = white ? new Float32Array((positions.length / 3) * 4).fill(1) : undefined;
      scene.add(new Mesh({ positions, normals, uvs, indices, colors }, { position: [0, 1, 0], roughness: 0.4, map, levelOfDetail: false }));
    }, white);
    return readPixels(page);
  };
  const lean = await draw(false);
  const full = await draw(true);
  const textured = countTextured(lean);
  expect(textured, 'pixels of the textured sphere (and its reflection)').toBeGreaterThan(1500);
  expect(differingPixels(lean, full, 2), 'pixels that differ by more than 2 of 255').toBe(0);
  expect(problems).toEqual([]);
});

/** Pixels far from the #202020 background: the sphere and its reflection. */
function countTextured(pixels: Pixels): number {
  let n = 0;
  for (let i = 0; i < pixels.data.length; i += 4) if (Math.abs(pixels.data[i] - 32) + Math.abs(pixels.data[i + 1] - 32) + Math.abs(pixels.data[i + 2] - 32) > 60) n++;
  return n;
}

test('back faces are culled unless the material is double-sided, in the reflection too', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, `${LOOK} camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`);
  // Turned the other way, the wall shows the camera its back.
  const back = { color: '#ff2020', roughness: 1, rotation: [-Math.PI / 2, 0, 0] };
  await addWall(page, null, [], back);
  let at = sampler(await readPixels(page));
  const isRed = ([r, g, b]: number[]) => r > g + 60 && r > b + 60;
  expect(isRed(at([0, 1.5, -1])), `single-sided ${at([0, 1.5, -1])}`).toBe(false);
  expect(isRed(at([0, -1.5, -1])), `single-sided, reflected ${at([0, -1.5, -1])}`).toBe(false);
  await page.evaluate(() => {
    const wall = document.querySelector('planar-mirror')!.scene.objects[0] as InstanceType<typeof window.planarMirror.Quad>;
    wall.material.doubleSided = true;
  });
  at = sampler(await readPixels(page));
  expect(isRed(at([0, 1.5, -1])), `double-sided ${at([0, 1.5, -1])}`).toBe(true);
  expect(isRed(at([0, -1.5, -1])), `double-sided, reflected ${at([0, -1.5, -1])}`).toBe(true);
  expect(problems).toEqual([]);
});

test("an alpha-masked object's shadow has its holes; an unlit one shows its colour as it is", async ({ page }) => {
  const problems = await openBlankPage(page);
  const orbit: [number, number, number] = [0, 50, 7];
  const projector = new ScreenProjector(orbit, [0, 0, 0]);
  // An opaque white ground, no mirror; a roof at y = 1 whose left half is cut away, the sun
  // from the right and above (light travels towards -x: the roof's shadow falls 1 to the left).
  await mountElement(page, `background="#202020" paused preset="none" plane="none" environment-intensity="0.2" sun-direction="1 1 0" camera-orbit="${orbit.join(' ')}" camera-target="0 0 0"`);
  await page.evaluate(() => {
    const { Box } = window.planarMirror;
    document.querySelector('planar-mirror')!.scene.add(new Box({ width: 8, height: 0.2, depth: 8, position: [0, -0.1, 0], color: '#ffffff', roughness: 1 }));
  });
  await addWall(page, 'map', [[0, 0, 32, 64, 'rgb(255 255 255 / 0)'], [32, 0, 32, 64, '#ffffff']], {
    color: '#3050ff', alphaMode: 'mask', position: [0, 1, 0], rotation: [0, 0, 0], height: 0.6,
  });
  const ground = async () => {
    const pixels = await readPixels(page);
    const [sx, sy] = projector.project([-1.5, 0, 0]);
    const [cx, cy] = projector.project([-0.5, 0, 0]);
    return { underHole: luminance(pixelAt(pixels, sx, sy)), underRoof: luminance(pixelAt(pixels, cx, cy)) };
  };
  const masked = await ground();
  // The roof's right half shades the ground 1 to its left; its cut-away left half does not.
  expect(masked.underHole - masked.underRoof, `ground: ${JSON.stringify(masked)}`).toBeGreaterThan(50);

  // Unlit: the base colour itself (through the tone mapper, which keeps mid colours), unshaded.
  await page.evaluate(() => {
    const scene = document.querySelector('planar-mirror')!.scene;
    const roof = scene.objects[1] as InstanceType<typeof window.planarMirror.Quad>;
    roof.material.alphaMode = 'opaque';
    roof.material.unlit = true;
  });
  const pixels = await readPixels(page);
  const [rx, ry] = projector.project([0.5, 1, 0]);
  const [r, g, b] = pixelAt(pixels, rx, ry);
  // '#3050ff' through PBR Neutral's toe: within a few levels of (48, 80, 255) scaled to its peak.
  expect(b, `unlit ${[r, g, b]}`).toBeGreaterThan(200);
  expect(Math.abs(r / b - 48 / 255), `unlit ${[r, g, b]}`).toBeLessThan(0.08);
  expect(Math.abs(g / b - 80 / 255), `unlit ${[r, g, b]}`).toBeLessThan(0.08);
  expect(problems).toEqual([]);
});
