import { expect, test, type Page } from '@playwright/test';
import { countPixels, differingPixels, isRed, luminance, mountElement, openBlankPage, pixelAt, readPixels, ScreenProjector, type Pixels } from './helpers/element-page';

// Production glTF (#28): the quadrant box (make-gltf-fixtures.mjs) with its texture as KTX2
// (UASTC on each transcode target, ETC1S on the preferred one), WebP and an undecodable AVIF with a PNG fallback (make-production-fixtures.mjs), each
// drawn as the PNG original is, on the model and in the floor mirror; a corrupt KTX2 costs its
// texture, not the model. Screenshots: test-results/production-*.png.

type Vec3 = [number, number, number];
const ORBIT: Vec3 = [0, 12, 4];
const TARGET: Vec3 = [0, 0.2, 0];
const ATTRIBUTES = `background="#202020" paused preset="none" alpha="0.2" disable-shadows camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`;

/** Shows the model at `url` in place of the last one; resolves with the model's problems and the time the load took. */
async function show(page: Page, url: string): Promise<{ problems: string[]; ms: number }> {
  return page.evaluate(async (url) => {
    const element = document.querySelector('planar-mirror')!;
    const start = performance.now();
    const model = await window.planarMirror.loadGLTF(url);
    for (const old of [...element.scene.objects]) element.scene.remove(old);
    element.scene.add(model);
    element.requestRender();
    await new Promise(requestAnimationFrame);
    await new Promise(requestAnimationFrame);
    return { problems: [...model.problems], ms: performance.now() - start };
  }, url);
}

const isBlue = ([r, g, b]: [number, number, number]) => b > 60 && b > 2 * r + 20 && b > g + 30;
const inside = (rect: number[], x: number, y: number) => x >= rect[0] && x <= rect[2] && y >= rect[1] && y <= rect[3];

/** Red top-left and blue bottom-left on the front face, swapped top to bottom in the floor mirror. */
function expectQuadrants(pixels: Pixels, name: string): void {
  const projector = new ScreenProjector(ORBIT, TARGET);
  const face = (y0: number, y1: number) => {
    const [ax, ay] = projector.project([-0.5, y1, 0.5]);
    const [bx, by] = projector.project([0.5, y0, 0.5]);
    return [Math.min(ax, bx) + 2, Math.min(ay, by) + 2, Math.max(ax, bx) - 2, Math.max(ay, by) - 2];
  };
  const count = (rect: number[], test: (p: [number, number, number]) => boolean, upper: boolean) => {
    const middle = (rect[1] + rect[3]) / 2;
    return countPixels(pixels, test, (x, y) => inside(rect, x, y) && (upper ? y < middle : y > middle));
  };
  const front = face(0.25, 1.25);
  const image = face(-1.25, -0.25);
  expect(count(front, isRed, true), `${name}: red in the upper half of the face`).toBeGreaterThan(20);
  expect(count(front, isRed, false), `${name}: red in its lower half`).toBe(0);
  expect(count(front, isBlue, false), `${name}: blue in the lower half of the face`).toBeGreaterThan(20);
  expect(count(image, isRed, false), `${name}: red in the lower half of the reflection`).toBeGreaterThan(10);
  expect(count(image, isRed, true), `${name}: red in its upper half`).toBe(0);
  expect(count(image, isBlue, true), `${name}: blue in the upper half of the reflection`).toBeGreaterThan(10);
}

// The tolerance against the PNG: 12 levels a channel covers ETC2's 5-bit base colours and
// modifiers (the farthest quadrant colour is 2 levels off; filtering between quadrants adds to it).
const TOLERANCE = 12;

