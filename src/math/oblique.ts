import { mat4 } from 'gl-matrix';
import type { ReadonlyMat4, ReadonlyVec4 } from 'gl-matrix';

/** How far (eye-space units, for a normalised plane) the eye must be behind the clip plane. */
export const OBLIQUE_MIN_EYE_DISTANCE = 1e-6;

/**
 * Whether {@link obliqueProjectionNO} gives a valid frustum for this eye-space clip plane: the
 * eye (the origin) must be on its negative side, `C.w < -1e-6` for a normalised plane. When it
 * is not (the camera on the kept side, or the plane passing through or too near the eye), the
 * renderer uses the standard projection instead.
 */
export function obliqueApplies(clipPlaneEye: ReadonlyVec4): boolean {
  return clipPlaneEye[3] < -OBLIQUE_MIN_EYE_DISTANCE;
}

/**
 * Lengyel's oblique near plane (TECHNIQUE.md stage 4; Lengyel 2005) for clip depth -1..1
 * (WebGL, gl-matrix's `perspectiveNO`): the near plane of `projection` becomes `clipPlaneEye`,
 * keeping the half-space `C·v > 0`, and the far plane goes through the far frustum corner
 * `q` opposite the plane (NDC z = +1), which costs the least depth precision.
 *
 *     q = ((sign(C.x) + M[8]) / M[0], (sign(C.y) + M[9]) / M[5], -1, (1 + M[10]) / M[14])
 *     c = C · (2 / (C · q));   row 2 (M[2], M[6], M[10], M[14]) := (c.x, c.y, c.z + 1, c.w)
 *
 * Rows 0, 1 and 3 are copied unchanged. The result is a valid frustum only when the eye is on
 * the negative side of the plane (`C.w < 0`, see {@link obliqueApplies}); callers must check
 * that first and keep the standard projection otherwise. If `C·q ≤ 0`, nothing in the view is
 * on the kept side and the pass can be skipped. `out` may be `projection`.
 *
 * @param out receives the oblique projection
 * @param projection an OpenGL-style perspective projection (column-major, `M[i + 4j]`)
 * @param clipPlaneEye the clip plane in eye space
 */
export function obliqueProjectionNO(
  out: mat4,
  projection: ReadonlyMat4,
  clipPlaneEye: ReadonlyVec4,
): mat4 {
  const cx = clipPlaneEye[0];
  const cy = clipPlaneEye[1];
  const cz = clipPlaneEye[2];
  const cw = clipPlaneEye[3];
  const qx = (Math.sign(cx) + projection[8]) / projection[0];
  const qy = (Math.sign(cy) + projection[9]) / projection[5];
  const qw = (1 + projection[10]) / projection[14];
  const scale = 2 / (cx * qx + cy * qy - cz + cw * qw);
  if (out !== projection) mat4.copy(out, projection);
  out[2] = cx * scale;
  out[6] = cy * scale;
  out[10] = cz * scale + 1;
  out[14] = cw * scale;
  return out;
}
