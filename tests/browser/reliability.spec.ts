import { expect, test, type Page } from '@playwright/test';
import { HEIGHT, WIDTH, mountElement, openBlankPage, readPixels, type Pixels } from './helpers/element-page';
import { gpuObjects } from './helpers/many-elements';

// What a page can do to the element: take the GPU context away, have no WebGL2, connect and
// disconnect it hundreds of times, move it, hide it, resize it, and run it for a long time.

function meanDifference(a: Pixels, b: Pixels): number {
  let total = 0;
  for (let i = 0; i < a.data.length; i++) total += Math.abs(a.data[i] - b.data[i]);
  return total / a.data.length;
}

/** Counts requestAnimationFrame callbacks that run from now on (the page's own loop included). */
async function countAnimationFrames(page: Page, milliseconds: number): Promise<number> {
  return page.evaluate(async (milliseconds) => {
    let count = 0;
    const original = window.requestAnimationFrame;
    window.requestAnimationFrame = (callback) =>
      original.call(window, (now) => {
        count++;
        callback(now);
      });
    // Callbacks already queued were scheduled through the original: give them one frame to run.
    await new Promise((resolve) => setTimeout(resolve, 50));
    count = 0;
    await new Promise((resolve) => setTimeout(resolve, milliseconds));
    window.requestAnimationFrame = original;
    return count;
  }, milliseconds);
}

test.describe('context loss', () => {
  test('lose and restore: every GPU object is rebuilt, the image comes back, the page is told', async ({ page }) => {
    const problems = await openBlankPage(page);
    await mountElement(page, 'paused time="1"');
    const before = await readPixels(page);
    const liveBefore = (await gpuObjects(page))!.live;
    const events = await page.evaluate(async () => {
      const element = document.querySelector('planar-mirror')!;
      const seen: string[] = [];
      element.addEventListener('error', (event) => seen.push(`error:${(event as unknown as CustomEvent).detail.type}`));
      const restored = new Promise<void>((resolve) => element.addEventListener('context-restored', () => { seen.push('context-restored'); resolve(); }, { once: true }));
      const gl = window.planarMirrorDebug()!.gl;
      const extension = gl.getExtension('WEBGL_lose_context')!;
      extension.loseContext();
      await new Promise((resolve) => setTimeout(resolve, 100));
      seen.push(`lost:${gl.isContextLost()}`);
      // Drawing while lost is a no-op, not an exception.
      element.toDataURL();
      extension.restoreContext();
      await restored;
      return seen;
    });
    expect(events).toEqual(['error:context-lost', 'lost:true', 'context-restored']);
    const after = await readPixels(page);
    const objects = (await gpuObjects(page))!;
    expect(objects.live, 'the same GPU objects, rebuilt on the new context').toBe(liveBefore);
    // Counted from the restore: all that was deleted since are the environment's 5 set-up
    // temporaries (the studio, prefilter and integration programs, their framebuffer and the
    // source cube).
    expect(objects.deleted, 'deleted since the restore').toBe(5);
    expect(objects.created, 'created since the restore').toBe(objects.live + 5);
    expect(meanDifference(before, after), 'the image after the restore').toBeLessThan(1);
    expect(await page.evaluate(() => window.planarMirrorDebug()!.gl.getError())).toBe(0);
    expect(problems).toEqual([]);
  });
});

test.describe('no WebGL2', () => {
  test('the slotted fallback is shown and error says webgl-unavailable', async ({ page }) => {
    const problems: string[] = [];
    page.on('pageerror', (error) => problems.push(error.message));
    await page.goto('/tests/browser/pages/no-webgl2.html');
    await page.waitForFunction(() => (window as unknown as { planarMirrorReady?: boolean }).planarMirrorReady);
    await expect(page.locator('#fallback')).toBeVisible();
    const result = await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      const canvas = element.shadowRoot!.querySelector('canvas')!;
      return {
        errors: (window as unknown as { errors: { type: string; message: string }[] }).errors,
        canvasShown: canvas.checkVisibility(),
        stats: element.stats,
        debug: window.planarMirrorDebug(),
      };
    });
    expect(result.errors).toHaveLength(1);
    expect(result.errors[0].type).toBe('webgl-unavailable');
    expect(result.errors[0].message).toMatch(/WebGL2/);
    expect(result.canvasShown).toBe(false);
    expect(result.stats).toBeNull();
    expect(result.debug).toBeNull();
    expect(problems).toEqual([]);
  });
});

