import { createIndexArray, type MeshData, type MorphTarget } from '../../geometry/mesh-data.js';

/** The per-vertex arrays a primitive without normals brings. */
export interface FlatInput {
  readonly positions: Float32Array;
  readonly uvs: Float32Array | null;
  readonly uvs1: Float32Array | null;
  readonly colors: Float32Array | null;
  readonly skin: { joints: Uint16Array; weights: Float32Array; joints1?: Uint16Array; weights1?: Float32Array } | null;
  readonly morphTargets: readonly MorphTarget[] | null;
}

/**
 * Flat-shaded triangles (glTF: "When normals are not specified, client implementations MUST
 * calculate flat normals"): every triangle gets three vertices of its own with its face normal,
 * the other attributes copied along. A triangle with no area gets (0, 1, 0).
 */
export function unweldFlat(input: FlatInput, triangles: ArrayLike<number>): MeshData {
  const count = triangles.length;
  const positions = gather(input.positions, triangles, 3);
  const normals = new Float32Array(count * 3);
  for (let t = 0; t < count; t += 3) {
    const a = t * 3;
    const abx = positions[a + 3] - positions[a], aby = positions[a + 4] - positions[a + 1], abz = positions[a + 5] - positions[a + 2];
    const acx = positions[a + 6] - positions[a], acy = positions[a + 7] - positions[a + 1], acz = positions[a + 8] - positions[a + 2];
    let nx = aby * acz - abz * acy;
    let ny = abz * acx - abx * acz;
    let nz = abx * acy - aby * acx;
    const length = Math.hypot(nx, ny, nz);
    if (length > 0 && Number.isFinite(length)) {
      nx /= length; ny /= length; nz /= length;
    } else {
      nx = 0; ny = 1; nz = 0;
    }
    for (let k = 0; k < 3; k++) {
      normals[a + k * 3] = nx;
      normals[a + k * 3 + 1] = ny;
      normals[a + k * 3 + 2] = nz;
    }
  }
  const indices = createIndexArray(count, count);
  for (let i = 0; i < count; i++) indices[i] = i;
  return {
    positions,
    normals,
    indices,
    ...(input.uvs && { uvs: gather(input.uvs, triangles, 2) }),
    ...(input.uvs1 && { uvs1: gather(input.uvs1, triangles, 2) }),
    ...(input.colors && { colors: gather(input.colors, triangles, 4) }),
    ...(input.skin && {
      joints: gather(input.skin.joints, triangles, 4),
      weights: gather(input.skin.weights, triangles, 4),
      ...(input.skin.joints1 && input.skin.weights1 && { joints1: gather(input.skin.joints1, triangles, 4), weights1: gather(input.skin.weights1, triangles, 4) }),
    }),
    // A flat face's normal does not morph with its vertices: the targets' normal deltas are left out.
    ...(input.morphTargets && { morphTargets: input.morphTargets.map((target) => ({ positions: gather(target.positions, triangles, 3) })) }),
  };
}

/** `values`' items (of `itemSize`) in the order `order` names them. */
function gather<T extends Float32Array | Uint16Array>(values: T, order: ArrayLike<number>, itemSize: number): T {
  const out = new (values.constructor as new (length: number) => T)(order.length * itemSize);
  for (let i = 0; i < order.length; i++) {
    const from = order[i] * itemSize;
    for (let k = 0; k < itemSize; k++) out[i * itemSize + k] = values[from + k];
  }
  return out;
}
