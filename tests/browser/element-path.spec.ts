import { expect, test, type Page } from '@playwright/test';
import { HEIGHT, WIDTH, mountElement, openBlankPage, readPixels, type Pixels } from './helpers/element-page';
import { mountMany } from './helpers/many-elements';

// How frames reach the screen (issue #14): one element on screen draws straight into the shared
// canvas shown in its box; several copy; one animation frame for the page; nothing drawn for a
// paused or off-screen element; antialiasing as a choice.

/** Where the page's shared WebGL canvas is: the index of the element whose shadow root holds it, or -1. */
function presenterIndex(page: Page): Promise<number> {
  return page.evaluate(() => {
    const canvas = window.planarMirrorDebug()!.gl.canvas as HTMLCanvasElement;
    const root = canvas.getRootNode();
    return [...document.querySelectorAll('planar-mirror')].findIndex((element) => element.shadowRoot === root);
  });
}

/** Counts, in the page, GL draw calls and 2D drawImage calls from now on; `read()` gives them. */
async function countCalls(page: Page): Promise<void> {
  await page.evaluate(() => {
    const counts = { draws: 0, copies: 0 };
    (window as unknown as { calls: typeof counts }).calls = counts;
    const gl = WebGL2RenderingContext.prototype;
    const drawElements = gl.drawElements;
    const drawArrays = gl.drawArrays;
    gl.drawElements = function (...args: Parameters<typeof drawElements>) {
      counts.draws++;
      return drawElements.apply(this, args);
    };
    gl.drawArrays = function (...args: Parameters<typeof drawArrays>) {
      counts.draws++;
      return drawArrays.apply(this, args);
    };
    const drawImage = CanvasRenderingContext2D.prototype.drawImage;
    CanvasRenderingContext2D.prototype.drawImage = function (this: CanvasRenderingContext2D, ...args: unknown[]) {
      counts.copies++;
      return (drawImage as (...a: unknown[]) => void).apply(this, args);
    };
  });
}

function calls(page: Page): Promise<{ draws: number; copies: number }> {
  return page.evaluate(() => ({ ...(window as unknown as { calls: { draws: number; copies: number } }).calls }));
}

function resetCalls(page: Page): Promise<void> {
  return page.evaluate(() => {
    const counts = (window as unknown as { calls: { draws: number; copies: number } }).calls;
    counts.draws = counts.copies = 0;
  });
}

const frames = (page: Page, n: number) =>
  page.evaluate((n) => new Promise<void>((resolve) => {
    const step = (k: number) => (k === 0 ? resolve() : requestAnimationFrame(() => step(k - 1)));
    step(n);
  }), n);

/** Mean of |a - b| over RGBA channels. */
function meanDifference(a: Pixels, b: Pixels): number {
  let total = 0;
  for (let i = 0; i < a.data.length; i++) total += Math.abs(a.data[i] - b.data[i]);
  return total / a.data.length;
}

/** The element's box as the page paints it (a screenshot: what is composited, not what toDataURL gives). */
async function painted(page: Page, selector: string): Promise<Pixels> {
  const png = await page.locator(selector).screenshot({ animations: 'disabled' });
  return page.evaluate(async (base64) => {
    const image = new Image();
    image.src = `data:image/png;base64,${base64}`;
    await image.decode();
    const canvas = document.createElement('canvas');
    canvas.width = image.width;
    canvas.height = image.height;
    const context = canvas.getContext('2d')!;
    context.drawImage(image, 0, 0);
    const data = context.getImageData(0, 0, image.width, image.height).data;
    return { width: image.width, height: image.height, data: Array.from(data) };
  }, png.toString('base64'));
}

/** Pixels of the teapot's gold. */
function warm(pixels: Pixels): number {
  let count = 0;
  const d = pixels.data;
  for (let i = 0; i < d.length; i += 4) if (d[i] > 60 && d[i] - d[i + 2] > 35 && d[i + 1] - d[i + 2] > 10) count++;
  return count;
}

