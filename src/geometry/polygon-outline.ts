import { PlanarMirrorError } from '../errors.js';

// A polygon mirror's outline, checked once when it is set: what ear clipping (ear-clipping.ts)
// needs to always succeed is a simple polygon (no edge crossing or touching another),
// counter-clockwise, with no repeated or collinear corners.

/** Twice the signed area of the polygon `points` (flat x, y pairs): positive when counter-clockwise. */
export function signedArea2(points: ArrayLike<number>): number {
  const n = points.length / 2;
  let sum = 0;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    sum += points[2 * j] * points[2 * i + 1] - points[2 * i] * points[2 * j + 1];
  }
  return sum;
}

/** `(b - a) × (c - a)`: positive when a, b, c turn counter-clockwise. */
export function cross3(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/**
 * The polygon `points` (flat x, y pairs, either winding, the first corner not repeated at the
 * end or repeated: both are read as the same polygon) as the outline to triangulate: corners
 * that repeat the one before or lie on the line through their neighbours (within 1e-12 of the
 * polygon's extent squared) are dropped, and the order is made counter-clockwise (in the
 * mirror's frame, x right and y up: counter-clockwise seen from the reflecting side).
 *
 * @throws PlanarMirrorError when fewer than 3 corners remain, the area is zero, or two edges
 *   cross or touch (the polygon is not simple), naming the edges by their corners' numbers
 *   (1-based, as given)
 */
export function checkPolygon(points: ArrayLike<number>, what = 'points'): Float64Array {
  let minX = Infinity;
  let minY = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  for (let i = 0; i < points.length; i += 2) {
    minX = Math.min(minX, points[i]);
    maxX = Math.max(maxX, points[i]);
    minY = Math.min(minY, points[i + 1]);
    maxY = Math.max(maxY, points[i + 1]);
  }
  const extent = Math.max(maxX - minX, maxY - minY);
  const epsilon = 1e-12 * extent * extent;
  // Corner numbers as given (for messages), then the kept corners in order.
  let kept: number[] = [];
  for (let i = 0; i < points.length / 2; i++) kept.push(i);
  for (let changed = true; changed && kept.length >= 3; ) {
    changed = false;
    const next: number[] = [];
    for (let k = 0; k < kept.length; k++) {
      const a = next.length > 0 ? next[next.length - 1] : kept[kept.length - 1];
      const b = kept[k];
      // The last corner's next is the first one kept in this pass, not one dropped from it.
      const c = k + 1 < kept.length ? kept[k + 1] : next.length > 0 ? next[0] : kept[0];
      const turn = cross3(points[2 * a], points[2 * a + 1], points[2 * b], points[2 * b + 1], points[2 * c], points[2 * c + 1]);
      if (Math.abs(turn) <= epsilon) changed = true;
      else next.push(b);
    }
    kept = next;
  }
  if (kept.length < 3) {
    throw new PlanarMirrorError(`${what}: the polygon has no area (its corners lie on one line or repeat); give 3 or more corners around an area`);
  }
  const out = new Float64Array(2 * kept.length);
  for (let k = 0; k < kept.length; k++) {
    out[2 * k] = points[2 * kept[k]];
    out[2 * k + 1] = points[2 * kept[k] + 1];
  }
  const crossing = findCrossing(out);
  if (crossing) {
    const [e, f] = crossing;
    const n = kept.length;
    const edge = (i: number) => `${kept[i] + 1}-${kept[(i + 1) % n] + 1}`;
    throw new PlanarMirrorError(
      `${what}: the polygon's edges ${edge(e)} and ${edge(f)} cross or touch; a mirror's outline must not cross itself (corners are numbered from 1 as given)`,
    );
  }
  if (signedArea2(out) < 0) reverse(out, kept);
  return out;
}

/** Reverses the corners of `out` in place (and the numbering alongside). */
function reverse(out: Float64Array, kept: number[]): void {
  const n = out.length / 2;
  for (let i = 0, j = n - 1; i < j; i++, j--) {
    const x = out[2 * i];
    const y = out[2 * i + 1];
    out[2 * i] = out[2 * j];
    out[2 * i + 1] = out[2 * j + 1];
    out[2 * j] = x;
    out[2 * j + 1] = y;
  }
  kept.reverse();
}

/** The first pair of edges (by their start corners) that cross or touch, other than neighbours at their shared corner. */
function findCrossing(p: Float64Array): [number, number] | null {
  const n = p.length / 2;
  for (let e = 0; e < n; e++) {
    const e1 = (e + 1) % n;
    for (let f = e + 1; f < n; f++) {
      const f1 = (f + 1) % n;
      const neighbours = f === e1 || f1 === e;
      if (neighbours) {
        // Neighbours meet at one corner; they overlap only when they fold back along one line,
        // which the collinear pass has removed. A triangle's three edges are all neighbours.
        continue;
      }
      if (segmentsMeet(p[2 * e], p[2 * e + 1], p[2 * e1], p[2 * e1 + 1], p[2 * f], p[2 * f + 1], p[2 * f1], p[2 * f1 + 1])) return [e, f];
    }
  }
  return null;
}

/** Whether segments ab and cd share a point (crossing, touching or overlapping). */
function segmentsMeet(ax: number, ay: number, bx: number, by: number, cx: number, cy: number, dx: number, dy: number): boolean {
  const d1 = Math.sign(cross3(ax, ay, bx, by, cx, cy));
  const d2 = Math.sign(cross3(ax, ay, bx, by, dx, dy));
  const d3 = Math.sign(cross3(cx, cy, dx, dy, ax, ay));
  const d4 = Math.sign(cross3(cx, cy, dx, dy, bx, by));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (
    (d1 === 0 && onSegment(ax, ay, bx, by, cx, cy)) ||
    (d2 === 0 && onSegment(ax, ay, bx, by, dx, dy)) ||
    (d3 === 0 && onSegment(cx, cy, dx, dy, ax, ay)) ||
    (d4 === 0 && onSegment(cx, cy, dx, dy, bx, by))
  );
}

/** Whether p, known to be on the line through ab, lies within the segment ab. */
function onSegment(ax: number, ay: number, bx: number, by: number, px: number, py: number): boolean {
  return Math.min(ax, bx) <= px && px <= Math.max(ax, bx) && Math.min(ay, by) <= py && py <= Math.max(ay, by);
}
