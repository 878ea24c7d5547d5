import type { ReadonlyMat4, ReadonlyVec3 } from 'gl-matrix';

/** Six frustum planes (left, right, bottom, top, near, far), 4 floats each, normals inward. */
export type FrustumPlanes = Float32Array;

/** Allocates storage for {@link frustumPlanes}. */
export function createFrustumPlanes(): FrustumPlanes {
  return new Float32Array(24);
}

/**
 * Extracts the clip planes of a view-projection matrix (Gribb and Hartmann), normalised.
 * With an oblique projection the "near" plane is the mirror's plane, so culling with these
 * planes also drops objects behind the mirror.
 */
export function frustumPlanes(out: FrustumPlanes, m: ReadonlyMat4): FrustumPlanes {
  for (let i = 0; i < 6; i++) {
    const row = i >> 1;
    const sign = i & 1 ? -1 : 1;
    // plane = row3 + sign * row(i/2); M is column-major, row r is M[r], M[4+r], M[8+r], M[12+r].
    const a = m[3] + sign * m[row];
    const b = m[7] + sign * m[4 + row];
    const c = m[11] + sign * m[8 + row];
    const d = m[15] + sign * m[12 + row];
    const length = Math.hypot(a, b, c) || 1;
    out[i * 4] = a / length;
    out[i * 4 + 1] = b / length;
    out[i * 4 + 2] = c / length;
    out[i * 4 + 3] = d / length;
  }
  return out;
}

/** True when a sphere touches the inside of every plane (conservative: may keep a few extra). */
export function sphereInFrustum(planes: FrustumPlanes, center: ReadonlyVec3, radius: number): boolean {
  for (let i = 0; i < 24; i += 4) {
    if (planes[i] * center[0] + planes[i + 1] * center[1] + planes[i + 2] * center[2] + planes[i + 3] < -radius) {
      return false;
    }
  }
  return true;
}