test.describe('presentation', () => {
  test('one element on screen draws straight into the shared canvas in its box: no copy, the same image', async ({ page }) => {
    const problems = await openBlankPage(page);
    await countCalls(page);
    await mountElement(page, 'paused time="1" background="#202020"');
    await frames(page, 3);
    expect(await presenterIndex(page), 'the shared canvas is in the element').toBe(0);
    await resetCalls(page);
    await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      element.cameraOrbit = [40, 25, 9];
    });
    await frames(page, 3);
    const counted = await calls(page);
    expect(counted.draws, 'the new camera was drawn').toBeGreaterThan(0);
    expect(counted.copies, 'and not copied').toBe(0);
    // On screen is what toDataURL gives: the shared canvas, over the element's own (cleared) one.
    const shown = await painted(page, 'planar-mirror');
    const frame = await readPixels(page);
    expect([shown.width, shown.height]).toEqual([WIDTH, HEIGHT]);
    expect(warm(frame), 'the teapot').toBeGreaterThan(200);
    expect(meanDifference(shown, frame), 'painted vs toDataURL').toBeLessThan(2);
    // The element's own canvas keeps its role and label, under the shared one, which is hidden from assistive technology.
    const roles = await page.evaluate(() => {
      const root = document.querySelector('planar-mirror')!.shadowRoot!;
      const canvases = [...root.querySelectorAll('canvas')];
      return canvases.map((canvas) => [canvas.getAttribute('role'), canvas.getAttribute('aria-hidden'), getComputedStyle(canvas).pointerEvents]);
    });
    expect(roles).toEqual([['img', null, 'auto'], [null, 'true', 'none']]);
    expect(problems).toEqual([]);
  });

  test('a second element on screen: both copy their frames, each shows its own; removed, the first shows the canvas again', async ({ page }) => {
    const problems = await openBlankPage(page);
    await countCalls(page);
    await mountMany(page, 2, WIDTH, HEIGHT, (i) => `paused time="1" background="#202020" camera-orbit="${i * 90} 25 9" id="e${i}"`);
    await frames(page, 3);
    expect(await presenterIndex(page), 'no element shows the shared canvas').toBe(-1);
    await resetCalls(page);
    await page.evaluate(() => {
      for (const element of document.querySelectorAll('planar-mirror')) element.cameraOrbit = [element.cameraOrbit[0] + 10, 25, 9];
    });
    await frames(page, 3);
    const counted = await calls(page);
    expect(counted.copies, 'one copy per element').toBe(2);
    const first = await painted(page, '#e0');
    const second = await painted(page, '#e1');
    expect(warm(first)).toBeGreaterThan(200);
    expect(warm(second)).toBeGreaterThan(200);
    expect(meanDifference(first, second), 'two views, not one frame twice').toBeGreaterThan(3);
    expect(meanDifference(first, await readPixels(page, '#e0'))).toBeLessThan(2);

    await page.evaluate(() => document.querySelector('#e1')!.remove());
    await frames(page, 3);
    expect(await presenterIndex(page), 'the one left shows the canvas').toBe(0);
    const alone = await painted(page, '#e0');
    expect(meanDifference(alone, first), 'and the same image').toBeLessThan(2);
    expect(problems).toEqual([]);
  });

  test('one element in view, another scrolled away: the one in view presents, the other draws nothing', async ({ page }) => {
    const problems = await openBlankPage(page);
    await page.setViewportSize({ width: 400, height: 300 });
    await countCalls(page);
    await page.evaluate(async ([width, height]) => {
      document.body.innerHTML =
        `<planar-mirror id="near" style="width:${width}px;height:${height}px"></planar-mirror>` +
        `<div style="height: 3000px"></div>` +
        `<planar-mirror id="far" style="width:${width}px;height:${height}px"></planar-mirror>`;
      await Promise.all([...document.querySelectorAll('planar-mirror')].map((element) => new Promise((resolve) => element.addEventListener('load', resolve, { once: true }))));
    }, [WIDTH, HEIGHT]);
    await frames(page, 4);
    expect(await presenterIndex(page)).toBe(0);
    // Both animate; only the near one draws: one frame's draw calls per animation frame.
    await page.evaluate(() => document.querySelector<HTMLElement>('#near')!.setAttribute('paused', ''));
    await frames(page, 2);
    await resetCalls(page);
    await frames(page, 10);
    expect((await calls(page)).draws, 'the far, animated element draws nothing, the near one is paused').toBe(0);
    // Scrolled to the far one: it presents and animates again.
    await page.evaluate(() => document.querySelector('#far')!.scrollIntoView());
    await frames(page, 4);
    expect(await presenterIndex(page)).toBe(1);
    await resetCalls(page);
    await frames(page, 5);
    expect((await calls(page)).draws).toBeGreaterThan(0);
    expect((await calls(page)).copies).toBe(0);
    expect(warm(await painted(page, '#far'))).toBeGreaterThan(200);
    expect(problems).toEqual([]);
  });
});

