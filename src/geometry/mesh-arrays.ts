import { PlanarMirrorError } from '../errors.js';
import { computeSmoothNormals, createIndexArray, type MeshData } from './mesh-data.js';
import { srgbToLinear } from '../math/brdf.js';
import { describe } from './validate.js';

/** Triangles from typed arrays: positions (xyz), optional normals (computed when absent), indices. */
export interface MeshArrays {
  positions: Float32Array | readonly number[];
  normals?: Float32Array | readonly number[];
  indices: Uint16Array | Uint32Array | readonly number[];
  /** Optional texture coordinates, (u, v) per vertex, (0, 0) the image's top-left corner. */
  uvs?: Float32Array | readonly number[];
  /** Optional second texture coordinates, for textures with `uvSet: 1`. */
  uvs1?: Float32Array | readonly number[];
  /** Optional tangents (x, y, z, w = ±1) for normal maps; derived from the uvs when absent. */
  tangents?: Float32Array | readonly number[];
  /** Optional vertex colours multiplying the base colour: RGB or RGBA per vertex, 0..1 (sRGB). */
  colors?: Float32Array | readonly number[];
}

/** The largest index a WebGL2 index buffer holds (UNSIGNED_INT). */
const MAX_INDEX = 2 ** 32 - 1;

/**
 * Checks `arrays` and copies them into MeshData (float32 positions and normals, the smallest
 * index type). What is refused, with a PlanarMirrorError naming the array, the entry and the
 * value:
 * - positions: not xyz triples, or a value that is not finite as float32 (NaN, 1e39);
 * - indices: not whole triangles, or an index that is not a whole number from 0 to the
 *   vertex count - 1 (checked on the values given, before any conversion: 65538 with 4
 *   vertices is an error, not vertex 2; so is anything from 2³² on);
 * - normals: a count other than the positions', a non-finite value or a zero-length normal.
 *   Finite normals that are not unit length are normalised.
 * Absent normals are computed (area-weighted, smooth).
 */
export function meshDataFrom(arrays: MeshArrays): MeshData {
  if (typeof arrays !== 'object' || arrays === null) {
    throw new PlanarMirrorError(`Mesh takes { positions, indices, normals? }, got ${describe(arrays)}`);
  }
  const positions = floats(arrays.positions, 'positions');
  if (positions.length === 0 || positions.length % 3 !== 0) {
    throw new PlanarMirrorError(`Mesh positions must be xyz triples, got ${positions.length} numbers`);
  }
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) {
      throw new PlanarMirrorError(`Mesh position ${i} is ${describe(arrayLike(arrays.positions, 'positions')[i])}, not finite (as float32)`);
    }
  }
  const vertexCount = positions.length / 3;
  const indices = checkedIndices(arrays.indices, vertexCount);
  let normals: Float32Array;
  if (arrays.normals !== undefined && arrays.normals !== null) {
    normals = floats(arrays.normals, 'normals');
    if (normals.length !== positions.length) {
      throw new PlanarMirrorError(`Mesh normals (${normals.length}) must match positions (${positions.length})`);
    }
    normalizeGiven(normals);
  } else {
    normals = computeSmoothNormals(positions, indices);
  }
  const colors = arrays.colors === undefined || arrays.colors === null ? undefined : vertexColors(arrays.colors, vertexCount);
  const uvs = optionalFloats(arrays.uvs, 'uvs', vertexCount * 2, 'two per vertex');
  const uvs1 = optionalFloats(arrays.uvs1, 'uvs1', vertexCount * 2, 'two per vertex');
  const tangents = optionalFloats(arrays.tangents, 'tangents', vertexCount * 4, 'four per vertex');
  const data: { -readonly [K in keyof MeshData]: MeshData[K] } = { positions, normals, indices };
  if (uvs) data.uvs = uvs;
  if (uvs1) data.uvs1 = uvs1;
  if (tangents) data.tangents = tangents;
  if (colors) data.colors = colors;
  return data;
}

