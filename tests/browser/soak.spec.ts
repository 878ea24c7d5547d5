import { expect, test } from '@playwright/test';
import { openBlankPage } from './helpers/element-page';

// A long run: 5,000 animated frames (drawn back to back, small canvas, a cheap animated scene)
// with gl.getError() checked every 250 frames and the heap measured after each 1,000.

const FRAMES = 5000;
const CHUNK = 1000;
const CHECK_EVERY = 250;

test('soak: 5,000 animated frames with no GL error and a flat heap', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = await openBlankPage(page);
  await page.evaluate(async () => {
    document.body.innerHTML = '<planar-mirror preset="none" shadow-map-size="128" camera-orbit="30 30 7" style="width:48px;height:36px"></planar-mirror>';
    const element = document.querySelector('planar-mirror')!;
    await new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
    // A box bobbing through the mirror floor: the animation clock drives it every frame.
    const box: InstanceType<typeof window.planarMirror.Box> & { update?: (time: number) => boolean } = new window.planarMirror.Box({ color: '#c8a060', width: 1.5, height: 1.5, depth: 1.5 });
    box.update = (time: number) => {
      box.position[1] = 0.5 + 0.5 * Math.sin(time * 3);
      box.rotation[1] = time;
      return true;
    };
    element.scene.add(box);
  });
  const cdp = await page.context().newCDPSession(page);
  const heap: number[] = [];
  const errors: number[] = [];
  let drawn = 0;
  const startTime = await page.evaluate(() => document.querySelector('planar-mirror')!.time);
  while (drawn < FRAMES) {
    const chunkErrors = await page.evaluate(
      ([chunk, every]) => {
        const element = document.querySelector('planar-mirror')!;
        const gl = window.planarMirrorDebug()!.gl;
        const found: number[] = [];
        for (let i = 0; i < chunk; i += every) {
          element.drawFrames(every, 1 / 60);
          found.push(gl.getError());
        }
        return found;
      },
      [CHUNK, CHECK_EVERY] as const,
    );
    errors.push(...chunkErrors);
    drawn += CHUNK;
    await cdp.send('HeapProfiler.collectGarbage');
    heap.push((await cdp.send('Runtime.getHeapUsage')).usedSize);
  }
  const end = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    return { time: element.time, drawCalls: element.stats!.drawCalls };
  });
  test.info().annotations.push({ type: 'soak', description: `${drawn} frames; heap after each ${CHUNK}: ${heap.map((h) => (h / 1e6).toFixed(2)).join(', ')} MB` });
  expect(drawn).toBe(FRAMES);
  expect(errors.length).toBe(FRAMES / CHECK_EVERY);
  expect(errors.every((e) => e === 0), `gl.getError() every ${CHECK_EVERY} frames: ${errors.join(',')}`).toBe(true);
  expect(end.time - startTime, 'the clock advanced every frame').toBeGreaterThanOrEqual(FRAMES / 60 - 0.01);
  expect(end.drawCalls, 'still drawing').toBeGreaterThan(2);
  // Flat: after the first thousand frames (warm-up), the heap grows by less than 512 kB.
  expect(heap[heap.length - 1] - heap[0], `heap ${heap.join(', ')}`).toBeLessThan(512 * 1024);
  expect(problems).toEqual([]);
});
