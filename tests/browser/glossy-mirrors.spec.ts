import { expect, test, type Page } from '@playwright/test';
import { differingPixels, luminance, mountElement, openBlankPage, pixelAt, readPixels, ScreenProjector, setAttributes, type Pixels } from './helpers/element-page';

// Glossy mirrors (roughness): the reflection blurred inside the mirror's pixels, sharp where the
// teapot touches the floor and softer farther from it; nothing outside the mirror changes.

/** Low and in front: the floor's reflection of the whole teapot is in view, below it. */
const ORBIT: [number, number, number] = [0, 12, 8];
/** time 0: the teapot at y = 1, its bottom on the floor (teapot-preset.ts). */
const SCENE = `paused time="0" alpha="0" disable-shadows background="#203048" camera-orbit="${ORBIT.join(' ')}"`;
const FLOOR = [[-4, 0, 4], [4, 0, 4], [4, 0, -4], [-4, 0, -4]] as const;

/**
 * Gradient energy Σ |∇L|² of the luminance over the pixels where `where` holds (forward
 * differences, both neighbours included): what blurring takes away.
 */
function gradientEnergy(pixels: Pixels, where: (x: number, y: number) => boolean): number {
  let energy = 0;
  for (let y = 0; y < pixels.height - 1; y++) {
    for (let x = 0; x < pixels.width - 1; x++) {
      if (!where(x, y) || !where(x + 1, y) || !where(x, y + 1)) continue;
      const l = luminance(pixelAt(pixels, x, y));
      const dx = luminance(pixelAt(pixels, x + 1, y)) - l;
      const dy = luminance(pixelAt(pixels, x, y + 1)) - l;
      energy += dx * dx + dy * dy;
    }
  }
  return energy;
}

const liveObjects = (page: Page) => page.evaluate(() => window.planarMirrorDebug()!.live);

