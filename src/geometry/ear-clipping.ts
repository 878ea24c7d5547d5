import { createIndexArray } from './mesh-data.js';
import { cross3 } from './polygon-outline.js';

/**
 * Triangulates a simple, counter-clockwise polygon (flat x, y pairs, as checkPolygon returns it)
 * by ear clipping: n - 2 triangles, each counter-clockwise, as indices into the corners. An ear
 * is a convex corner whose triangle with its two neighbours holds no other corner (only reflex
 * corners can be inside, so only they are tested); cutting it leaves a simple polygon, which
 * always has another ear (Meisters' two-ears theorem). After a cut only the two neighbours can
 * change status, so the whole costs O(n · reflex corners).
 */
export function triangulatePolygon(points: ArrayLike<number>): Uint16Array | Uint32Array {
  const n = points.length / 2;
  const out = createIndexArray(n, 3 * Math.max(0, n - 2));
  if (n < 3) return out;
  const prev = new Int32Array(n);
  const next = new Int32Array(n);
  for (let i = 0; i < n; i++) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  const reflex = new Uint8Array(n);
  const ear = new Uint8Array(n);
  const turn = (i: number) => {
    const a = prev[i];
    const b = next[i];
    return cross3(points[2 * a], points[2 * a + 1], points[2 * i], points[2 * i + 1], points[2 * b], points[2 * b + 1]);
  };
  const isEar = (i: number) => {
    if (reflex[i]) return false;
    const a = prev[i];
    const c = next[i];
    const ax = points[2 * a];
    const ay = points[2 * a + 1];
    const bx = points[2 * i];
    const by = points[2 * i + 1];
    const cx = points[2 * c];
    const cy = points[2 * c + 1];
    for (let j = next[c]; j !== a; j = next[j]) {
      if (!reflex[j]) continue;
      const px = points[2 * j];
      const py = points[2 * j + 1];
      // On the triangle's boundary counts as inside: the cut would touch that corner.
      if (cross3(ax, ay, bx, by, px, py) >= 0 && cross3(bx, by, cx, cy, px, py) >= 0 && cross3(cx, cy, ax, ay, px, py) >= 0) return false;
    }
    return true;
  };
  for (let i = 0; i < n; i++) reflex[i] = turn(i) <= 0 ? 1 : 0;
  for (let i = 0; i < n; i++) ear[i] = isEar(i) ? 1 : 0;
  let remaining = n;
  let written = 0;
  let i = 0;
  let searched = 0;
  while (remaining > 3) {
    // A full turn without an ear happens only through rounding in a near-degenerate outline:
    // cut the corner anyway, so the loop ends and the mesh stays whole.
    if (ear[i] || searched >= remaining) {
      const a = prev[i];
      const c = next[i];
      out[written++] = a;
      out[written++] = i;
      out[written++] = c;
      next[a] = c;
      prev[c] = a;
      remaining--;
      searched = 0;
      for (const k of [a, c]) {
        reflex[k] = turn(k) <= 0 ? 1 : 0;
        ear[k] = isEar(k) ? 1 : 0;
      }
      i = c;
      continue;
    }
    i = next[i];
    searched++;
  }
  out[written++] = prev[i];
  out[written++] = i;
  out[written++] = next[i];
  return out;
}
