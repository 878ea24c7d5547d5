import { expect, test, type Page } from '@playwright/test';
import { encodeHDR } from '../../scripts/rgbe.mjs';
import { openBlankPage, pixelAt, readPixels, ScreenProjector, type Pixels } from './helpers/element-page';

// skybox-height: the sky's image projected onto the ground (scene/ground-projection.ts). The
// image: blue above the horizon; below it red within 30° of straight down, green elsewhere. At
// infinity the view (30° above the floor, a 45° field) never looks 60° down: no red anywhere.
// Projected from 2 m, the image's nadir lands on the ground under the target, and the ground
// within 2·tan 30° = 1.15 m of it is red. The floor mirror (1 m square, at the target) lies on
// that ground: it reflects the dome above it (blue), never the projected ground (red).

type RGB = [number, number, number];
const ORBIT: [number, number, number] = [0, 30, 4];
const TARGET: [number, number, number] = [0, 0, 0];
const SCENE = `paused preset="none" size="1 1" alpha="0" camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}" skybox-image="/generated/ground.hdr"`;

async function serveGroundImage(page: Page): Promise<void> {
  const bytes = encodeHDR('ground', 64, 32, ([, y]: RGB) => (y > 0 ? [0.05, 0.05, 0.6] : -y > Math.cos(Math.PI / 6) ? [0.6, 0.05, 0.05] : [0.05, 0.6, 0.05]));
  await page.route('**/generated/ground.hdr', (route) => route.fulfill({ status: 200, contentType: 'image/vnd.radiance', body: Buffer.from(bytes) }));
}

const red = ([r, g, b]: RGB) => r - Math.max(g, b) > 60;
const green = ([r, g, b]: RGB) => g - Math.max(r, b) > 60;
const blue = ([r, g, b]: RGB) => b - Math.max(r, g) > 60;

test('skybox-height projects the sky onto the ground, and the floor mirror reflects the dome over it', async ({ page }) => {
  const problems = await openBlankPage(page);
  await serveGroundImage(page);
  await page.evaluate(async (scene) => {
    document.body.innerHTML = `<planar-mirror ${scene} style="width:160px;height:120px"></planar-mirror>`;
    await new Promise((resolve) => document.querySelector('planar-mirror')!.addEventListener('load', resolve, { once: true }));
  }, SCENE);
  const projector = new ScreenProjector(ORBIT, TARGET);
  // The mirror's centre, and ground beside the mirror (0.9 m out: off the mirror, inside the red disc).
  const [mx, my] = projector.project([0, 0, 0]);
  const [gx, gy] = projector.project([0.9, 0, 0]);
  const [hx, hy] = projector.project([-0.9, 0, 0]);
  const sample = (pixels: Pixels) => ({ mirror: pixelAt(pixels, mx, my), ground: pixelAt(pixels, gx, gy), other: pixelAt(pixels, hx, hy) });

  // The sky at infinity (skybox-height 0, the default). skybox-image fires no event: frames are read until it shows.
  let flat = sample(await readPixels(page));
  for (let i = 0; i < 40 && !blue(flat.mirror); i++) {
    await page.waitForTimeout(500);
    flat = sample(await readPixels(page));
  }
  expect(blue(flat.mirror), `mirror ${flat.mirror}`).toBe(true);
  expect(green(flat.ground), `ground ${flat.ground}`).toBe(true);
  let pixels = await readPixels(page);
  expect(countWhere(pixels, red)).toBe(0);

  await page.evaluate(() => document.querySelector('planar-mirror')!.setAttribute('skybox-height', '200cm'));
  pixels = await readPixels(page);
  const projected = sample(pixels);
  // The ground round the mirror shows the image's nadir, on both sides; the mirror still the dome.
  expect(red(projected.ground), `ground ${projected.ground}`).toBe(true);
  expect(red(projected.other), `other side ${projected.other}`).toBe(true);
  expect(blue(projected.mirror), `mirror ${projected.mirror}`).toBe(true);
  // The red disc: a good part of the frame, all of it below the horizon's row.
  const [, horizon] = projector.project([0, 0, -1e4]);
  expect(countWhere(pixels, red)).toBeGreaterThan(500);
  expect(countWhere(pixels, red, (_x, y) => y < horizon)).toBe(0);

  // A bad value: a warning naming it, an error event, the last good value kept.
  const bad = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const warnings: string[] = [];
    const warn = console.warn;
    console.warn = (...args: unknown[]) => { warnings.push(args.join(' ')); };
    let errors = 0;
    element.addEventListener('error', () => errors++);
    element.setAttribute('skybox-height', '-1m');
    element.setAttribute('skybox-height', '2deg');
    console.warn = warn;
    return { warnings, errors, kept: (element as unknown as { skyboxHeight: number }).skyboxHeight };
  });
  expect(bad.errors).toBe(2);
  expect(bad.warnings.filter((w) => w.includes('skybox-height'))).toHaveLength(2);
  expect(bad.kept).toBe(2);
  expect(red(sample(await readPixels(page)).ground)).toBe(true);
  expect(problems).toEqual([]);
});

function countWhere(pixels: Pixels, is: (rgb: RGB) => boolean, where: (x: number, y: number) => boolean = () => true): number {
  let n = 0;
  for (let y = 0; y < pixels.height; y++) for (let x = 0; x < pixels.width; x++) if (where(x, y) && is(pixelAt(pixels, x, y))) n++;
  return n;
}
