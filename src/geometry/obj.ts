import { PlanarMirrorError } from '../errors.js';
import { computeSmoothNormals, toIndexArray, type MeshData } from './mesh-data.js';
import { requireIntegerInRange } from './validate.js';

/** Limits that keep a hostile or mistaken file from exhausting memory. */
export interface ParseOBJOptions {
  /** Most `v` (and `vn`) statements, and most distinct vertices in the result. Default 1,000,000. */
  readonly maxVertices?: number;
  /** Largest input accepted, in UTF-8 bytes. Default 32 MiB. */
  readonly maxBytes?: number;
}

export const OBJ_DEFAULT_MAX_VERTICES = 1_000_000;
export const OBJ_DEFAULT_MAX_BYTES = 32 * 1024 * 1024;

// Statements of the OBJ format that a triangle mesh does not need: accepted and skipped.
const IGNORED = new Set([
  'vt', 'vp', 'o', 'g', 's', 'usemtl', 'mtllib', 'l', 'p', 'mg', 'cstype', 'deg', 'bmat', 'step',
  'curv', 'curv2', 'surf', 'parm', 'trim', 'hole', 'scrv', 'sp', 'end', 'con', 'bevel', 'c_interp',
  'd_interp', 'lod', 'usemap', 'maplib', 'shadow_obj', 'trace_obj', 'ctech', 'stech', 'call', 'csh',
]);
const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;
const INTEGER = /^[+-]?\d+$/;
const MAX_QUOTED = 80;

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
 * @throws PlanarMirrorError naming the line number and quoting the line for a malformed
 *   statement (a bad number, a face index of 0 or out of range, a face with fewer than 3 corners,
 *   an unknown keyword), and for input over `maxBytes`, more than `maxVertices` vertices, or no face.
 */
export function parseOBJ(text: string, options: ParseOBJOptions = {}): MeshData {
  if (typeof text !== 'string') {
    throw new PlanarMirrorError(`parseOBJ: expected the file's text as a string, got ${typeof text}.`);
  }
  const maxVertices = requireIntegerInRange(
    'parseOBJ', 'options.maxVertices', options.maxVertices ?? OBJ_DEFAULT_MAX_VERTICES, 1, 0xffffffff);
  const maxBytes = requireIntegerInRange(
    'parseOBJ', 'options.maxBytes', options.maxBytes ?? OBJ_DEFAULT_MAX_BYTES, 1, Number.MAX_SAFE_INTEGER);
  if (exceedsUtf8Bytes(text, maxBytes)) {
    throw new PlanarMirrorError(
      `parseOBJ: the input (${text.length} characters) is larger than maxBytes (${maxBytes} bytes of UTF-8).`);
  }

  const positions: number[] = [];
  const normals: number[] = [];
  // Per triangle corner: position index, normal index (-1: none); per triangle: its line.
  const cornerV: number[] = [];
  const cornerN: number[] = [];
  const triangleLine: number[] = [];
  let allCornersHaveNormals = true;
  const lines = text.split(/\r\n|\r|\n/);
  const faceV: number[] = [];
  const faceN: number[] = [];

  for (let i = 0; i < lines.length; i++) {
    const lineNumber = i + 1;
    let line = stripComment(lines[i]);
    // A trailing backslash joins the next line to this one.
    while (line.trimEnd().endsWith('\\')) {
      line = line.trimEnd().slice(0, -1);
      if (i + 1 < lines.length) line += ` ${stripComment(lines[++i])}`;
    }
    line = line.trim();
    if (line === '') continue;
    const tokens = line.split(/\s+/);
    const keyword = tokens[0];
    const fail = (problem: string): never => {
      throw new PlanarMirrorError(`parseOBJ: line ${lineNumber}: ${problem}: ${quote(line)}.`);
    };

    if (keyword === 'v' || keyword === 'vn') {
      const isNormal = keyword === 'vn';
      const count = tokens.length - 1;
      if (isNormal ? count !== 3 : count < 3 || count > 7) {
        fail(isNormal
          ? `vn needs 3 numbers, got ${count}`
          : `v needs 3 numbers (up to 7 with w or a colour), got ${count}`);
      }
      const target = isNormal ? normals : positions;
      if (target.length / 3 >= maxVertices) fail(`more than maxVertices (${maxVertices}) ${keyword} statements`);
      for (let k = 1; k <= count; k++) {
        const token = tokens[k];
        const value = NUMBER.test(token) ? Number(token) : NaN;
        if (!Number.isFinite(value)) fail(`${quote(token)} is not a finite number`);
        if (k <= 3) target.push(value);
      }
    } else if (keyword === 'f') {
      const count = tokens.length - 1;
      if (count < 3) fail(`a face needs at least 3 corners, got ${count}`);
      faceV.length = 0;
      faceN.length = 0;
      for (let k = 1; k <= count; k++) {
        const parts = tokens[k].split('/');
        if (parts.length > 3) {
          fail(`${quote(tokens[k])} is not a corner (v, v/vt, v//vn or v/vt/vn)`);
        }
        faceV.push(resolveIndex(parts[0], positions.length / 3, 'vertex', tokens[k], fail));
        if (parts.length > 1 && parts[1] !== '' && !INTEGER.test(parts[1])) {
          fail(`${quote(parts[1])} is not a texture index`);
        }
        if (parts.length === 3) {
          faceN.push(resolveIndex(parts[2], normals.length / 3, 'normal', tokens[k], fail));
        } else {
          faceN.push(-1);
          allCornersHaveNormals = false;
        }
      }
      for (let k = 1; k + 1 < count; k++) {
        cornerV.push(faceV[0], faceV[k], faceV[k + 1]);
        cornerN.push(faceN[0], faceN[k], faceN[k + 1]);
        triangleLine.push(lineNumber);
      }
    } else if (!IGNORED.has(keyword)) {
      fail(`unknown statement ${quote(keyword)} (read: v, vn, f; skipped: vt, o, g, s, usemtl, mtllib `
        + 'and the rest of the format)');
    }
  }
  if (cornerV.length === 0) {
    const counted = `${lines.length} line${lines.length === 1 ? '' : 's'}`;
    throw new PlanarMirrorError(`parseOBJ: no faces (f statements) in ${counted} of input.`);
  }
  return buildMesh(positions, normals, cornerV, allCornersHaveNormals ? cornerN : null, triangleLine, maxVertices);
}

