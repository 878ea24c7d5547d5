import { expect, test, type Page } from '@playwright/test';
import { differingPixels, luminance, mountElement, openBlankPage, pixelAt, readPixels, ScreenProjector, type Pixels } from './helpers/element-page';

// glTF animation in the element and the engine (#24), on the fixtures of
// scripts/make-animated-models.mjs: the skinned bar bent by 90° in the view and in the floor
// mirror, compared with the same bar mirrored by hand; its shadow bending; the morph cube's
// lifted top face in the view, the reflection and the shadow; scrubbing equal to playing; a
// paused element drawing nothing; 200 joints; the events of play(); the bad animations
// reported while the model still draws. Screenshots: test-results/animation-*.png.

type Vec3 = [number, number, number];

/** The fixtures' red (lit, shaded or seen through the mirror's film). */
const isRed = ([r, g, b]: Vec3) => r > 50 && r > 2.2 * g && r > 2.2 * b;
const isGreen = ([r, g, b]: Vec3) => g > 40 && g > 1.6 * r && g > 1.3 * b;

async function screenshot(page: Page, name: string): Promise<void> {
  await page.locator('planar-mirror').screenshot({ path: `test-results/animation-${name}.png` });
}

/** Which pixels satisfy `test`, as a 0/1 mask. */
const mask = (pixels: Pixels, test: (p: Vec3) => boolean): Uint8Array => {
  const out = new Uint8Array(pixels.width * pixels.height);
  for (let y = 0; y < pixels.height; y++) for (let x = 0; x < pixels.width; x++) out[y * pixels.width + x] = test(pixelAt(pixels, x, y)) ? 1 : 0;
  return out;
};
const count = (m: Uint8Array) => m.reduce((sum, v) => sum + v, 0);
const xor = (a: Uint8Array, b: Uint8Array) => a.reduce((sum, v, i) => sum + (v !== b[i] ? 1 : 0), 0);

/**
 * Loads `url` with the engine's loadGLTF into the mounted element's scene, posed by `pose`
 * (animation name and time) and scaled by `scale`; as many copies as scales are given.
 */
async function addModels(page: Page, url: string, pose: [string, number] | null, scales: Vec3[]): Promise<void> {
  await page.evaluate(async ({ url, pose, scales }) => {
    const element = document.querySelector('planar-mirror')!;
    for (const scale of scales) {
      const model = await window.planarMirror.loadGLTF(url);
      (model.scale as Float32Array).set(scale);
      model.pose(pose ? pose[0] : null, pose ? pose[1] : 0);
      element.scene.add(model);
    }
    element.requestRender();
  }, { url, pose, scales });
}

const ORBIT: Vec3 = [25, 18, 6.5];
const TARGET: Vec3 = [-0.3, 0.2, 0];
const VIEW = `background="#404040" paused camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`;

test('the bar bent by 90°: bent in the view and in the floor mirror in the same frame, as the bar mirrored by hand', async ({ page }) => {
  const problems = await openBlankPage(page);
  const projector = new ScreenProjector(ORBIT, TARGET);
  // The element's floor mirror (a perfect one) shows the posed model and its image.
  await mountElement(page, `${VIEW} preset="none" alpha="0" disable-shadows`);
  await addModels(page, '/models/bent-bar.glb', ['Bend', 1], [[1, 1, 1]]);
  const mirrored = await readPixels(page);
  await screenshot(page, 'bar-bent-mirror');
  await addModels(page, '/models/bent-bar.glb', null, []);
  // By hand: no mirror, the model and a copy scaled by -1 in y (its image in the floor y = 0).
  await mountElement(page, `${VIEW} preset="none" plane="none" disable-shadows`);
  await addModels(page, '/models/bent-bar.glb', ['Bend', 1], [[1, 1, 1], [1, -1, 1]]);
  const byHand = await readPixels(page);
  await screenshot(page, 'bar-bent-by-hand');
  // The straight bar, for contrast.
  await mountElement(page, `${VIEW} preset="none" alpha="0" disable-shadows`);
  await addModels(page, '/models/bent-bar.glb', null, [[1, 1, 1]]);
  const straight = await readPixels(page);
  await screenshot(page, 'bar-straight-mirror');

  const red = mask(mirrored, isRed);
  expect(count(red), 'the bent bar and its image are drawn').toBeGreaterThan(300);
  // Silhouettes agree but for the antialiased edges.
  expect(xor(red, mask(byHand, isRed)), 'the mirror image matches the bar mirrored by hand').toBeLessThan(0.08 * count(red));
  // The arm (turned to -X, its axis at y = 1) and its image are red when bent, not when straight.
  for (const point of [[-0.6, 1, 0], [-0.6, -1, 0]] as Vec3[]) {
    const [x, y] = projector.project(point).map(Math.round);
    expect(isRed(pixelAt(mirrored, x, y)), `bent: red at ${point}`).toBe(true);
    expect(isRed(pixelAt(straight, x, y)), `straight: not red at ${point}`).toBe(false);
  }
  // The straight bar's top (y = 1.9) and its image are gone when bent.
  for (const point of [[0, 1.9, 0], [0, -1.9, 0]] as Vec3[]) {
    const [x, y] = projector.project(point).map(Math.round);
    expect(isRed(pixelAt(straight, x, y)), `straight: red at ${point}`).toBe(true);
    expect(isRed(pixelAt(mirrored, x, y)), `bent: not red at ${point}`).toBe(false);
  }
  expect(problems).toEqual([]);
});

