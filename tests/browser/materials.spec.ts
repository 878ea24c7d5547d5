import { expect, test, type Page } from '@playwright/test';
import { mountElement, openBlankPage, readPixels, ScreenProjector, WIDTH, HEIGHT, type Pixels } from './helpers/element-page';

// Physically based materials (#10): metallic-roughness under the built-in studio environment
// and the sun, the look attributes (background, exposure, sun, shadow and environment
// intensities) and the transparent default background.

const luminance = (p: Pixels, i: number) => 0.2126 * p.data[i] + 0.7152 * p.data[i + 1] + 0.0722 * p.data[i + 2];

/** Luminance of each pixel inside the disc (cx, cy, r) of the image. */
function disc(pixels: Pixels, cx: number, cy: number, r: number): number[] {
  const values: number[] = [];
  for (let y = Math.floor(cy - r); y <= cy + r; y++) {
    for (let x = Math.floor(cx - r); x <= cx + r; x++) {
      if ((x - cx) ** 2 + (y - cy) ** 2 > r * r || x < 0 || y < 0 || x >= pixels.width || y >= pixels.height) continue;
      values.push(luminance(pixels, (y * pixels.width + x) * 4));
    }
  }
  return values;
}

/** One sphere of radius 1 at the origin, seen head-on from 4 units, filling the middle of the view. */
async function sphereScene(page: Page, attributes: string, material: Record<string, unknown>): Promise<number[]> {
  await mountElement(page, `paused preset="none" plane="0 1 0 5" disable-shadows camera-orbit="0 0 4" camera-target="0 0 0" ${attributes}`);
  await page.evaluate((material) => {
    const el = document.querySelector('planar-mirror')!;
    el.scene.add(new window.planarMirror.Sphere({ radius: 1, segments: 48, ...material }));
  }, material);
  // The sphere's image: radius 1 at distance 4 under a 45° field of view, about 0.6 of the half height.
  return disc(await readPixels(page), WIDTH / 2, HEIGHT / 2, HEIGHT * 0.25);
}

const mean = (values: number[]) => values.reduce((a, b) => a + b, 0) / values.length;

test('a metal sphere is not black under the default environment (and is without light)', async ({ page }) => {
  await openBlankPage(page);
  const metal = { color: '#d8d8d8', metalness: 1, roughness: 0.2 };
  const lit = await sphereScene(page, '', metal);
  const dark = await sphereScene(page, 'environment-intensity="0" sun-intensity="0"', metal);
  expect(mean(lit), 'mean luminance, studio and sun').toBeGreaterThan(50);
  // Some of the studio's panels are mirrored in it: bright spots.
  expect(Math.max(...lit), 'brightest pixel').toBeGreaterThan(200);
  expect(mean(dark), 'no light at all: a metal has no diffuse to show').toBeLessThan(3);
});

test("a rough metal sphere's highlight is wider and dimmer than a smooth one's", async ({ page }) => {
  await openBlankPage(page);
  // The sun alone, behind the camera and a little up: one highlight near the sphere's centre.
  const sunOnly = 'environment-intensity="0" sun-direction="0.3 0.4 1" sun-intensity="6"';
  const highlight = (values: number[]) => {
    const peak = Math.max(...values);
    return { peak, area: values.filter((v) => v > peak / 2).length };
  };
  const smooth = highlight(await sphereScene(page, sunOnly, { color: '#ffffff', metalness: 1, roughness: 0.2 }));
  const rough = highlight(await sphereScene(page, sunOnly, { color: '#ffffff', metalness: 1, roughness: 0.6 }));
  expect(smooth.area, `pixels above half the peak: smooth ${smooth.area}, rough ${rough.area}`).toBeLessThan(rough.area / 3);
  expect(smooth.peak).toBeGreaterThan(rough.peak);
});

test('exposure scales the image; shadow-intensity="0" lifts the shadows', async ({ page }) => {
  await openBlankPage(page);
  const matte = { color: '#808080', roughness: 1 };
  const base = mean(await sphereScene(page, '', matte));
  const brighter = mean(await sphereScene(page, 'exposure="2"', matte));
  expect(brighter, `exposure 1: ${base.toFixed(1)}, 2: ${brighter.toFixed(1)}`).toBeGreaterThan(base * 1.2);
  // The teapot's shadow on the floor (opaque here), with and without.
  const frame = async (attributes: string) => {
    await mountElement(page, `paused time="1" alpha="1" ${attributes}`);
    return readPixels(page);
  };
  const shadowed = await frame('');
  const unshadowed = await frame('shadow-intensity="0"');
  let lighter = 0;
  let darker = 0;
  for (let i = 0; i < shadowed.data.length; i += 4) {
    const change = luminance(unshadowed, i) - luminance(shadowed, i);
    if (change > 8) lighter++;
    if (change < -8) darker++;
  }
  expect(lighter, 'pixels lighter without the shadow').toBeGreaterThan(150);
  expect(darker, 'pixels darker without the shadow').toBe(0);
});

