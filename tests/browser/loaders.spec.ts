import { createServer, type IncomingMessage, type Server, type ServerResponse } from 'node:http';
import type { AddressInfo } from 'node:net';
import { gzipSync } from 'node:zlib';
import { expect, test, type Page } from '@playwright/test';
import { gridOBJ } from '../unit/helpers/obj-text';
import { openBlankPage } from './helpers/element-page';

// loadOBJ over real HTTP: limits that hold while a response streams (a gzip bomb, a chunked
// response with no length), abort, and the page's longest main-thread task while a large
// valid file loads (PerformanceObserver 'longtask'). Big inputs are made here, never committed.

const MIB = 1 << 20;
/** 64 KiB of comment lines: text that trips no limit but the byte count. */
const PADDING = Buffer.from(`# ${'padding '.repeat(7)}\n`.repeat(1024));

/** How much of each streamed response the server wrote before the browser hung up. */
const sent = new Map<string, { bytes: number; closed: boolean }>();
let server: Server;
let origin: string;
let bomb: Buffer;
/** The valid file /model.obj serves. */
let model = Buffer.alloc(0);

/** Writes `PADDING` until `total` bytes or the browser hangs up, minding back-pressure. */
function stream(request: IncomingMessage, response: ServerResponse, body: Buffer | null, total: number, stallAfter = Infinity): void {
  const record = { bytes: 0, closed: false };
  sent.set(new URL(request.url ?? '/', 'http://x').pathname, record);
  response.on('close', () => (record.closed = true));
  let chunks = 0;
  const write = () => {
    while (!record.closed && record.bytes < total && chunks < stallAfter) {
      const chunk = body === null ? PADDING : body.subarray(record.bytes, record.bytes + PADDING.length);
      record.bytes += chunk.length;
      chunks++;
      if (!response.write(chunk)) return; // wait for 'drain'
    }
    if (record.bytes >= total) response.end();
  };
  response.on('drain', write);
  write();
}

test.beforeAll(() => {
  // 200 MiB of comment lines, gzipped to well under 1 MiB: a response whose Content-Length
  // passes any check.
  bomb = gzipSync(Buffer.concat(Array.from({ length: 200 * 16 }, () => PADDING)), { level: 9 });
  server = createServer((request, response) => {
    const path = new URL(request.url ?? '/', 'http://x').pathname;
    const cors = { 'access-control-allow-origin': '*', 'content-type': 'text/plain' };
    if (path === '/bomb.obj') {
      response.writeHead(200, { ...cors, 'content-encoding': 'gzip', 'content-length': String(bomb.length) });
      stream(request, response, bomb, bomb.length);
    } else if (path === '/endless.obj') {
      response.writeHead(200, cors); // no Content-Length: chunked transfer encoding
      stream(request, response, null, 200 * MIB);
    } else if (path === '/model.obj') {
      response.writeHead(200, { ...cors, 'content-length': String(model.length) });
      stream(request, response, model, model.length);
    } else if (path === '/quiet.obj') {
      response.writeHead(200, cors);
      stream(request, response, null, 200 * MIB, 4); // 256 KiB, then nothing
    } else {
      response.writeHead(404).end();
    }
  });
  return new Promise<void>((resolve) => {
    server.listen(0, '127.0.0.1', () => {
      origin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
      resolve();
    });
  });
});

test.afterAll(async () => {
  server.closeAllConnections();
  await new Promise((resolve) => server.close(resolve));
});

interface Outcome {
  ms: number;
  message: string;
  name: string;
}

/** Runs loadOBJ(url, options) in the page; aborts after `abortAfterMs` when given. */
function load(page: Page, url: string, options: { maxBytes?: number }, abortAfterMs?: number): Promise<Outcome & { sinceAbort: number }> {
  return page.evaluate(async ([url, options, abortAfterMs]) => {
    const controller = new AbortController();
    let abortedAt = NaN;
    if (abortAfterMs !== undefined) {
      setTimeout(() => {
        abortedAt = performance.now();
        controller.abort();
      }, abortAfterMs);
    }
    const start = performance.now();
    try {
      await window.planarMirror.loadOBJ(url, { ...options, signal: controller.signal });
      return { ms: performance.now() - start, message: 'loaded', name: '', sinceAbort: NaN };
    } catch (error) {
      const end = performance.now();
      return { ms: end - start, message: (error as Error).message, name: (error as Error).name, sinceAbort: end - abortedAt };
    }
  }, [url, options, abortAfterMs] as const);
}

