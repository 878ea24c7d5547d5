import { writeFileSync } from 'node:fs';
import { expect, test, type Page, type TestInfo } from '@playwright/test';
import {
  addShape,
  countPixels,
  differingPixels,
  HEIGHT,
  isRed,
  isWarm,
  luminance,
  mountElement,
  openBlankPage,
  pixelAt,
  readPixels,
  ScreenProjector,
  setAttributes,
  WIDTH,
} from './helpers/element-page';

// Invariants of the method (TECHNIQUE.md) that hold in any view, written against mutations of
// the renderer that the rest of the suite let through (issue 16): the stencil, not the
// scissor, confines a reflection; the surface pass gives its pixels back; a limit panel is lit
// like the surface it stands for; shadows in a reflection are the reflected shadows; nested
// images keep their colours; alpha blends surface over reflection in proportion; and an
// unmasked reflection is the scene's mirrored twin. Each test fails with its mutation applied
// by hand (the stencil test ALWAYS, the surface's stencil op KEEP, the panel's world normal,
// the shadow looked up at the reflected position, swapped blend factors...).

/** Sets a field of the element's renderer settings (private: a test-only switch). */
async function setRendererSetting(page: Page, name: string, value: unknown): Promise<void> {
  await page.evaluate(
    ([name, value]) => {
      (window.planarMirrorRenderer(document.querySelector('planar-mirror')!)!.settings as unknown as Record<string, unknown>)[name] = value;
    },
    [name, value] as const,
  );
}

/** Saves the element's current frame as a PNG attachment of the test (for a person to look at). */
async function attachFrame(page: Page, testInfo: TestInfo, name: string): Promise<void> {
  const url = await page.evaluate(() => document.querySelector('planar-mirror')!.toDataURL());
  const path = testInfo.outputPath(`${name}.png`);
  writeFileSync(path, Buffer.from(url.slice(url.indexOf(',') + 1), 'base64'));
  await testInfo.attach(name, { path, contentType: 'image/png' });
}

// Two facing wall mirrors, x = +1 (the element's, facing -x) and x = -1 (a child, facing +x),
// seen from x = -0.9 looking down the corridor along +x (mirrors.spec.ts has the same set-up).
const CORRIDOR_ORBIT: [number, number, number] = [270, 0, 0.9];
function corridor(target: readonly number[] = [0, 0, 0]): string {
  return `background="#202020" paused preset="none" plane="-1 0 0 1" size="8 4" disable-shadows camera-target="${target.join(' ')}" camera-orbit="${CORRIDOR_ORBIT.join(' ')}"`;
}