test.describe('lifecycle', () => {
  const CYCLES = 200;

  test(`${CYCLES} connect/disconnect cycles leak no GPU objects and leave no animation loop`, async ({ page }) => {
    test.setTimeout(90_000);
    const problems = await openBlankPage(page);
    // Animating (not paused): each connection starts the frame loop, each removal must stop it.
    await mountElement(page, 'shadow-map-size="256"');
    await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      (window as unknown as { kept: Element }).kept = element;
      element.remove();
    });
    const start = (await gpuObjects(page))!;
    const result = await page.evaluate(async (cycles) => {
      const element = (window as unknown as { kept: HTMLElementTagNameMap['planar-mirror'] }).kept;
      for (let i = 0; i < cycles; i++) {
        document.body.append(element);
        element.toDataURL();
        element.remove();
        if (i % 50 === 0) await new Promise((resolve) => requestAnimationFrame(resolve));
      }
      return window.planarMirrorDebug()!;
    }, CYCLES);
    expect(result.live, 'GPU objects alive after the cycles').toBe(start.live);
    expect(result.created - start.created, 'each cycle made its objects again').toBeGreaterThanOrEqual(CYCLES * 4);
    expect(result.deleted - start.deleted).toBe(result.created - start.created);
    expect(result.elements).toBe(0);
    expect(await countAnimationFrames(page, 300), 'animation frames after removal').toBe(0);
    // The count is real: connected and animating, the element asks for frames; removed, it stops.
    await page.evaluate(() => document.body.append((window as unknown as { kept: Element }).kept));
    expect(await countAnimationFrames(page, 300), 'animation frames while connected').toBeGreaterThan(2);
    await page.evaluate(() => (window as unknown as { kept: Element }).kept.remove());
    expect(await countAnimationFrames(page, 300), 'animation frames after the last removal').toBe(0);
    expect(problems).toEqual([]);
  });

  test('an element moved to another container keeps rendering', async ({ page }) => {
    await openBlankPage(page);
    await mountElement(page, 'paused time="1"');
    const before = await readPixels(page);
    const moved = await page.evaluate(async () => {
      const element = document.querySelector('planar-mirror')!;
      const box = document.createElement('section');
      document.body.append(box);
      box.append(element);
      element.setAttribute('camera-orbit', '120 25 9');
      await new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
      return { parent: element.parentElement!.localName, elements: window.planarMirrorDebug()!.elements };
    });
    expect(moved).toEqual({ parent: 'section', elements: 1 });
    const after = await readPixels(page);
    expect(meanDifference(before, after), 'the new view is drawn').toBeGreaterThan(1);
    expect(after.data.some((v, i) => i % 4 === 0 && v > 150), 'the teapot is there').toBe(true);
  });
});

test.describe('size', () => {
  for (const scale of [1, 3]) {
    test(`the backing store follows the element's size at device pixel ratio ${scale} (capped at 2)`, async ({ browser }) => {
      const context = await browser.newContext({ deviceScaleFactor: scale, viewport: { width: 320, height: 240 } });
      const page = await context.newPage();
      await openBlankPage(page);
      await mountElement(page, 'paused');
      const ratio = Math.min(scale, 2);
      const sizes = await page.evaluate(async () => {
        const element = document.querySelector('planar-mirror')!;
        const canvas = element.shadowRoot!.querySelector('canvas')!;
        const frame = () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
        const first = [canvas.width, canvas.height];
        element.style.width = '100px';
        element.style.height = '50px';
        await frame();
        await frame();
        return [first, [canvas.width, canvas.height]];
      });
      expect(sizes[0]).toEqual([WIDTH * ratio, HEIGHT * ratio]);
      expect(sizes[1]).toEqual([100 * ratio, 50 * ratio]);
      const pixels = await readPixels(page);
      expect([pixels.width, pixels.height]).toEqual([100 * ratio, 50 * ratio]);
      await context.close();
    });
  }

  test('a change of device pixel ratio is picked up by the next frame', async ({ page }) => {
    // (Chromium's emulation fires no resolution media-query change, which the element also
    // listens for; each frame reads the ratio, so the next one has the new size.)
    await openBlankPage(page);
    await mountElement(page, 'paused');
    const cdp = await page.context().newCDPSession(page);
    for (const ratio of [1.5, 1]) {
      await cdp.send('Emulation.setDeviceMetricsOverride', { width: 320, height: 240, deviceScaleFactor: ratio, mobile: false });
      const pixels = await readPixels(page);
      expect([pixels.width, pixels.height]).toEqual([WIDTH * ratio, HEIGHT * ratio]);
    }
  });

  for (const hiding of ['display: none', 'width: 0']) {
    test(`inside a container with ${hiding} that later appears`, async ({ page }) => {
      await openBlankPage(page);
      const result = await page.evaluate(async (hiding) => {
        document.body.innerHTML = `<div id="box" style="${hiding}"><planar-mirror paused style="width: 100%; height: 90px"></planar-mirror></div>`;
        const element = document.querySelector('planar-mirror')!;
        let loaded = false;
        element.addEventListener('load', () => (loaded = true), { once: true });
        const frame = () => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve)));
        await frame();
        await frame();
        const hidden = { loaded, stats: element.stats !== null };
        document.getElementById('box')!.setAttribute('style', 'width: 120px');
        await new Promise<void>((resolve) => {
          if (loaded) resolve();
          else element.addEventListener('load', () => resolve(), { once: true });
        });
        const canvas = element.shadowRoot!.querySelector('canvas')!;
        return { hidden, shown: [canvas.width, canvas.height] };
      }, hiding);
      expect(result.hidden).toEqual({ loaded: false, stats: true });
      expect(result.shown).toEqual([120, 90]);
      const pixels = await readPixels(page);
      expect(pixels.data.some((v, i) => i % 4 === 0 && v > 150), 'the teapot is drawn').toBe(true);
    });
  }
});