test('the background is transparent by default: alpha 0 where nothing is drawn, the page shows through the mirror', async ({ page }) => {
  await openBlankPage(page);
  await page.evaluate(() => (document.body.style.background = '#ff00ff'));
  await mountElement(page, 'paused time="1" camera-orbit="0 60 9"');
  const pixels = await readPixels(page);
  // Top-left corner: sky, nothing drawn.
  expect(pixels.data.slice(0, 4), 'RGBA of an empty pixel').toEqual([0, 0, 0, 0]);
  // The page composited under the element: magenta at the corner, and the mirror's 40% grey
  // surface over magenta where the floor reflects nothing but the background.
  const shot = await page.locator('planar-mirror').screenshot();
  const colors = await page.evaluate(async (base64) => {
    const image = new Image();
    image.src = `data:image/png;base64,${base64}`;
    await image.decode();
    const canvas = new OffscreenCanvas(image.width, image.height);
    const context = canvas.getContext('2d')!;
    context.drawImage(image, 0, 0);
    const at = (x: number, y: number) => Array.from(context.getImageData(x, y, 1, 1).data);
    return { corner: at(2, 2), floorEdge: at(Math.round(image.width * 0.12), Math.round(image.height * 0.85)) };
  }, shot.toString('base64'));
  expect(colors.corner.slice(0, 3)).toEqual([255, 0, 255]);
  const [r, g, b] = colors.floorEdge;
  expect(r - g, `floor over the page ${colors.floorEdge}: magenta shows through`).toBeGreaterThan(60);
  expect(g, 'and the grey surface tints it').toBeGreaterThan(40);
  expect(b).toBeGreaterThan(g + 30);
});

test('background takes any CSS colour; bad look values warn, fire error and keep the last good value', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'paused time="1" background="rgb(51 102 153)"');
  expect((await readPixels(page)).data.slice(0, 4)).toEqual([51, 102, 153, 255]);
  const result = await page.evaluate(() => {
    const el = document.querySelector('planar-mirror')!;
    const errors: string[] = [];
    el.addEventListener('error', (event) => errors.push(`${(event as unknown as CustomEvent).detail.attribute}: ${(event as unknown as CustomEvent).detail.message}`));
    el.setAttribute('background', 'not-a-colour');
    el.setAttribute('exposure', '-1');
    el.setAttribute('sun-direction', '0 0 0');
    el.setAttribute('sun-color', 'bogus');
    el.setAttribute('shadow-intensity', '2');
    el.environmentIntensity = 'lots' as unknown as number;
    el.background = 'oklch(70% 0.1 200)';
    const kept = { exposure: el.exposure, sunDirection: el.sunDirection, shadowIntensity: el.shadowIntensity, background: el.background };
    el.background = null;
    return { errors, kept, restored: el.background };
  });
  expect(result.errors).toEqual([
    expect.stringMatching(/^background: .*"not-a-colour" is not a CSS colour/),
    expect.stringMatching(/^exposure: .*"-1" must be from 0 to 100/),
    expect.stringMatching(/^sun-direction: .*must not be the zero vector/),
    expect.stringMatching(/^sun-color: .*"bogus" is not a CSS colour/),
    expect.stringMatching(/^shadow-intensity: .*"2" must be from 0 to 1/),
    expect.stringMatching(/^environment-intensity: /),
  ]);
  expect(result.kept.exposure).toBe(1);
  expect(result.kept.shadowIntensity).toBe(1);
  expect(result.kept.background).toBe('oklch(70% 0.1 200)');
  expect(result.kept.sunDirection.map((v) => Math.round(v * 1000) / 1000)).toEqual([0.318, 0.848, 0.424]);
  expect(result.restored).toBe('transparent');
  expect(problems.filter((p) => !p.startsWith('console.'))).toEqual([]);
});

test('background="environment" draws the studio behind everything, and the floor mirror reflects it', async ({ page }) => {
  const problems = await openBlankPage(page);
  // Looking down at a perfect floor mirror (alpha 0) with nothing on it: every pixel of the
  // floor shows the reflected sky, every other pixel the sky itself.
  const frame = async (background: string) => {
    await mountElement(page, `paused preset="none" alpha="0" disable-shadows camera-orbit="0 40 6" camera-target="0 0 0" background="${background}"`);
    return readPixels(page);
  };
  const sky = await frame('environment');
  const black = await frame('#000000');
  let opaque = 0;
  let lit = 0;
  for (let i = 0; i < sky.data.length; i += 4) {
    if (sky.data[i + 3] === 255) opaque++;
    if (luminance(sky, i) > 10) lit++;
  }
  const pixels = sky.data.length / 4;
  expect(opaque, 'opaque pixels with the sky').toBe(pixels);
  expect(lit, 'pixels brighter than black: the room and its panels').toBeGreaterThan(pixels * 0.9);
  // Points on the (empty, perfect) floor mirror: black over a black background, the mirrored
  // sky with the environment.
  const projector = new ScreenProjector([0, 40, 6], [0, 0, 0]);
  for (const point of [[0, 0, 2], [-2, 0, 0], [2, 0, -2]] as [number, number, number][]) {
    const [x, y] = projector.project(point);
    const i = (Math.round(y) * sky.width + Math.round(x)) * 4;
    expect(luminance(black, i), `floor at ${point} over black`).toBeLessThan(2);
    expect(luminance(sky, i), `floor at ${point} with the sky`).toBeGreaterThan(10);
  }
  const distinct = new Set<number>();
  for (let i = 0; i < sky.data.length; i += 4) distinct.add(Math.round(luminance(sky, i) / 8));
  expect(distinct.size, 'luminance levels (a room, not a flat colour)').toBeGreaterThan(6);
  expect(problems).toEqual([]);
});