test('the bent bar\'s shadow bends too: the floor under the turned arm darkens', async ({ page }) => {
  const problems = await openBlankPage(page);
  const orbit: Vec3 = [0, 55, 6];
  const target: Vec3 = [-0.3, 0, 0];
  const projector = new ScreenProjector(orbit, target);
  // An opaque floor (plane="none"), the sun high and a little behind, so the arm's shadow falls
  // 0.3 in front of it (towards the camera), where the arm does not hide it.
  await mountElement(page, `src="/models/bent-bar.glb" plane="none" background="#404040" paused sun-direction="0 1 -0.3" camera-orbit="${orbit.join(' ')}" camera-target="${target.join(' ')}"`);
  const straight = await readPixels(page);
  await screenshot(page, 'bar-shadow-straight');
  await page.evaluate(() => {
    document.querySelector('planar-mirror')!.currentTime = 1;
  });
  const bent = await readPixels(page);
  await screenshot(page, 'bar-shadow-bent');
  const floor = (pixels: Pixels, point: Vec3) => {
    const [x, y] = projector.project(point).map(Math.round);
    return luminance(pixelAt(pixels, x, y));
  };
  const under = [-0.7, 0, 0.3] as Vec3;
  const beside = [-0.7, 0, 1.0] as Vec3;
  expect(floor(straight, under), 'straight: the floor under the arm is lit').toBeGreaterThan(0.85 * floor(straight, beside));
  // The environment light still reaches a shadowed floor: it darkens by about a third.
  expect(floor(bent, under), 'bent: the floor under the arm is in its shadow').toBeLessThan(0.85 * floor(straight, under));
  expect(floor(bent, beside), 'bent: beside the shadow the floor is as lit as before').toBeGreaterThan(0.95 * floor(straight, beside));
  expect(problems).toEqual([]);
});

test('the morph cube\'s lifted top face shows in the view, the reflection and the shadow', async ({ page }) => {
  const problems = await openBlankPage(page);
  const projector = new ScreenProjector(ORBIT, [0, 0.3, 0]);
  // A mirror large enough for the grown cube's image, seen this low.
  const view = `background="#404040" paused size="16 16" camera-orbit="${ORBIT.join(' ')}" camera-target="0 0.3 0"`;
  const shot = async (extra: string, time: number | null, name: string) => {
    await mountElement(page, `src="/models/morph-cube.glb" ${view} ${extra}`);
    if (time !== null) await page.evaluate((time) => (document.querySelector('planar-mirror')!.currentTime = time), time);
    const pixels = await readPixels(page);
    await screenshot(page, name);
    return pixels;
  };
  const rest = await shot('alpha="0" disable-shadows', null, 'cube-rest');
  const grown = await shot('alpha="0" disable-shadows', 1, 'cube-grown');
  // Above the rest cube's top (y = 1) and below its image's bottom (y = -1): red only when grown.
  for (const point of [[0, 1.6, 0.5], [0, -1.6, 0.5]] as Vec3[]) {
    const [x, y] = projector.project(point).map(Math.round);
    expect(isRed(pixelAt(rest, x, y)), `rest: not red at ${point}`).toBe(false);
    expect(isRed(pixelAt(grown, x, y)), `grown: red at ${point}`).toBe(true);
  }
  // The shadow on an opaque floor, the sun 45° up from +X: twice as long when the cube is twice as tall.
  const sun = 'plane="none" sun-direction="1 1 0"';
  const shortShadow = await shot(sun, null, 'cube-shadow-rest');
  const longShadow = await shot(sun, 1, 'cube-shadow-grown');
  const [x, y] = projector.project([-2, 0, 0]).map(Math.round);
  const [cx, cy] = projector.project([-2, 0, 1.5]).map(Math.round);
  expect(luminance(pixelAt(shortShadow, x, y)), 'rest: the floor at x = -2 is lit').toBeGreaterThan(0.85 * luminance(pixelAt(shortShadow, cx, cy)));
  expect(luminance(pixelAt(longShadow, x, y)), 'grown: the floor at x = -2 is in its shadow').toBeLessThan(0.85 * luminance(pixelAt(shortShadow, x, y)));
  expect(problems).toEqual([]);
});

