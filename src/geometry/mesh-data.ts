import { PlanarMirrorError } from '../errors.js';
import { checkDeformData } from './deform-data-checks.js';

/** Indexed triangle geometry on the CPU, ready for upload. Counter-clockwise front faces. */
export interface MeshData {
  /** xyz per vertex. */
  readonly positions: Float32Array;
  /** Unit xyz per vertex. */
  readonly normals: Float32Array;
  /** Three per triangle, counter-clockwise seen from the side the normals point to. */
  readonly indices: Uint16Array | Uint32Array;
  /**
   * Texture coordinates (u, v) per vertex, glTF's convention: (0, 0) is the image's top-left
   * corner, v grows downwards. Absent: textures are not applied (the material's colour only).
   */
  readonly uvs?: Float32Array;
  /** A second set of texture coordinates, for textures whose `uvSet` is 1 (glTF's TEXCOORD_1). */
  readonly uvs1?: Float32Array;
  /**
   * Tangents per vertex (x, y, z, w: w = ±1 the bitangent's handedness, as glTF's TANGENT), for
   * normal maps. Absent: derived from the positions and uvs when a normal map needs them.
   */
  readonly tangents?: Float32Array;
  /** Colours per vertex, linear RGBA (four each), multiplying the base colour (glTF's COLOR_0). */
  readonly colors?: Float32Array;
  /**
   * Skinning: four joints per vertex (indices into the skin's joint list, glTF's JOINTS_0) and
   * their weights (WEIGHTS_0); `joints1` / `weights1` a second four (JOINTS_1 / WEIGHTS_1). The
   * weights of a vertex sum to 1 over both sets.
   */
  readonly joints?: Uint16Array;
  readonly weights?: Float32Array;
  readonly joints1?: Uint16Array;
  readonly weights1?: Float32Array;
  /** Morph targets, in the file's order: per-vertex deltas added with the targets' weights before skinning. */
  readonly morphTargets?: readonly MorphTarget[];
}

/**
 * One morph target of a mesh: xyz deltas per vertex of the positions and, when the mesh's targets
 * all have them, of the normals and tangents (glTF's target POSITION, NORMAL, TANGENT).
 */
export interface MorphTarget {
  readonly positions: Float32Array;
  readonly normals?: Float32Array;
  readonly tangents?: Float32Array;
}

/** Axis-aligned bounds of a mesh's positions. */
export interface Bounds {
  readonly min: [number, number, number];
  readonly max: [number, number, number];
}

/** The normal a vertex gets when its triangles have no area to derive one from. */
const FALLBACK_NORMAL_Y = 1;

/** The smallest index array that can address `vertexCount` vertices. */
export function createIndexArray(vertexCount: number, length: number): Uint16Array | Uint32Array {
  return vertexCount > 0xffff ? new Uint32Array(length) : new Uint16Array(length);
}

/** Copies `indices` into the smallest index array type for `vertexCount` vertices. */
export function toIndexArray(vertexCount: number, indices: ArrayLike<number>): Uint16Array | Uint32Array {
  const out = createIndexArray(vertexCount, indices.length);
  for (let i = 0; i < indices.length; i++) out[i] = indices[i];
  return out;
}

/** Bounds of the positions; an empty mesh gives min = max = (0, 0, 0). */
export function computeBounds(mesh: Pick<MeshData, 'positions'>): Bounds {
  const p = mesh.positions;
  if (p.length < 3) return { min: [0, 0, 0], max: [0, 0, 0] };
  const min: [number, number, number] = [p[0], p[1], p[2]];
  const max: [number, number, number] = [p[0], p[1], p[2]];
  for (let i = 3; i < p.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      const v = p[i + k];
      if (v < min[k]) min[k] = v;
      if (v > max[k]) max[k] = v;
    }
  }
  return { min, max };
}

/**
 * Normalises each xyz triple of `normals` in place. A triple that is zero or not finite becomes
 * (0, 1, 0), so the result is always unit length.
 */
export function normalizeNormals(normals: Float32Array | Float64Array): void {
  for (let i = 0; i < normals.length; i += 3) {
    const x = normals[i];
    const y = normals[i + 1];
    const z = normals[i + 2];
    const len = Math.sqrt(x * x + y * y + z * z);
    if (len > 1e-30 && Number.isFinite(len)) {
      normals[i] = x / len;
      normals[i + 1] = y / len;
      normals[i + 2] = z / len;
    } else {
      normals[i] = 0;
      normals[i + 1] = FALLBACK_NORMAL_Y;
      normals[i + 2] = 0;
    }
  }
}

