import { vec3, type ReadonlyMat4, type ReadonlyVec4, type vec4 } from 'gl-matrix';

const center = vec3.create();

/**
 * A sphere (x, y, z, r) around every position: centred on their bounding box, with the radius
 * of the farthest. Not the smallest sphere, but within √3 of it and found in two passes, which
 * is what culling needs. No positions: the point sphere at the origin.
 */
export function boundingSphere(out: vec4, positions: ArrayLike<number>): vec4 {
  let minX = Infinity, minY = Infinity, minZ = Infinity;
  let maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  for (let i = 0; i + 2 < positions.length; i += 3) {
    const x = positions[i], y = positions[i + 1], z = positions[i + 2];
    if (x < minX) minX = x;
    if (x > maxX) maxX = x;
    if (y < minY) minY = y;
    if (y > maxY) maxY = y;
    if (z < minZ) minZ = z;
    if (z > maxZ) maxZ = z;
  }
  if (positions.length < 3) {
    out[0] = out[1] = out[2] = out[3] = 0;
    return out;
  }
  const cx = (minX + maxX) / 2, cy = (minY + maxY) / 2, cz = (minZ + maxZ) / 2;
  let radiusSquared = 0;
  for (let i = 0; i + 2 < positions.length; i += 3) {
    const dx = positions[i] - cx, dy = positions[i + 1] - cy, dz = positions[i + 2] - cz;
    const d = dx * dx + dy * dy + dz * dz;
    if (d > radiusSquared) radiusSquared = d;
  }
  out[0] = cx;
  out[1] = cy;
  out[2] = cz;
  out[3] = Math.sqrt(radiusSquared);
  return out;
}

/**
 * `sphere` under the affine `matrix`: its centre transformed, its radius times the most the
 * matrix stretches any direction, so the result holds every point the transformed sphere holds.
 * For a rotation and scale (orthogonal columns: every TRS node) that is the longest column,
 * exactly; for a sheared matrix (a child turned under a parent's non-uniform scale) the
 * Frobenius norm, which bounds it from above.
 */
export function transformSphere(out: vec4, sphere: ReadonlyVec4, matrix: ReadonlyMat4): vec4 {
  vec3.set(center, sphere[0], sphere[1], sphere[2]);
  vec3.transformMat4(center, center, matrix);
  out[0] = center[0];
  out[1] = center[1];
  out[2] = center[2];
  out[3] = sphere[3] * maxStretch(matrix, 0);
  return out;
}

/**
 * The most the 4 x 4 matrix at `offset` in `m` (column-major) stretches any direction: its
 * longest column when the columns are orthogonal (a rotation and scale), else its Frobenius
 * norm, which bounds it from above.
 */
export function maxStretch(m: ArrayLike<number>, offset: number): number {
  const k = offset;
  const xx = m[k] * m[k] + m[k + 1] * m[k + 1] + m[k + 2] * m[k + 2];
  const yy = m[k + 4] * m[k + 4] + m[k + 5] * m[k + 5] + m[k + 6] * m[k + 6];
  const zz = m[k + 8] * m[k + 8] + m[k + 9] * m[k + 9] + m[k + 10] * m[k + 10];
  const xy = m[k] * m[k + 4] + m[k + 1] * m[k + 5] + m[k + 2] * m[k + 6];
  const yz = m[k + 4] * m[k + 8] + m[k + 5] * m[k + 9] + m[k + 6] * m[k + 10];
  const zx = m[k + 8] * m[k] + m[k + 9] * m[k + 1] + m[k + 10] * m[k + 2];
  const largest = Math.max(xx, yy, zz);
  const orthogonal = Math.max(xy * xy, yz * yz, zx * zx) <= 1e-12 * largest * largest;
  return Math.sqrt(orthogonal ? largest : xx + yy + zz);
}
