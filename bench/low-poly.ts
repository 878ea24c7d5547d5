// Low-poly shapes for the generated bench scenes (built-scenes.ts): plain indexed triangles,
// counter-clockwise seen from outside, that both sides draw as they are (planar-mirror as a
// MeshData, three.js as a BufferGeometry of the same arrays), so their triangle counts are equal.
import type { MeshData } from '../src/core.js';

/** Positions, normals and 16-bit indices: a MeshData without the optional arrays. */
export interface Triangles extends MeshData {
  readonly positions: Float32Array;
  readonly normals: Float32Array;
  readonly indices: Uint16Array;
}

/**
 * A surface of revolution about +y: `profile` is (radius, height) pairs from the bottom up,
 * swept through `segments` steps. (segments + 1) x points vertices (the seam duplicated),
 * 2 x segments x (points - 1) triangles; a point of radius 0 closes the shape there (its
 * triangles are kept, of zero area, so the count stays the formula's). Normals: the profile's
 * own, perpendicular to its chord at each point, so the surface shades smooth.
 */
export function lathe(profile: readonly (readonly [number, number])[], segments: number): Triangles {
  const points = profile.length;
  const positions = new Float32Array((segments + 1) * points * 3);
  const normals = new Float32Array(positions.length);
  let o = 0;
  for (let s = 0; s <= segments; s++) {
    const phi = (s / segments) * 2 * Math.PI;
    const sin = Math.sin(phi);
    const cos = Math.cos(phi);
    for (let p = 0; p < points; p++) {
      const [r, y] = profile[p];
      // The chord through the neighbours; the outward normal of (dr, dy) is (dy, -dr).
      const [r0, y0] = profile[Math.max(0, p - 1)];
      const [r1, y1] = profile[Math.min(points - 1, p + 1)];
      const nr = y1 - y0;
      const ny = -(r1 - r0);
      const length = Math.hypot(nr, ny) || 1;
      positions[o] = r * sin;
      positions[o + 1] = y;
      positions[o + 2] = r * cos;
      normals[o] = (nr / length) * sin;
      normals[o + 1] = ny / length;
      normals[o + 2] = (nr / length) * cos;
      o += 3;
    }
  }
  const indices = new Uint16Array(segments * (points - 1) * 6);
  let i = 0;
  for (let s = 0; s < segments; s++) {
    for (let p = 0; p < points - 1; p++) {
      const a = s * points + p;
      const b = (s + 1) * points + p;
      // Seen from outside, with phi growing counter-clockwise from +y: a, b, b + 1 and a, b + 1, a + 1.
      indices.set([a, b, b + 1, a, b + 1, a + 1], i);
      i += 6;
    }
  }
  return { positions, normals, indices };
}

/** A torus about +y of ring radius `ring` and tube radius `tube`: 2 x segments x sides triangles. */
export function torus(ring: number, tube: number, segments: number, sides: number): Triangles {
  const positions = new Float32Array((segments + 1) * (sides + 1) * 3);
  const normals = new Float32Array(positions.length);
  let o = 0;
  for (let s = 0; s <= segments; s++) {
    const phi = (s / segments) * 2 * Math.PI;
    for (let k = 0; k <= sides; k++) {
      const theta = (k / sides) * 2 * Math.PI;
      const nx = Math.cos(theta) * Math.sin(phi);
      const ny = Math.sin(theta);
      const nz = Math.cos(theta) * Math.cos(phi);
      positions[o] = ring * Math.sin(phi) + tube * nx;
      positions[o + 1] = tube * ny;
      positions[o + 2] = ring * Math.cos(phi) + tube * nz;
      normals[o] = nx;
      normals[o + 1] = ny;
      normals[o + 2] = nz;
      o += 3;
    }
  }
  const indices = new Uint16Array(segments * sides * 6);
  let i = 0;
  for (let s = 0; s < segments; s++) {
    for (let k = 0; k < sides; k++) {
      const a = s * (sides + 1) + k;
      const b = (s + 1) * (sides + 1) + k;
      // theta grows from the outer equator upwards: outward is a, b, b + 1 (as the lathe).
      indices.set([a, b, b + 1, a, b + 1, a + 1], i);
      i += 6;
    }
  }
  return { positions, normals, indices };
}

