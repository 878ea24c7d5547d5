import type { mat3, ReadonlyMat4 } from 'gl-matrix';

/**
 * The environment's frame seen from a pass: the matrix that takes a direction in the pass's
 * rendered space (after its product of reflections, `reflection`) to the direction the
 * environment is read in, with the environment turned by `rotationDegrees` about +Y:
 *
 *     E = R_y(−θ) · Mᵀ      (M the linear part of `reflection`, orthogonal, so Mᵀ = M⁻¹)
 *
 * `R_y(θ)` turns right-handedly about +Y (+X towards −Z: counter-clockwise seen from above), so
 * what the unturned environment shows in direction d is seen in direction R_y(θ)·d, as three.js's
 * `scene.environmentRotation.y` turns it. Column-major, gl-matrix layout.
 *
 * @param out receives E (it may not alias `reflection`, which is a mat4)
 */
export function environmentFromRendered(out: mat3, reflection: ReadonlyMat4, rotationDegrees: number): mat3 {
  const angle = (rotationDegrees * Math.PI) / 180;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  // Row i of Mᵀ is column i of M: (m[4i], m[4i + 1], m[4i + 2]). R_y(−θ) rows: (c, 0, −s), (0, 1, 0), (s, 0, c).
  for (let j = 0; j < 3; j++) {
    // Column j of Mᵀ is row j of M: (m[j], m[4 + j], m[8 + j]).
    const x = reflection[j];
    const y = reflection[4 + j];
    const z = reflection[8 + j];
    out[3 * j] = c * x - s * z;
    out[3 * j + 1] = y;
    out[3 * j + 2] = s * x + c * z;
  }
  return out;
}