test('scrubbing with currentTime gives the image that playing to that time gives', async ({ page }) => {
  const problems = await openBlankPage(page);
  const view = 'src="/models/walker.glb" background="#404040" camera-orbit="30 15 4" camera-target="0 0.8 0"';
  await mountElement(page, `${view} paused autoplay`);
  const rest = await readPixels(page);
  // Played: the clock runs 36 frames of 1/60 s (0.6 s), drawn synchronously (no animation frame between).
  const played = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    element.paused = false;
    element.drawFrames(36, 1 / 60);
    element.paused = true;
    return element.currentTime;
  });
  expect(played).toBeCloseTo(0.6, 9);
  const playing = await readPixels(page);
  await screenshot(page, 'walker-played');
  await mountElement(page, `${view} paused`);
  await page.evaluate(() => (document.querySelector('planar-mirror')!.currentTime = 0.6));
  const scrubbed = await readPixels(page);
  await screenshot(page, 'walker-scrubbed');
  expect(differingPixels(playing, rest, 8), 'the pose at 0.6 s is not the rest pose').toBeGreaterThan(100);
  expect(differingPixels(playing, scrubbed, 2), 'scrubbed to 0.6 s = played to 0.6 s').toBe(0);
  expect(problems).toEqual([]);
});

/** Counts GL draw calls in the page from now on. */
async function countDraws(page: Page): Promise<() => Promise<number>> {
  await page.evaluate(() => {
    const counter = { draws: 0 };
    (window as unknown as { counter: typeof counter }).counter = counter;
    const proto = WebGL2RenderingContext.prototype;
    const drawElements = proto.drawElements;
    proto.drawElements = function (...args: Parameters<typeof drawElements>) {
      counter.draws++;
      return drawElements.apply(this, args);
    };
  });
  return () => page.evaluate(() => {
    const counter = (window as unknown as { counter: { draws: number } }).counter;
    const draws = counter.draws;
    counter.draws = 0;
    return draws;
  });
}

const frames = (page: Page, n: number) =>
  page.evaluate((n) => new Promise<void>((resolve) => {
    const step = (k: number) => (k === 0 ? resolve() : requestAnimationFrame(() => step(k - 1)));
    step(n);
  }), n);

test('paused draws nothing; play() draws every frame and advances; pause() stops both; the events say so', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'src="/models/bent-bar.glb" background="#404040" paused autoplay');
  await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const seen: string[] = [];
    (window as unknown as { seen: string[] }).seen = seen;
    for (const type of ['play', 'pause', 'loop', 'finished'] as const) element.addEventListener(type, () => seen.push(type));
  });
  const draws = await countDraws(page);
  await frames(page, 10);
  expect(await draws(), 'paused (autoplay waits for the clock): no draw').toBe(0);
  const before = await page.evaluate(() => document.querySelector('planar-mirror')!.paused);
  expect(before).toBe(true);
  await page.evaluate(() => document.querySelector('planar-mirror')!.play());
  await frames(page, 10);
  const playing = await page.evaluate(() => ({ paused: document.querySelector('planar-mirror')!.paused, time: document.querySelector('planar-mirror')!.currentTime }));
  expect(playing.paused).toBe(false);
  expect(playing.time).toBeGreaterThan(0);
  expect(await draws(), 'playing: frames are drawn').toBeGreaterThan(10);
  await page.evaluate(() => document.querySelector('planar-mirror')!.pause());
  await frames(page, 2);
  await draws();
  const stopped = await page.evaluate(() => document.querySelector('planar-mirror')!.currentTime);
  await frames(page, 10);
  expect(await draws(), 'paused again: no draw').toBe(0);
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.currentTime)).toBe(stopped);
  expect(await page.evaluate(() => (window as unknown as { seen: string[] }).seen)).toEqual(['play', 'pause']);
  expect(problems).toEqual([]);
});

