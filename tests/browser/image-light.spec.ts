import { expect, test, type Page } from '@playwright/test';
import { decodedRGBE, encodeHDR, pixelDirection, pixelSolidAngle } from '../../scripts/rgbe.mjs';
import { srgbToLinear } from '../../src/math/brdf';
import { HEIGHT, mountElement, openBlankPage, pixelAt, readPixels, ScreenProjector, WIDTH, type Pixels } from './helpers/element-page';

// The image-based light as model-viewer and three.js give it (#31): the white furnace test in the
// renderer itself, a sun far brighter than a half float lighting a box as Lambert's integral of
// the file says, and the panorama's orientation, seen directly and in a floor mirror.

type RGB = [number, number, number];

/** Serves `bytes` as `/generated/<name>.hdr` and sets it as environment-image; resolves on environment-change. */
async function useHDR(page: Page, name: string, bytes: Uint8Array): Promise<string | null> {
  await page.route(`**/generated/${name}.hdr`, (route) => route.fulfill({ status: 200, contentType: 'image/vnd.radiance', body: Buffer.from(bytes) }));
  return page.evaluate(async (url) => {
    const element = document.querySelector('planar-mirror')!;
    const changed = new Promise<string | null>((resolve, reject) => {
      element.addEventListener('environment-change', (event) => resolve(event.detail.url), { once: true });
      setTimeout(() => reject(new Error('no environment-change within 20 s')), 20_000);
    });
    element.setAttribute('environment-image', url);
    return changed;
  }, `/generated/${name}.hdr`);
}

/** The linear scene colour behind an output pixel, where every channel is in PBR Neutral's pass-through range. */
function sceneLinear(pixel: RGB, exposure: number): RGB {
  return pixel.map((p) => {
    const toned = srgbToLinear(p / 255);
    expect(toned, `channel ${p} is past PBR Neutral's toe and below its shoulder`).toBeGreaterThan(0.04);
    expect(toned).toBeLessThan(0.72);
    return (toned + 0.04) / exposure;
  }) as RGB;
}

/** Mean of the pixels within `radius` of (cx, cy). */
function discMean(pixels: Pixels, cx: number, cy: number, radius: number): RGB {
  const sum = [0, 0, 0];
  let count = 0;
  for (let y = Math.floor(cy - radius); y <= cy + radius; y++) {
    for (let x = Math.floor(cx - radius); x <= cx + radius; x++) {
      if ((x - cx) ** 2 + (y - cy) ** 2 > radius * radius) continue;
      const p = pixelAt(pixels, x, y);
      for (let c = 0; c < 3; c++) sum[c] += p[c];
      count++;
    }
  }
  return sum.map((s) => s / count) as RGB;
}

const STAGE = 'paused preset="none" plane="none" floor="none" sun-intensity="0" disable-shadows';

test('white furnace: white metal spheres of roughness 0 to 1 under a uniform white environment reflect it all, within 3%', async ({ page }) => {
  await openBlankPage(page);
  const exposure = 0.5;
  await mountElement(page, `${STAGE} exposure="${exposure}" camera-orbit="0 0 6.5" camera-target="0 0 0"`);
  const roughness = [0, 0.25, 0.5, 0.75, 1];
  await page.evaluate((roughness) => {
    const element = document.querySelector('planar-mirror')!;
    roughness.forEach((r, i) => element.scene.add(new window.planarMirror.Sphere({
      radius: 0.5, segments: 48, color: '#ffffff', metalness: 1, roughness: r, position: [-2.4 + 1.2 * i, 0, 0],
    })));
  }, roughness);
  expect(await useHDR(page, 'white', encodeHDR('uniform white', 64, 32, () => [1, 1, 1]))).toBe('/generated/white.hdr');
  const pixels = await readPixels(page);
  const projector = new ScreenProjector([0, 0, 6.5], [0, 0, 0]);
  const found = roughness.map((r, i) => {
    const [x, y] = projector.project([-2.4 + 1.2 * i, 0, 0]);
    // The middle 60% of the disc (n·v above 0.8).
    const [red] = sceneLinear(discMean(pixels, x, y, 0.6 * 0.5 * (projector.project([0.5, 0, 0])[0] - projector.project([0, 0, 0])[0])), exposure);
    return { roughness: r, reflected: Number(red.toFixed(3)) };
  });
  test.info().annotations.push({ type: 'furnace', description: JSON.stringify(found) });
  for (const { roughness, reflected } of found) expect(Math.abs(reflected - 1), `roughness ${roughness} reflects ${reflected}`).toBeLessThan(0.03);
});

