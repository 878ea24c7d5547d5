import { expect, test } from '@playwright/test';
import {
  addShape,
  countPixels,
  isRed,
  isWarm,
  luminance,
  mountElement,
  openBlankPage,
  pixelAt,
  readPixels,
  ScreenProjector,
  setAttributes,
} from './helpers/element-page';

// One test per stage of TECHNIQUE.md, each probing pixels a wrong implementation gets wrong.
// The teapot is frozen at t = 1: centre y = 1 + 0.5 sin 1 = 1.42.

const ORBIT: [number, number, number] = [30, 25, 9];
const TEAPOT_Y = 1 + 0.5 * Math.sin(1);

test.describe('the planar reflector, stage by stage', () => {
  let problems: string[] = [];
  test.beforeEach(async ({ page }) => {
    problems = await openBlankPage(page);
  });
  test.afterEach(() => {
    expect(problems).toEqual([]);
  });

  test('stage 1: the reflected teapot appears where its mirror image projects', async ({ page }) => {
    const projector = new ScreenProjector(ORBIT);
    // The mirror image of the teapot's centre (R flips y about the floor y = 0).
    const [x, y] = projector.project([0, -TEAPOT_Y, 0]);
    await mountElement(page, `paused time="1" alpha="0" disable-shadows camera-orbit="${ORBIT.join(' ')}"`);
    const perfect = await readPixels(page);
    expect(isWarm(pixelAt(perfect, x, y)), `pixel ${pixelAt(perfect, x, y)} at the image`).toBe(true);
    await setAttributes(page, { alpha: '1' });
    const opaque = await readPixels(page);
    expect(isWarm(pixelAt(opaque, x, y)), `pixel ${pixelAt(opaque, x, y)} on the opaque floor`).toBe(false);
  });

  test('stage 2: alpha blends the floor over the reflection in proportion', async ({ page }) => {
    const projector = new ScreenProjector(ORBIT);
    const [x, y] = projector.project([0, -TEAPOT_Y, 0]);
    await mountElement(page, `paused time="1" alpha="0" disable-shadows camera-orbit="${ORBIT.join(' ')}"`);
    const reflection = pixelAt(await readPixels(page), x, y);
    await setAttributes(page, { alpha: '1' });
    const floor = pixelAt(await readPixels(page), x, y);
    await setAttributes(page, { alpha: '0.5' });
    const half = pixelAt(await readPixels(page), x, y);
    for (let c = 0; c < 3; c++) {
      expect(Math.abs(half[c] - (reflection[c] + floor[c]) / 2)).toBeLessThanOrEqual(4);
    }
  });

  test('stage 3: without the stencil the reflection leaks outside the mirror; with it, not', async ({ page }) => {
    // A 3 x 3 mirror: the reflected teapot is larger than it, and the camera sees past its edge.
    const orbit: [number, number, number] = [30, 12, 9];
    const projector = new ScreenProjector(orbit);
    const corners = [[-1.5, 0, 1.5], [1.5, 0, 1.5], [1.5, 0, -1.5], [-1.5, 0, -1.5]] as const;
    const attributes = `paused time="1" size="3 3" disable-shadows camera-orbit="${orbit.join(' ')}"`;
    await mountElement(page, `${attributes} alpha="1"`);
    const realOnly = await readPixels(page);
    const outsideMirrorAndTeapot = (x: number, y: number): boolean =>
      !projector.insidePolygon(corners, x, y, 1.5) && !isWarm(pixelAt(realOnly, x, y));

    await setAttributes(page, { alpha: '0', masking: 'none' });
    const leaking = countPixels(await readPixels(page), isWarm, outsideMirrorAndTeapot);
    await setAttributes(page, { masking: 'stencil' });
    const masked = countPixels(await readPixels(page), isWarm, outsideMirrorAndTeapot);
    expect(leaking, 'warm pixels outside the mirror without the stencil').toBeGreaterThan(100);
    expect(masked, 'warm pixels outside the mirror with the stencil').toBeLessThanOrEqual(3);
  });

  test('stage 4: an object behind the mirror shows in it only without clipping', async ({ page }) => {
    await mountElement(page, `paused preset="none" alpha="0" disable-shadows camera-orbit="30 40 9"`);
    // A red box entirely below the floor: its mirror image floats above the floor, in view.
    await addShape(page, 'Box', { position: [0, -1.2, 0], color: '#ff0000' });
    const counts: Record<string, number> = {};
    for (const clipping of ['none', 'oblique', 'discard']) {
      await setAttributes(page, { clipping });
      counts[clipping] = countPixels(await readPixels(page), isRed);
    }
    expect(counts.none, 'red pixels with clipping="none"').toBeGreaterThan(150);
    expect(counts.oblique, 'red pixels with clipping="oblique"').toBe(0);
    expect(counts.discard, 'red pixels with clipping="discard"').toBe(0);
  });

  test('stage 4: clipping keeps everything in front of the mirror', async ({ page }) => {
    // The same box above the floor must be reflected in every mode.
    await mountElement(page, `paused preset="none" alpha="0" disable-shadows camera-orbit="30 40 9"`);
    await addShape(page, 'Box', { position: [0, 1.2, 0], color: '#ff0000' });
    const counts: number[] = [];
    for (const clipping of ['none', 'oblique', 'discard']) {
      await setAttributes(page, { clipping });
      counts.push(countPixels(await readPixels(page), isRed));
    }
    // Real box + its reflection, the same in all three modes (within antialiasing).
    expect(Math.max(...counts) - Math.min(...counts)).toBeLessThanOrEqual(6);
  });

  test('shadows darken the floor under the teapot', async ({ page }) => {
    // Seen from the light's far side, so the shadow lies between camera and teapot.
    const orbit: [number, number, number] = [210, 35, 9];
    const projector = new ScreenProjector(orbit);
    // The light is at (3, 8, 4) aiming at the origin: the shadow of the centre falls at c - L * c.y / L.y.
    const shadowPoint: [number, number, number] = [(-3 * TEAPOT_Y) / 8, 0, (-4 * TEAPOT_Y) / 8];
    const [x, y] = projector.project(shadowPoint);
    const litPoint = projector.project([-3, 0, 1]);
    await mountElement(page, `paused time="1" alpha="1" disable-shadows camera-orbit="${orbit.join(' ')}"`);
    const off = await readPixels(page);
    await setAttributes(page, { 'disable-shadows': null });
    const on = await readPixels(page);
    expect(luminance(pixelAt(off, x, y)) - luminance(pixelAt(on, x, y)), 'darkening in the shadow').toBeGreaterThan(25);
    expect(Math.abs(luminance(pixelAt(off, ...litPoint)) - luminance(pixelAt(on, ...litPoint))), 'lit floor unchanged').toBeLessThan(3);
  });
});
