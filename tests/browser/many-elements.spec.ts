import { expect, test } from '@playwright/test';
import { openBlankPage } from './helpers/element-page';
import { cellDifference, gpuObjects, mountMany, summarise } from './helpers/many-elements';

// Chromium keeps at most 16 live WebGL contexts; every element draws with one shared context
// and shows its frame in its own canvas, so 24 on a page all render.

const COUNT = 24;
const WIDTH = 96;
const HEIGHT = 72;

/** Each element a different view: azimuth steps of 15 degrees, three floor opacities. */
function attributesOf(i: number): string {
  return `paused time="1" shadow-map-size="256" camera-orbit="${i * 15} 25 9" alpha="${[0.2, 0.5, 0.9][i % 3]}"`;
}

test.describe('many elements', () => {
  test(`${COUNT} elements on one page all render their own view`, async ({ page }) => {
    test.setTimeout(90_000);
    await page.setViewportSize({ width: 800, height: 400 });
    const problems = await openBlankPage(page);
    // Chromium warns "Too many active WebGL contexts" when it drops the oldest one.
    page.on('console', (message) => {
      if (/too many active webgl contexts|context lost/i.test(message.text())) problems.push(`console.${message.type()}: ${message.text()}`);
    });
    await mountMany(page, 1, WIDTH, HEIGHT, attributesOf);
    const single = (await gpuObjects(page))!;
    await mountMany(page, COUNT, WIDTH, HEIGHT, attributesOf);
    const frames = await summarise(page);
    expect(frames).toHaveLength(COUNT);
    for (const [i, frame] of frames.entries()) {
      expect([frame.width, frame.height], `element ${i} size`).toEqual([WIDTH, HEIGHT]);
      expect(frame.warm, `element ${i}: the teapot's gold`).toBeGreaterThan(60);
    }
    // Every pair differs: no element shows another's frame.
    let smallest = Infinity;
    for (let i = 0; i < COUNT; i++) {
      for (let j = i + 1; j < COUNT; j++) smallest = Math.min(smallest, cellDifference(frames[i], frames[j]));
    }
    expect(smallest, 'the closest two frames differ').toBeGreaterThan(0.5);
    // One context: the programs and the teapot's meshes are made once for all of them.
    const objects = await gpuObjects(page);
    expect(objects?.elements).toBe(COUNT);
    // The full teapot (shadow pass) and its coarse mesh (images this small), each once, and
    // each element's mirror quad (its own shape data).
    expect(objects?.meshes, 'one full and one coarse teapot mesh for every element, and a quad per mirror').toBe(2 + COUNT);
    // Programs, the shadow map and the teapots are there once; each more element adds only its
    // mirror's quad (a vertex array and 3 buffers).
    expect(objects!.live - single.live).toBe(4 * (COUNT - 1));
    expect(problems).toEqual([]);
  });

  test('time per frame: 1 element and 24 elements', async ({ page }) => {
    test.setTimeout(90_000);
    await page.setViewportSize({ width: 800, height: 400 });
    await openBlankPage(page);
    const attributes = (i: number) => `paused time="1" shadow-map-size="256" camera-orbit="${i * 15} 25 9"`;
    const measure = () =>
      page.evaluate(() => {
        const elements = [...document.querySelectorAll('planar-mirror')];
        const frames = 10;
        for (const element of elements) element.drawFrames(1);
        const start = performance.now();
        for (let f = 0; f < frames; f++) for (const element of elements) element.drawFrames(1);
        // Wait for the GPU: a read-back of one pixel through the last element.
        window.planarMirrorDebug()!.gl.finish();
        return (performance.now() - start) / frames;
      });
    await mountMany(page, 1, WIDTH, HEIGHT, attributes);
    const one = await measure();
    await mountMany(page, COUNT, WIDTH, HEIGHT, attributes);
    const many = await measure();
    const note = `${WIDTH}x${HEIGHT} px, SwiftShader: 1 element ${one.toFixed(1)} ms/frame, ${COUNT} elements ${many.toFixed(1)} ms/frame (${(many / COUNT).toFixed(1)} ms each)`;
    test.info().annotations.push({ type: 'frame time', description: note });
    console.log(`frame time: ${note}`);
    expect(many).toBeGreaterThan(0);
  });
});