/** A grey sky over a darker ground, with a sun of `sun` radiance about 1° across towards `sunDirection`. */
function sunnyRadiance(sunDirection: RGB, sun: number) {
  const length = Math.hypot(...sunDirection);
  const s = sunDirection.map((v) => v / length);
  return (d: number[]): RGB => {
    if (d[0] * s[0] + d[1] * s[1] + d[2] * s[2] > Math.cos(0.6 * (Math.PI / 180))) return [sun, sun, sun];
    return d[1] > 0 ? [0.5, 0.52, 0.55] : [0.3, 0.3, 0.3];
  };
}

test('a sun of 200,000 (three times a half float\'s largest) lights a white box as Lambert\'s integral of the file says, within 5%', async ({ page }) => {
  await openBlankPage(page);
  const width = 1024;
  const height = 512;
  const radiance = sunnyRadiance([0.45, 0.7, 0.55], 2e5);
  const bytes = encodeHDR('bright sun', width, height, radiance);
  // The exact diffuse light of a white matte face of normal n: ∫ L (n·l)⁺ dl / π over the file's pixels, as decoded.
  const faces: { name: string; normal: RGB; centre: RGB }[] = [
    { name: '+X', normal: [1, 0, 0], centre: [0.5, 0.5, 0] },
    { name: '+Y', normal: [0, 1, 0], centre: [0, 1, 0] },
    { name: '+Z', normal: [0, 0, 1], centre: [0, 0.5, 0.5] },
  ];
  const exact = faces.map(() => [0, 0, 0]);
  let brightest = 0;
  for (let y = 0; y < height; y++) {
    const solidAngle = pixelSolidAngle(y, width, height);
    for (let x = 0; x < width; x++) {
      const d = pixelDirection(x, y, width, height);
      const l = decodedRGBE(radiance(d));
      brightest = Math.max(brightest, l[0]);
      faces.forEach((face, i) => {
        const cosine = Math.max(0, d[0] * face.normal[0] + d[1] * face.normal[1] + d[2] * face.normal[2]);
        for (let c = 0; c < 3; c++) exact[i][c] += (l[c] * cosine * solidAngle) / Math.PI;
      });
    }
  }
  expect(brightest, 'the sun is brighter than a half float holds').toBeGreaterThan(65504 * 3);
  const exposure = Number((0.55 / Math.max(...exact.map((e) => e[0]))).toPrecision(3));
  await mountElement(page, `${STAGE} exposure="${exposure}" camera-orbit="45 30 4" camera-target="0 0.5 0"`);
  await page.evaluate(() => {
    document.querySelector('planar-mirror')!.scene.add(new window.planarMirror.Box({
      width: 1, height: 1, depth: 1, position: [0, 0.5, 0], color: '#ffffff', metalness: 0, roughness: 1,
    }));
  });
  await useHDR(page, 'sun', bytes);
  const pixels = await readPixels(page);
  await page.locator('planar-mirror').screenshot({ path: test.info().outputPath('sunlit-box.png') });
  const projector = new ScreenProjector([45, 30, 4], [0, 0.5, 0]);
  const found = faces.map((face, i) => {
    const [x, y] = projector.project(face.centre);
    const seen = sceneLinear(discMean(pixels, x, y, 3), exposure);
    return { face: face.name, seen: seen.map((v) => Number(v.toFixed(4))), exact: exact[i].map((v) => Number(v.toFixed(4))), ratio: Number((seen[0] / exact[i][0]).toFixed(3)) };
  });
  test.info().annotations.push({ type: 'bright sun', description: JSON.stringify(found) });
  for (const { face, ratio } of found) expect(Math.abs(ratio - 1), `face ${face}: ${JSON.stringify(found)}`).toBeLessThan(0.05);
});

/** A dim sky with three coloured discs at 12° up: red towards +X (the image's centre), green +Z, blue −Z. */
function markedRadiance(d: number[]): RGB {
  const elevation = Math.sin(12 * (Math.PI / 180));
  const marks: [RGB, RGB][] = [[[1, 0, 0], [1.5, 0.02, 0.02]], [[0, 0, 1], [0.02, 1.5, 0.02]], [[0, 0, -1], [0.02, 0.02, 1.5]]];
  for (const [towards, color] of marks) {
    const c = Math.sqrt(1 - elevation * elevation);
    if (d[0] * towards[0] * c + d[1] * elevation + d[2] * towards[2] * c > Math.cos(8 * (Math.PI / 180))) return color;
  }
  // A gradient, so that the mirror's upside-down image of the sky differs from the sky.
  return d[1] > 0 ? [0.1 + 0.3 * d[1], 0.12, 0.15] : [0.05, 0.05, 0.05];
}

const dominant = ([r, g, b]: RGB): string => (r > 2 * g && r > 2 * b ? 'red' : g > 2 * r && g > 2 * b ? 'green' : b > 2 * r && b > 2 * g ? 'blue' : 'none');

