import { PlanarMirrorError } from '../../errors.js';
import { decodeBase64Sliced } from '../sliced-decoding.js';
import { TaskSlicer } from '../task-slicer.js';
import { quoteURL } from '../../text/url-text.js';
import type { ByteBudget } from './byte-budget.js';
import { jsonText } from './gltf-checks.js';
import type { GLTFJSON } from './gltf-json.js';
import { fetchBytes } from './read-source.js';

/** The bytes a document's buffers and images name, by URI, as gltf-transform's readJSON takes them. */
export interface GLTFResources {
  /** URI → bytes; `@glb.bin` is the GLB's BIN chunk. */
  readonly resources: Record<string, Uint8Array>;
  /** Each buffer's bytes, in order (null: a buffer without data, such as a meshopt fallback). */
  readonly buffers: (Uint8Array | null)[];
}


/**
 * Gathers every buffer's and image's bytes: data: URIs decoded, other URIs fetched relative to
 * `base` (the .gltf's own URL) in parallel within the budget, the GLB's BIN chunk for buffer 0
 * without a URI. `onResource` is told as each arrives (progress).
 *
 * @throws PlanarMirrorError naming the file and the URI: a resource that cannot be fetched (a
 *   404), a malformed data: URI, a relative URI in a file read from a blob, a buffer shorter
 *   than its byteLength
 */
export async function gatherResources(
  json: GLTFJSON,
  bin: Uint8Array | null,
  base: string | null,
  name: string,
  budget: ByteBudget,
  signal: AbortSignal | undefined,
  onResource: (done: number, total: number) => void,
): Promise<GLTFResources> {
  const resources: Record<string, Uint8Array> = {};
  if (bin !== null) resources['@glb.bin'] = bin;
  const uris = new Set<string>();
  for (const item of [...(json.buffers ?? []), ...(json.images ?? [])]) {
    if (item.uri === undefined) continue;
    if (typeof item.uri !== 'string') throw new PlanarMirrorError(`glTF ${name}: a uri is ${jsonText(item.uri)}, not a string`);
    uris.add(item.uri);
  }
  let done = 0;
  const keys = new Map<string, string>();
  await Promise.all([...uris].map(async (uri, i) => {
    const key = resourceKey(uri, i);
    keys.set(uri, key);
    resources[key] = await resolveURI(uri, base, name, budget, signal);
    onResource(++done, uris.size);
  }));
  for (const item of [...(json.buffers ?? []), ...(json.images ?? [])]) {
    if (item.uri !== undefined) item.uri = keys.get(item.uri as string);
  }
  const buffers = (json.buffers ?? []).map((buffer, b) => {
    const bytes = typeof buffer.uri === 'string' ? resources[buffer.uri] : b === 0 ? bin : null;
    const declared = buffer.byteLength;
    if (!Number.isInteger(declared) || (declared as number) < 0) {
      throw new PlanarMirrorError(`glTF ${name}: buffers[${b}].byteLength is ${jsonText(declared)}, not a whole number of 0 or more`);
    }
    if (bytes !== null && bytes.byteLength < (declared as number)) {
      throw new PlanarMirrorError(`glTF ${name}: buffers[${b}] is ${bytes.byteLength} bytes, shorter than its byteLength ${declared} (truncated)`);
    }
    return bytes;
  });
  return { resources, buffers };
}

async function resolveURI(uri: string, base: string | null, name: string, budget: ByteBudget, signal: AbortSignal | undefined): Promise<Uint8Array> {
  if (uri.slice(0, 5).toLowerCase() === 'data:') return decodeDataURI(uri, name, new TaskSlicer(signal));
  if (base === null) {
    throw new PlanarMirrorError(`glTF ${name} names the external file ${quoteURL(uri)}: a file read from memory can only use data: URIs and a GLB's own buffer`);
  }
  let url: string;
  try {
    url = new URL(uri, base).href;
  } catch {
    throw new PlanarMirrorError(`glTF ${name}: ${quoteURL(uri)} is not a URI`);
  }
  return fetchBytes(url, `glTF ${name}: ${quoteURL(uri)}`, budget, signal);
}

/**
 * The key a resource's bytes are kept under, and that its `uri` is rewritten to: the URI
 * itself, but a short stand-in for a data: URI (`@data-uri-<n>.<extension of its media type>`,
 * the extension being what glTF-Transform reads a type from). A data: URI can be tens of
 * megabytes, and a string used as a property key (ours, and glTF-Transform's `uri in
 * resources`) stays in the engine's inline caches after the model is gone: a 40 MB buffer's
 * URI outlived its model by one load (hostile-models row 10).
 */
function resourceKey(uri: string, index: number): string {
  if (uri.slice(0, 5).toLowerCase() !== 'data:') return uri;
  // No regular expression on the URI, nor on a slice of it: the engine's last-match record
  // would keep the whole URI alive (a slice refers to its parent string).
  let end = 5;
  while (end < uri.length && end < 5 + 64 && uri[end] !== ';' && uri[end] !== ',') end++;
  const extension = DATA_EXTENSIONS.get(uri.slice(5, end).toLowerCase()) ?? 'bin';
  return `@data-uri-${index}.${extension}`;
}

/** The extension glTF-Transform reads a data: URI's media type back from (its FileUtils). */
const DATA_EXTENSIONS = new Map([
  ['image/png', 'png'], ['image/jpeg', 'jpg'], ['image/webp', 'webp'], ['image/avif', 'avif'],
  ['image/ktx2', 'ktx2'], ['image/gif', 'gif'], ['image/bmp', 'bmp'], ['model/gltf-binary', 'glb'],
]);

/**
 * A `data:[<type>][;base64],<data>` URI's bytes (RFC 2397). Found with indexOf, not a regular
 * expression: V8 keeps the last match's subject alive, and that would hold a 40 MB URI (the
 * whole .gltf's text) after its model is gone.
 */
async function decodeDataURI(uri: string, name: string, slicer: TaskSlicer): Promise<Uint8Array> {
  const comma = uri.indexOf(',');
  const where = `glTF ${name}: the data: URI ${quoteURL(uri)}`;
  if (comma < 0) throw new PlanarMirrorError(`${where} has no comma before its data`);
  const base64 = uri.slice(comma - 7, comma).toLowerCase() === ';base64';
  try {
    if (!base64) return new TextEncoder().encode(decodeURIComponent(uri.slice(comma + 1)));
    return await decodeBase64Sliced(uri.slice(comma + 1), slicer);
  } catch (error) {
    slicer.signal?.throwIfAborted();
    throw new PlanarMirrorError(`${where} is not valid ${base64 ? 'base64' : 'percent-encoding'}`);
  }
}
