import { PlanarMirrorError } from '../../errors.js';
import { GrowableArray } from '../../geometry/growable-array.js';
import { computeSmoothNormals, createIndexArray, type MeshData } from '../../geometry/mesh-data.js';

/** What the OBJ parser collected: `v` and `vn` as xyz triples, and each triangle corner's indices. */
export interface OBJCorners {
  readonly positions: ArrayLike<number>;
  readonly normals: ArrayLike<number>;
  /** Per triangle corner: its 0-based `v`. */
  readonly cornerV: ArrayLike<number>;
  /** Per triangle corner: its 0-based `vn`; null when some corner named none. */
  readonly cornerN: ArrayLike<number> | null;
  /** Per triangle: the line of its `f` statement (for messages). */
  readonly triangleLine: ArrayLike<number>;
}

/** How many corners {@link buildOBJMeshInSteps} handles between two of its steps (a few ms). */
const CORNERS_PER_STEP = 1 << 16;

/**
 * Turns the corners into indexed vertices, one per distinct (v, vn) pair, or per `v` when the
 * normals are computed. Given normals are normalised; a zero one is replaced by the computed one.
 * A generator: it pauses (yields) every 65,536 corners so that a caller can give the page a
 * turn; run to its end, it returns the mesh.
 * @throws PlanarMirrorError when the faces need more than `maxVertices` distinct vertices
 */
export function* buildOBJMeshInSteps(corners: OBJCorners, maxVertices: number): Generator<void, MeshData> {
  const { positions, normals, cornerV, cornerN, triangleLine } = corners;
  const outV = new GrowableArray(Int32Array);
  const outN = new GrowableArray(Int32Array);
  const indices = new Uint32Array(cornerV.length);
  // Each v's first vertex, and (with normals) the vn it was made with: a flat table answers most
  // corners; only a v met again with another vn asks the map of (v, vn) pairs.
  const vertexOfV = new Int32Array(positions.length / 3).fill(-1);
  const normalOfV = new Int32Array(cornerN === null ? 0 : positions.length / 3);
  const vertexOfPair = new Map<number, number>();
  const normalCount = normals.length / 3;
  for (let c = 0; c < cornerV.length; c++) {
    if ((c & (CORNERS_PER_STEP - 1)) === 0 && c > 0) yield;
    const v = cornerV[c];
    const n = cornerN === null ? -1 : cornerN[c];
    let index: number | undefined = vertexOfV[v];
    const firstOfV = index < 0;
    if (!firstOfV && cornerN !== null && normalOfV[v] !== n) index = vertexOfPair.get(v * normalCount + n);
    if (firstOfV || index === undefined) {
      index = outV.length;
      if (index >= maxVertices) {
        throw new PlanarMirrorError(`parseOBJ: line ${triangleLine[Math.floor(c / 3)]}: the faces use more `
          + `than maxVertices (${maxVertices}) distinct vertices.`);
      }
      if (firstOfV) {
        vertexOfV[v] = index;
        if (cornerN !== null) normalOfV[v] = n;
      } else {
        vertexOfPair.set(v * normalCount + n, index);
      }
      outV.push(v);
      outN.push(n);
    }
    indices[c] = index;
  }
  yield;
  const vertexOf = outV.values;
  const normalOf = outN.values;

  const vertexCount = outV.length;
  const outPositions = new Float32Array(vertexCount * 3);
  for (let v = 0; v < vertexCount; v++) {
    for (let k = 0; k < 3; k++) outPositions[v * 3 + k] = positions[vertexOf[v] * 3 + k];
  }
  const outIndices = vertexCount > 0xffff ? indices : createIndexArray(vertexCount, indices.length);
  if (outIndices !== indices) outIndices.set(indices);
  yield;
  if (cornerN === null) {
    return { positions: outPositions, normals: computeSmoothNormals(outPositions, outIndices), indices: outIndices };
  }
  const outNormals = new Float32Array(vertexCount * 3);
  let computed: Float32Array | null = null;
  for (let v = 0; v < vertexCount; v++) {
    const n = normalOf[v] * 3;
    const len = Math.hypot(normals[n], normals[n + 1], normals[n + 2]);
    for (let k = 0; k < 3; k++) outNormals[v * 3 + k] = normals[n + k] / len;
    if (!(len > 1e-30) || !Number.isFinite(len)) {
      computed ??= computeSmoothNormals(outPositions, outIndices);
      outNormals.set(computed.subarray(v * 3, v * 3 + 3), v * 3);
    }
  }
  return { positions: outPositions, normals: outNormals, indices: outIndices };
}
