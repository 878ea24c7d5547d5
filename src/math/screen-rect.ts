import type { ReadonlyMat4 } from 'gl-matrix';

/** A pixel rectangle (x, y from the bottom-left, as gl.scissor takes it): [x, y, width, height]. */
export type ScreenRect = Int32Array;

/**
 * Clip w below which a vertex counts as at or behind the eye. With an oblique projection the
 * near plane (`z > -w`) is the mirror's, which does not exclude the space behind the eye.
 */
const MIN_W = 1e-6;

// Scratch polygons in clip space (x, y, z, w per vertex), grown when a polygon needs more: each
// of the three clip planes adds at most one vertex to a convex polygon.
let polygonA = new Float64Array(4 * 8);
let polygonB = new Float64Array(4 * 8);

/**
 * The pixel bounds of a convex polygon (xyz triples) seen through `viewProjection`, clamped to
 * `clip` and written into `out`; returns whether the result has any area. The polygon is first
 * clipped in clip space as the rasterizer clips it, against the eye (`w > 1e-6`), the near
 * plane (`z > -w`, the mirror's own plane for an oblique projection) and the far plane
 * (`z < w`), so a mirror partly behind the eye gets the bounds of its visible part and one
 * wholly behind the eye, or beyond the far plane, none (a zero-area rectangle at `clip`'s
 * corner, as for one outside `clip`). Used to scissor each reflection pass to its mirror's
 * screen bounds. Allocates nothing (after the first polygon of each size).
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
  const count = Math.floor(corners.length / 3);
  // Stryker disable next-line ConditionalExpression,EqualityOperator: growing more often than needed only allocates more.
  if (polygonA.length < 4 * (count + 3)) {
    polygonA = new Float64Array(4 * (count + 3));
    polygonB = new Float64Array(4 * (count + 3));
  }
  // Stryker disable next-line EqualityOperator: one more vertex (NaN, or a stray coordinate) lands past `count`, which is never read.
  for (let i = 0; i < count; i++) {
    const x = corners[3 * i];
    const y = corners[3 * i + 1];
    const z = corners[3 * i + 2];
    const k = 4 * i;
    polygonA[k] = m[0] * x + m[4] * y + m[8] * z + m[12];
    polygonA[k + 1] = m[1] * x + m[5] * y + m[9] * z + m[13];
    polygonA[k + 2] = m[2] * x + m[6] * y + m[10] * z + m[14];
    polygonA[k + 3] = m[3] * x + m[7] * y + m[11] * z + m[15];
  }
  // In front of the eye (w > MIN_W), then the near (w + z > 0) and far (w - z > 0) planes.
  let n = clipPolygon(polygonB, polygonA, count, 0, 1, -MIN_W);
  n = clipPolygon(polygonA, polygonB, n, 1, 1, 0);
  n = clipPolygon(polygonB, polygonA, n, -1, 1, 0);
  if (n < 3) return empty(out, clip);
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (let i = 0; i < 4 * n; i += 4) {
    const w = polygonB[i + 3];
    const sx = ((polygonB[i] / w) * 0.5 + 0.5) * width;
    const sy = ((polygonB[i + 1] / w) * 0.5 + 0.5) * height;
    // Stryker disable EqualityOperator: on a tie either value is the same bound.
    if (sx < minX) minX = sx;
    if (sy < minY) minY = sy;
    if (sx > maxX) maxX = sx;
    if (sy > maxY) maxY = sy;
    // Stryker restore EqualityOperator
  }
  const x0 = Math.max(clip[0], Math.floor(minX));
  const y0 = Math.max(clip[1], Math.floor(minY));
  const x1 = Math.min(clip[0] + clip[2], Math.ceil(maxX));
  const y1 = Math.min(clip[1] + clip[3], Math.ceil(maxY));
  if (!(x1 > x0 && y1 > y0)) return empty(out, clip);
  out[0] = x0;
  out[1] = y0;
  out[2] = x1 - x0;
  out[3] = y1 - y0;
  return true;
}

/** Writes the zero-area rectangle at `clip`'s corner into `out`; returns false. */
function empty(out: ScreenRect, clip: ScreenRect): boolean {
  out[0] = clip[0];
  out[1] = clip[1];
  out[2] = 0;
  out[3] = 0;
  return false;
}

/**
 * One Sutherland-Hodgman step in clip space: keeps the part of the convex polygon `input`
 * (`count` vertices, xyzw) where `zSign·z + wSign·w + offset > 0`, writes it into `output`
 * and returns its vertex count.
 */
function clipPolygon(
  output: Float64Array,
  input: Float64Array,
  count: number,
  zSign: number,
  wSign: number,
  offset: number,
): number {
  let n = 0;
  for (let i = 0; i < count; i++) {
    const a = 4 * i;
    const b = 4 * ((i + 1) % count);
    const da = zSign * input[a + 2] + wSign * input[a + 3] + offset;
    const db = zSign * input[b + 2] + wSign * input[b + 3] + offset;
    // Stryker disable next-line EqualityOperator: a vertex on the plane is added anyway as the crossing of an edge to it from the kept side (t = 0 or 1); of a convex polygon whose both neighbours are cut, it is all that is left, under 3 vertices either way.
    if (da > 0) {
      output[4 * n] = input[a];
      output[4 * n + 1] = input[a + 1];
      output[4 * n + 2] = input[a + 2];
      output[4 * n + 3] = input[a + 3];
      n++;
    }
    if ((da > 0) !== (db > 0)) {
      const t = da / (da - db);
      // Stryker disable next-line EqualityOperator: a fifth value lands in the next vertex's slot, written over before it is read, or past the end.
      for (let j = 0; j < 4; j++) output[4 * n + j] = input[a + j] + t * (input[b + j] - input[a + j]);
      n++;
    }
  }
  return n;
}