test.describe('glossy mirrors', () => {
  let problems: string[] = [];
  test.beforeEach(async ({ page }) => {
    problems = await openBlankPage(page);
  });
  test.afterEach(() => expect(problems).toEqual([]));

  test('roughness 0 is the perfect mirror, pixel for pixel, and makes no GPU object', async ({ page }) => {
    await mountElement(page, SCENE);
    const plain = await readPixels(page);
    const live = await liveObjects(page);
    await setAttributes(page, { roughness: '0' });
    expect(differingPixels(plain, await readPixels(page), 0), 'pixels differing at roughness 0').toBe(0);
    expect(await liveObjects(page), 'GPU objects at roughness 0').toBe(live);
    await setAttributes(page, { roughness: '0.5' });
    const glossy = await readPixels(page);
    expect(differingPixels(plain, glossy, 8), 'pixels differing at roughness 0.5').toBeGreaterThan(100);
    expect(await liveObjects(page), 'GPU objects at roughness 0.5: the gloss target and its programs').toBeGreaterThan(live);
    await setAttributes(page, { roughness: '0' });
    expect(differingPixels(plain, await readPixels(page), 0), 'pixels differing back at roughness 0').toBe(0);
  });

  test('roughness 0.5 softens the reflection, more far from the floor than at contact; nothing outside the mirror changes', async ({ page }) => {
    const projector = new ScreenProjector(ORBIT);
    const inFloor = (x: number, y: number) => projector.insidePolygon(FLOOR, x, y, -2);
    const outsideFloor = (x: number, y: number) => !projector.insidePolygon(FLOOR, x, y, 2);
    // The reflection's rows: the image of the teapot's foot (y 0..0.3 under the floor) and of
    // its upper body (y 0.9..1.4), each across the teapot's width.
    const band = (low: number, high: number) => {
      const [, top] = projector.project([0, -low, 0]);
      const [, bottom] = projector.project([0, -high, 0]);
      const [left] = projector.project([-2, -low, 0]);
      const [right] = projector.project([2, -low, 0]);
      return (x: number, y: number) => y >= top && y <= bottom && x >= left && x <= right && inFloor(x, y);
    };
    const contact = band(0, 0.3);
    const far = band(0.9, 1.4);
    await mountElement(page, SCENE);
    const sharp = await readPixels(page);
    await setAttributes(page, { roughness: '0.5' });
    const glossy = await readPixels(page);

    const whole = (x: number, y: number) => inFloor(x, y);
    const sharpEnergy = gradientEnergy(sharp, whole);
    const glossyEnergy = gradientEnergy(glossy, whole);
    expect(sharpEnergy, 'gradient energy of the sharp reflection').toBeGreaterThan(1000);
    expect(glossyEnergy / sharpEnergy, 'gradient energy inside the mirror, glossy / sharp').toBeLessThan(0.6);
    const contactKept = gradientEnergy(glossy, contact) / gradientEnergy(sharp, contact);
    const farKept = gradientEnergy(glossy, far) / gradientEnergy(sharp, far);
    expect(farKept, 'energy kept far from the floor').toBeLessThan(0.5 * contactKept);
    expect(contactKept, 'energy kept at the contact').toBeGreaterThan(0.3);
    expect(differingPixels(sharp, glossy, 0, outsideFloor), 'pixels outside the mirror that changed').toBe(0);
  });

  test('with two mirrors only the glossy one is blurred', async ({ page }) => {
    const orbit: [number, number, number] = [30, 15, 10];
    const projector = new ScreenProjector(orbit);
    const wall = [[-4, 0, -4], [4, 0, -4], [4, 4, -4], [-4, 4, -4]] as const;
    const inWall = (x: number, y: number) => projector.insidePolygon(wall, x, y, -2) && !projector.insidePolygon(FLOOR, x, y, 2);
    const inFloor = (x: number, y: number) => projector.insidePolygon(FLOOR, x, y, -2) && !projector.insidePolygon(wall, x, y, 2);
    const wallMarkup = '<mirror-surface plane="0 0 1 4" size="8 4" center="0 2 -4" up="0 1 0" alpha="0"></mirror-surface>';
    await mountElement(page, `paused time="0" alpha="0" disable-shadows background="#203048" camera-orbit="${orbit.join(' ')}"`, wallMarkup);
    const sharp = await readPixels(page);
    await setAttributes(page, { roughness: '0.6' });
    const floorGlossy = await readPixels(page);
    expect(differingPixels(sharp, floorGlossy, 0, inWall), 'wall pixels changed by the glossy floor').toBe(0);
    expect(differingPixels(sharp, floorGlossy, 8, inFloor), 'floor pixels changed by its roughness').toBeGreaterThan(50);

    await setAttributes(page, { roughness: null });
    await page.evaluate(() => document.querySelector('mirror-surface')!.setAttribute('roughness', '0.6'));
    const wallGlossy = await readPixels(page);
    expect(differingPixels(sharp, wallGlossy, 0, inFloor), 'floor pixels changed by the glossy wall').toBe(0);
    expect(differingPixels(sharp, wallGlossy, 8, inWall), 'wall pixels changed by its roughness').toBeGreaterThan(50);
  });

  test('bad roughness values warn, fire error and keep the last good value; addMirror refuses them', async ({ page }) => {
    await mountElement(page, 'paused roughness="0.3"');
    const result = await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      const surface = document.createElement('mirror-surface');
      element.append(surface);
      const errors: string[] = [];
      const warn = console.warn;
      console.warn = () => {};
      element.addEventListener('error', (event) => errors.push((event as CustomEvent).detail.attribute));
      surface.addEventListener('error', (event) => errors.push(`surface ${(event as CustomEvent).detail.attribute}`));
      const kept: unknown[] = [];
      for (const bad of ['-1', 'abc', '1.5', '']) {
        element.setAttribute('roughness', bad);
        kept.push((element as unknown as { roughness: number }).roughness);
      }
      surface.setAttribute('roughness', '0.7');
      surface.setAttribute('roughness', 'abc');
      const surfaceKept = surface.mirror.roughness;
      let refused = '';
      try {
        element.addMirror({ roughness: 2 } as never);
      } catch (error) {
        refused = String(error);
      }
      const added = element.addMirror({ roughness: 0.25, plane: [1, 0, 0, 4] });
      console.warn = warn;
      return { kept, errors, surfaceKept, refused, added: added.roughness };
    });
    expect(result.kept).toEqual([0.3, 0.3, 0.3, 0.3]);
    expect(result.errors).toEqual(['roughness', 'roughness', 'roughness', 'roughness', 'surface roughness']);
    expect(result.surfaceKept).toBe(0.7);
    expect(result.refused).toMatch(/^PlanarMirrorError: .*addMirror: roughness 2 must be from 0 to 1/);
    expect(result.added).toBe(0.25);
  });
});
