import type { mat4, ReadonlyVec4 } from 'gl-matrix';

/**
 * The reflection through a normalised plane `(n, d)`: `R = I - 2·n·nᵀ` with translation
 * `-2d·n` (TECHNIQUE.md stage 1, after Kilgard 1999; `P·n = -d`). Column-major, gl-matrix
 * layout. `R` is an involution with determinant -1 (winding flips) and fixes the plane.
 * Draw the reflected scene with `view · R · model`.
 *
 * @param out receives R
 * @param plane a normalised plane; an unnormalised one gives a matrix that is not a reflection
 */
export function reflectionMatrix(out: mat4, plane: ReadonlyVec4): mat4 {
  const x = plane[0];
  const y = plane[1];
  const z = plane[2];
  const d = plane[3];
  out[0] = 1 - 2 * x * x;
  out[1] = -2 * x * y;
  out[2] = -2 * x * z;
  out[3] = 0;
  out[4] = -2 * x * y;
  out[5] = 1 - 2 * y * y;
  out[6] = -2 * y * z;
  out[7] = 0;
  out[8] = -2 * x * z;
  out[9] = -2 * y * z;
  out[10] = 1 - 2 * z * z;
  out[11] = 0;
  out[12] = -2 * d * x;
  out[13] = -2 * d * y;
  out[14] = -2 * d * z;
  out[15] = 1;
  return out;
}
