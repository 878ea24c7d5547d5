import type { ReadonlyMat4 } from 'gl-matrix';

/** A pixel rectangle (x, y from the bottom-left, as gl.scissor takes it): [x, y, width, height]. */
export type ScreenRect = Int32Array;

/**
 * The pixel bounds of a convex polygon (xyz triples) seen through `viewProjection`, clamped to
 * `clip` and written into `out`. A polygon that crosses the eye plane gets `clip` itself (a
 * conservative answer); one entirely outside gets a zero-area rectangle. Returns whether the
 * result has any area. Used to scissor each reflection pass to its mirror's screen bounds.
 */
export function polygonScreenRect(
  out: ScreenRect,
  corners: Float32Array,
  viewProjection: ReadonlyMat4,
  width: number,
  height: number,
  clip: ScreenRect,
): boolean {
  const m = viewProjection;
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  let crossesEye = false;
  let allLeft = true;
  let allRight = true;
  let allBelow = true;
  let allAbove = true;
  let allBehind = true;
  for (let i = 0; i + 2 < corners.length; i += 3) {
    const x = corners[i];
    const y = corners[i + 1];
    const z = corners[i + 2];
    const cx = m[0] * x + m[4] * y + m[8] * z + m[12];
    const cy = m[1] * x + m[5] * y + m[9] * z + m[13];
    const cw = m[3] * x + m[7] * y + m[11] * z + m[15];
    if (cx > -cw) allLeft = false;
    if (cx < cw) allRight = false;
    if (cy > -cw) allBelow = false;
    if (cy < cw) allAbove = false;
    if (cw > 1e-6) allBehind = false;
    if (cw <= 1e-6) {
      crossesEye = true;
      continue;
    }
    const sx = (cx / cw * 0.5 + 0.5) * width;
    const sy = (cy / cw * 0.5 + 0.5) * height;
    if (sx < minX) minX = sx;
    if (sy < minY) minY = sy;
    if (sx > maxX) maxX = sx;
    if (sy > maxY) maxY = sy;
  }
  if (allLeft || allRight || allBelow || allAbove || allBehind) {
    out[0] = clip[0];
    out[1] = clip[1];
    out[2] = 0;
    out[3] = 0;
    return false;
  }
  if (crossesEye) {
    out.set(clip);
    return clip[2] > 0 && clip[3] > 0;
  }
  const x0 = Math.max(clip[0], Math.floor(minX));
  const y0 = Math.max(clip[1], Math.floor(minY));
  const x1 = Math.min(clip[0] + clip[2], Math.ceil(maxX));
  const y1 = Math.min(clip[1] + clip[3], Math.ceil(maxY));
  out[0] = x0;
  out[1] = y0;
  out[2] = Math.max(0, x1 - x0);
  out[3] = Math.max(0, y1 - y0);
  return out[2] > 0 && out[3] > 0;
}