test('KTX2 (UASTC on each transcode target, ETC1S), WebP and an AVIF falling back to PNG draw the quadrants as the PNG does, upright and mirrored; a corrupt KTX2 costs its texture only', async ({ page }) => {
  test.setTimeout(90_000);
  const problems = await openBlankPage(page);
  await mountElement(page, ATTRIBUTES);
  await show(page, '/models/textured-box.glb');
  const png = await readPixels(page);
  expectQuadrants(png, 'PNG');
  for (const [name, url] of [['webp', '/models/textured-box-webp.glb'], ['avif-fallback', '/models/textured-box-avif-fallback.glb']]) {
    const shown = await show(page, url);
    expect(shown.problems, name).toEqual([]);
    const pixels = await readPixels(page);
    await page.locator('planar-mirror').screenshot({ path: `test-results/production-${name}.png` });
    expectQuadrants(pixels, name);
    expect(differingPixels(pixels, png, TOLERANCE), `${name}: pixels more than ${TOLERANCE} levels from the PNG box`).toBe(0);
  }
  // Each transcode target this device has: the same picture, its GPU bytes and load time.
  const pngBytes = (await page.evaluate(() => document.querySelector('planar-mirror')!.stats!.textureBytes));
  // RGBA8 with a generated mip chain: 8 x 8 x 4 bytes and a third more.
  expect(pngBytes).toBe(Math.round((8 * 8 * 4 * 4) / 3));
  const available = await page.evaluate(() => {
    const gl = window.planarMirrorDebug()!.gl;
    return { astc: gl.getExtension('WEBGL_compressed_texture_astc') !== null, bc7: gl.getExtension('EXT_texture_compression_bptc') !== null, etc2: gl.getExtension('WEBGL_compressed_texture_etc') !== null, rgba8: true };
  });
  const measured: string[] = [];
  for (const target of ['astc', 'bc7', 'etc2', 'rgba8'] as const) {
    if (!available[target]) {
      measured.push(`${target}: not on this device`);
      continue;
    }
    await page.evaluate(async (target) => {
      const { restrictTranscodeTargets } = await import('/src/gl/compressed-formats.ts' as string) as typeof import('../../src/gl/compressed-formats');
      restrictTranscodeTargets([target]);
    }, target);
    const shown = await show(page, '/models/textured-box-ktx2.glb');
    const pixels = await readPixels(page);
    const bytes = await page.evaluate(() => document.querySelector('planar-mirror')!.stats!.textureBytes);
    const gpuError = await page.evaluate(() => window.planarMirrorDebug()!.gl.getError());
    expect(gpuError, target).toBe(0);
    // Levels 8², 4², 2², 1²: 4 + 1 + 1 + 1 blocks of 16 bytes; RGBA8: 4 bytes a texel.
    expect(bytes, target).toBe(target === 'rgba8' ? (64 + 16 + 4 + 1) * 4 : 7 * 16);
    await page.locator('planar-mirror').screenshot({ path: `test-results/production-ktx2-${target}.png` });
    expectQuadrants(pixels, `KTX2 as ${target}`);
    expect(differingPixels(pixels, png, TOLERANCE), `${target}: pixels off the PNG box`).toBe(0);
    measured.push(`${target}: ${bytes} bytes on the GPU, load and first frame ${shown.ms.toFixed(0)} ms`);
  }
  await page.evaluate(async () => {
    const { restrictTranscodeTargets } = await import('/src/gl/compressed-formats.ts' as string) as typeof import('../../src/gl/compressed-formats');
    restrictTranscodeTargets(null);
  });
  // ETC1S (basisu's encoder), on the target this device prefers for it (ETC2, else BC7, ASTC, RGBA8).
  const etc1s = await show(page, '/models/textured-box-etc1s.glb');
  expect(etc1s.problems, 'etc1s').toEqual([]);
  const etc1sPixels = await readPixels(page);
  const etc1sGPU = await page.evaluate(() => ({ bytes: document.querySelector('planar-mirror')!.stats!.textureBytes, error: window.planarMirrorDebug()!.gl.getError() }));
  expect(etc1sGPU.error, 'etc1s').toBe(0);
  expect([7 * 16, (64 + 16 + 4 + 1) * 4], 'etc1s: a block format or RGBA8').toContain(etc1sGPU.bytes);
  await page.locator('planar-mirror').screenshot({ path: 'test-results/production-ktx2-etc1s.png' });
  expectQuadrants(etc1sPixels, 'KTX2 ETC1S');
  expect(differingPixels(etc1sPixels, png, TOLERANCE), `etc1s: pixels more than ${TOLERANCE} levels from the PNG box`).toBe(0);
  measured.push(`ETC1S: ${etc1sGPU.bytes} bytes on the GPU, load and first frame ${etc1s.ms.toFixed(0)} ms`);
  console.log(`KTX2 box, per target (PNG: ${pngBytes} bytes): ${measured.join('; ')}`);
  // A corrupt KTX2 texture: a model error naming its image; the model still draws, without the texture.
  const url = '/tests/fixtures/gltf/corrupt-ktx2.glb';
  const detail = page.evaluate(() => new Promise<{ type: string; message: string }>((resolve) => {
    document.addEventListener('error', (event) => resolve((event as unknown as CustomEvent).detail), { capture: true, once: true });
  }));
  // A new element on the same page (and context: its programs are compiled already).
  await mountElement(page, `src="${url}" ${ATTRIBUTES}`);
  const error = await detail;
  expect(error.type).toBe('model');
  expect(error.message).toMatch(/image 0 \("quadrants"\) \(KTX2, \d+ bytes\) is not a KTX2 file the Basis Universal transcoder can read .*drawn without it/);
  await page.waitForFunction(() => document.querySelector('planar-mirror')!.model !== null);
  const pixels = await readPixels(page);
  // The box draws in its material's white: no red, but lit pixels on its face.
  expect(countPixels(pixels, isRed)).toBe(0);
  expect(countPixels(pixels, ([r, g, b]) => r > 120 && g > 120 && b > 120)).toBeGreaterThan(200);
  expect(problems).toEqual([]);
});

