import { expect, test, type Page } from '@playwright/test';
import { differingPixels, mountElement, openBlankPage, readPixels, type Pixels } from './helpers/element-page';

// environment-image (#10): an equirectangular .hdr (or PNG/JPEG) lights the scene instead of the
// studio, prefiltered like it. The bundled sunset (public/environments/sunset.hdr) is orange at
// the horizon and blue above: a metal sphere that reflects it turns warm.

const SUNSET = '/environments/sunset.hdr';

/** A white metal sphere (roughness 0.2) filling the middle of the view, on an empty stage. */
async function metalSphere(page: Page): Promise<void> {
  await mountElement(page, 'paused preset="none" plane="0 1 0 5" disable-shadows camera-orbit="0 0 4" camera-target="0 0 0"');
  await page.evaluate(() => {
    const el = document.querySelector('planar-mirror')!;
    el.scene.add(new window.planarMirror.Sphere({ radius: 1, segments: 48, color: '#ffffff', metalness: 1, roughness: 0.2 }));
  });
}

/** Sets environment-image and waits until the element uses it (its property names it). */
async function useImage(page: Page, url: string): Promise<void> {
  await page.evaluate((url) => document.querySelector('planar-mirror')!.setAttribute('environment-image', url), url);
  await page.waitForFunction((url) => document.querySelector('planar-mirror')!.environmentImage === url, url);
}

/** Mean r, g, b of the sphere's middle (a disc of 0.25 of the height about the centre). */
function sphereMean(pixels: Pixels): [number, number, number] {
  const sum = [0, 0, 0];
  let count = 0;
  const r = pixels.height * 0.25;
  for (let y = 0; y < pixels.height; y++) {
    for (let x = 0; x < pixels.width; x++) {
      if ((x - pixels.width / 2) ** 2 + (y - pixels.height / 2) ** 2 > r * r) continue;
      const i = (y * pixels.width + x) * 4;
      for (let c = 0; c < 3; c++) sum[c] += pixels.data[i + c];
      count++;
    }
  }
  return [sum[0] / count, sum[1] / count, sum[2] / count];
}

const glError = (page: Page) => page.evaluate(() => window.planarMirrorDebug()!.gl.getError());
const liveObjects = (page: Page) => page.evaluate(() => window.planarMirrorDebug()!.live);

test('a metal sphere turns towards the sunset image; removing the attribute restores the studio', async ({ page }) => {
  await openBlankPage(page);
  await metalSphere(page);
  const studio = await readPixels(page);
  const live = await liveObjects(page);
  await useImage(page, SUNSET);
  const sunset = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: test.info().outputPath('sunset-sphere.png') });
  const [sr, , sb] = sphereMean(studio);
  const [ir, ig, ib] = sphereMean(sunset);
  // The studio is neutral grey; the sunset's horizon is orange: red rises over blue.
  expect(Math.abs(sr - sb), `studio: mean red ${sr.toFixed(1)}, blue ${sb.toFixed(1)}`).toBeLessThan(6);
  expect(ir - ib, `sunset: mean red ${ir.toFixed(1)}, green ${ig.toFixed(1)}, blue ${ib.toFixed(1)}`).toBeGreaterThan(25);
  expect(await liveObjects(page), 'GPU objects live: the cubes are redrawn in place').toBe(live);
  expect(await glError(page)).toBe(0);

  await page.evaluate(() => document.querySelector('planar-mirror')!.removeAttribute('environment-image'));
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.environmentImage)).toBeNull();
  const restored = await readPixels(page);
  expect(differingPixels(restored, studio, 2), 'pixels off the studio frame by more than 2/255').toBe(0);
  expect(await liveObjects(page), 'GPU objects live after the studio is back').toBe(live);
  expect(await glError(page)).toBe(0);
});

