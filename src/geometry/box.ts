import type { MeshData } from './mesh-data.js';
import { requirePositiveFinite } from './validate.js';

// Each face: its outward normal and two in-plane axes u, v with u × v = normal, so the corners
// (-u-v, +u-v, +u+v, -u+v) run counter-clockwise seen from outside.
const FACES: readonly (readonly [number, number, number])[][] = [
  [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
  [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
  [[0, 1, 0], [1, 0, 0], [0, 0, -1]],
  [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
  [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
  [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],
];
const CORNERS = [[-1, -1], [1, -1], [1, 1], [-1, 1]] as const;

/**
 * An axis-aligned box centred on the origin: 24 vertices (4 per face, so the normals are flat),
 * 12 triangles, counter-clockwise seen from outside.
 */
export function createBoxGeometry(width = 1, height = 1, depth = 1): MeshData {
  const half = [
    requirePositiveFinite('createBoxGeometry', 'width', width) / 2,
    requirePositiveFinite('createBoxGeometry', 'height', height) / 2,
    requirePositiveFinite('createBoxGeometry', 'depth', depth) / 2,
  ];
  const positions = new Float32Array(24 * 3);
  const normals = new Float32Array(24 * 3);
  const indices = new Uint16Array(36);
  // Each face shows the whole image, upright where the face is upright (v runs against the
  // face's v axis: the image's top row is at +v).
  const uvs = new Float32Array(24 * 2);
  for (let f = 0; f < 6; f++) {
    const [n, u, v] = FACES[f];
    for (let c = 0; c < 4; c++) {
      const [su, sv] = CORNERS[c];
      const o = (f * 4 + c) * 3;
      uvs[(f * 4 + c) * 2] = (su + 1) / 2;
      uvs[(f * 4 + c) * 2 + 1] = (1 - sv) / 2;
      for (let k = 0; k < 3; k++) {
        positions[o + k] = (n[k] + su * u[k] + sv * v[k]) * half[k];
        normals[o + k] = n[k];
      }
    }
    const b = f * 4;
    indices.set([b, b + 1, b + 2, b, b + 2, b + 3], f * 6);
  }
  return { positions, normals, indices, uvs };
}
