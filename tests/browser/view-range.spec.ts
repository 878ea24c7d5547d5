import { expect, test, type Page } from '@playwright/test';
import {
  addShape,
  countPixels,
  HEIGHT,
  isRed,
  isWarm,
  mountElement,
  openBlankPage,
  readPixels,
  ScreenProjector,
  WIDTH,
} from './helpers/element-page';

// The depth range follows the scene (src/math/depth-range.ts): the scene stays drawn from far
// away (the far plane was fixed at 100), close up, and in reflections that lie far out.

/** Not the clear colour (#202020, set on every element here): something was drawn there. */
const drawn = ([r, g, b]: [number, number, number]) => Math.max(Math.abs(r - 32), Math.abs(g - 32), Math.abs(b - 32)) > 6;
const FLOOR = [[-4, 0, 4], [4, 0, 4], [4, 0, -4], [-4, 0, -4]] as const;

async function depthRange(page: Page): Promise<[number, number]> {
  return page.evaluate(() => {
    const camera = window.planarMirrorRenderer(document.querySelector('planar-mirror')!)!.camera;
    return [camera.near, camera.far];
  });
}

test.describe('view depth range', () => {
  let problems: string[] = [];
  test.beforeEach(async ({ page }) => {
    problems = await openBlankPage(page);
  });
  test.afterEach(() => expect(problems).toEqual([]));

  test('camera-orbit="30 25 150": the teapot and the floor are drawn', async ({ page }) => {
    const orbit: [number, number, number] = [30, 25, 150];
    const projector = new ScreenProjector(orbit);
    // Antialiased, so that the floor's edge pixels, partly covered, are drawn too (counted below).
    await mountElement(page, `background="#202020" paused time="1.5" disable-shadows antialias="4" camera-orbit="${orbit.join(' ')}"`);
    const pixels = await readPixels(page);
    const onFloor = countPixels(pixels, drawn, (x, y) => projector.insidePolygon(FLOOR, x, y));
    const floorArea = countPixels(pixels, () => true, (x, y) => projector.insidePolygon(FLOOR, x, y));
    // At 150 units the 8 × 8 floor covers a few dozen pixels (its edge ones partly) and the
    // teapot a handful; with the far plane at 100 none of them was drawn.
    expect(floorArea).toBeGreaterThan(20);
    expect(onFloor, 'drawn pixels inside the floor').toBeGreaterThan(0.8 * floorArea);
    expect(countPixels(pixels, isWarm), 'teapot pixels').toBeGreaterThanOrEqual(2);
  });

  test('camera-orbit="30 25 1.5": close up, the teapot fills the view and nothing is cut away', async ({ page }) => {
    await mountElement(page, 'background="#202020" paused time="1.5" disable-shadows camera-orbit="30 25 1.5"');
    const pixels = await readPixels(page);
    // The eye is about 0.1 units off the body: a near plane past that opens a hole in it (the
    // fixed near plane, 0.1, showed the floor and the background through half of the view).
    expect(countPixels(pixels, isWarm), 'teapot pixels').toBeGreaterThan(0.97 * WIDTH * HEIGHT);
    expect(countPixels(pixels, (rgb) => !drawn(rgb)), 'background pixels').toBe(0);
    const [nearPlane] = await depthRange(page);
    expect(nearPlane).toBeLessThan(0.05);
  });

  test('zooming out with 20 wheel notches (camera-controls) keeps the scene drawn', async ({ page }) => {
    await mountElement(page, 'background="#202020" paused time="1.5" disable-shadows camera-controls');
    await page.mouse.move(WIDTH / 2, HEIGHT / 2);
    for (let i = 0; i < 20; i++) await page.mouse.wheel(0, 100);
    const distance = await page.evaluate(() => document.querySelector('planar-mirror')!.cameraOrbit[2]);
    // Each notch of 100 zooms out by e^0.2: 9 · e^4 ≈ 491 units.
    expect(distance).toBeCloseTo(9 * Math.exp(4), 0);
    const projector = new ScreenProjector([30, 25, distance]);
    const pixels = await readPixels(page);
    const floorArea = countPixels(pixels, () => true, (x, y) => projector.insidePolygon(FLOOR, x, y));
    const onFloor = countPixels(pixels, drawn, (x, y) => projector.insidePolygon(FLOOR, x, y, 0.5));
    expect(floorArea).toBeGreaterThan(0);
    expect(onFloor, 'drawn pixels at the floor').toBeGreaterThanOrEqual(floorArea);
  });

  test('a reflection 120 units away is drawn', async ({ page }) => {
    // A wall mirror at z = -80 facing +z; a red sphere of radius 5 at the origin, behind the
    // camera (at z ≈ -41, looking towards -z): its image, at z = -160, is 119 units away.
    const orbit: [number, number, number] = [0, 0, 9];
    const target: [number, number, number] = [0, 1, -50];
    const projector = new ScreenProjector(orbit, target);
    await mountElement(
      page,
      `paused time="1.5" disable-shadows plane="0 0 1 80" size="60 40" center="0 1 -80" up="0 1 0" alpha="0" camera-orbit="${orbit.join(' ')}" camera-target="${target.join(' ')}"`,
    );
    await addShape(page, 'Sphere', { radius: 5, position: [0, 1, 0], color: '#ff0000' });
    const pixels = await readPixels(page);
    const [cx, cy] = projector.project([0, 1, -160]);
    // The image's radius: 5 units at 119, about 6 pixels.
    const inImage = (x: number, y: number) => Math.hypot(x - cx, y - cy) < 4;
    expect(countPixels(pixels, isRed, inImage), 'red pixels at the image').toBeGreaterThan(30);
    const [, farPlane] = await depthRange(page);
    expect(farPlane).toBeGreaterThan(124);
  });

  test('huge mirrors: 1e4 is drawn right; 1e6 and 1e9 are refused with a warning, the frame kept right', async ({ page }) => {
    await mountElement(page, 'background="#202020" paused time="1.5" disable-shadows');
    const small = countPixels(await readPixels(page), isWarm);
    const result = await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      const warnings: string[] = [];
      const originalWarn = console.warn;
      console.warn = (...args: unknown[]) => warnings.push(args.join(' '));
      const messages: string[] = [];
      element.addEventListener('error', (event) => messages.push((event as unknown as CustomEvent).detail.message));
      element.setAttribute('size', '1e4 1e4');
      const limit = Array.from(element.size);
      element.setAttribute('size', '1e6 1e6');
      element.setAttribute('size', '1e9 1e9');
      let thrown = '';
      try {
        element.addMirror({ size: [1e9, 1e9] });
      } catch (error) {
        thrown = (error as Error).message;
      }
      console.warn = originalWarn;
      return { limit, kept: Array.from(element.size), messages, warnings: warnings.length, thrown };
    });
    expect(result.limit).toEqual([1e4, 1e4]);
    expect(result.kept).toEqual([1e4, 1e4]);
    expect(result.messages).toHaveLength(2);
    for (const message of result.messages) expect(message).toMatch(/size \[10+, 10+\]: width 10+ is larger than 10000/);
    expect(result.warnings).toBe(2);
    expect(result.thrown).toMatch(/larger than 10000/);
    // The 10,000-unit floor (kept) draws the teapot and its reflection as the 8 × 8 one does;
    // a 1e6 floor drew a flat grey frame, the teapot gone.
    const pixels = await readPixels(page);
    const huge = countPixels(pixels, isWarm);
    expect(Math.abs(huge - small), `teapot pixels: ${huge} with the 1e4 floor, ${small} with the 8 × 8 one`).toBeLessThan(0.05 * small);
    expect(countPixels(pixels, (rgb) => !drawn(rgb)), 'background pixels (the floor fills the view)').toBe(0);
  });
});
