import { resolveOBJLimits, type OBJLimitsAndBytes, type ParseOBJOptions } from '../geometry/obj.js';
import { OBJParser } from '../geometry/obj-parser.js';
import type { MeshData } from '../geometry/mesh-data.js';
import { PlanarMirrorError } from '../errors.js';
import { readWithLimit } from '../loaders/read-with-limit.js';
import { TaskSlicer } from '../loaders/task-slicer.js';
import type { MeshObjectOptions } from './mesh-object.js';
import { MeshObject } from './mesh-object.js';

/** What `loadOBJ` takes: the object's options, the parser's limits, and a signal. */
export interface LoadOBJOptions extends MeshObjectOptions, ParseOBJOptions {
  /**
   * Cancels the load, download and parse alike: the promise rejects with `signal.reason` (an
   * `AbortError` DOMException unless `abort()` was given another reason) within a few ms.
   */
  readonly signal?: AbortSignal;
}

/**
 * Bytes decoded and parsed between looks at the clock (a millisecond or two of work): a body may
 * come in one 20 MB chunk (a Blob, a cache), and decoding that alone would be a long task.
 */
const PIECE = 1 << 16;

/**
 * Fetches an OBJ file and makes a scene object of it. The text is parsed while it downloads, in
 * slices of about 10 ms that give the page the main thread in between (a 21 MB file makes no
 * long task), and the limits hold as it streams: bytes are counted as they arrive (after any
 * gzip is undone), so a response over `maxBytes` is stopped there whatever its Content-Length
 * said; `maxVertices` and `maxTriangles` are checked statement by statement, before anything
 * reaches the GPU. Rejects with a PlanarMirrorError that names the URL and, for malformed files,
 * the line; with `signal.reason` when `signal` aborts.
 */
export async function loadOBJ(url: string, options: LoadOBJOptions = {}): Promise<MeshObject> {
  const { signal } = options;
  const limits = resolveOBJLimits('loadOBJ', options);
  signal?.throwIfAborted();
  const name = `OBJ ${JSON.stringify(url)}`;
  let response: Response;
  try {
    response = await fetch(url, { signal });
  } catch (error) {
    signal?.throwIfAborted();
    throw new PlanarMirrorError(`could not fetch ${name}: ${String(error)}`);
  }
  const refuse = (problem: string): never => {
    response.body?.cancel().catch(() => { /* already closed */ });
    throw new PlanarMirrorError(problem);
  };
  if (!response.ok) refuse(`could not fetch ${name}: HTTP ${response.status}`);
  // Dev servers answer unknown paths with their HTML page and a 200.
  if ((response.headers.get('content-type') ?? '').includes('text/html')) {
    refuse(`${name} answered with an HTML page, not an OBJ file`);
  }
  const declared = Number(response.headers.get('content-length') ?? 0);
  if (declared > limits.maxBytes) refuse(`${name} is ${declared} bytes, over the ${limits.maxBytes}-byte limit (maxBytes)`);

  try {
    return new MeshObject(await parseResponse(response, limits, signal), options);
  } catch (error) {
    signal?.throwIfAborted();
    const message = error instanceof Error ? error.message.replace(/^planar-mirror:\s*/, '') : String(error);
    throw new PlanarMirrorError(`${name}: ${message}`);
  }
}

/** Reads and parses the body as it arrives, yielding to the page between slices. */
async function parseResponse(
  response: Response,
  limits: OBJLimitsAndBytes,
  signal: AbortSignal | undefined,
): Promise<MeshData> {
  const parser = new OBJParser(limits);
  const slicer = new TaskSlicer(signal);
  const decoder = new TextDecoder();
  if (response.body !== null) {
    for await (const bytes of readWithLimit(response.body, { maxBytes: limits.maxBytes, signal })) {
      for (let start = 0; start < bytes.byteLength; start += PIECE) {
        // A UTF-8 sequence cut between two pieces waits in the decoder for the rest.
        parser.push(decoder.decode(bytes.subarray(start, start + PIECE), { stream: true }));
        if (slicer.due) await slicer.yield();
      }
    }
  }
  parser.push(decoder.decode());
  const steps = parser.finishInSteps();
  for (;;) {
    const step = steps.next();
    if (step.done === true) return step.value;
    if (slicer.due) await slicer.yield();
  }
}
