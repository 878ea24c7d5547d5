import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { expect, test, type CDPSession, type Page } from '@playwright/test';
import {
  dataURIBufferModel, manyVertexPrimitives, nodeChain, pointModel, repeatedRoots, sharedMesh, texturedTriangle,
  triangleModel, uniformJPEG, blackPNG, zeroFilledModel,
} from '../helpers/hostile-files';
import { differingPixels, mountElement, openBlankPage, readPixels, WIDTH, HEIGHT } from './helpers/element-page';

// Issue #32 through the element, one test per row of its table: each hostile file, made here
// and served from 127.0.0.1, gets its `error` of the right type within 1 s, the longest task
// meanwhile is at most 300 ms, the JS heap (after a collection) and the GPU's scene data are back
// within 5 MB of before, and the model shown before is still what is drawn; a texture over the
// limits costs that texture only (#28): the model is drawn without it. One page for them all
// (serial): the good model is loaded once.

const MIB = 1 << 20;
let server: Server;
let origin = '';
const files = new Map<string, [string, Uint8Array]>();

test.beforeAll(async () => {
  const glb = 'model/gltf-binary';
  const gltf = 'model/gltf+json';
  files.set('/good.glb', [glb, triangleModel(1)]);
  files.set('/small-texture.glb', [glb, texturedTriangle(blackPNG(4, 4), 'image/png')]);
  files.set('/chain.glb', [glb, nodeChain(100_000)]);
  files.set('/roots.glb', [glb, repeatedRoots(100_000)]);
  files.set('/shared.glb', [glb, sharedMesh(100_000, 3)]);
  const text = (json: string) => new Uint8Array(Buffer.from(json));
  files.set('/zero-filled.gltf', [gltf, text(zeroFilledModel(4_000_000, 8_000_000))]);
  files.set('/two-primitives.glb', [glb, manyVertexPrimitives(2, 81)]);
  const jpeg = uniformJPEG(16384, 16384);
  files.set('/huge.jpg', ['image/jpeg', jpeg]);
  files.set('/huge.png', ['image/png', blackPNG(16384, 16384)]);
  files.set('/huge-texture.glb', [glb, texturedTriangle(jpeg, 'image/jpeg')]);
  files.set('/wide.glb', [glb, triangleModel(1e6)]);
  files.set('/point.glb', [glb, pointModel()]);
  files.set('/data-texture.glb', [glb, texturedTriangle(new Uint8Array(MIB).fill(7), 'image/png', 'data-uri')]);
  // 30 MB of binary: a 40 MB .gltf.
  files.set('/data-buffer.gltf', [gltf, text(dataURIBufferModel(30 * MIB, false))]);
  files.set('/data-buffer-overrun.gltf', [gltf, text(dataURIBufferModel(30 * MIB, true))]);
  server = createServer((request, response) => {
    const file = files.get(new URL(request.url ?? '/', 'http://x').pathname);
    if (!file) {
      response.writeHead(404, { 'access-control-allow-origin': '*' }).end();
      return;
    }
    response.writeHead(200, { 'content-type': file[0], 'access-control-allow-origin': '*' }).end(file[1]);
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  origin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});

test.afterAll(async () => {
  server.closeAllConnections();
  await new Promise((resolve) => server.close(resolve));
});

test.describe.configure({ mode: 'serial' });

let page: Page;
let cdp: CDPSession;
let problems: string[];
const warnings: string[] = [];

test.beforeAll(async ({ browser }) => {
  page = await browser.newPage({ viewport: { width: 320, height: 240 } });
  page.on('console', (message) => {
    if (message.type() === 'warning') warnings.push(message.text());
  });
  cdp = await page.context().newCDPSession(page);
  problems = await openBlankPage(page);
  await mountElement(page, `src="${origin}/good.glb" background="#202020" paused disable-shadows`);
  // Long tasks from here on, for each row to read.
  await page.evaluate(() => {
    const tasks: number[] = [];
    (window as unknown as { longTasks: number[] }).longTasks = tasks;
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) tasks.push(entry.duration);
    }).observe({ type: 'longtask' });
  });
});

test.afterAll(async () => {
  await page.close();
});

/** The JS heap in use after a full collection, in bytes. */
async function heap(): Promise<number> {
  await cdp.send('HeapProfiler.collectGarbage');
  await cdp.send('HeapProfiler.collectGarbage');
  return (await cdp.send('Runtime.getHeapUsage')).usedSize;
}

interface Outcome {
  event: string;
  type: string;
  message: string;
  ms: number;
  longestTask: number;
}

