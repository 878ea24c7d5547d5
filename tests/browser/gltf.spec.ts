import { expect, test, type Page } from '@playwright/test';
import {
  countPixels, differingPixels, isRed, luminance, mountElement, openBlankPage, pixelAt, readPixels,
  ScreenProjector, type Pixels,
} from './helpers/element-page';

// loadGLTF (#11) in the element: the committed fixtures (scripts/make-gltf-fixtures.mjs) on a
// floor mirror, where they should be, textured, reflected, shadowed, and the broken files
// refused with their errors while the element goes on drawing. Screenshots: test-results/gltf-*.png.

type Vec3 = [number, number, number];
const BACKGROUND = 0x20;

/** Mounts the element (no preset, the floor mirror) and adds the model at `url`; returns its world bounds. */
async function showModel(page: Page, url: string, orbit: Vec3, target: Vec3, extra = 'disable-shadows'): Promise<{ min: Vec3; max: Vec3 }> {
  await mountElement(page, `background="#202020" paused preset="none" alpha="0.2" camera-orbit="${orbit.join(' ')}" camera-target="${target.join(' ')}" ${extra}`);
  return page.evaluate(async (url) => {
    const model = await window.planarMirror.loadGLTF(url);
    (window as unknown as { model: typeof model }).model = model;
    const element = document.querySelector('planar-mirror')!;
    element.scene.add(model);
    element.requestRender();
    return model.worldBounds() as { min: [number, number, number]; max: [number, number, number] };
  }, url);
}

/** The screen rectangle (x0, y0, x1, y1) of a box's eight corners, grown by `margin` pixels. */
function screenRect(projector: ScreenProjector, { min, max }: { min: Vec3; max: Vec3 }, margin: number): [number, number, number, number] {
  const xs: number[] = [];
  const ys: number[] = [];
  for (const x of [min[0], max[0]]) for (const y of [min[1], max[1]]) for (const z of [min[2], max[2]]) {
    const [sx, sy] = projector.project([x, y, z]);
    xs.push(sx);
    ys.push(sy);
  }
  return [Math.min(...xs) - margin, Math.min(...ys) - margin, Math.max(...xs) + margin, Math.max(...ys) + margin];
}

const inside = (rect: number[], x: number, y: number) => x >= rect[0] && x <= rect[2] && y >= rect[1] && y <= rect[3];
const mirrored = ({ min, max }: { min: Vec3; max: Vec3 }) => ({ min: [min[0], -max[1], min[2]] as Vec3, max: [max[0], -min[1], max[2]] as Vec3 });

async function screenshot(page: Page, name: string): Promise<void> {
  await page.locator('planar-mirror').screenshot({ path: `test-results/gltf-${name}.png` });
}

const FIXTURES: [string, string][] = [
  ['textured box', '/models/textured-box.glb'],
  ['hierarchy', '/models/hierarchy.glb'],
  ['non-indexed pyramid', '/models/non-indexed.glb'],
  ['vertex colours', '/models/vertex-colors.glb'],
  ['alpha mask', '/models/alpha-mask.glb'],
  ['Draco box', '/models/textured-box-draco.glb'],
  ['meshopt box', '/models/textured-box-meshopt.glb'],
  ['.gltf with external .bin and .png', '/models/external/textured-box.gltf'],
];

test('each fixture renders inside its projected bounds and their mirror image, nowhere else', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = await openBlankPage(page);
  const orbit: Vec3 = [25, 20, 7];
  const target: Vec3 = [0, 0.3, 0];
  const projector = new ScreenProjector(orbit, target);
  await mountElement(page, `background="#202020" paused preset="none" alpha="0.2" disable-shadows camera-orbit="${orbit.join(' ')}" camera-target="${target.join(' ')}"`);
  const empty = await readPixels(page);
  for (const [name, url] of FIXTURES) {
    const bounds = await showModel(page, url, orbit, target);
    const pixels = await readPixels(page);
    await screenshot(page, name.replace(/\W+/g, '-'));
    const direct = screenRect(projector, bounds, 2);
    const reflected = screenRect(projector, mirrored(bounds), 2);
    const changed = (where: (x: number, y: number) => boolean) => differingPixels(pixels, empty, 6, where);
    expect(changed((x, y) => inside(direct, x, y)), `${name}: changed pixels in its bounds`).toBeGreaterThan(40);
    expect(changed((x, y) => inside(reflected, x, y) && !inside(direct, x, y)), `${name}: changed pixels in its reflection`).toBeGreaterThan(10);
    expect(changed((x, y) => !inside(direct, x, y) && !inside(reflected, x, y)), `${name}: changed pixels elsewhere`).toBe(0);
  }
  expect(problems).toEqual([]);
});

const isRedPixel = (p: [number, number, number]) => isRed(p);
const isBlue = ([r, g, b]: [number, number, number]) => b > 60 && b > 2 * r + 20 && b > g + 30;

