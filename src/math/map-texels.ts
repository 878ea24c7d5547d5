import type { ReadonlyMat4 } from 'gl-matrix';

/**
 * How many texels of a map `size` texels square one world unit spans under the orthographic
 * `viewProjection` that draws it (the sun's shadow map): clip x and y cover the map's 2 units of
 * NDC, so a unit spans `size / 2` times the longer of the matrix's x and y rows. 0 where that is
 * not finite.
 */
export function texelsPerUnit(viewProjection: ReadonlyMat4, size: number): number {
  const m = viewProjection;
  const perUnit = (size / 2) * Math.max(Math.hypot(m[0], m[4], m[8]), Math.hypot(m[1], m[5], m[9]));
  return Number.isFinite(perUnit) ? perUnit : 0;
}
