import { PlanarMirrorError } from '../errors.js';
import type { ByteBudget } from './byte-budget.js';
import type { GLTFJSON } from './gltf-json.js';
import { fetchBytes } from './read-source.js';

/** The bytes a document's buffers and images name, by URI, as gltf-transform's readJSON takes them. */
export interface GLTFResources {
  /** URI → bytes; `@glb.bin` is the GLB's BIN chunk. */
  readonly resources: Record<string, Uint8Array>;
  /** Each buffer's bytes, in order (null: a buffer without data, such as a meshopt fallback). */
  readonly buffers: (Uint8Array | null)[];
}

const DATA_URI = /^data:([^,]*?)(;base64)?,(.*)$/s;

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
    if (typeof item.uri !== 'string') throw new PlanarMirrorError(`glTF ${name}: a uri is ${JSON.stringify(item.uri)}, not a string`);
    uris.add(item.uri);
  }
  let done = 0;
  await Promise.all([...uris].map(async (uri) => {
    resources[uri] = await resolveURI(uri, base, name, budget, signal);
    onResource(++done, uris.size);
  }));
  const buffers = (json.buffers ?? []).map((buffer, b) => {
    const bytes = typeof buffer.uri === 'string' ? resources[buffer.uri] : b === 0 ? bin : null;
    const declared = buffer.byteLength;
    if (!Number.isInteger(declared) || (declared as number) < 0) {
      throw new PlanarMirrorError(`glTF ${name}: buffers[${b}].byteLength is ${JSON.stringify(declared)}, not a whole number of 0 or more`);
    }
    if (bytes !== null && bytes.byteLength < (declared as number)) {
      throw new PlanarMirrorError(`glTF ${name}: buffers[${b}] is ${bytes.byteLength} bytes, shorter than its byteLength ${declared} (truncated)`);
    }
    return bytes;
  });
  return { resources, buffers };
}

async function resolveURI(uri: string, base: string | null, name: string, budget: ByteBudget, signal: AbortSignal | undefined): Promise<Uint8Array> {
  const data = DATA_URI.exec(uri);
  if (data !== null) return decodeDataURI(data, name);
  if (base === null) {
    throw new PlanarMirrorError(`glTF ${name} names the external file ${JSON.stringify(uri)}: a file read from memory can only use data: URIs and a GLB's own buffer`);
  }
  let url: string;
  try {
    url = new URL(uri, base).href;
  } catch {
    throw new PlanarMirrorError(`glTF ${name}: ${JSON.stringify(uri)} is not a URI`);
  }
  return fetchBytes(url, `glTF ${name}: ${JSON.stringify(uri)}`, budget, signal);
}

function decodeDataURI([, , base64, payload]: RegExpExecArray, name: string): Uint8Array {
  try {
    if (base64 === undefined) return new TextEncoder().encode(decodeURIComponent(payload));
    const text = atob(payload);
    const bytes = new Uint8Array(text.length);
    for (let i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
    return bytes;
  } catch {
    throw new PlanarMirrorError(`glTF ${name}: a data: URI is not valid base64 or percent-encoding`);
  }
}
