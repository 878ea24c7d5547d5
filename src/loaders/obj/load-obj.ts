import type { ParseOBJOptions } from './obj.js';
import { messageOf, PlanarMirrorError } from '../../errors.js';
import { fetchResponse } from '../fetch-response.js';
import { quoteURL } from '../../text/url-text.js';
import type { MeshObjectOptions } from '../../scene/mesh-object.js';
import { MeshObject } from '../../scene/mesh-object.js';

/** What `loadOBJ` takes: the object's options, the parser's limits, and a signal. */
export interface LoadOBJOptions extends MeshObjectOptions, ParseOBJOptions {
  /**
   * Cancels the load, download and parse alike: the promise rejects with `signal.reason` (an
   * `AbortError` DOMException unless `abort()` was given another reason) within a few ms.
   */
  readonly signal?: AbortSignal;
}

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
  // The parser is a chunk of its own, fetched on the first load: pages without OBJ files do
  // not download it (the no-build bundle loads it from beside itself).
  const { parseOBJResponse, resolveOBJLimits } = await import('./obj-response.js');
  const limits = resolveOBJLimits('loadOBJ', options);
  signal?.throwIfAborted();
  const name = `OBJ ${quoteURL(url)}`;
  let response: Response;
  try {
    response = await fetchResponse(url, { signal, maxBytes: limits.maxBytes, kind: 'an OBJ file' });
  } catch (error) {
    signal?.throwIfAborted();
    throw new PlanarMirrorError(`${name}: ${messageOf(error)}`);
  }
  try {
    return new MeshObject(await parseOBJResponse(response, limits, signal), options);
  } catch (error) {
    signal?.throwIfAborted();
    throw new PlanarMirrorError(`${name}: ${messageOf(error)}`);
  }
}