/** Runs `start` in the page and waits for the element's next `load` or `error`; returns which, how fast, and the longest task meanwhile. */
async function outcomeOf(start: string, arg: string): Promise<Outcome> {
  return page.evaluate(async ([start, arg]) => {
    const element = document.querySelector('planar-mirror')!;
    const tasks = (window as unknown as { longTasks: number[] }).longTasks;
    tasks.length = 0;
    const begin = performance.now();
    const result = new Promise<Omit<Outcome, 'longestTask' | 'ms'>>((resolve) => {
      element.addEventListener('load', () => resolve({ event: 'load', type: '', message: '' }), { once: true });
      element.addEventListener('error', (e) => resolve({ event: 'error', type: e.detail.type, message: e.detail.message }), { once: true });
      setTimeout(() => resolve({ event: 'none within 30 s', type: '', message: '' }), 30_000);
    });
    if (start === 'src') element.setAttribute('src', arg);
    else element.setAttribute('environment-image', arg);
    const outcome = await result;
    const ms = performance.now() - begin;
    // A long task is reported after it ends: give the observer a turn.
    await new Promise((resolve) => setTimeout(resolve, 50));
    return { ...outcome, ms, longestTask: Math.max(0, ...tasks) };
  }, [start, arg] as const);
}

const dataBytes = () => page.evaluate(() => window.planarMirrorDebug()!.dataBytes);

/**
 * The row's bar: `attribute` set to the file at `path` gets an `error` of `type` within 1 s
 * whose message matches `message`, with no task over 300 ms, memory back within 5 MB, and the
 * good model still drawn, pixel for pixel.
 */
async function refused(path: string, type: 'model' | 'environment', message: RegExp, attribute: 'src' | 'environment-image' = 'src'): Promise<Outcome> {
  const before = await readPixels(page);
  const [heapBefore, gpuBefore] = [await heap(), await dataBytes()];
  const outcome = await outcomeOf(attribute, `${origin}${path}`);
  expect(outcome.event, outcome.message).toBe('error');
  expect(outcome.type).toBe(type);
  expect(outcome.message).toMatch(message);
  expect(outcome.ms, 'the error comes within 1 s').toBeLessThan(1000);
  expect(outcome.longestTask, 'the longest task meanwhile').toBeLessThanOrEqual(300);
  expect(Math.abs((await heap()) - heapBefore), 'JS heap after a collection, against before').toBeLessThan(5 * MIB);
  expect(Math.abs((await dataBytes()) - gpuBefore), 'scene data on the GPU').toBeLessThan(5 * MIB);
  expect(differingPixels(await readPixels(page), before, 2), 'the model before is still drawn').toBe(0);
  console.log(`${path}: ${outcome.type} error after ${outcome.ms.toFixed(0)} ms, longest task ${outcome.longestTask.toFixed(0)} ms`);
  return outcome;
}

/**
 * A texture's bar (#28): the file at `path` shows, drawn without its texture, after an `error` of
 * type `model` whose message matches `message` and one console warning naming the image, within
 * 1 s and with no task over 300 ms; nothing is allocated for the image (heap and GPU data within
 * 5 MB, no texture bytes on the GPU). The textured triangle drawn with its material's factors is
 * the good model's white triangle, pixel for pixel.
 */
async function drawnWithout(path: string, message: RegExp): Promise<Outcome> {
  // The first textured model on a page costs a task of up to 300 ms here (what any such model
  // sets up, not its image's): the same triangle with a 4 x 4 PNG is shown first, then the good
  // model again, so the bar measures the refused image alone.
  expect((await outcomeOf('src', `${origin}/small-texture.glb`)).event).toBe('load');
  expect((await outcomeOf('src', `${origin}/good.glb`)).event).toBe('load');
  warnings.length = 0;
  const before = await readPixels(page);
  const [heapBefore, gpuBefore] = [await heap(), await dataBytes()];
  const loaded = page.evaluate(() => new Promise<void>((resolve) => document.querySelector('planar-mirror')!.addEventListener('load', () => resolve(), { once: true })));
  const outcome = await outcomeOf('src', `${origin}${path}`);
  expect(outcome.event, outcome.message).toBe('error');
  expect(outcome.type).toBe('model');
  expect(outcome.message).toMatch(message);
  expect(outcome.message).toContain('the material is drawn without it');
  await loaded;
  expect(outcome.ms, 'the error comes within 1 s').toBeLessThan(1000);
  expect(outcome.longestTask, 'the longest task meanwhile').toBeLessThanOrEqual(300);
  expect(warnings.filter((w) => w.includes('image 0'))).toHaveLength(1);
  const shown = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    return { map: element.model!.parts[0].material.map ?? null, textureBytes: element.stats!.textureBytes };
  });
  expect(shown.map, 'the part has no base colour map').toBeNull();
  expect(shown.textureBytes, 'texture bytes on the GPU').toBe(0);
  expect(Math.abs((await heap()) - heapBefore), 'JS heap after a collection, against before').toBeLessThan(5 * MIB);
  expect(Math.abs((await dataBytes()) - gpuBefore), 'scene data on the GPU').toBeLessThan(5 * MIB);
  expect(differingPixels(await readPixels(page), before, 2), 'the triangle drawn with its factors').toBe(0);
  console.log(`${path}: drawn without its texture, model error after ${outcome.ms.toFixed(0)} ms, longest task ${outcome.longestTask.toFixed(0)} ms`);
  return outcome;
}

