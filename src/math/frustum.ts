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
 *
 * The side planes may be narrowed to a sub-rectangle of the view, in NDC (-1..1 each way):
 * a reflection pass is scissored to its mirror's screen rectangle, so an object whose image
 * falls outside it costs nothing but its vertices, and culling against the narrowed frustum
 * saves those too. `x_ndc >= left` is `row0 - left * row3 >= 0` in clip space, and so on.
 */
export function frustumPlanes(
  out: FrustumPlanes,
  m: ReadonlyMat4,
  left = -1,
  right = 1,
  bottom = -1,
  top = 1,
): FrustumPlanes {
  // Row r of the column-major M is M[r], M[4 + r], M[8 + r], M[12 + r].
  setPlane(out, 0, m, 0, 1, -left); // x >= left
  setPlane(out, 1, m, 0, -1, right); // x <= right
  setPlane(out, 2, m, 1, 1, -bottom); // y >= bottom
  setPlane(out, 3, m, 1, -1, top); // y <= top
  setPlane(out, 4, m, 2, 1, 1); // z >= -1 (near)
  setPlane(out, 5, m, 2, -1, 1); // z <= 1 (far)
  return out;
}

/** Plane `index` = sign · row(`row`) + w · row3, normalised. */
function setPlane(out: FrustumPlanes, index: number, m: ReadonlyMat4, row: number, sign: number, w: number): void {
  const a = sign * m[row] + w * m[3];
  const b = sign * m[4 + row] + w * m[7];
  const c = sign * m[8 + row] + w * m[11];
  const d = sign * m[12 + row] + w * m[15];
  const length = Math.hypot(a, b, c) || 1;
  const k = index * 4;
  out[k] = a / length;
  out[k + 1] = b / length;
  out[k + 2] = c / length;
  out[k + 3] = d / length;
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

/**
 * True when a sphere lies wholly inside every plane: whatever it holds is in view, so the parts
 * of an object inside it need no test of their own.
 */
export function sphereInsideFrustum(planes: FrustumPlanes, center: ReadonlyVec3, radius: number): boolean {
  for (let i = 0; i < 24; i += 4) {
    if (planes[i] * center[0] + planes[i + 1] * center[1] + planes[i + 2] * center[2] + planes[i + 3] < radius) {
      return false;
    }
  }
  return true;
}