/** An optional per-vertex array: absent, or `length` finite numbers. */
function optionalFloats(value: unknown, name: string, length: number, what: string): Float32Array | undefined {
  if (value === undefined || value === null) return undefined;
  const values = floats(value, name);
  if (values.length !== length) throw new PlanarMirrorError(`Mesh ${name} (${values.length}) must be ${what} (${length})`);
  for (let i = 0; i < values.length; i++) {
    if (!Number.isFinite(values[i])) throw new PlanarMirrorError(`Mesh ${name} ${i} is ${describe(arrayLike(value, name)[i])}, not finite`);
  }
  return values;
}

/** RGB or RGBA per vertex in 0..1 (sRGB, as colours are given everywhere) to linear RGBA. */
function vertexColors(value: unknown, vertexCount: number): Float32Array {
  const given = floats(value, 'colors');
  const channels = given.length === vertexCount * 3 ? 3 : given.length === vertexCount * 4 ? 4 : 0;
  if (channels === 0) {
    throw new PlanarMirrorError(`Mesh colors (${given.length}) must be RGB or RGBA per vertex (${vertexCount * 3} or ${vertexCount * 4} numbers)`);
  }
  const out = new Float32Array(vertexCount * 4);
  for (let v = 0; v < vertexCount; v++) {
    for (let c = 0; c < 4; c++) {
      const x = c < channels ? given[v * channels + c] : 1;
      if (!(x >= 0 && x <= 1)) throw new PlanarMirrorError(`Mesh color ${v * channels + c} is ${x}: each channel must be from 0 to 1`);
      out[v * 4 + c] = c < 3 ? srgbToLinear(x) : x;
    }
  }
  return out;
}

function arrayLike(value: unknown, name: string): ArrayLike<unknown> {
  const length = typeof value === 'object' && value !== null ? (value as { length?: unknown }).length : undefined;
  if (typeof length !== 'number' || !Number.isInteger(length) || length < 0) {
    throw new PlanarMirrorError(`Mesh ${name} must be an array or typed array, got ${describe(value)}`);
  }
  return value as ArrayLike<unknown>;
}

function floats(value: unknown, name: string): Float32Array {
  const source = arrayLike(value, name);
  const out = new Float32Array(source.length);
  for (let i = 0; i < source.length; i++) {
    const v = source[i];
    if (typeof v !== 'number') throw new PlanarMirrorError(`Mesh ${name}[${i}] is ${describe(v)}, not a number`);
    out[i] = v;
  }
  return out;
}

function checkedIndices(value: unknown, vertexCount: number): Uint16Array | Uint32Array {
  const source = arrayLike(value, 'indices');
  if (source.length === 0 || source.length % 3 !== 0) {
    throw new PlanarMirrorError(`Mesh indices must be triangles (a multiple of 3), got ${source.length}`);
  }
  const last = Math.min(vertexCount - 1, MAX_INDEX);
  const out = createIndexArray(vertexCount, source.length);
  for (let i = 0; i < source.length; i++) {
    const index = source[i];
    if (typeof index !== 'number' || !Number.isInteger(index) || index < 0 || index > last) {
      throw new PlanarMirrorError(`Mesh index ${describe(index)} at ${i} is not a vertex: indices are whole numbers from 0 to ${last}`);
    }
    out[i] = index;
  }
  return out;
}

/** Normalises given normals in place; a non-finite or zero-length one is an error (not guessed). */
function normalizeGiven(normals: Float32Array): void {
  for (let i = 0; i < normals.length; i += 3) {
    const x = normals[i];
    const y = normals[i + 1];
    const z = normals[i + 2];
    const length = Math.hypot(x, y, z);
    if (!Number.isFinite(length) || !(length > 0)) {
      throw new PlanarMirrorError(`Mesh normal of vertex ${i / 3} is (${x}, ${y}, ${z}): it must be finite and not zero`);
    }
    normals[i] = x / length;
    normals[i + 1] = y / length;
    normals[i + 2] = z / length;
  }
}