/**
 * Adds each triangle's unnormalised geometric normal (a × b, twice its area, so larger triangles
 * weigh more) to its three vertices in `out`. Accumulates in double precision when `out` is a
 * Float64Array; does not normalise.
 */
export function accumulateFaceNormals(
  out: Float32Array | Float64Array,
  positions: ArrayLike<number>,
  indices: ArrayLike<number>,
): void {
  for (let t = 0; t + 2 < indices.length; t += 3) {
    const ia = indices[t] * 3;
    const ib = indices[t + 1] * 3;
    const ic = indices[t + 2] * 3;
    const abx = positions[ib] - positions[ia];
    const aby = positions[ib + 1] - positions[ia + 1];
    const abz = positions[ib + 2] - positions[ia + 2];
    const acx = positions[ic] - positions[ia];
    const acy = positions[ic + 1] - positions[ia + 1];
    const acz = positions[ic + 2] - positions[ia + 2];
    const nx = aby * acz - abz * acy;
    const ny = abz * acx - abx * acz;
    const nz = abx * acy - aby * acx;
    addTo(out, ia, nx, ny, nz);
    addTo(out, ib, nx, ny, nz);
    addTo(out, ic, nx, ny, nz);
  }
}

function addTo(out: Float32Array | Float64Array, i: number, x: number, y: number, z: number): void {
  out[i] += x;
  out[i + 1] += y;
  out[i + 2] += z;
}

/**
 * Area-weighted smooth vertex normals of an indexed triangle mesh (CCW fronts). A vertex used by
 * no triangle with area gets (0, 1, 0) rather than NaN.
 */
export function computeSmoothNormals(positions: ArrayLike<number>, indices: ArrayLike<number>): Float32Array {
  const sum = new Float64Array(positions.length - (positions.length % 3));
  accumulateFaceNormals(sum, positions, indices);
  normalizeNormals(sum);
  return Float32Array.from(sum);
}

/**
 * Throws unless `data` is drawable: Float32Array positions and normals of equal length, a
 * multiple of 3, and Uint16Array or Uint32Array indices, three per triangle, each naming a
 * vertex; the optional arrays of their lengths (skins and morph targets: deform-data-checks.ts).
 * Checked once per upload, for MeshData a page builds by hand.
 */
export function checkMeshData(data: MeshData, where: string): void {
  const fail = (what: string): never => {
    throw new PlanarMirrorError(`${where}: ${what}`);
  };
  if (!data || typeof data !== 'object') fail('a MeshData object { positions, normals, indices } is needed');
  const { positions, normals, indices } = data;
  if (!(positions instanceof Float32Array) || positions.length % 3 !== 0) fail('positions must be a Float32Array of xyz triples');
  if (!(normals instanceof Float32Array) || normals.length !== positions.length) fail('normals must be a Float32Array as long as positions');
  if (!(indices instanceof Uint16Array || indices instanceof Uint32Array) || indices.length % 3 !== 0) {
    fail('indices must be a Uint16Array or Uint32Array, three per triangle');
  }
  const vertexCount = positions.length / 3;
  if (data.uvs !== undefined && (!(data.uvs instanceof Float32Array) || data.uvs.length !== vertexCount * 2)) {
    fail(`uvs must be a Float32Array of (u, v) pairs, one per vertex (${vertexCount * 2} numbers)`);
  }
  if (data.uvs1 !== undefined && (!(data.uvs1 instanceof Float32Array) || data.uvs1.length !== vertexCount * 2)) {
    fail(`uvs1 must be a Float32Array of (u, v) pairs, one per vertex (${vertexCount * 2} numbers)`);
  }
  if (data.tangents !== undefined && (!(data.tangents instanceof Float32Array) || data.tangents.length !== vertexCount * 4)) {
    fail(`tangents must be a Float32Array of (x, y, z, w), one per vertex (${vertexCount * 4} numbers)`);
  }
  if (data.colors !== undefined && (!(data.colors instanceof Float32Array) || data.colors.length !== vertexCount * 4)) {
    fail(`colors must be a Float32Array of RGBA, one per vertex (${vertexCount * 4} numbers)`);
  }
  checkDeformData(data, vertexCount, fail);
  for (let i = 0; i < indices.length; i++) {
    if (indices[i] >= vertexCount) fail(`index ${indices[i]} (at ${i}) names no vertex (there are ${vertexCount})`);
  }
}