test('play({ repetitions, pingpong }): a loop event between repetitions, finished after the last, on the clock', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'src="/models/bent-bar.glb" background="#404040" paused');
  const result = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const seen: string[] = [];
    element.addEventListener('loop', (event) => seen.push(`loop ${event.detail.count}`));
    element.addEventListener('finished', () => seen.push(`finished at ${element.currentTime}`));
    element.play({ repetitions: 3 });
    element.drawFrames(240, 1 / 60);
    const straight = { seen: [...seen], time: element.currentTime, paused: element.paused };
    seen.length = 0;
    element.play({ repetitions: 2, pingpong: true });
    element.drawFrames(90, 1 / 60);
    const half = element.currentTime;
    element.drawFrames(90, 1 / 60);
    element.pause();
    return { straight, pingpong: { seen, half, time: element.currentTime } };
  });
  expect(result.straight).toEqual({ seen: ['loop 1', 'loop 2', 'finished at 1'], time: 1, paused: true });
  // Back and forth: 1.5 s in, the second (backward) repetition is halfway back; at 2 s it is home.
  expect(result.pingpong.half).toBeCloseTo(0.5, 6);
  expect(result.pingpong).toMatchObject({ seen: ['loop 1', 'finished at 0'], time: 0 });
  expect(() => {}).not.toThrow();
  const refused = await page.evaluate(() => {
    try {
      document.querySelector('planar-mirror')!.play({ repetitions: 0 });
      return 'played';
    } catch (error) {
      return String(error);
    }
  });
  expect(refused).toMatch(/play: repetitions 0 must be a whole number from 1, or Infinity/);
  expect(problems).toEqual([]);
});

test('a model with 200 joints draws, curled into an arch, without a GL error', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'src="/models/joints-200.glb" background="#404040" paused camera-orbit="0 10 6" camera-target="-1.2 0.8 0"');
  const rest = await readPixels(page);
  await page.evaluate(() => (document.querySelector('planar-mirror')!.currentTime = 1));
  const coiled = await readPixels(page);
  await screenshot(page, 'joints-200-curled');
  const error = await page.evaluate(() => window.planarMirrorDebug()!.gl.getError());
  expect(error).toBe(0);
  expect(count(mask(coiled, isGreen)), 'the curled tube is drawn').toBeGreaterThan(150);
  // The arch's top, (-1.27, 1.27, 0): green when curled.
  const [x, y] = new ScreenProjector([0, 10, 6], [-1.2, 0.8, 0]).project([-1.27, 1.27, 0]).map(Math.round);
  expect(isGreen(pixelAt(coiled, x, y)), 'the top of the arch').toBe(true);
  expect(differingPixels(coiled, rest, 10), 'coiled differs from the straight rest pose').toBeGreaterThan(200);
  expect(problems).toEqual([]);
});

test('bad animations: an error each, naming the animation, the channel and the reason; the model drawn in its rest pose', async ({ page }) => {
  const problems = await openBlankPage(page);
  const result = await page.evaluate(async () => {
    document.body.innerHTML = '<planar-mirror style="width:160px;height:120px" background="#404040" paused autoplay></planar-mirror>';
    const element = document.querySelector('planar-mirror')!;
    const errors: { type: string; message: string }[] = [];
    element.addEventListener('error', (event) => errors.push({ type: event.detail.type, message: event.detail.message }));
    await new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
    element.setAttribute('src', '/tests/fixtures/gltf/bad-animations.gltf');
    await new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
    return { errors, names: element.availableAnimations };
  });
  expect(result.names).toEqual(['Spin']);
  expect(result.errors.map((error) => error.type)).toEqual(['model', 'model', 'model']);
  expect(result.errors[0].message).toMatch(/animation 3 \("Lost"\) is left out .*channel 0 targets node 7, which does not exist/);
  expect(result.errors[1].message).toMatch(/animation 1 \("Backwards"\) is left out .*key time 2 \(0\.5\) is not after key time 1 \(1\)/);
  expect(result.errors[2].message).toMatch(/animation 2 \("Short"\) is left out .*output has 6 numbers where its 3 key times ask for 9/);
  const pixels = await readPixels(page);
  await screenshot(page, 'bad-animations');
  expect(count(mask(pixels, isRed)), 'the box is drawn').toBeGreaterThan(200);
  // Its rest pose: a bad name is refused too, and the animation shown stays.
  const named = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const errors: string[] = [];
    element.addEventListener('error', (event) => errors.push(event.detail.message));
    element.setAttribute('animation-name', 'Backwards');
    return { errors, duration: element.duration };
  });
  expect(named.errors[0]).toMatch(/the model has no animation of that name \(it has "Spin"\); the animation shown stays/);
  expect(named.duration).toBe(1);
  expect(problems.filter((problem) => !problem.startsWith('console.error'))).toEqual([]);
});
