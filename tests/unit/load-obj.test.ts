import { afterEach, describe, expect, it, vi } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { parseOBJ } from '../../src/loaders/obj/obj';
import { OBJParser } from '../../src/loaders/obj/obj-parser';
import { readWithLimit } from '../../src/loaders/read-with-limit';
import { TaskSlicer } from '../../src/loaders/task-slicer';
import { loadOBJ } from '../../src/loaders/obj/load-obj';
import { gridOBJ } from './helpers/obj-text';

// loadOBJ in Node, with fetch answered by hand-made streams: how much of a body it reads, when
// it stops, and how it aborts. The browser tests (tests/browser/loaders.spec.ts) do the same
// over HTTP, with gzip, and measure the page's longest task.

const TRIANGLE = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n';
const encoder = new TextEncoder();

/**
 * A body that starts with `first`, then makes `chunk` again on every pull (forever, or `count`
 * times, or until it stalls after `stallAfter` pulls), and a record of what was asked of it.
 */
function endlessBody(chunk: string, { count = Infinity, stallAfter = Infinity, first = '' } = {}) {
  const bytes = encoder.encode(chunk);
  const record = { pulls: 0, cancelled: false, reason: undefined as unknown };
  const stream = new ReadableStream<Uint8Array>({
    pull(controller) {
      record.pulls++;
      if (record.pulls > stallAfter) return new Promise<void>(() => {}); // the network goes quiet
      if (record.pulls === 1 && first !== '') controller.enqueue(encoder.encode(first));
      if (record.pulls > count) controller.close();
      else controller.enqueue(bytes);
      return undefined;
    },
    cancel(reason) {
      record.cancelled = true;
      record.reason = reason;
    },
  });
  return { stream, record };
}

function answerWith(body: BodyInit, headers: Record<string, string> = {}) {
  const fetch = vi.fn(async (_url: string, init?: RequestInit) => {
    init?.signal?.throwIfAborted();
    return new Response(body, { headers: { 'content-type': 'text/plain', ...headers } });
  });
  vi.stubGlobal('fetch', fetch);
  return fetch;
}

async function rejection(promise: Promise<unknown>): Promise<Error> {
  try {
    await promise;
  } catch (error) {
    return error as Error;
  }
  throw new Error('the load did not fail');
}

afterEach(() => {
  vi.unstubAllGlobals();
  vi.restoreAllMocks();
});

describe('loadOBJ: limits that hold while the body streams', () => {
  it('stops reading at maxBytes whatever the Content-Length said, and cancels the download', async () => {
    const { stream, record } = endlessBody('v 0 0 0\n'.repeat(8192)); // 64 KiB a chunk, forever
    answerWith(stream, { 'content-length': '100' });
    const error = await rejection(loadOBJ('/bomb.obj', { maxBytes: 1 << 20 }));
    expect(error).toBeInstanceOf(PlanarMirrorError);
    expect(error.message).toBe('planar-mirror: OBJ "/bomb.obj": the response is larger than maxBytes '
      + '(1048576 bytes): stopped reading at 1114112 bytes');
    expect(record.pulls).toBeLessThanOrEqual(18); // 17 chunks read, at most one more queued
    expect(record.cancelled).toBe(true);
  });

  it('accepts a body of exactly maxBytes', async () => {
    answerWith(TRIANGLE);
    expect((await loadOBJ('/t.obj', { maxBytes: TRIANGLE.length })).geometry.indices.length).toBe(3);
  });

  it('stops the download when the text is malformed at its start', async () => {
    const { stream, record } = endlessBody('v 1 x 0\n'.repeat(8192));
    answerWith(stream);
    const error = await rejection(loadOBJ('/bad.obj'));
    expect(error.message).toBe('planar-mirror: OBJ "/bad.obj": parseOBJ: line 1: "x" is not a finite number: "v 1 x 0".');
    expect(record.pulls).toBeLessThanOrEqual(2);
    expect(record.cancelled).toBe(true);
  });

  it('refuses "f 1 2 3" repeated 4 million times at the triangle cap, before the end of the body', async () => {
    // 8 bytes a face, 8,192 faces a chunk: 500 chunks are 4 million faces (32 MB).
    const { stream, record } = endlessBody('f 1 2 3\n'.repeat(8192), { count: 500, first: 'v 0 0 0\nv 1 0 0\nv 0 1 0\n' });
    answerWith(stream);
    const error = await rejection(loadOBJ('/faces.obj', { maxTriangles: 100_000 }));
    expect(error.message).toContain('line 100004: the faces make more than maxTriangles (100000) triangles');
    expect(record.pulls).toBeLessThanOrEqual(14); // 13 chunks hold 106,496 faces
    expect(record.cancelled).toBe(true);
  }, 30_000);
});