test("the textured box's asymmetric texture shows upright on its front face and upside down in the floor mirror", async ({ page }) => {
  const problems = await openBlankPage(page);
  const orbit: Vec3 = [0, 12, 4];
  const target: Vec3 = [0, 0.2, 0];
  await showModel(page, '/models/textured-box.glb', orbit, target);
  const pixels = await readPixels(page);
  await screenshot(page, 'texture-mirrored');
  const projector = new ScreenProjector(orbit, target);
  // The front face (z = 0.5) spans y 0.25..1.25; its mirror image y -1.25..-0.25.
  const face = (y0: number, y1: number) => screenRect(projector, { min: [-0.5, y0, 0.5], max: [0.5, y1, 0.5] }, -2);
  const count = (rect: number[], test: (p: [number, number, number]) => boolean, upper: boolean) => {
    const middle = (rect[1] + rect[3]) / 2;
    return countPixels(pixels, test, (x, y) => inside(rect, x, y) && (upper ? y < middle : y > middle));
  };
  const front = face(0.25, 1.25);
  const image = face(-1.25, -0.25);
  // Red is the image's top-left quadrant, blue its bottom-left.
  expect(count(front, isRedPixel, true)).toBeGreaterThan(20);
  expect(count(front, isRedPixel, false)).toBe(0);
  expect(count(front, isBlue, false)).toBeGreaterThan(20);
  expect(count(front, isBlue, true)).toBe(0);
  expect(count(image, isRedPixel, false)).toBeGreaterThan(10);
  expect(count(image, isRedPixel, true)).toBe(0);
  expect(count(image, isBlue, true)).toBeGreaterThan(10);
  expect(count(image, isBlue, false)).toBe(0);
  // Left stays left in a floor mirror: red is in the left half of both.
  const leftHalf = (rect: number[]) => (x: number, y: number) => inside(rect, x, y) && x < (rect[0] + rect[2]) / 2;
  expect(countPixels(pixels, isRedPixel, (x, y) => inside(front, x, y) && !leftHalf(front)(x, y))).toBe(0);
  expect(countPixels(pixels, isRedPixel, (x, y) => inside(image, x, y) && !leftHalf(image)(x, y))).toBe(0);
  expect(problems).toEqual([]);
});

test("a model's shadow falls on the mirror floor", async ({ page }) => {
  const problems = await openBlankPage(page);
  const orbit: Vec3 = [0, 35, 5];
  const target: Vec3 = [0.5, 0.3, 0];
  // The sun from -x and above: the box's shadow lies on the floor at x 0.5..1.1.
  await showModel(page, '/models/textured-box.glb', orbit, target, 'sun-direction="-4 8 0" alpha="0.7"');
  const withShadow = await readPixels(page);
  await screenshot(page, 'shadow');
  await page.evaluate(() => {
    (window as unknown as { model: { castsShadow: boolean } }).model.castsShadow = false;
    document.querySelector('planar-mirror')!.requestRender();
  });
  const without = await readPixels(page);
  const projector = new ScreenProjector(orbit, target);
  const shadowRect = screenRect(projector, { min: [0.6, 0, -0.4], max: [1.0, 0, 0.4] }, 0);
  const farRect = screenRect(projector, { min: [-2.5, 0, -0.4], max: [-1.5, 0, 0.4] }, 0);
  const darker = (where: (x: number, y: number) => boolean) =>
    countPixels(withShadow, () => true, (x, y) => where(x, y) && luminance(pixelAt(without, x, y)) - luminance(pixelAt(withShadow, x, y)) > 8);
  expect(darker((x, y) => inside(shadowRect, x, y))).toBeGreaterThan(20);
  expect(darker((x, y) => inside(farRect, x, y))).toBe(0);
  expect(problems).toEqual([]);
});

test("the hierarchy's child sits where its parent's rotation and scale put it", async ({ page }) => {
  const problems = await openBlankPage(page);
  const orbit: Vec3 = [90, 20, 7];
  const target: Vec3 = [0, 0.5, 0];
  await showModel(page, '/models/hierarchy.glb', orbit, target);
  const pixels = await readPixels(page);
  await screenshot(page, 'hierarchy');
  const projector = new ScreenProjector(orbit, target);
  const near = (point: Vec3, radius: number) => {
    const [cx, cy] = projector.project(point);
    return (x: number, y: number) => Math.hypot(x - cx, y - cy) <= radius;
  };
  // The red child: at (0, 0.5, -1.5) by its transforms; at (1.5, 0.5, 0) if the rotation were lost.
  expect(countPixels(pixels, isRedPixel, near([0, 0.5, -1.5], 4))).toBeGreaterThan(15);
  expect(countPixels(pixels, isRedPixel, near([1.5, 0.5, 0], 6))).toBe(0);
  expect(countPixels(pixels, isRedPixel, (x, y) => !near([0, 0.5, -1.5], 9)(x, y) && !near([0, -0.5, -1.5], 9)(x, y))).toBe(0);
  expect(problems).toEqual([]);
});

