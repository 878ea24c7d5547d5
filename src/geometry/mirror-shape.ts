import type { ReadonlyVec3 } from 'gl-matrix';
import { triangulatePolygon } from './ear-clipping.js';
import { createIndexArray, type MeshData } from './mesh-data.js';

// The surface of a mirror of any outline, in its own frame (x along `right`, y along `up`,
// from `center`): what the mask, the depth reset, the surface and the panel passes draw.

/** The outlines a mirror takes as `shape`; a script mirror may be a planar mesh too. */
export type MirrorShape = 'rectangle' | 'ellipse' | 'polygon';
export const MIRROR_SHAPES: readonly MirrorShape[] = ['rectangle', 'ellipse', 'polygon'];

/** The coarsest ellipse: a mirror a few pixels across still looks round. */
export const MIN_ELLIPSE_SEGMENTS = 16;
/**
 * The finest ellipse. With `r (1 - cos(π/n))` the gap between the arc and its chords, 4096
 * segments keep an 8-unit mirror within a quarter pixel until the camera is 1/80 of a unit from
 * it on a 1000-pixel-high canvas: nearer than the near plane the scene gets.
 */
export const MAX_ELLIPSE_SEGMENTS = 4096;
/** The largest gap between the true edge and the drawn one, in pixels. */
export const ELLIPSE_EDGE_ERROR_PX = 0.25;

/**
 * The segment count (a power of two, so a moving camera changes it seldom) that draws an ellipse
 * whose larger semi-axis is `radius` within {@link ELLIPSE_EDGE_ERROR_PX} of its true edge, where
 * one scene unit at the mirror spans at most `pixelsPerUnit` pixels. Uniform steps in angle on
 * an ellipse are an affine image of a circle's, so the gap is at most `radius (1 - cos(π/n))`.
 * Clamped to {@link MIN_ELLIPSE_SEGMENTS}..{@link MAX_ELLIPSE_SEGMENTS}; Infinity (the eye on the
 * mirror) gives the most.
 */
export function ellipseSegments(radius: number, pixelsPerUnit: number): number {
  let n = MIN_ELLIPSE_SEGMENTS;
  const budget = ELLIPSE_EDGE_ERROR_PX / (radius * pixelsPerUnit);
  while (n < MAX_ELLIPSE_SEGMENTS && !(1 - Math.cos(Math.PI / n) <= budget)) n *= 2;
  return n;
}

/** The ellipse inscribed in `width × height`, as `segments` corners (flat x, y), counter-clockwise from +x. */
export function ellipseOutline(width: number, height: number, segments: number): Float64Array {
  const out = new Float64Array(2 * segments);
  for (let i = 0; i < segments; i++) {
    const angle = (2 * Math.PI * i) / segments;
    out[2 * i] = (width / 2) * Math.cos(angle);
    out[2 * i + 1] = (height / 2) * Math.sin(angle);
  }
  return out;
}

/** The rectangle `width × height` about the origin, counter-clockwise from the bottom-left. */
export function rectangleOutline(width: number, height: number): Float64Array {
  const x = width / 2;
  const y = height / 2;
  return new Float64Array([-x, -y, x, -y, x, y, -x, y]);
}

/**
 * An outline's triangles: a fan from the first corner for a convex outline (`convex`), ear
 * clipping for any simple one; both counter-clockwise when the outline is.
 */
export function outlineIndices(outline: ArrayLike<number>, convex: boolean): Uint16Array | Uint32Array {
  if (!convex) return triangulatePolygon(outline);
  const n = outline.length / 2;
  const out = createIndexArray(n, 3 * (n - 2));
  for (let i = 1; i + 1 < n; i++) {
    out[3 * i - 3] = 0;
    out[3 * i - 2] = i;
    out[3 * i - 1] = i + 1;
  }
  return out;
}

/**
 * The mesh of a flat outline placed on a mirror: corner (x, y) at `center + x right + y up`, every
 * normal `normal`; counter-clockwise outlines stay counter-clockwise seen from the side
 * `normal` points to (with `right × up = normal`, as mirrorBasis makes them).
 */
export function placeOutline(
  outline: ArrayLike<number>,
  indices: Uint16Array | Uint32Array,
  center: ReadonlyVec3,
  right: ReadonlyVec3,
  up: ReadonlyVec3,
  normal: ReadonlyVec3,
): MeshData {
  const n = outline.length / 2;
  const positions = new Float32Array(3 * n);
  const normals = new Float32Array(3 * n);
  for (let i = 0; i < n; i++) {
    const x = outline[2 * i];
    const y = outline[2 * i + 1];
    for (let axis = 0; axis < 3; axis++) {
      positions[3 * i + axis] = center[axis] + x * right[axis] + y * up[axis];
      normals[3 * i + axis] = normal[axis];
    }
  }
  return { positions, normals, indices };
}

/** The bounds of an outline, `[minX, minY, maxX, maxY]`. */
export function outlineBounds(out: Float64Array, outline: ArrayLike<number>): Float64Array {
  out[0] = out[1] = Infinity;
  out[2] = out[3] = -Infinity;
  for (let i = 0; i < outline.length; i += 2) {
    out[0] = Math.min(out[0], outline[i]);
    out[1] = Math.min(out[1], outline[i + 1]);
    out[2] = Math.max(out[2], outline[i]);
    out[3] = Math.max(out[3], outline[i + 1]);
  }
  return out;
}
