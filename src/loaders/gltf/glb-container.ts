import { PlanarMirrorError } from '../../errors.js';

const GLB_MAGIC = 0x46546c67; // 'glTF'
const CHUNK_JSON = 0x4e4f534a; // 'JSON'
const CHUNK_BIN = 0x004e4942; // 'BIN\0'

/** The two chunks of a binary glTF. */
export interface GLBChunks {
  readonly json: Uint8Array;
  readonly bin: Uint8Array | null;
}

/** Whether `bytes` start with the GLB magic. */
export function isGLB(bytes: Uint8Array): boolean {
  return bytes.byteLength >= 4 && new DataView(bytes.buffer, bytes.byteOffset, 4).getUint32(0, true) === GLB_MAGIC;
}

/**
 * Splits a GLB (glTF 2.0, "Binary glTF Layout") into its JSON and BIN chunks, checking every
 * length against the bytes that arrived: a file cut short says how many bytes its header
 * promised and how many there are.
 *
 * @throws PlanarMirrorError naming `name` for a wrong version, a truncated file or chunk, or a
 *   first chunk that is not JSON
 */
export function readGLB(bytes: Uint8Array, name: string): GLBChunks {
  const fail = (problem: string): never => {
    throw new PlanarMirrorError(`glTF ${name}: ${problem}`);
  };
  if (bytes.byteLength < 20) fail(`a GLB of ${bytes.byteLength} bytes is truncated (its header and first chunk header take 20)`);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const version = view.getUint32(4, true);
  if (version !== 2) fail(`GLB version ${version}: only version 2 (glTF 2.0) is read`);
  const length = view.getUint32(8, true);
  if (length > bytes.byteLength) fail(`truncated GLB: its header says ${length} bytes, ${bytes.byteLength} arrived`);
  let json: Uint8Array | null = null;
  let bin: Uint8Array | null = null;
  for (let offset = 12, chunk = 0; offset < length; chunk++) {
    if (offset + 8 > length) fail(`truncated GLB: chunk ${chunk} header at byte ${offset} runs past the end (${length})`);
    const chunkLength = view.getUint32(offset, true);
    const type = view.getUint32(offset + 4, true);
    const start = offset + 8;
    if (start + chunkLength > length) {
      fail(`truncated GLB: chunk ${chunk} says ${chunkLength} bytes from byte ${start}, the file ends at ${length}`);
    }
    const data = bytes.subarray(start, start + chunkLength);
    if (chunk === 0 && type !== CHUNK_JSON) fail('the first GLB chunk is not JSON');
    if (chunk === 0) json = data;
    else if (chunk === 1 && type === CHUNK_BIN) bin = data;
    offset = start + chunkLength;
  }
  if (json === null) fail('a GLB without a JSON chunk');
  return { json: json!, bin };
}
