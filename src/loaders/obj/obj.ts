import { PlanarMirrorError } from '../../errors.js';
import type { MeshData } from '../../geometry/mesh-data.js';
import { OBJParser, type OBJLimits } from './obj-parser.js';
import { requireIntegerInRange } from '../../geometry/validate.js';

/** Limits that keep a hostile or mistaken file from exhausting memory or the GPU. */
export interface ParseOBJOptions {
  /** Most `v` (and `vn`) statements, and most distinct vertices in the result. Default 1,000,000. */
  readonly maxVertices?: number;
  /**
   * Most triangles (polygons count as their fan: n corners make n - 2), checked face by face
   * while the file is read. Default 2,000,000.
   */
  readonly maxTriangles?: number;
  /** Largest input accepted, in UTF-8 bytes. Default 32 MiB. */
  readonly maxBytes?: number;
}

export const OBJ_DEFAULT_MAX_VERTICES = 1_000_000;
export const OBJ_DEFAULT_MAX_TRIANGLES = 2_000_000;
export const OBJ_DEFAULT_MAX_BYTES = 32 * 1024 * 1024;

/** The limits of {@link ParseOBJOptions}, defaults filled in. */
export interface OBJLimitsAndBytes extends OBJLimits {
  readonly maxBytes: number;
}

/** The options' limits, checked, defaults filled in. `where` names the caller in messages. */
export function resolveOBJLimits(where: string, options: ParseOBJOptions): OBJLimitsAndBytes {
  return {
    maxVertices: requireIntegerInRange(
      where, 'options.maxVertices', options.maxVertices ?? OBJ_DEFAULT_MAX_VERTICES, 1, 0xffffffff),
    maxTriangles: requireIntegerInRange(
      where, 'options.maxTriangles', options.maxTriangles ?? OBJ_DEFAULT_MAX_TRIANGLES, 1, 0xffffffff),
    maxBytes: requireIntegerInRange(
      where, 'options.maxBytes', options.maxBytes ?? OBJ_DEFAULT_MAX_BYTES, 1, Number.MAX_SAFE_INTEGER),
  };
}

/**
 * Parses Wavefront OBJ text into a triangle mesh. Reads `v` (x y z, optionally followed by w or
 * an r g b colour, which are checked and dropped), `vn` and `f` with any of the corner forms
 * `v`, `v/vt`, `v//vn`, `v/vt/vn`, negative (relative) indices, and polygons (split into a fan
 * from their first corner, keeping their winding). Comments (`#` to the end of the line), blank
 * lines and `\` line continuations are allowed; `vt`, `o`, `g`, `s`, `usemtl`, `mtllib` and the
 * format's other statements are skipped.
 *
 * Normals: when every face corner names a `vn`, each distinct (v, vn) pair becomes a vertex with
 * that normal (normalised; a zero one is replaced by the computed normal). Otherwise the `vn` are
 * ignored and each `v` gets the area-weighted smooth normal of its faces.
 *
 * Time is linear in the length of the text (see `OBJParser`, which also reads text in
 * pieces; `loadOBJ` uses it to read while downloading and to yield to the page).
 *
 * @throws PlanarMirrorError naming the line number and quoting the line for a malformed
 *   statement (a bad number, a face index of 0 or out of range, a face with fewer than 3 corners,
 *   an unknown keyword), and for input over `maxBytes`, more than `maxVertices` vertices, more
 *   than `maxTriangles` triangles, or no face.
 */
export function parseOBJ(text: string, options: ParseOBJOptions = {}): MeshData {
  if (typeof text !== 'string') {
    throw new PlanarMirrorError(`parseOBJ: expected the file's text as a string, got ${typeof text}.`);
  }
  const limits = resolveOBJLimits('parseOBJ', options);
  if (exceedsUtf8Bytes(text, limits.maxBytes)) {
    throw new PlanarMirrorError(
      `parseOBJ: the input (${text.length} characters) is larger than maxBytes (${limits.maxBytes} bytes of UTF-8).`);
  }
  const parser = new OBJParser(limits);
  parser.push(text);
  return parser.finish();
}

/** Whether `text` takes more than `limit` bytes as UTF-8 (counting stops once it does). */
function exceedsUtf8Bytes(text: string, limit: number): boolean {
  if (text.length > limit) return true; // every UTF-16 unit is at least one byte
  if (text.length * 3 <= limit) return false; // and at most three
  let bytes = 0;
  for (let i = 0; i < text.length && bytes <= limit; i++) {
    const c = text.charCodeAt(i);
    if (c < 0x80) bytes += 1;
    else if (c < 0x800) bytes += 2;
    else if (c >= 0xd800 && c <= 0xdbff && i + 1 < text.length && isLowSurrogate(text.charCodeAt(i + 1))) {
      bytes += 4; // a surrogate pair: one 4-byte code point
      i++;
    } else bytes += 3;
  }
  return bytes > limit;
}

function isLowSurrogate(c: number): boolean {
  return c >= 0xdc00 && c <= 0xdfff;
}
