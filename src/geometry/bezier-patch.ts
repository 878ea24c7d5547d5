/**
 * Bicubic Bezier patch evaluation: S(u, v) = Σ_r Σ_c B_r(v) B_c(u) P[r][c] with the cubic
 * Bernstein basis B, and its partial derivatives ∂S/∂u, ∂S/∂v.
 */

/** Writes the four cubic Bernstein weights at t into out[0..3] and their derivatives into out[4..7]. */
export function bernstein(out: Float64Array, t: number): Float64Array {
  const s = 1 - t;
  out[0] = s * s * s;
  out[1] = 3 * t * s * s;
  out[2] = 3 * t * t * s;
  out[3] = t * t * t;
  out[4] = -3 * s * s;
  out[5] = 3 * s * s - 6 * t * s;
  out[6] = 6 * t * s - 3 * t * t;
  out[7] = 3 * t * t;
  return out;
}

const basisU = new Float64Array(8);
const basisV = new Float64Array(8);

/**
 * Evaluates one patch. `control` holds 16 xyz points, row-major (row = v, column = u).
 * Writes the point into out[0..2], ∂S/∂u into out[3..5] and ∂S/∂v into out[6..8].
 */
export function evaluateBezierPatch(out: Float64Array, control: ArrayLike<number>, u: number, v: number): Float64Array {
  bernstein(basisU, u);
  bernstein(basisV, v);
  out.fill(0, 0, 9);
  for (let r = 0; r < 4; r++) {
    for (let c = 0; c < 4; c++) {
      const o = (r * 4 + c) * 3;
      const w = basisV[r] * basisU[c];
      const wu = basisV[r] * basisU[c + 4];
      const wv = basisV[r + 4] * basisU[c];
      for (let k = 0; k < 3; k++) {
        const p = control[o + k];
        out[k] += w * p;
        out[3 + k] += wu * p;
        out[6 + k] += wv * p;
      }
    }
  }
  return out;
}
