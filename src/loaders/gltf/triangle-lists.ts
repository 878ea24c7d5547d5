import { PlanarMirrorError } from '../../errors.js';

/** glTF primitive modes (glTF 2.0, 3.7.2.1 "mesh.primitive.mode"). */
export const MODE_TRIANGLES = 4;
export const MODE_TRIANGLE_STRIP = 5;
export const MODE_TRIANGLE_FAN = 6;

/** Whether a primitive of `mode` has triangles (points and lines are not drawn). */
export function isTriangleMode(mode: number): boolean {
  return mode === MODE_TRIANGLES || mode === MODE_TRIANGLE_STRIP || mode === MODE_TRIANGLE_FAN;
}

/**
 * The triangle list of a primitive's vertex sequence (its indices, or 0..n-1 without them), as
 * glTF defines strips and fans (3.7.2.1): strip triangle i is (v_i, v_i+1+i%2, v_i+2-i%2), which
 * keeps every triangle's winding; fan triangle i is (v_i+1, v_i+2, v_0).
 *
 * @throws PlanarMirrorError (with `where`) when a triangle list's length is not a multiple of 3
 */
export function toTriangleList(mode: number, sequence: ArrayLike<number>, where: string): number[] {
  const n = sequence.length;
  if (mode === MODE_TRIANGLES) {
    if (n % 3 !== 0) throw new PlanarMirrorError(`${where}: ${n} vertices in a triangle list, not a multiple of 3`);
    return Array.from(sequence);
  }
  const out: number[] = [];
  for (let i = 0; i + 2 < n; i++) {
    if (mode === MODE_TRIANGLE_STRIP) {
      const odd = i % 2;
      out.push(sequence[i], sequence[i + 1 + odd], sequence[i + 2 - odd]);
    } else {
      out.push(sequence[i + 1], sequence[i + 2], sequence[0]);
    }
  }
  return out;
}

/** 0, 1, ..., count - 1: the vertex sequence of a primitive without indices. */
export function sequentialIndices(count: number): Uint32Array {
  const out = new Uint32Array(count);
  for (let i = 0; i < count; i++) out[i] = i;
  return out;
}
