import type { ReadonlyMat4, ReadonlyVec3 } from 'gl-matrix';

/**
 * The scale {@link projectedRadius} needs: pixels per unit of clip-space y over w, for a
 * projection whose `[5]` entry is `projectionY` on a view `height` pixels tall.
 */
export function pixelScale(projectionY: number, height: number): number {
  return (Math.abs(projectionY) * height) / 2;
}

/**
 * The on-screen radius in pixels of a sphere at `center` (in the space `viewProjection` takes
 * to clip space), Infinity when the eye is within a radius of it. It divides by the distance to
 * the sphere's near side rather than to its centre, so it errs large: what levels of detail
 * need, since too large a radius only keeps more detail. Clip w is what the oblique near plane
 * leaves alone, so a reflection's oblique projection measures as the plain one.
 */
export function projectedRadius(viewProjection: ReadonlyMat4, center: ReadonlyVec3, radius: number, scale: number): number {
  const m = viewProjection;
  const w = m[3] * center[0] + m[7] * center[1] + m[11] * center[2] + m[15];
  if (!(w > radius)) return Infinity;
  return (radius * scale) / (w - radius);
}
