import { fetchResponse } from '../fetch-response.js';
import { DEFAULT_MODEL_LIMITS } from './gltf-limits.js';
import type { GLTFSource } from './read-source.js';

/**
 * The request for a glTF file named by URL, sent the moment `loadGLTF` is called, beside the
 * parser chunk's own request rather than after it has loaded (issue #30: the model's bytes
 * arrived seconds late on a busy page, waiting for a chain of chunks). The pipeline takes the
 * response and reads it under its byte budget; a load that fails before reading it (a bad
 * option, an abort) releases it, which cancels the body.
 */
export class EarlyRequest {
  private taken = false;

  private constructor(
    /** The URL resolved against the page, as the pipeline resolves it. */
    readonly url: string,
    private readonly response: Promise<Response>,
  ) {
    // Its failure is the pipeline's to report when it takes the response, or nobody's.
    response.catch(() => undefined);
  }

  /**
   * Sends the request for `source` when it is a URL (null for a File, a Blob or bytes, or for a
   * URL that does not parse: the pipeline reports that). The Content-Length check uses
   * `maxBytes` when it is a valid limit, else the default: the pipeline checks the option itself.
   */
  static send(source: GLTFSource, maxBytes: number | undefined, signal: AbortSignal | undefined): EarlyRequest | null {
    if (typeof source !== 'string' && !(source instanceof URL)) return null;
    if (signal?.aborted) return null;
    let url: string;
    try {
      url = new URL(String(source), typeof location !== 'undefined' ? location.href : undefined).href;
    } catch {
      return null;
    }
    const limit = Number.isInteger(maxBytes) && (maxBytes as number) >= 1 ? (maxBytes as number) : DEFAULT_MODEL_LIMITS.maxBytes;
    return new EarlyRequest(url, fetchResponse(url, { signal, maxBytes: limit, kind: 'a glTF file' }));
  }

  /** The response (or its refusal), for the one reader of this request. */
  take(): Promise<Response> {
    this.taken = true;
    return this.response;
  }

  /** The load ended without reading it: the body, if one came, is cancelled. */
  release(): void {
    if (this.taken) return;
    this.taken = true;
    this.response.then((response) => response.body?.cancel().catch(() => undefined), () => undefined);
  }
}
