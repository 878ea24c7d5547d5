import { PlanarMirrorError } from '../../errors.js';
import { quoteText } from '../../text/quote-text.js';
import { quoteURL } from '../../text/url-text.js';
import { fetchResponse } from '../fetch-response.js';
import type { ByteBudget } from './byte-budget.js';
import type { EarlyRequest } from './early-request.js';

/** What loadGLTF reads: a URL, a File or Blob (drag and drop), or bytes already in memory. */
export type GLTFSource = string | URL | Blob | ArrayBuffer | ArrayBufferView;

/** A source's bytes, the name its errors use, and the URL its relative references resolve against. */
export interface SourceBytes {
  readonly bytes: Uint8Array;
  readonly name: string;
  readonly base: string | null;
}

/** The name a source's errors carry: its URL quoted, the File's name, or "glTF blob" / "bytes". */
export function sourceName(source: GLTFSource): string {
  if (typeof source === 'string' || source instanceof URL) return quoteURL(String(source));
  if (typeof File !== 'undefined' && source instanceof File) return quoteText(source.name);
  if (typeof Blob !== 'undefined' && source instanceof Blob) return 'blob';
  return 'bytes';
}

/**
 * Fetches (relative to the page) or reads the source within the budget; a URL's response comes
 * from `request` when loadGLTF sent it already.
 *
 * @throws PlanarMirrorError naming the source: a failed fetch, an HTTP error, an HTML page where
 *   a file was expected (a dev server's fallback), more than maxBytes (see fetchResponse)
 */
export async function readSource(source: GLTFSource, budget: ByteBudget, signal: AbortSignal | undefined, request: EarlyRequest | null = null): Promise<SourceBytes> {
  const name = sourceName(source);
  if (typeof source === 'string' || source instanceof URL) {
    const base = typeof location !== 'undefined' ? location.href : undefined;
    const url = new URL(String(source), base).href;
    const response = request?.url === url ? request.take() : undefined;
    return { bytes: await fetchBytes(url, `glTF ${name}`, budget, signal, response), name, base: url };
  }
  if (typeof Blob !== 'undefined' && source instanceof Blob) {
    if (source.size > budget.maxBytes) throw new PlanarMirrorError(`glTF ${name} is ${source.size} bytes, over the ${budget.maxBytes}-byte limit (maxBytes)`);
    return { bytes: await budget.read(source.stream(), `glTF ${name}`), name, base: null };
  }
  if (source instanceof ArrayBuffer || ArrayBuffer.isView(source)) {
    const bytes = source instanceof ArrayBuffer ? new Uint8Array(source) : new Uint8Array(source.buffer, source.byteOffset, source.byteLength);
    budget.take(bytes.byteLength, `glTF ${name}`);
    return { bytes, name, base: null };
  }
  throw new PlanarMirrorError(`loadGLTF takes a URL, a File or Blob, or an ArrayBuffer, got ${Object.prototype.toString.call(source)}`);
}

/** GETs `url` within the budget (or reads `sent`, its request made already); `name` is what errors call it. */
export async function fetchBytes(url: string, name: string, budget: ByteBudget, signal: AbortSignal | undefined, sent?: Promise<Response>): Promise<Uint8Array> {
  try {
    const response = await (sent ?? fetchResponse(url, { signal, maxBytes: budget.maxBytes, kind: 'a glTF file' }));
    if (response.body === null) return new Uint8Array(0);
    return await budget.read(response.body, 'it');
  } catch (error) {
    signal?.throwIfAborted();
    throw new PlanarMirrorError(`${name}: ${error instanceof Error ? error.message.replace(/^planar-mirror:\s*/, '') : String(error)}`);
  }
}