test('a 404 and a file that is no image fire error (type environment, naming the URL); the image before stays', async ({ page }) => {
  await openBlankPage(page);
  await page.route('**/missing.hdr', (route) => route.fulfill({ status: 404, body: 'not here' }));
  await page.route('**/notes.png', (route) => route.fulfill({ status: 200, contentType: 'image/png', body: 'just some text' }));
  await metalSphere(page);
  await useImage(page, SUNSET);
  const before = await readPixels(page);
  const cases: [string, RegExp][] = [
    ['/missing.hdr', /HTTP 404/],
    ['/notes.png', /neither a Radiance \.hdr nor a PNG, JPEG, WebP, AVIF, GIF or BMP image \(\d+ bytes\)/],
  ];
  for (const [url, reason] of cases) {
    const detail = await page.evaluate(
      (url) =>
        new Promise<{ type: string; message: string }>((resolve) => {
          const el = document.querySelector('planar-mirror')!;
          el.addEventListener('error', (event) => resolve((event as unknown as CustomEvent).detail), { once: true });
          el.setAttribute('environment-image', url);
        }),
      url,
    );
    expect(detail.type).toBe('environment');
    expect(detail.message).toContain(JSON.stringify(url));
    expect(detail.message).toMatch(reason);
    expect(await page.evaluate(() => document.querySelector('planar-mirror')!.environmentImage), 'the image in use').toBe(SUNSET);
    const after = await readPixels(page);
    expect(differingPixels(after, before, 2), `pixels changed after ${url} failed`).toBe(0);
  }
  expect(await glError(page)).toBe(0);
});

test('a PNG is read from sRGB: an orange panorama makes the metal sphere orange', async ({ page }) => {
  await openBlankPage(page);
  // A 64 x 32 PNG of #ff8000, made by the browser's own encoder.
  const png = await page.evaluate(async () => {
    const canvas = new OffscreenCanvas(64, 32);
    const context = canvas.getContext('2d')!;
    context.fillStyle = '#ff8000';
    context.fillRect(0, 0, 64, 32);
    return Array.from(new Uint8Array(await (await canvas.convertToBlob({ type: 'image/png' })).arrayBuffer()));
  });
  await page.route('**/orange.png', (route) => route.fulfill({ status: 200, contentType: 'image/png', body: Buffer.from(png) }));
  await metalSphere(page);
  await useImage(page, '/orange.png');
  const [r, g, b] = sphereMean(await readPixels(page));
  // Linear (1, 0.22, 0) all round, plus the sun's white highlight: red well over green over blue.
  expect(r - g, `mean red ${r.toFixed(1)}, green ${g.toFixed(1)}, blue ${b.toFixed(1)}`).toBeGreaterThan(40);
  expect(g - b, 'green over blue').toBeGreaterThan(10);
  expect(await glError(page)).toBe(0);
});

test('a newer value aborts the load before it: its late failure reports nothing', async ({ page }) => {
  await openBlankPage(page);
  let release = () => {};
  const held = new Promise<void>((resolve) => (release = resolve));
  await page.route('**/slow.hdr', async (route) => {
    await held;
    await route.fulfill({ status: 404, body: 'late' }).catch(() => { /* the page cancelled it */ });
  });
  await metalSphere(page);
  await page.evaluate(() => {
    const el = document.querySelector('planar-mirror')!;
    const messages: string[] = [];
    (window as unknown as { environmentErrors: string[] }).environmentErrors = messages;
    el.addEventListener('error', (event) => messages.push((event as unknown as CustomEvent).detail.message));
    el.setAttribute('environment-image', '/slow.hdr');
  });
  await useImage(page, SUNSET);
  release();
  // Long enough for the held 404 to have come back and been reported, were it not aborted.
  await page.waitForTimeout(500);
  expect(await page.evaluate(() => (window as unknown as { environmentErrors: string[] }).environmentErrors), 'error events').toEqual([]);
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.environmentImage)).toBe(SUNSET);
});

