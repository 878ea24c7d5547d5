import { mat4, vec4 } from 'gl-matrix';
import type { ReadonlyMat4, ReadonlyVec3, ReadonlyVec4, vec3 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';

/**
 * A plane is a vec4 `(a, b, c, d)` with `a·x + b·y + c·z + d = 0`; the normal `(a, b, c)`
 * points to the reflecting side (TECHNIQUE.md, stage 1). Normals shorter than this are rejected.
 */
export const MIN_NORMAL_LENGTH = 1e-8;

/** Scratch inverse, in double precision so that transformPlane loses nothing to float32. */
const inverse = new Float64Array(16);

/** Scratch for a normalised plane before it is stored (float32 in a vec4). */
const scratch = new Float64Array(4);

/**
 * Scales a plane so that its normal has unit length (all four components divided by |n|).
 * `out` may be `plane`.
 *
 * @throws PlanarMirrorError when the normal is shorter than `MIN_NORMAL_LENGTH`
 */
export function normalizePlane(out: vec4, plane: ReadonlyVec4): vec4 {
  const length = normalizeComponents(scratch, plane[0], plane[1], plane[2], plane[3]);
  if (!(length >= MIN_NORMAL_LENGTH)) {
    throw new PlanarMirrorError(
      `cannot normalise plane (${plane[0]}, ${plane[1]}, ${plane[2]}, ${plane[3]}): ` +
        `its normal has length ${length}, at least ${MIN_NORMAL_LENGTH} is needed`,
    );
  }
  return vec4.set(out, scratch[0], scratch[1], scratch[2], scratch[3]);
}

/**
 * Writes `(a, b, c, d) / |(a, b, c)|` into `out` (double precision) and returns `|(a, b, c)|`.
 * The components are first scaled by the largest of them: `Math.hypot(1e308, 0, 1.5e308)`
 * overflows to Infinity, and dividing by it would silently give a zero normal. The returned
 * length may still be Infinity (or 0, or NaN for non-finite input); callers check it
 * (normalizePlane here; the mirror's plane option in render/mirror-options.ts, with its own message).
 */
export function normalizeComponents(out: Float64Array, a: number, b: number, c: number, d: number): number {
  const largest = Math.max(Math.abs(a), Math.abs(b), Math.abs(c));
  if (!(largest > 0) || !Number.isFinite(largest)) {
    out.fill(0);
    return largest === 0 ? 0 : Number.NaN;
  }
  const x = a / largest;
  const y = b / largest;
  const z = c / largest;
  const scaledLength = Math.hypot(x, y, z); // within [1, √3]
  out[0] = x / scaledLength;
  out[1] = y / scaledLength;
  out[2] = z / scaledLength;
  out[3] = d / largest / scaledLength;
  return largest * scaledLength;
}

/**
 * Signed distance `a·x + b·y + c·z + d` of `point` from a normalised plane: positive on the
 * reflecting side. For an unnormalised plane it is the distance times |n|.
 */
export function planeDistance(plane: ReadonlyVec4, point: ReadonlyVec3): number {
  return plane[0] * point[0] + plane[1] * point[1] + plane[2] * point[2] + plane[3];
}

/**
 * Transforms a plane by the point transform `matrix` (e.g. a view matrix, giving an eye-space
 * plane): `out = (M⁻¹)ᵀ · plane`, so that `p` on the plane maps to `M·p` on `out` and signs of
 * distances are kept. The result is not renormalised: it stays normalised for rigid transforms,
 * and for scaled ones distances are scaled. `out` may be `plane`.
 * Used for the eye-space clip plane of TECHNIQUE.md stage 4.
 *
 * @throws PlanarMirrorError when `matrix` is singular
 */
export function transformPlane(out: vec4, plane: ReadonlyVec4, matrix: ReadonlyMat4): vec4 {
  if (!mat4.invert(inverse, matrix)) {
    throw new PlanarMirrorError('cannot transform a plane by a singular matrix (determinant 0)');
  }
  const a = plane[0];
  const b = plane[1];
  const c = plane[2];
  const d = plane[3];
  // Row i of (M⁻¹)ᵀ is column i of M⁻¹, i.e. inverse[4i .. 4i + 3].
  for (let i = 0; i < 4; i++) {
    const k = 4 * i;
    out[i] = inverse[k] * a + inverse[k + 1] * b + inverse[k + 2] * c + inverse[k + 3] * d;
  }
  return out;
}

/**
 * The point of the plane closest to the origin: `-d·n / |n|²`, which is `-d·n` for a
 * normalised plane.
 *
 * @throws PlanarMirrorError when the normal is shorter than `MIN_NORMAL_LENGTH`
 */
export function planePoint(out: vec3, plane: ReadonlyVec4): vec3 {
  const a = plane[0];
  const b = plane[1];
  const c = plane[2];
  const lengthSquared = a * a + b * b + c * c;
  if (!(lengthSquared >= MIN_NORMAL_LENGTH * MIN_NORMAL_LENGTH)) {
    throw new PlanarMirrorError(
      `plane (${a}, ${b}, ${c}, ${plane[3]}) has no point: its normal has length 0`,
    );
  }
  const s = -plane[3] / lengthSquared;
  out[0] = a * s;
  out[1] = b * s;
  out[2] = c * s;
  return out;
}

/**
 * The plane that keeps everything, (0, 0, 0, 1): every point is at distance 1 on its kept
 * side. A pass with it as its discard plane clips nothing in the shader.
 */
export const KEEP_ALL_PLANE: ReadonlyVec4 = Object.freeze([0, 0, 0, 1]) as ReadonlyVec4;

/** Whether a discard plane keeps everything (no normal, non-negative offset). */
export function keepsAll(plane: ReadonlyVec4): boolean {
  return plane[0] === 0 && plane[1] === 0 && plane[2] === 0 && plane[3] >= 0;
}