describe('loadOBJ: abort', () => {
  it('rejects at once with the AbortError of an aborted signal, fetching nothing', async () => {
    const fetch = answerWith(TRIANGLE);
    const error = await rejection(loadOBJ('/t.obj', { signal: AbortSignal.abort() }));
    expect(error).toBeInstanceOf(DOMException);
    expect(error.name).toBe('AbortError');
    expect(fetch).not.toHaveBeenCalled();
  });

  it('aborts a download that has gone quiet, within a few ms, and cancels it with the reason', async () => {
    const { stream, record } = endlessBody('v 0 0 0\n'.repeat(100), { stallAfter: 2 });
    answerWith(stream);
    const controller = new AbortController();
    const load = rejection(loadOBJ('/slow.obj', { signal: controller.signal }));
    await new Promise((resolve) => setTimeout(resolve, 50));
    const start = performance.now();
    controller.abort();
    const error = await load;
    expect(performance.now() - start).toBeLessThan(50);
    expect(error.name).toBe('AbortError');
    expect(record.cancelled).toBe(true);
    expect((record.reason as Error).name).toBe('AbortError');
  });

  it('aborts a parse in progress within one slice, with the reason given', async () => {
    const { text } = gridOBJ(5e6); // 77 pieces of 64 KiB
    answerWith(text);
    const controller = new AbortController();
    const reason = new Error('the user went elsewhere');
    let pieces = 0;
    let abortedAt = 0;
    const push = OBJParser.prototype.push;
    vi.spyOn(OBJParser.prototype, 'push').mockImplementation(function (this: OBJParser, piece: string) {
      if (++pieces === 10) {
        controller.abort(reason);
        abortedAt = performance.now();
      }
      push.call(this, piece);
    });
    expect(await rejection(loadOBJ('/big.obj', { signal: controller.signal }))).toBe(reason);
    expect(performance.now() - abortedAt).toBeLessThan(100);
    expect(pieces).toBeLessThan(30); // a slice (10 ms) is a few pieces
  }, 30_000);
});

describe('loadOBJ: large valid files', () => {
  it('gives the page turns while it parses, and the same mesh as parseOBJ', async () => {
    const { text, vertices } = gridOBJ(5e6);
    answerWith(text);
    await loadOBJ('/grid.obj'); // warm: the first run also compiles the parser
    // The response is made before the clock starts: encoding 5 MB is the test's work, not loadOBJ's.
    const response = new Response(text);
    vi.stubGlobal('fetch', vi.fn(async () => response));
    const turns: number[] = [];
    const timer = setInterval(() => turns.push(performance.now()), 0);
    const start = performance.now();
    const object = await loadOBJ('/grid.obj');
    const end = performance.now();
    turns.push(end);
    clearInterval(timer);
    // Slices of 10 ms: a timer gets a turn between any two of them. The old loader made one wait
    // of the whole parse; the bound (150 ms, or a quarter of the load on a slow, busy machine)
    // leaves room for a garbage collection and for the machine's other work.
    let longestWait = turns[0] - start;
    for (let k = 1; k < turns.length; k++) longestWait = Math.max(longestWait, turns[k] - turns[k - 1]);
    expect(turns.length).toBeGreaterThan(5);
    expect(longestWait).toBeLessThan(Math.max(150, (end - start) / 4));
    const mesh = parseOBJ(text);
    expect(object.geometry.positions.length / 3).toBe(vertices);
    expect(Array.from(object.geometry.indices)).toEqual(Array.from(mesh.indices));
    expect(Array.from(object.geometry.normals)).toEqual(Array.from(mesh.normals));
  }, 30_000);
});

describe('readWithLimit and TaskSlicer', () => {
  it('readWithLimit cancels the stream when the loop is left early', async () => {
    const { stream, record } = endlessBody('x'.repeat(10));
    for await (const chunk of readWithLimit(stream, { maxBytes: 1000 })) {
      expect(chunk.byteLength).toBe(10);
      break;
    }
    expect(record.cancelled).toBe(true);
  });

  it('TaskSlicer is due after its slice, starts a new one after yielding, and checks the signal', async () => {
    const controller = new AbortController();
    const slicer = new TaskSlicer(controller.signal, 5);
    expect(slicer.due).toBe(false);
    const start = performance.now();
    while (performance.now() - start < 6) { /* work */ }
    expect(slicer.due).toBe(true);
    await slicer.yield();
    expect(slicer.due).toBe(false);
    controller.abort();
    await expect(slicer.yield()).rejects.toMatchObject({ name: 'AbortError' });
  });
});