test('orientation: the image\'s centre is seen towards +X, +Z a quarter to its right; the floor mirror shows the sky\'s mirror image; environment-rotation turns it', async ({ page }) => {
  await openBlankPage(page);
  // The camera 1 above a perfect floor mirror, looking level: the horizon is the middle row.
  await mountElement(page, 'paused preset="none" plane="0 1 0 0" size="400 400" alpha="0" sun-intensity="0" background="environment" camera-orbit="270 0 4" camera-target="0 1 0"');
  await useHDR(page, 'marks', encodeHDR('three marks', 256, 128, markedRadiance));
  const markRow = HEIGHT / 2 - (HEIGHT / 2) * (Math.tan(12 * (Math.PI / 180)) / Math.tan(22.5 * (Math.PI / 180)));
  const seen = async (azimuth: number, rotation: number) => {
    await page.evaluate(([azimuth, rotation]) => {
      const element = document.querySelector('planar-mirror')!;
      element.cameraOrbit = [azimuth, 0, 4];
      element.environmentRotation = rotation;
    }, [azimuth, rotation]);
    const pixels = await readPixels(page);
    let asymmetry = 0;
    for (let k = 2; k < HEIGHT / 2; k++) {
      for (let x = 0; x < WIDTH; x++) {
        const above = pixelAt(pixels, x, HEIGHT / 2 - 1 - k);
        const below = pixelAt(pixels, x, HEIGHT / 2 + k);
        for (let c = 0; c < 3; c++) asymmetry += Math.abs(above[c] - below[c]);
      }
    }
    return {
      sky: dominant(discMean(pixels, WIDTH / 2, markRow, 2)),
      mirror: dominant(discMean(pixels, WIDTH / 2, HEIGHT - 1 - markRow, 2)),
      asymmetry: asymmetry / (3 * WIDTH * (HEIGHT / 2 - 2)),
    };
  };
  const views = {
    towardsPlusX: await seen(270, 0),
    towardsPlusZ: await seen(180, 0),
    towardsMinusZ: await seen(0, 0),
    turnedTowardsMinusZ: await seen(0, 90),
  };
  test.info().annotations.push({ type: 'orientation', description: JSON.stringify(views) });
  expect([views.towardsPlusX.sky, views.towardsPlusZ.sky, views.towardsMinusZ.sky, views.turnedTowardsMinusZ.sky]).toEqual(['red', 'green', 'blue', 'red']);
  for (const [name, view] of Object.entries(views)) {
    expect(view.mirror, `${name}: the mirror shows the mark below the horizon`).toBe(view.sky);
    expect(view.asymmetry, `${name}: rows below the horizon mirror those above (mean difference /255)`).toBeLessThan(1);
  }
});

test('floor="none" with plane="none": nothing under the teapot; floor="auto" brings the opaque floor back; the studio again is announced', async ({ page }) => {
  await openBlankPage(page);
  const orbit: [number, number, number] = [30, 25, 9];
  await mountElement(page, `paused time="1" disable-shadows plane="none" floor="none" background="#ff00ff" camera-orbit="${orbit.join(' ')}"`);
  const projector = new ScreenProjector(orbit);
  // The 8 x 8 floor, less a margin for its edge pixels.
  const corners: [number, number, number][] = [[-3.8, 0, 3.8], [3.8, 0, 3.8], [3.8, 0, -3.8], [-3.8, 0, -3.8]];
  const magentaOnFloor = (pixels: Pixels) => {
    let count = 0;
    for (let y = 0; y < HEIGHT; y++) {
      for (let x = 0; x < WIDTH; x++) {
        const [r, g, b] = pixelAt(pixels, x, y);
        if (projector.insidePolygon(corners, x, y) && r > 240 && g < 15 && b > 240) count++;
      }
    }
    return count;
  };
  const bare = await readPixels(page);
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.scene.objects.length), 'the teapot alone').toBe(1);
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.floor)).toBe('none');
  await page.evaluate(() => (document.querySelector('planar-mirror')!.floor = 'auto'));
  const floored = await readPixels(page);
  expect(magentaOnFloor(bare), 'background where the floor would be').toBeGreaterThan(3000);
  expect(magentaOnFloor(floored), 'background on the opaque floor').toBe(0);

  // An image, then the studio again: environment-change each time, with the URL, then null.
  expect(await useHDR(page, 'grey', encodeHDR('grey', 64, 32, () => [0.5, 0.5, 0.5]))).toBe('/generated/grey.hdr');
  const studio = await page.evaluate(async () => {
    const element = document.querySelector('planar-mirror')!;
    const changed = new Promise<string | null>((resolve) => element.addEventListener('environment-change', (event) => resolve(event.detail.url), { once: true }));
    element.removeAttribute('environment-image');
    return changed;
  });
  expect(studio).toBeNull();
});
