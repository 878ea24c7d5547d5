export type { Bounds, MeshData } from './mesh-data.js';
export {
  accumulateFaceNormals,
  computeBounds,
  computeSmoothNormals,
  createIndexArray,
  normalizeNormals,
  toIndexArray,
} from './mesh-data.js';
export { bernstein, evaluateBezierPatch } from './bezier-patch.js';
export { createBoxGeometry } from './box.js';
export { createQuadGeometry } from './quad.js';
export { createSphereGeometry } from './sphere.js';
export { createTeapotGeometry, TEAPOT_MAX_SEGMENTS } from './teapot.js';
export { TEAPOT_PARTS, TEAPOT_PATCH_COUNT, TEAPOT_PATCHES, TEAPOT_VERTICES } from './teapot-patches.js';
export { OBJ_DEFAULT_MAX_BYTES, OBJ_DEFAULT_MAX_TRIANGLES, OBJ_DEFAULT_MAX_VERTICES, parseOBJ, type ParseOBJOptions } from './obj.js';
export { weldVertices, type WeldOptions } from './weld-vertices.js';
export { computeTangents } from './tangents.js';
