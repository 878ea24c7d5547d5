import { concatBytes } from './concat-bytes.js';
import type { TaskSlicer } from './task-slicer.js';

/** Characters decoded between looks at the clock: a few milliseconds of work. */
const PIECE = 1 << 20;

/**
 * UTF-8 bytes as text, a piece at a time, yielding to the page between slices: a 40 MB .gltf
 * (an embedded buffer) decodes in about 100 ms here, a long task if done at once.
 */
export async function decodeUTF8Sliced(bytes: Uint8Array, slicer: TaskSlicer): Promise<string> {
  if (bytes.byteLength <= PIECE) return new TextDecoder().decode(bytes);
  const decoder = new TextDecoder();
  const pieces: string[] = [];
  for (let start = 0; start < bytes.byteLength; start += PIECE) {
    // A UTF-8 sequence cut between two pieces waits in the decoder for the rest.
    pieces.push(decoder.decode(bytes.subarray(start, start + PIECE), { stream: true }));
    if (slicer.due) await slicer.yield();
  }
  pieces.push(decoder.decode());
  return pieces.join('');
}

interface Base64Decoding {
  fromBase64?: (text: string, options?: { lastChunkHandling?: 'strict' | 'loose' }) => Uint8Array;
}

/**
 * Base64 text to bytes, in pieces of whole four-character groups, yielding between slices (30 MB
 * of data: URI takes about 140 ms at once here), with the engine's decoder
 * (`Uint8Array.fromBase64`, whose strict mode refuses a piece that cuts a group). Text whose
 * groups a piece cuts (whitespace inside) is decoded in one go instead, as it is where there is
 * only `atob` (which would decode a cut group without a word).
 *
 * @throws when the text is not base64
 */
export async function decodeBase64Sliced(text: string, slicer: TaskSlicer): Promise<Uint8Array> {
  slicer.signal?.throwIfAborted();
  const native = (Uint8Array as unknown as Base64Decoding).fromBase64;
  if (typeof native !== 'function') return binaryToBytes(atob(text));
  const decode = (piece: string, strict: boolean) => native.call(Uint8Array, piece, strict ? { lastChunkHandling: 'strict' } : undefined);
  if (text.length <= PIECE) return decode(text, false);
  const pieces: Uint8Array[] = [];
  try {
    for (let start = 0; start < text.length; start += PIECE) {
      const end = Math.min(start + PIECE, text.length);
      // Every piece but the last must be whole groups with no padding: strict refuses a cut one.
      const piece = decode(text.slice(start, end), end < text.length);
      pieces.push(piece);
      if (slicer.due) await slicer.yield();
    }
  } catch (error) {
    if (slicer.signal?.aborted) throw error;
    return decode(text, false);
  }
  return concatBytes(pieces);
}

function binaryToBytes(binary: string): Uint8Array {
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}