test.describe('copies', () => {
  test('the shared buffer fits the largest frame on screen: a large element gone, the small ones copy from a small buffer', async ({ page }) => {
    const problems = await openBlankPage(page);
    const size = () => page.evaluate(() => {
      const canvas = window.planarMirrorDebug()!.gl.canvas;
      return [canvas.width, canvas.height];
    });
    await page.evaluate(async () => {
      document.body.innerHTML =
        '<planar-mirror id="large" paused style="display:inline-block;width:320px;height:240px"></planar-mirror>' +
        '<planar-mirror class="small" paused style="display:inline-block;width:80px;height:60px"></planar-mirror>' +
        '<planar-mirror class="small" paused style="display:inline-block;width:80px;height:60px"></planar-mirror>';
      await Promise.all([...document.querySelectorAll('planar-mirror')].map((element) => new Promise((resolve) => element.addEventListener('load', resolve, { once: true }))));
    });
    await frames(page, 3);
    expect(await size()).toEqual([320, 240]);
    await page.evaluate(() => document.querySelector('#large')!.remove());
    await frames(page, 3);
    expect(await size(), 'two small ones copy').toEqual([80, 60]);
    await page.evaluate(() => {
      for (const element of document.querySelectorAll('planar-mirror')) element.cameraOrbit = [60, 25, 9];
    });
    await frames(page, 3);
    for (const index of [0, 1]) expect(warm(await painted(page, `.small >> nth=${index}`)), `small element ${index}`).toBeGreaterThan(20);
    expect(problems).toEqual([]);
  });
});

test.describe('scheduling', () => {
  test('four animated elements share one animation frame callback a frame', async ({ page }) => {
    const problems = await openBlankPage(page);
    await mountMany(page, 4, 80, 60, (i) => `camera-orbit="${i * 90} 25 9"`);
    const counted = await page.evaluate(async () => {
      let requests = 0;
      let frames = 0;
      const original = window.requestAnimationFrame;
      window.requestAnimationFrame = (callback) => {
        requests++;
        return original.call(window, callback);
      };
      await new Promise((resolve) => setTimeout(resolve, 100));
      requests = 0;
      const start = performance.now();
      const stats = [...document.querySelectorAll('planar-mirror')].map(() => 0);
      await new Promise<void>((resolve) => {
        const tick = () => {
          frames++;
          document.querySelectorAll('planar-mirror').forEach((element, i) => (stats[i] = element.time));
          if (performance.now() - start > 800) resolve();
          else original.call(window, tick);
        };
        original.call(window, tick);
      });
      window.requestAnimationFrame = original;
      return { requests, frames, times: stats };
    });
    // Every element animates (its clock runs) ...
    for (const time of counted.times) expect(time).toBeGreaterThan(0.1);
    // ... with one request per frame for all four (four before: one per element).
    expect(counted.requests).toBeLessThanOrEqual(counted.frames + 2);
    expect(counted.requests).toBeGreaterThan(0);
    expect(problems).toEqual([]);
  });

  test('a paused, unchanged element draws no frame; a change draws exactly one', async ({ page }) => {
    const problems = await openBlankPage(page);
    await countCalls(page);
    await mountElement(page, 'paused time="2"');
    await frames(page, 3);
    await resetCalls(page);
    await page.waitForTimeout(1000);
    await frames(page, 2);
    expect((await calls(page)).draws, 'a second of a paused element').toBe(0);
    // One frame's draw calls, as drawn now (the shadow map is kept: nothing moved).
    await page.evaluate(() => document.querySelector('planar-mirror')!.drawFrames(1, 0));
    const perFrame = (await calls(page)).draws;
    expect(perFrame).toBeGreaterThan(0);
    await resetCalls(page);
    await page.evaluate(() => document.querySelector('planar-mirror')!.setAttribute('alpha', '0.5'));
    await frames(page, 5);
    expect((await calls(page)).draws, 'one frame for the change').toBe(perFrame);
    expect(problems).toEqual([]);
  });
});