test('an image over the GPU\'s largest texture fires error (type environment, naming the URL); the light before stays', async ({ page }) => {
  await openBlankPage(page);
  await metalSphere(page);
  await useImage(page, '/environments/softbox.hdr');
  const before = await readPixels(page);
  // This GPU's largest texture made 200 pixels a side: the 256 x 128 sunset is over it.
  const detail = await page.evaluate(
    (url) =>
      new Promise<{ type: string; message: string }>((resolve) => {
        const proto = WebGL2RenderingContext.prototype;
        const getParameter = proto.getParameter;
        proto.getParameter = function (this: WebGL2RenderingContext, name: number) {
          return name === this.MAX_TEXTURE_SIZE ? 200 : getParameter.call(this, name);
        };
        const el = document.querySelector('planar-mirror')!;
        el.addEventListener(
          'error',
          (event) => {
            proto.getParameter = getParameter;
            resolve((event as unknown as CustomEvent).detail);
          },
          { once: true },
        );
        el.setAttribute('environment-image', url);
      }),
    SUNSET,
  );
  expect(detail.type).toBe('environment');
  expect(detail.message).toContain(JSON.stringify(SUNSET));
  expect(detail.message).toMatch(/256 x 128, over this GPU's largest texture \(200 pixels a side\)/);
  const after = await readPixels(page);
  expect(differingPixels(after, before, 2), 'pixels changed after the refused image').toBe(0);
  expect(await glError(page)).toBe(0);
});

test('Renderer.environment (core): an image lights the next frame, null brings the studio back; one over the largest texture throws and changes nothing', async ({ page }) => {
  const problems = await openBlankPage(page);
  const result = await page.evaluate(async () => {
    const core = await import('/src/core.ts' as string);
    const canvas = document.createElement('canvas');
    canvas.width = 64;
    canvas.height = 64;
    const gl = canvas.getContext('webgl2', { stencil: true })!;
    const scene = new core.Scene().add(new core.Sphere({ radius: 1, segments: 32, color: '#ffffff', metalness: 1, roughness: 0.2 }));
    const renderer = new core.Renderer(gl, scene);
    renderer.settings.shadows = false;
    Object.assign(renderer.camera, { azimuth: 0, elevation: 0, distance: 4 });
    renderer.camera.target.set([0, 0, 0]);
    renderer.setSize(64, 64);
    const centre = () => {
      renderer.render();
      const pixel = new Uint8Array(4);
      gl.readPixels(32, 32, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
      return Array.from(pixel.slice(0, 3));
    };
    const studio = centre();
    // Linear (1, 0.22, 0) all round: an orange light.
    const data = new Float32Array(16 * 8 * 3);
    for (let i = 0; i < data.length; i += 3) data.set([1, 0.22, 0], i);
    const orange = { width: 16, height: 8, data };
    renderer.environment = orange;
    const lit = centre();
    let refused = '';
    try {
      renderer.environment = { width: 100000, height: 1, data: new Float32Array(300000) };
    } catch (error) {
      refused = `${(error as Error).name}: ${(error as Error).message}`;
    }
    const kept = renderer.environment === orange;
    const afterRefusal = centre();
    renderer.environment = null;
    const back = centre();
    renderer.dispose();
    return { studio, lit, refused, kept, afterRefusal, back, error: gl.getError() };
  });
  const [r, g, b] = result.lit;
  expect(Math.abs(result.studio[0] - result.studio[2]), `the studio is grey: ${result.studio.join(', ')}`).toBeLessThan(10);
  expect(r - b, `orange light: centre ${result.lit.join(', ')}, studio ${result.studio.join(', ')}`).toBeGreaterThan(40);
  expect(g - b, 'green over blue').toBeGreaterThan(5);
  expect(result.refused).toMatch(/^PlanarMirrorError: .*100000 x 1, over this GPU's largest texture/);
  expect(result.kept, 'the value before the refused one stays').toBe(true);
  expect(result.afterRefusal, 'the light before the refused one stays').toEqual(result.lit);
  expect(result.back, 'null: the studio again').toEqual(result.studio);
  expect(result.error).toBe(0);
  expect(problems).toEqual([]);
});
