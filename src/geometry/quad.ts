import type { MeshData } from './mesh-data.js';
import { requirePositiveFinite } from './validate.js';

/**
 * A rectangle in the XZ plane, centred on the origin and facing +Y (the floor of a scene):
 * `width` along x, `height` along z. Four vertices, two CCW triangles seen from above.
 */
export function createQuadGeometry(width = 1, height = 1): MeshData {
  const hx = requirePositiveFinite('createQuadGeometry', 'width', width) / 2;
  const hz = requirePositiveFinite('createQuadGeometry', 'height', height) / 2;
  // Seen from +Y with x to the right, +z points towards the viewer (down on the page), so
  // (-x,+z) → (+x,+z) → (+x,-z) runs counter-clockwise.
  const positions = new Float32Array([-hx, 0, hz, hx, 0, hz, hx, 0, -hz, -hx, 0, -hz]);
  const normals = new Float32Array([0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0]);
  const indices = new Uint16Array([0, 1, 2, 0, 2, 3]);
  // Seen from above: the image upright with its top towards -z (away from a default camera).
  const uvs = new Float32Array([0, 1, 1, 1, 1, 0, 0, 0]);
  return { positions, normals, indices, uvs };
}