test.describe('antialias', () => {
  /** Hard steps: neighbouring pixels (across and down) whose luminance differs by over 150 (the bright floor against black), which antialiasing splits in two. */
  function hardSteps(pixels: Pixels): number {
    const { width, height, data } = pixels;
    const luminance = (x: number, y: number) => {
      const i = (y * width + x) * 4;
      return 0.2126 * data[i] + 0.7152 * data[i + 1] + 0.0722 * data[i + 2];
    };
    let count = 0;
    for (let y = 0; y < height - 1; y++) {
      for (let x = 0; x < width - 1; x++) {
        const here = luminance(x, y);
        if (Math.abs(here - luminance(x + 1, y)) > 150) count++;
        if (Math.abs(here - luminance(x, y + 1)) > 150) count++;
      }
    }
    return count;
  }

  test('off, 4 and auto (none on this software rasterizer); 16 is clamped to the device', async ({ page }) => {
    const problems = await openBlankPage(page);
    await mountElement(page, 'paused time="1" background="#000000" plane="none" camera-orbit="30 25 7" antialias="off"');
    const off = await readPixels(page);
    await page.evaluate(() => document.querySelector('planar-mirror')!.setAttribute('antialias', '4'));
    const four = await readPixels(page);
    await page.evaluate(() => document.querySelector('planar-mirror')!.removeAttribute('antialias'));
    const auto = await readPixels(page);
    await page.evaluate(() => document.querySelector('planar-mirror')!.setAttribute('antialias', '16'));
    const sixteen = await readPixels(page);
    const info = await page.evaluate(() => {
      const gl = window.planarMirrorDebug()!.gl;
      const debug = gl.getExtension('WEBGL_debug_renderer_info');
      return { error: gl.getError(), renderer: String(debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : ''), max: gl.getParameter(gl.MAX_SAMPLES) as number, antialias: gl.getContextAttributes()!.antialias };
    });
    expect(info.error).toBe(0);
    expect(info.antialias, 'the shared context has no multisampling of its own').toBe(false);
    expect(hardSteps(off), 'the floor and teapot against black have hard edges').toBeGreaterThan(60);
    expect(hardSteps(four), 'hard steps with 4 samples vs none').toBeLessThan(hardSteps(off) * 0.6);
    expect(meanDifference(four, off)).toBeGreaterThan(0.05);
    if (/swiftshader/i.test(info.renderer)) expect(meanDifference(auto, off), 'auto is off on SwiftShader').toBe(0);
    else expect(meanDifference(auto, four), 'auto is 4 samples on a GPU').toBe(0);
    if (info.max <= 16) expect(meanDifference(sixteen, info.max === 4 ? four : sixteen)).toBe(0);
    expect(problems).toEqual([]);
  });

  test('a bad value warns, fires error and keeps the last good one', async ({ page }) => {
    await openBlankPage(page);
    const warnings: string[] = [];
    page.on('console', (message) => {
      if (message.type() === 'warning') warnings.push(message.text());
    });
    await mountElement(page, 'paused time="1" antialias="4"');
    const before = await readPixels(page);
    const errors = await page.evaluate(async () => {
      const element = document.querySelector('planar-mirror')!;
      const seen: unknown[] = [];
      element.addEventListener('error', (event) => seen.push((event as CustomEvent).detail));
      for (const bad of ['fast', '-1', '2.5', '99']) element.setAttribute('antialias', bad);
      await new Promise((resolve) => setTimeout(resolve, 50));
      return { seen, property: element.antialias };
    });
    expect(errors.seen).toHaveLength(4);
    for (const detail of errors.seen as { type: string; attribute: string }[]) expect(detail).toMatchObject({ type: 'attribute', attribute: 'antialias' });
    expect(warnings.filter((text) => text.includes('antialias'))).toHaveLength(4);
    expect(errors.property, 'the last good value').toBe('4');
    expect(meanDifference(await readPixels(page), before)).toBe(0);
  });

  test('a glossy mirror with antialiasing off blurs its reflection (the copy of an unresolved view)', async ({ page }) => {
    const problems = await openBlankPage(page);
    await mountElement(page, 'paused time="1" background="#202020" antialias="off"');
    const sharp = await readPixels(page);
    await page.evaluate(() => document.querySelector('planar-mirror')!.setAttribute('roughness', '0.6'));
    const glossy = await readPixels(page);
    expect(await page.evaluate(() => window.planarMirrorDebug()!.gl.getError())).toBe(0);
    expect(meanDifference(sharp, glossy)).toBeGreaterThan(0.3);
    expect(problems).toEqual([]);
  });
});
