import { accumulateFaceNormals, normalizeNormals, toIndexArray, type MeshData } from './mesh-data.js';

/** How {@link weldVertices} decides that two vertices are one. */
export interface WeldOptions {
  /** Positions are compared after rounding to multiples of this (same units as the positions). */
  readonly tolerance: number;
  /** Coincident vertices whose normals differ by more than this (radians) stay separate: a crease. */
  readonly creaseAngle: number;
  /**
   * Texture coordinates per input vertex, if any: merged vertices with different (u, v) (a
   * texture seam) stay separate vertices, sharing the merged normal, so the seam shades smooth.
   */
  readonly uvs?: Float64Array;
}

/**
 * Merges coincident vertices of a triangle soup (a patch seam, a pole) into one, averaging their
 * normals, except across creases; then drops the triangles that became degenerate (two corners
 * merged, or zero area) and the vertices no triangle uses. `normals` may hold zero vectors where a
 * normal was unknown: those take the merged normal, or failing that the area-weighted normal of
 * their triangles. Inputs are not modified.
 */
export function weldVertices(
  positions: Float64Array,
  normals: Float64Array,
  indices: ArrayLike<number>,
  options: WeldOptions,
): MeshData {
  const vertexCount = Math.floor(positions.length / 3);
  const cosCrease = Math.cos(options.creaseAngle);
  const inverseTolerance = 1 / options.tolerance;
  const cells = new Map<string, number[]>();
  const clusterOf = new Int32Array(vertexCount);
  const clusterPosition: number[] = [];
  const clusterFirstNormal: number[] = [];
  const clusterNormalSum: number[] = [];

  for (let v = 0; v < vertexCount; v++) {
    const o = v * 3;
    const qx = Math.round(positions[o] * inverseTolerance);
    const qy = Math.round(positions[o + 1] * inverseTolerance);
    const qz = Math.round(positions[o + 2] * inverseTolerance);
    const key = `${qx},${qy},${qz}`;
    const nx = normals[o];
    const ny = normals[o + 1];
    const nz = normals[o + 2];
    const known = nx !== 0 || ny !== 0 || nz !== 0;
    let cell = cells.get(key);
    if (cell === undefined) {
      cell = [];
      cells.set(key, cell);
    }
    let found = -1;
    for (const c of cell) {
      const fx = clusterFirstNormal[c * 3];
      const fy = clusterFirstNormal[c * 3 + 1];
      const fz = clusterFirstNormal[c * 3 + 2];
      const firstKnown = fx !== 0 || fy !== 0 || fz !== 0;
      if (!known || !firstKnown || nx * fx + ny * fy + nz * fz >= cosCrease) {
        found = c;
        if (!firstKnown && known) clusterFirstNormal.splice(c * 3, 3, nx, ny, nz);
        break;
      }
    }
    if (found < 0) {
      found = clusterPosition.length / 3;
      cell.push(found);
      clusterPosition.push(positions[o], positions[o + 1], positions[o + 2]);
      clusterFirstNormal.push(nx, ny, nz);
      clusterNormalSum.push(0, 0, 0);
    }
    clusterOf[v] = found;
    clusterNormalSum[found * 3] += nx;
    clusterNormalSum[found * 3 + 1] += ny;
    clusterNormalSum[found * 3 + 2] += nz;
  }

  // Remap the triangles, dropping the degenerate ones, and number the used clusters in order.
  // Output vertices: one per cluster used, or per (cluster, uv) pair with texture coordinates.
  const uvs = options.uvs;
  const outputOf = new Map<string, number>();
  const outputCluster: number[] = [];
  const outputUv: number[] = [];
  const kept: number[] = [];
  const output = (vertex: number, cluster: number): number => {
    const key = uvs ? `${cluster},${uvs[vertex * 2]},${uvs[vertex * 2 + 1]}` : `${cluster}`;
    let index = outputOf.get(key);
    if (index === undefined) {
      index = outputCluster.length;
      outputOf.set(key, index);
      outputCluster.push(cluster);
      if (uvs) outputUv.push(uvs[vertex * 2], uvs[vertex * 2 + 1]);
    }
    return index;
  };
  for (let t = 0; t + 2 < indices.length; t += 3) {
    const a = clusterOf[indices[t]];
    const b = clusterOf[indices[t + 1]];
    const c = clusterOf[indices[t + 2]];
    if (a === b || b === c || a === c || hasNoArea(clusterPosition, a, b, c)) continue;
    kept.push(output(indices[t], a), output(indices[t + 1], b), output(indices[t + 2], c));
  }

  const used = outputCluster.length;
  const outPositions = new Float32Array(used * 3);
  const sums = new Float64Array(used * 3);
  for (let n = 0; n < used; n++) {
    const k = outputCluster[n];
    for (let i = 0; i < 3; i++) {
      outPositions[n * 3 + i] = clusterPosition[k * 3 + i];
      sums[n * 3 + i] = clusterNormalSum[k * 3 + i];
    }
  }
  fillUnknownNormals(sums, outPositions, kept);
  normalizeNormals(sums);
  const mesh = { positions: outPositions, normals: Float32Array.from(sums), indices: toIndexArray(used, kept) };
  return uvs ? { ...mesh, uvs: Float32Array.from(outputUv) } : mesh;
}

/** True when the triangle's area is zero up to rounding (collinear or coincident corners). */
function hasNoArea(p: readonly number[], a: number, b: number, c: number): boolean {
  const abx = p[b * 3] - p[a * 3];
  const aby = p[b * 3 + 1] - p[a * 3 + 1];
  const abz = p[b * 3 + 2] - p[a * 3 + 2];
  const acx = p[c * 3] - p[a * 3];
  const acy = p[c * 3 + 1] - p[a * 3 + 1];
  const acz = p[c * 3 + 2] - p[a * 3 + 2];
  const cx = aby * acz - abz * acy;
  const cy = abz * acx - abx * acz;
  const cz = abx * acy - aby * acx;
  const scale = abx * abx + aby * aby + abz * abz + acx * acx + acy * acy + acz * acz;
  return Math.sqrt(cx * cx + cy * cy + cz * cz) <= 1e-12 * scale;
}

/** Gives each zero normal in `sums` the area-weighted normal of its triangles. */
function fillUnknownNormals(sums: Float64Array, positions: Float32Array, indices: readonly number[]): void {
  let unknown = false;
  for (let i = 0; i < sums.length && !unknown; i += 3) {
    unknown = sums[i] === 0 && sums[i + 1] === 0 && sums[i + 2] === 0;
  }
  if (!unknown) return;
  const face = new Float64Array(sums.length);
  accumulateFaceNormals(face, positions, indices);
  for (let i = 0; i < sums.length; i += 3) {
    if (sums[i] === 0 && sums[i + 1] === 0 && sums[i + 2] === 0) {
      sums[i] = face[i];
      sums[i + 1] = face[i + 1];
      sums[i + 2] = face[i + 2];
    }
  }
}