/**
 * Mounts lights.glb (no sun, a dim environment) with `attributes` and `inner` children, seen
 * from `orbit`, and draws it with the model's lights and then without (model-lights="off"); the
 * first frame is saved as test-results/`screenshot`.png. `gain` is a point's luminance with the
 * lights less without, `brightness` its luminance with them (both over a 5 x 5 pixel patch).
 */
async function withAndWithoutLights(page: Page, screenshot: string, orbit: Vec3, target: Vec3, attributes: string, inner = '') {
  await mountElement(page, `src="/models/lights.glb" ${attributes} background="#000000" paused alpha="0.6" disable-shadows sun-intensity="0" environment-intensity="0.15" camera-orbit="${orbit.join(' ')}" camera-target="${target.join(' ')}"`, inner);
  const lit = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: `test-results/${screenshot}.png` });
  await page.evaluate(async () => {
    document.querySelector('planar-mirror')!.setAttribute('model-lights', 'off');
    await new Promise(requestAnimationFrame);
  });
  const unlit = await readPixels(page);
  const projector = new ScreenProjector(orbit, target);
  const brightness = (point: Vec3) => luminance(meanAround(lit, projector, point, 2));
  return { brightness, gain: (point: Vec3) => brightness(point) - luminance(meanAround(unlit, projector, point, 2)) };
}

/** The mean colour of the pixels within `radius` of where `point` projects. */
function meanAround(pixels: Pixels, projector: ScreenProjector, point: Vec3, radius = 3): [number, number, number] {
  const [cx, cy] = projector.project(point);
  const sum = [0, 0, 0];
  let n = 0;
  for (let y = Math.round(cy - radius); y <= Math.round(cy + radius); y++) {
    for (let x = Math.round(cx - radius); x <= Math.round(cx + radius); x++) {
      const p = pixelAt(pixels, x, y);
      for (let k = 0; k < 3; k++) sum[k] += p[k];
      n++;
    }
  }
  return sum.map((s) => s / n) as [number, number, number];
}

