import { mat4 } from 'gl-matrix';
import type { ReadonlyMat4, ReadonlyVec4 } from 'gl-matrix';

/**
 * How a pass clipped at an eye-space plane is best drawn: `'oblique'` (Lengyel's near plane),
 * `'discard'` (the standard projection and a discard plane in the shader) or `'skip'` (nothing
 * in the view is on the kept side).
 *
 * - `'discard'` when the eye is not behind the plane (`C.w >= 0`): the oblique frustum would
 *   be inverted.
 * - `'skip'` when the eye is behind the plane and `C·q <= 0` for the far corner `q` opposite
 *   it: with the eye on the clipped side, the frustum's far corners bound `C·v` over the whole
 *   frustum, so none of it is kept (the plane is seen edge-on, or the view looks away from
 *   it). {@link obliqueProjectionNO} would divide by `C·q` there.
 * - `'discard'` when the oblique projection would resolve depth more coarsely than the
 *   standard one. Along a view ray, NDC depth changes with eye depth `w` at `2fn / ((f - n) w²)`
 *   for the standard projection (`-M[14] / w²`) and at `2h / ((C·q) w²)` for the oblique one,
 *   `h = -C.w` being the eye's distance from the (normalised) plane: the oblique projection
 *   loses when the plane passes closer to the eye than about the near distance
 *   (`h < n · C·q · f / (f - n)`, with `C·q` about 0.5 to 1.2). With 24-bit depth, 5 cm at 30
 *   units, n = 0.1, a floor mirror h below the eye: 5,183 depth steps oblique against 69 at
 *   h = 4; 1.8 against 93 at h = 0.001, and the order inverted at h = 1e-5.
 * - `'oblique'` otherwise.
 *
 * @param clipPlaneEye the clip plane in eye space, normalised, keeping `C·v > 0`
 * @param projection the OpenGL-style perspective projection (column-major, `M[i + 4j]`)
 */
export function obliqueChoice(clipPlaneEye: ReadonlyVec4, projection: ReadonlyMat4): ObliqueChoice {
  const h = -clipPlaneEye[3];
  if (!(h > 0)) return 'discard';
  const cq = farCornerDot(clipPlaneEye, projection);
  if (!(cq > 0)) return 'skip';
  return (2 * h) / cq >= -projection[14] ? 'oblique' : 'discard';
}

/** What `obliqueChoice` decides. */
export type ObliqueChoice = 'oblique' | 'discard' | 'skip';

/**
 * `C·q`, with `q` the far corner of the frustum opposite the plane (TECHNIQUE.md stage 4), as
 * the homogeneous eye-space point `((sign(C.x) + M[8]) / M[0], (sign(C.y) + M[9]) / M[5], -1,
 * (1 + M[10]) / M[14])`, which is the corner scaled by 1/far (a positive factor).
 */
export function farCornerDot(clipPlaneEye: ReadonlyVec4, projection: ReadonlyMat4): number {
  const cx = clipPlaneEye[0];
  const cy = clipPlaneEye[1];
  const qx = (Math.sign(cx) + projection[8]) / projection[0];
  const qy = (Math.sign(cy) + projection[9]) / projection[5];
  const qw = (1 + projection[10]) / projection[14];
  return cx * qx + cy * qy - clipPlaneEye[2] + clipPlaneEye[3] * qw;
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
 * the negative side of the plane (`C.w < 0`) and `C·q > 0`; callers ask `obliqueChoice`
 * first, which also says when the standard projection with a discard plane keeps more depth
 * precision. `out` may be `projection`.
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
  const scale = 2 / farCornerDot(clipPlaneEye, projection);
  const cx = clipPlaneEye[0];
  const cy = clipPlaneEye[1];
  const cz = clipPlaneEye[2];
  const cw = clipPlaneEye[3];
  if (out !== projection) mat4.copy(out, projection);
  out[2] = cx * scale;
  out[6] = cy * scale;
  out[10] = cz * scale + 1;
  out[14] = cw * scale;
  return out;
}