test('row 1: a chain of 100,000 nodes (2 MB) is refused from its JSON', async () => {
  await refused('/chain.glb', 'model', /it has 100000 nodes, over the limit of 50000 \(maxNodes\)/);
});

test('row 2: a scene listing node 0 100,000 times is refused at the second', async () => {
  await refused('/roots.glb', 'model', /scenes\[0\]\.nodes lists node 0 twice/);
});

test('row 3: 100,000 nodes sharing one mesh (7.6 MB) are refused, not drawn with 300,003 draw calls', async () => {
  await refused('/shared.glb', 'model', /it has 100000 nodes, over the limit of 50000 \(maxNodes\)/);
});

test('row 4: a 304-byte .gltf of zero-filled accessors (4M vertices, 8M triangles) allocates nothing', async () => {
  await refused('/zero-filled.gltf', 'model', /zero-filling its accessors without a bufferView .* takes the load past 67108864 bytes \(maxBytes\)/);
});

test('row 5: maxVertices and maxTriangles are over the model: two primitives of 81 vertices pass neither 100 nor 30', async () => {
  const messages = await page.evaluate(async (url) => {
    const attempt = (options: object) => window.planarMirror.loadGLTF(url, options).then(() => 'loaded', (error: Error) => error.message);
    return [await attempt({ maxVertices: 100 }), await attempt({ maxTriangles: 30 }), await attempt({ maxVertices: 162, maxTriangles: 158 })];
  }, `${origin}/two-primitives.glb`);
  expect(messages[0]).toMatch(/it draws 162 vertices in its 2 draw parts .*over the limit of 100 \(maxVertices\)/);
  expect(messages[1]).toMatch(/it draws 158 triangles in its 2 draw parts .*over the limit of 30 \(maxTriangles\)/);
  expect(messages[2]).toBe('loaded');
});

test('row 6: a 1 MiB JPEG and a 260 KB PNG whose headers say 16384 x 16384 are never decoded: as a glTF texture (the model drawn without it), an environment-image, through loadTexture', async () => {
  await drawnWithout('/huge-texture.glb', /image 0 is 16384 x 16384 \(its JPEG header\): at most 4096 x 4096 is accepted, so it is not decoded/);
  await refused('/huge.jpg', 'environment', /the image is 16384 x 16384 \(its JPEG header\): at most 4096 x 2048 is accepted/, 'environment-image');
  await refused('/huge.png', 'environment', /the image is 16384 x 16384 \(its PNG header\)/, 'environment-image');
  const [heapBefore, tasks] = [await heap(), await page.evaluate(() => ((window as unknown as { longTasks: number[] }).longTasks.length = 0))];
  expect(tasks).toBe(0);
  const result = await page.evaluate(async (url) => {
    const begin = performance.now();
    const message = await window.planarMirror.loadTexture(url).then(() => 'loaded', (error: Error) => error.message);
    await new Promise((resolve) => setTimeout(resolve, 50));
    return { message, ms: performance.now() - begin - 50, longestTask: Math.max(0, ...(window as unknown as { longTasks: number[] }).longTasks) };
  }, `${origin}/huge.jpg`);
  expect(result.message).toMatch(/loadTexture: "http:.*\/huge.jpg" is 16384 x 16384 \(its JPEG header\): at most 4096 x 4096 is accepted, so it is not decoded/);
  expect(result.ms).toBeLessThan(1000);
  expect(result.longestTask).toBeLessThanOrEqual(300);
  expect(Math.abs((await heap()) - heapBefore)).toBeLessThan(5 * MIB);
  await page.evaluate(() => document.querySelector('planar-mirror')!.removeAttribute('environment-image'));
});

test("the header reader agrees with Chromium's decoder on the PNG, JPEG and WebP it encodes (lossy and lossless)", async () => {
  const sizes = await page.evaluate(async () => {
    const { readImageHeader } = await import('/src/loaders/image-size.ts' as string) as typeof import('../../src/loaders/image-size');
    const canvas = new OffscreenCanvas(333, 77);
    canvas.getContext('2d')!.fillRect(10, 10, 50, 20);
    const out: [string, unknown, [number, number]][] = [];
    for (const [type, quality] of [['image/png', 1], ['image/jpeg', 0.8], ['image/webp', 0.8], ['image/webp', 1]] as const) {
      const blob = await canvas.convertToBlob({ type, quality });
      const bitmap = await createImageBitmap(blob);
      out.push([`${type} ${quality}`, readImageHeader(new Uint8Array(await blob.arrayBuffer())), [bitmap.width, bitmap.height]]);
      bitmap.close();
    }
    return out;
  });
  for (const [type, header, decoded] of sizes) {
    expect(header, type).toMatchObject({ width: decoded[0], height: decoded[1] });
    expect(decoded, type).toEqual([333, 77]);
  }
});