test("variant-name switches the box between three colours in the view and its reflection within one frame; the model's point and spot lights light the floor and the box, also mirrored and on a panel past the recursion limit", async ({ page }) => {
  test.setTimeout(90_000);
  const problems = await openBlankPage(page);
  const orbit: Vec3 = [0, 12, 5];
  await mountElement(page, `src="/models/variants-box.glb" background="#202020" paused alpha="0.2" disable-shadows camera-orbit="${orbit.join(' ')}" camera-target="0 0.2 0"`);
  const info = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const bounds = element.model!.worldBounds();
    return { available: element.availableVariants, variants: [...element.model!.variants], min: [...bounds.min], max: [...bounds.max] };
  });
  expect(info.available).toEqual(['crimson', 'emerald', 'sapphire']);
  expect(info.variants).toEqual(info.available);
  const projector = new ScreenProjector(orbit, [0, 0.2, 0]);
  const middle = (info.min[1] + info.max[1]) / 2;
  const face: Vec3 = [0, middle, info.max[2]];
  // Just under the floor: the top of the face's mirror image, well inside the floor mirror.
  const mirrored: Vec3 = [0, -(info.min[1] + 0.25), info.max[2]];
  const show = async (name: string | null) => page.evaluate(async (name) => {
    const element = document.querySelector('planar-mirror')!;
    if (name === null) element.removeAttribute('variant-name');
    else element.setAttribute('variant-name', name);
    // One frame: the next animation frame draws it (the element's callback runs before this one).
    await new Promise(requestAnimationFrame);
  }, name);
  const dominant = (p: [number, number, number]) => (p[0] > p[1] + 30 && p[0] > p[2] + 30 ? 'red' : p[1] > p[0] + 30 && p[1] > p[2] + 30 ? 'green' : p[2] > p[0] + 30 && p[2] > p[1] + 30 ? 'blue' : 'grey');
  for (const [name, colour] of [['crimson', 'red'], ['emerald', 'green'], ['sapphire', 'blue'], [null, 'grey']] as const) {
    await show(name);
    const pixels = await readPixels(page);
    if (name) await page.locator('planar-mirror').screenshot({ path: `test-results/production-variant-${name}.png` });
    expect(dominant(meanAround(pixels, projector, face)), `${name}: the face`).toBe(colour);
    const reflected = meanAround(pixels, projector, mirrored, 2);
    expect(dominant(reflected), `${name}: its reflection (${reflected.map(Math.round).join(', ')})`).toBe(colour);
  }
  // A name the model lacks: reported, and the variant shown stays.
  const error = await page.evaluate(async () => {
    const element = document.querySelector('planar-mirror')!;
    element.setAttribute('variant-name', 'emerald');
    await new Promise(requestAnimationFrame);
    const detail = new Promise<{ type: string; attribute: string; message: string }>((resolve) => {
      element.addEventListener('error', (event) => resolve((event as CustomEvent).detail), { once: true });
    });
    element.setAttribute('variant-name', 'gold');
    return detail;
  });
  expect(error).toMatchObject({ type: 'attribute', attribute: 'variant-name' });
  expect(error.message).toContain('no variant "gold" (it has 3: "crimson", "emerald", "sapphire"); the variant shown stays');
  await page.evaluate(() => new Promise(requestAnimationFrame));
  expect(dominant(meanAround(await readPixels(page), projector, face))).toBe('green');

  // KHR_lights_punctual, on a new element of the same page: the point light brightens the floor
  // near it and the box's lit side, also in the reflection; the spot's cone cuts its pool.
  const { gain, brightness } = await withAndWithoutLights(page, 'production-lights', [-50, 25, 6], [0, 0.2, 0], 'size="7 7"');
  // The floor under the point light, and far from it.
  expect(gain([-1.2, 0, 0.3]), 'floor under the point light').toBeGreaterThan(20);
  // The spot's pool (its axis meets the floor at x = 1.2; outer cone radius 1.5 tan 0.35 = 0.55 m).
  expect(gain([1.2, 0, 0]), 'floor inside the spot cone').toBeGreaterThan(20);
  expect(Math.abs(gain([1.2, 0, 0.9])), 'floor outside the cone (and past the point light range)').toBeLessThanOrEqual(3);
  // The box's -X face faces the point light, its +Z face does not: both as seen and mirrored.
  expect(gain([-0.2, 0.2, 0]), 'the lit side').toBeGreaterThan(15);
  expect(gain([-0.2, -0.2, 0]), 'the lit side, in the reflection').toBeGreaterThan(8);
  expect(brightness([-0.2, -0.2, 0]) - brightness([0, -0.2, 0.2]), 'lit side against the unlit one, in the reflection').toBeGreaterThan(8);

  // A mirror's deepest level: with recursion 1 a wall mirror at x = -2.5 shows the floor as a
  // panel past the limit (PanelProgram), which the point light lights too. Its pool's image
  // lies at x = -3.8 (before the panel had the lights: the same with them and without, 41.0).
  const wall = '<mirror-surface plane="1 0 0 2.5" size="5 3" center="-2.5 1.5 0" up="0 1 0" alpha="0"></mirror-surface>';
  const panel = await withAndWithoutLights(page, 'production-lights-panel', [90, 20, 6], [-1.5, 0.3, 0], 'size="5 5" recursion="1"', wall);
  expect(panel.gain([-3.8, 0, 0.3]), 'the point light pool on the floor panel seen in the wall').toBeGreaterThan(40);
  expect(problems.filter((p) => !p.includes('variant-name'))).toEqual([]);
});