test('the Draco and meshopt boxes look like the uncompressed one', async ({ page }) => {
  const problems = await openBlankPage(page);
  const orbit: Vec3 = [30, 20, 4];
  const target: Vec3 = [0, 0.3, 0];
  const frames: Pixels[] = [];
  for (const url of ['/models/textured-box.glb', '/models/textured-box-draco.glb', '/models/textured-box-meshopt.glb']) {
    await showModel(page, url, orbit, target);
    frames.push(await readPixels(page));
  }
  const [plain, dracoFrame, meshoptFrame] = frames;
  const covered = countPixels(plain, ([r, g, b]) => Math.max(Math.abs(r - BACKGROUND), Math.abs(g - BACKGROUND), Math.abs(b - BACKGROUND)) > 6);
  expect(covered).toBeGreaterThan(1000);
  // Quantized positions move an edge by a fraction of a pixel: a few edge pixels differ.
  expect(differingPixels(dracoFrame, plain, 24)).toBeLessThanOrEqual(12);
  expect(differingPixels(meshoptFrame, plain, 24)).toBeLessThanOrEqual(12);
  expect(problems).toEqual([]);
});

const BAD: [string, string, RegExp][] = [
  ['malformed JSON', '/tests/fixtures/gltf/malformed.gltf', /malformed\.gltf" is not valid JSON/],
  ['a truncated GLB', '/tests/fixtures/gltf/truncated.glb', /truncated\.glb": truncated GLB: its header says 2144 bytes, 1072 arrived/],
  ['a buffer that 404s', '/tests/fixtures/gltf/missing-buffer.gltf', /missing-buffer\.gltf": "missing\.bin": (could not fetch it: HTTP 404|it answered with an HTML page)/],
  ['an image that 404s', '/tests/fixtures/gltf/missing-image.gltf', /missing-image\.gltf": "missing\.png": (could not fetch it: HTTP 404|it answered with an HTML page)/],
  ['an accessor that overruns its buffer', '/tests/fixtures/gltf/overrun.gltf', /overrun\.gltf": accessors\[0\] overruns its buffer/],
  ['an index out of range', '/tests/fixtures/gltf/index-out-of-range.gltf', /index 5 \(at 2\) names no vertex \(there are 3\)/],
  ['NaN positions', '/tests/fixtures/gltf/nan-positions.gltf', /POSITION of vertex 1 is not finite \(NaN\)/],
  ['an unsupported required extension', '/tests/fixtures/gltf/unsupported-extension.gltf', /requires the extension "EXT_lights_image_based"/],
  ['a file over maxBytes', '/models/textured-box.glb?limit', /over the 1000-byte limit \(maxBytes\)|past 1000 bytes \(maxBytes\)/],
];

test('each bad file is refused with its name and problem, and the element goes on drawing the same frame', async ({ page }) => {
  const problems = await openBlankPage(page);
  const orbit: Vec3 = [25, 20, 6];
  const target: Vec3 = [0, 0.3, 0];
  await showModel(page, '/models/textured-box.glb', orbit, target);
  const before = await readPixels(page);
  const results = await page.evaluate(async (bad) => {
    const messages: string[] = [];
    for (const [, url] of bad) {
      try {
        await window.planarMirror.loadGLTF(url, url.endsWith('?limit') ? { maxBytes: 1000 } : {});
        messages.push('loaded');
      } catch (error) {
        messages.push(`${(error as Error).name}: ${(error as Error).message}`);
      }
    }
    const element = document.querySelector('planar-mirror')!;
    const decoders = performance.getEntriesByType('resource').map((r) => r.name).filter((name) => /draco|meshopt/.test(name));
    return { messages, objects: element.scene.objects.length, decoders };
  }, BAD.map(([name, url]) => [name, url] as const));
  BAD.forEach(([name, url], i) => {
    expect(results.messages[i], name).toMatch(/^PlanarMirrorError: planar-mirror: /);
    expect(results.messages[i], name).toContain(url.replace('?limit', ''));
    expect(results.messages[i], name).toMatch(BAD[i][2]);
  });
  expect(results.objects).toBe(1);
  // No file here is compressed: neither decoder was fetched.
  expect(results.decoders).toEqual([]);
  const after = await readPixels(page);
  expect(differingPixels(after, before, 0)).toBe(0);
  // The dev server answers missing files with its HTML page; a real 404 would be logged by the
  // browser as a failed request, which is the only console error allowed here.
  expect(problems.filter((p) => !p.includes('404'))).toEqual([]);
});