test('a gzip response that expands to 200 MiB is stopped at maxBytes (32 MiB) as it streams', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = await openBlankPage(page);
  const outcome = await load(page, `${origin}/bomb.obj`, {});
  expect(outcome.name).toBe('PlanarMirrorError');
  const match = /the response is larger than maxBytes \(33554432 bytes\): stopped reading at (\d+) bytes$/.exec(outcome.message);
  expect(match, outcome.message).not.toBeNull();
  // Stopped within a chunk of the limit (the browser inflates in chunks of a MiB or two), not
  // after decoding 200 MiB (16.7 s before).
  expect(Number(match![1]) - 32 * MIB).toBeLessThanOrEqual(4 * MIB);
  console.log(`gzip bomb (${bomb.length} bytes gzipped, 200 MiB inflated): refused after ${outcome.ms.toFixed(0)} ms`);
  expect(problems).toEqual([]);
});

test('a chunked response with no Content-Length is stopped at maxBytes and the download ends there', async ({ page }) => {
  await openBlankPage(page);
  const outcome = await load(page, `${origin}/endless.obj`, { maxBytes: 2 * MIB });
  expect(outcome.message).toMatch(/larger than maxBytes \(2097152 bytes\): stopped reading at \d+ bytes$/);
  // The browser hung up: the server wrote little more than the limit plus what was in flight.
  await expect.poll(() => sent.get('/endless.obj')?.closed).toBe(true);
  const bytes = sent.get('/endless.obj')!.bytes;
  console.log(`endless response: refused after ${outcome.ms.toFixed(0)} ms; the server wrote ${(bytes / MIB).toFixed(1)} of 200 MiB`);
  expect(bytes).toBeLessThan(40 * MIB);
});

test('abort: a load whose download has gone quiet rejects with an AbortError within 100 ms, and hangs up', async ({ page }) => {
  await openBlankPage(page);
  const outcome = await load(page, `${origin}/quiet.obj`, {}, 500);
  expect(outcome.name).toBe('AbortError');
  expect(outcome.sinceAbort).toBeLessThan(100);
  await expect.poll(() => sent.get('/quiet.obj')?.closed).toBe(true);
  expect(sent.get('/quiet.obj')!.bytes).toBe(4 * PADDING.length);
});

interface Measured {
  ms: number;
  longest: number;
  tasks: number;
  vertices: number;
}

/**
 * Loads `text` over HTTP `runs` times and returns, per load, its time and the longest task
 * meanwhile (PerformanceObserver 'longtask': tasks over 50 ms). Not through page.route: Chromium
 * hands a fulfilled body to the page in one piece, in a task of its own that lasts a second for
 * 5 MB; a server's body arrives as the network delivers it.
 */
async function measureLongestTask(page: Page, text: string, runs: number): Promise<Measured[]> {
  model = Buffer.from(text);
  await openBlankPage(page);
  return page.evaluate(async ([url, runs]) => {
    const results: Measured[] = [];
    for (let run = 0; run < runs; run++) {
      const tasks: PerformanceEntry[] = [];
      const observer = new PerformanceObserver((list) => tasks.push(...list.getEntries()));
      observer.observe({ type: 'longtask' });
      const start = performance.now();
      const object = await window.planarMirror.loadOBJ(url);
      const end = performance.now();
      await new Promise((resolve) => setTimeout(resolve, 200)); // entries arrive after their task
      observer.disconnect();
      const during = tasks.filter((task) => task.startTime + task.duration > start && task.startTime < end);
      results.push({
        ms: end - start,
        longest: Math.max(0, ...during.map((task) => task.duration)),
        tasks: during.length,
        vertices: object.geometry.positions.length / 3,
      });
    }
    return results;
  }, [`${origin}/model.obj`, runs] as const);
}

const median = (values: number[]) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

// Before these loaders (same machine, Chromium 156): 5 MB loaded in 1.2-1.7 s with a longest task
// of 0.7-1.4 s; 21.4 MB in 4.2-4.4 s with one of 3.3-3.6 s (the whole parse in one task).
for (const [megabytes, bound] of [[5, 200], [21.4, 300]]) {
  test(`a ${megabytes} MB OBJ loads with no main-thread task over ${bound} ms`, async ({ page }) => {
    test.setTimeout(180_000);
    const { text, vertices } = gridOBJ(megabytes * 1e6);
    const runs = await measureLongestTask(page, text, 3);
    console.log(`${(text.length / 1e6).toFixed(1)} MB, ${vertices} vertices: ${runs.map((r) => `loaded in `
      + `${r.ms.toFixed(0)} ms, longest task ${r.longest.toFixed(0)} ms (${r.tasks} over 50 ms)`).join('; ')}`);
    for (const run of runs) expect(run.vertices).toBe(vertices);
    // Work is cut into 10 ms slices. The median of three loads: on a machine shared with other
    // test runs, the renderer (a low-priority process) can lose the CPU for a while mid-task,
    // the more often the more tasks a load has (hence the larger file's looser bound).
    expect(median(runs.map((run) => run.longest))).toBeLessThan(bound);
  });
}