/** Turns the corners into indexed vertices, one per distinct (v, vn) pair or per v. */
function buildMesh(
  positions: readonly number[],
  normals: readonly number[],
  cornerV: readonly number[],
  cornerN: readonly number[] | null,
  triangleLine: readonly number[],
  maxVertices: number,
): MeshData {
  const vertexOf = new Map<number, number>();
  const outV: number[] = [];
  const outN: number[] = [];
  const indices = new Array<number>(cornerV.length);
  const normalCount = normals.length / 3 + 1;
  for (let c = 0; c < cornerV.length; c++) {
    const key = cornerN === null ? cornerV[c] : cornerV[c] * normalCount + cornerN[c] + 1;
    let index = vertexOf.get(key);
    if (index === undefined) {
      index = outV.length;
      if (index >= maxVertices) {
        const line = triangleLine[Math.floor(c / 3)];
        throw new PlanarMirrorError(
          `parseOBJ: line ${line}: the faces use more than maxVertices (${maxVertices}) distinct vertices.`);
      }
      vertexOf.set(key, index);
      outV.push(cornerV[c]);
      outN.push(cornerN === null ? -1 : cornerN[c]);
    }
    indices[c] = index;
  }

  const vertexCount = outV.length;
  const outPositions = new Float32Array(vertexCount * 3);
  for (let v = 0; v < vertexCount; v++) {
    for (let k = 0; k < 3; k++) outPositions[v * 3 + k] = positions[outV[v] * 3 + k];
  }
  const outIndices = toIndexArray(vertexCount, indices);
  if (cornerN === null) {
    const smooth = computeSmoothNormals(outPositions, outIndices);
    return { positions: outPositions, normals: smooth, indices: outIndices };
  }
  const outNormals = new Float32Array(vertexCount * 3);
  let computed: Float32Array | null = null;
  for (let v = 0; v < vertexCount; v++) {
    const n = outN[v] * 3;
    const len = Math.hypot(normals[n], normals[n + 1], normals[n + 2]);
    for (let k = 0; k < 3; k++) outNormals[v * 3 + k] = normals[n + k] / len;
    if (!(len > 1e-30) || !Number.isFinite(len)) {
      computed ??= computeSmoothNormals(outPositions, outIndices);
      outNormals.set(computed.subarray(v * 3, v * 3 + 3), v * 3);
    }
  }
  return { positions: outPositions, normals: outNormals, indices: outIndices };
}

/** A 1-based or negative (relative to the `count` defined so far) index as a 0-based one. */
function resolveIndex(
  token: string,
  count: number,
  what: string,
  corner: string,
  fail: (problem: string) => never,
): number {
  if (!INTEGER.test(token)) fail(`${quote(corner)} has no valid ${what} index`);
  const index = Number(token);
  const resolved = index > 0 ? index - 1 : count + index;
  if (index === 0 || resolved < 0 || resolved >= count) {
    const plural = what === 'vertex' ? 'vertices' : `${what}s`;
    fail(`${what} index ${token} is out of range (${count} ${count === 1 ? what : plural} defined so far)`);
  }
  return resolved;
}

function stripComment(line: string): string {
  const hash = line.indexOf('#');
  return hash < 0 ? line : line.slice(0, hash);
}

function quote(text: string): string {
  return JSON.stringify(text.length > MAX_QUOTED ? `${text.slice(0, MAX_QUOTED)}…` : text);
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
