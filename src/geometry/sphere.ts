import { createIndexArray, type MeshData } from './mesh-data.js';
import { requireIntegerInRange, requirePositiveFinite } from './validate.js';

/** Most segments accepted either way: keeps a typo from allocating gigabytes. */
const MAX_SEGMENTS = 1024;

/**
 * A UV sphere centred on the origin, like three.js's SphereGeometry: (widthSegments + 1) ×
 * (heightSegments + 1) vertices (the seam and the poles are duplicated so that every column has
 * its own), 2 · widthSegments · (heightSegments - 1) triangles (no zero-area ones at the poles),
 * counter-clockwise seen from outside.
 */
export function createSphereGeometry(radius = 1, widthSegments = 24, heightSegments = 16): MeshData {
  requirePositiveFinite('createSphereGeometry', 'radius', radius);
  const w = requireIntegerInRange('createSphereGeometry', 'widthSegments', widthSegments, 3, MAX_SEGMENTS);
  const h = requireIntegerInRange('createSphereGeometry', 'heightSegments', heightSegments, 2, MAX_SEGMENTS);
  const vertexCount = (w + 1) * (h + 1);
  const positions = new Float32Array(vertexCount * 3);
  const normals = new Float32Array(vertexCount * 3);
  // Equirectangular: u follows the longitude, v from the north pole (0) to the south (1).
  const uvs = new Float32Array(vertexCount * 2);
  let o = 0;
  for (let iy = 0; iy <= h; iy++) {
    const theta = (iy / h) * Math.PI; // from the north pole (+y) down
    // Exact poles: sin(π) is 1.2e-16, not 0.
    const ringRadius = iy === 0 || iy === h ? 0 : Math.sin(theta);
    const y = iy === 0 ? 1 : iy === h ? -1 : Math.cos(theta);
    for (let ix = 0; ix <= w; ix++) {
      const phi = (ix / w) * 2 * Math.PI;
      // x = -cos φ, z = sin φ: walking ix eastwards goes counter-clockwise seen from +y.
      const nx = -Math.cos(phi) * ringRadius;
      const nz = Math.sin(phi) * ringRadius;
      normals[o] = nx;
      normals[o + 1] = y;
      normals[o + 2] = nz;
      positions[o] = nx * radius;
      positions[o + 1] = y * radius;
      positions[o + 2] = nz * radius;
      uvs[(o / 3) * 2] = ix / w;
      uvs[(o / 3) * 2 + 1] = iy / h;
      o += 3;
    }
  }
  const indices = createIndexArray(vertexCount, 6 * w * (h - 1));
  let t = 0;
  for (let iy = 0; iy < h; iy++) {
    for (let ix = 0; ix < w; ix++) {
      const a = iy * (w + 1) + ix + 1;
      const b = iy * (w + 1) + ix;
      const c = (iy + 1) * (w + 1) + ix;
      const d = (iy + 1) * (w + 1) + ix + 1;
      if (iy !== 0) {
        indices[t++] = a;
        indices[t++] = b;
        indices[t++] = d;
      }
      if (iy !== h - 1) {
        indices[t++] = b;
        indices[t++] = c;
        indices[t++] = d;
      }
    }
  }
  return { positions, normals, indices, uvs };
}