test("base64 decoded in pieces by the engine's decoder equals atob's, also with whitespace that shifts the groups", async () => {
  const results = await page.evaluate(async () => {
    const { decodeBase64Sliced } = await import('/src/loaders/sliced-decoding.ts' as string) as typeof import('../../src/loaders/sliced-decoding');
    const { TaskSlicer } = await import('/src/loaders/task-slicer.ts' as string) as typeof import('../../src/loaders/task-slicer');
    const bytes = new Uint8Array(3_000_001).map((_, i) => (i * 31 + (i >> 9)) & 0xff);
    let binary = '';
    for (let i = 0; i < bytes.length; i += 4096) binary += String.fromCharCode(...bytes.subarray(i, i + 4096));
    const base64 = btoa(binary);
    const same = (a: Uint8Array) => a.length === bytes.length && a.every((v, i) => v === bytes[i]);
    const slicer = () => new TaskSlicer(undefined, 0);
    return {
      native: typeof (Uint8Array as unknown as { fromBase64?: unknown }).fromBase64,
      plain: same(await decodeBase64Sliced(base64, slicer())),
      spaced: same(await decodeBase64Sliced(`${base64.slice(0, 1001)} \n${base64.slice(1001)}`, slicer())),
    };
  });
  expect(results).toEqual({ native: 'function', plain: true, spaced: true });
});

test('row 9: an undecodable texture given as a 1.3 MB data: URI is named in a message of a few hundred characters; the model is drawn without it', async () => {
  const outcome = await drawnWithout('/data-texture.glb', /image 0 \(1048576 bytes\) is not a PNG, JPEG, WebP, AVIF, GIF or BMP image/);
  expect(outcome.message.length).toBeLessThan(600);
  expect(warnings.length).toBe(1);
  expect(warnings[0].length).toBeLessThan(600);
});

test('credentials in a src are never printed', async () => {
  warnings.length = 0;
  const outcome = await outcomeOf('src', origin.replace('http://', 'http://user:hunter2@') + '/good.glb');
  expect(outcome.event).toBe('error');
  expect(outcome.message).toContain('"http://***@127.0.0.1:');
  expect(outcome.message).toContain('its URL holds a user name or password');
  expect(warnings.join('\n')).not.toContain('hunter2');
  expect(outcome.message).not.toContain('hunter2');
});

test('a 40 MB data: buffer that its accessor overruns is refused unread; a valid one leaves nothing behind once replaced and the element removed (row 10)', async () => {
  await refused('/data-buffer-overrun.gltf', 'model', /accessors\[0\] overruns its buffer/);
  const heapBefore = await heap();
  const loaded = await outcomeOf('src', `${origin}/data-buffer.gltf`);
  expect(loaded.event).toBe('load');
  expect(await outcomeOf('src', `${origin}/good.glb`)).toMatchObject({ event: 'load' });
  expect(Math.abs((await heap()) - heapBefore), 'heap after the 30 MB model was replaced').toBeLessThan(5 * MIB);
});

test('row 7: a model 1e6 units wide is scaled to a stage the camera reaches, with its floor; a model without extent is refused', async () => {
  await refused('/point.glb', 'model', /the model has no extent \(every vertex at \[0,0,0\]\): there is nothing to frame or to show/);
  const outcome = await outcomeOf('src', `${origin}/wide.glb`);
  expect(outcome.event).toBe('load');
  const state = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    return { scale: element.model!.scale[0], distance: element.cameraOrbit[2], size: element.size };
  });
  expect(state.scale).toBeLessThan(1e-3);
  expect(state.distance).toBeCloseTo(250, 6);
  expect(state.size[0]).toBeCloseTo(3e6 * state.scale, 0);
  await page.locator('planar-mirror').screenshot({ path: 'test-results/hostile-wide-model.png' });
  const pixels = await readPixels(page);
  // The triangle and its floor mirror: something is drawn in the lower half.
  let drawn = 0;
  for (let y = HEIGHT / 2; y < HEIGHT; y++) {
    for (let x = 0; x < WIDTH; x++) {
      const i = (y * WIDTH + x) * 4;
      if (Math.abs(pixels.data[i] - 32) + Math.abs(pixels.data[i + 1] - 32) + Math.abs(pixels.data[i + 2] - 32) > 24) drawn++;
    }
  }
  expect(drawn).toBeGreaterThan(100);
  expect(problems).toEqual([]);
});