test.describe('method invariants', () => {
  let problems: string[] = [];
  test.beforeEach(async ({ page }) => {
    problems = await openBlankPage(page);
  });
  test.afterEach(() => expect(problems).toEqual([]));

  test('the stencil, not the scissor, keeps a reflection inside its mirror in a diagonal view', async ({ page }, testInfo) => {
    // A 3 x 3 floor mirror seen along its diagonal: on screen a diamond, whose bounding
    // rectangle (the scissor) holds as much floor-less background as mirror.
    const orbit: [number, number, number] = [45, 14, 8];
    const projector = new ScreenProjector(orbit);
    const corners = [[-1.5, 0, 1.5], [1.5, 0, 1.5], [1.5, 0, -1.5], [-1.5, 0, -1.5]] as const;
    await mountElement(page, `paused time="1" size="3 3" alpha="1" disable-shadows camera-orbit="${orbit.join(' ')}"`);
    const realOnly = await readPixels(page);
    const outsideMirrorAndTeapot = (x: number, y: number): boolean =>
      !projector.insidePolygon(corners, x, y, 1.5) && !isWarm(pixelAt(realOnly, x, y));

    await setAttributes(page, { alpha: '0', masking: 'none' });
    const leaking = countPixels(await readPixels(page), isWarm, outsideMirrorAndTeapot);
    await attachFrame(page, testInfo, 'unmasked');
    await setAttributes(page, { masking: 'stencil' });
    const scissored = countPixels(await readPixels(page), isWarm, outsideMirrorAndTeapot);
    await setRendererSetting(page, 'scissor', false);
    const stencilOnly = countPixels(await readPixels(page), isWarm, outsideMirrorAndTeapot);
    await attachFrame(page, testInfo, 'stencil-only');
    expect(leaking, 'warm pixels outside the mirror without the stencil').toBeGreaterThan(150);
    expect(scissored, 'warm pixels outside the mirror, stencil and scissor').toBeLessThanOrEqual(3);
    expect(stencilOnly, 'warm pixels outside the mirror, stencil alone').toBeLessThanOrEqual(3);
  });

  test('an opaque mirror hides what it reflects, nested reflections included (the surface pass unwinds the stencil)', async ({ page }, testInfo) => {
    // The mirror in view is opaque: recursion 2 must look exactly like recursion 1. If its
    // surface pass left the nested mirror's pixels tagged, that surface would skip them.
    await mountElement(
      page,
      `${corridor()} alpha="1" recursion="1"`,
      '<mirror-surface plane="1 0 0 1" size="8 4" alpha="0.3"></mirror-surface>',
    );
    await addShape(page, 'Sphere', { position: [0, 0, 0.9], radius: 0.2, color: '#ff0000' });
    const one = await readPixels(page);
    await setAttributes(page, { recursion: '2' });
    const two = await readPixels(page);
    await attachFrame(page, testInfo, 'recursion-2');
    expect(countPixels(two, isRed), 'red pixels: the sphere is hidden behind the opaque mirror').toBe(0);
    expect(differingPixels(one, two, 2), 'pixels differing between recursion 1 and 2').toBe(0);
  });

  test('a mirror past the recursion limit is lit like the opaque surface it stands for', async ({ page }, testInfo) => {
    // The far wall (alpha 1) seen in the near one: at recursion 1 a limit panel (its own cheap
    // shader, lit on the CPU), at recursion 2 its real surface, opaque over its reflection.
    // Both are lit in the reflected space: normal, light and up reflected together.
    await mountElement(
      page,
      `${corridor()} alpha="0" recursion="1"`,
      '<mirror-surface plane="1 0 0 1" size="8 4" alpha="1"></mirror-surface>',
    );
    const panel = await readPixels(page);
    await attachFrame(page, testInfo, 'limit-panel');
    await setAttributes(page, { recursion: '2' });
    const surface = await readPixels(page);
    await attachFrame(page, testInfo, 'surface');
    // The far wall's image fills the view (the panel leaves out only the small specular term).
    const [x, y] = [WIDTH / 2, HEIGHT / 2];
    expect(luminance(pixelAt(panel, x, y)), `limit panel pixel ${pixelAt(panel, x, y)}`).toBeGreaterThan(40);
    expect(differingPixels(panel, surface, 6), 'pixels where the limit panel and the surface differ').toBe(0);
  });

  test('shadows seen in a mirror are the mirror images of the real shadows', async ({ page }, testInfo) => {
    // A wall mirror at z = -3 facing +z, a grey floor slab and a box above it. The light is at
    // (3, 8, 4) aiming at the origin: the box's centre casts its shadow at c - L * c.y / L.y.
    const orbit: [number, number, number] = [0, 30, 9];
    const target: [number, number, number] = [0, 0.5, -3];
    const projector = new ScreenProjector(orbit, target);
    const boxY = 1;
    const shadow: [number, number, number] = [(-3 * boxY) / 8, 0, (-4 * boxY) / 8];
    const mirrored = (p: [number, number, number]): [number, number, number] => [p[0], p[1], -6 - p[2]];
    const [sx, sy] = projector.project(mirrored(shadow));
    const [lx, ly] = projector.project(mirrored([2, 0, 1.5]));
    await mountElement(
      page,
      `paused preset="none" plane="0 0 1 3" size="8 4" center="0 2 -3" up="0 1 0" alpha="0" disable-shadows camera-target="${target.join(' ')}" camera-orbit="${orbit.join(' ')}"`,
    );
    await addShape(page, 'Box', { position: [0, -0.05, 0], scale: [8, 0.1, 6], color: '#b0b0b0', roughness: 1 });
    await addShape(page, 'Box', { position: [0, boxY, 0], scale: [0.8, 0.8, 0.8], color: '#4060ff' });
    const off = await readPixels(page);
    await setAttributes(page, { 'disable-shadows': null });
    const on = await readPixels(page);
    await attachFrame(page, testInfo, 'shadows');
    const darkening = luminance(pixelAt(off, sx, sy)) - luminance(pixelAt(on, sx, sy));
    const litChange = luminance(pixelAt(off, lx, ly)) - luminance(pixelAt(on, lx, ly));
    expect(darkening, `darkening at the shadow's image (${sx.toFixed(0)}, ${sy.toFixed(0)})`).toBeGreaterThan(25);
    expect(Math.abs(litChange), `change at a lit point's image (${lx.toFixed(0)}, ${ly.toFixed(0)})`).toBeLessThan(3);
  });

  test('a box keeps its colours in nested reflections (depths 1, 2 and 3)', async ({ page }, testInfo) => {
    // Perfect mirrors (alpha 0): the image of a face at any depth has the colour of the real
    // face it is the image of. Face of image k that looks at the camera (-x): the real box's
    // +x face for odd k (lit by the sun), its -x face for even k (turned from the sun).
    // The camera looks down the corridor from (-0.9, 0.3, -0.55); the box lies below and to
    // the side of that line, far enough off it that no image hides the next one's face.
    const box: [number, number, number] = [0, -0.35, 0.45];
    const half = 0.15;
    const target: [number, number, number] = [0, 0.3, -0.55];
    const projector = new ScreenProjector(CORRIDOR_ORBIT, target);
    await mountElement(
      page,
      `${corridor(target)} alpha="0" recursion="3"`,
      '<mirror-surface plane="1 0 0 1" size="8 4" alpha="0"></mirror-surface>',
    );
    await addShape(page, 'Box', { position: box, scale: [2 * half, 2 * half, 2 * half], color: '#d08040', roughness: 1 });
    const nested = await readPixels(page);
    await attachFrame(page, testInfo, 'nested');
    const images = [1, 2, 3].map((k) => pixelAt(nested, ...projector.project([box[0] + 2 * k - half, box[1], box[2]])));

    // The real faces seen directly, from inside the corridor.
    const direct: Record<'+x' | '-x', [number, number, number]> = { '+x': [0, 0, 0], '-x': [0, 0, 0] };
    for (const [face, azimuth, sign] of [['+x', 90, 1], ['-x', 270, -1]] as const) {
      const orbit: [number, number, number] = [azimuth, 0, 0.7];
      await setAttributes(page, { 'camera-target': box.join(' '), 'camera-orbit': orbit.join(' ') });
      const view = await readPixels(page);
      await attachFrame(page, testInfo, `face${face}`);
      direct[face] = pixelAt(view, ...new ScreenProjector(orbit, box).project([box[0] + sign * half, box[1], box[2]]));
    }
    expect(luminance(direct['+x']) - luminance(direct['-x']), 'the sunlit face is the brighter').toBeGreaterThan(20);
    for (let k = 1; k <= 3; k++) {
      const expected = direct[k % 2 === 1 ? '+x' : '-x'];
      const seen = images[k - 1];
      for (let c = 0; c < 3; c++) {
        expect(Math.abs(seen[c] - expected[c]), `depth ${k}: ${seen} against the direct ${expected}`).toBeLessThanOrEqual(4);
      }
    }
  });

  test('alpha 0.25 blends a quarter of the surface over three quarters of the reflection', async ({ page }, testInfo) => {
    // 0.25, not 0.5: swapped blend factors give 0.75 surface + 0.25 reflection, which 0.5 hides.
    const orbit: [number, number, number] = [30, 25, 9];
    const projector = new ScreenProjector(orbit);
    const corners = [[-4, 0, 4], [4, 0, 4], [4, 0, -4], [-4, 0, -4]] as const;
    // Over an opaque background: the blend is checked against colours, not transparency.
    await mountElement(page, `background="#202020" paused time="1" alpha="0" camera-orbit="${orbit.join(' ')}"`);
    const reflection = await readPixels(page);
    await setAttributes(page, { alpha: '1' });
    const surface = await readPixels(page);
    await setAttributes(page, { alpha: '0.25' });
    const blended = await readPixels(page);
    await attachFrame(page, testInfo, 'alpha-0.25');
    let compared = 0;
    let contrasted = 0;
    let reflectedTeapot = 0;
    let worst = 0;
    for (let y = 0; y < HEIGHT; y++) {
      for (let x = 0; x < WIDTH; x++) {
        if (!projector.insidePolygon(corners, x, y, -1.5)) continue;
        const r = pixelAt(reflection, x, y);
        const s = pixelAt(surface, x, y);
        const b = pixelAt(blended, x, y);
        compared++;
        if (isWarm(r) && !isWarm(s)) reflectedTeapot++;
        if (Math.max(...[0, 1, 2].map((c) => Math.abs(s[c] - r[c]))) > 40) contrasted++;
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(b[c] - (0.25 * s[c] + 0.75 * r[c])));
      }
    }
    // The references are what they claim: alpha 0 shows the reflected teapot, alpha 1 hides it.
    expect(reflectedTeapot, 'teapot pixels reflected at alpha 0 and hidden at alpha 1').toBeGreaterThan(300);
    expect(compared, 'mirror pixels compared').toBeGreaterThan(3000);
    expect(contrasted, 'mirror pixels where surface and reflection differ by over 40/255').toBeGreaterThan(300);
    expect(worst, 'largest error against 0.25 surface + 0.75 reflection (0..255)').toBeLessThanOrEqual(2);
  });

  test('an unmasked reflection is the scene mirrored by hand, lit by the mirrored light', async ({ page }, testInfo) => {
    // A wall mirror at x = 2 facing -x, masking="none": the reflection is drawn wherever it
    // projects. The twin: each box reflected through x = 2 by hand (x -> 4 - x, a turn about y
    // negated), drawn with the mirror turned away and the light reflected the same way.
    const orbit: [number, number, number] = [255, 15, 5];
    const target: [number, number, number] = [1.6, 0.6, 0];
    const boxes = [
      { position: [0, 0.5, 0], scale: [0.8, 0.8, 0.8], rotation: [0, 0.4, 0], color: '#e03020' },
      { position: [0.9, 1.1, 1.3], scale: [0.4, 1.2, 0.6], rotation: [0, -0.7, 0], color: '#30c040' },
      { position: [-0.4, 0.4, -1.4], scale: [1.0, 0.3, 0.5], rotation: [0.5, 0, 0], color: '#3050e0' },
    ] as const;
    await mountElement(
      page,
      // The sun only: the studio environment is not mirror-symmetric, so a twin mirrored by hand
      // would need the environment mirrored too (the reflection pass mirrors it for its light).
      `background="#202020" environment-intensity="0" paused preset="none" masking="none" plane="1 0 0 -2" size="6 4" center="2 1 0" up="0 1 0" alpha="0" disable-shadows camera-target="${target.join(' ')}" camera-orbit="${orbit.join(' ')}"`,
    );
    await page.evaluate((boxes) => {
      const { Box } = window.planarMirror;
      const element = document.querySelector('planar-mirror')!;
      const real = boxes.map((options) => new Box(options));
      const twins = boxes.map(({ position: [x, y, z], rotation: [a, b, c], ...rest }) =>
        new Box({ ...rest, position: [4 - x, y, z], rotation: [a, -b, -c], visible: false }));
      for (const box of [...real, ...twins]) element.scene.add(box);
      (window as unknown as { boxes: { real: typeof real; twins: typeof twins } }).boxes = { real, twins };
    }, boxes);
    // The mirror turned away (normal +x, the camera on its -x side): no reflection, the real boxes.
    const realOnly = await readPixels(page);
    await setAttributes(page, { plane: '-1 0 0 2' });
    const reflected = await readPixels(page);
    await attachFrame(page, testInfo, 'reflected');
    // The sun reflected through x = 2 with the boxes: (3, 8, 4) towards it becomes (-3, 8, 4).
    await setAttributes(page, { plane: '1 0 0 -2', 'sun-direction': '-3 8 4' });
    await page.evaluate(() => {
      const { boxes } = window as unknown as { boxes: { real: { visible: boolean }[]; twins: { visible: boolean }[] } };
      for (const box of boxes.real) box.visible = false;
      for (const box of boxes.twins) box.visible = true;
    });
    const twin = await readPixels(page);
    await attachFrame(page, testInfo, 'twin');

    // Compared where no real box is (the main pass draws those over the reflection), one
    // pixel of antialiased edge around them left out.
    const background = pixelAt(realOnly, 0, 0);
    const isBackground = (x: number, y: number) =>
      x >= 0 && y >= 0 && x < WIDTH && y < HEIGHT && Math.max(...[0, 1, 2].map((c) => Math.abs(pixelAt(realOnly, x, y)[c] - background[c]))) <= 2;
    const clear = (x: number, y: number) => {
      for (let dy = -1; dy <= 1; dy++) for (let dx = -1; dx <= 1; dx++) if (!isBackground(Math.min(WIDTH - 1, Math.max(0, x + dx)), Math.min(HEIGHT - 1, Math.max(0, y + dy)))) return false;
      return true;
    };
    const twinPixels = countPixels(twin, (rgb) => Math.max(...[0, 1, 2].map((c) => Math.abs(rgb[c] - background[c]))) > 2, clear);
    expect(twinPixels, 'pixels of the twin boxes compared').toBeGreaterThan(800);
    expect(differingPixels(reflected, twin, 24, clear), 'pixels where the reflection and the twin differ by over 24/255').toBeLessThanOrEqual(8);
    expect(differingPixels(reflected, twin, 6, clear), 'pixels where they differ by over 6/255').toBeLessThanOrEqual(24);
  });
});
