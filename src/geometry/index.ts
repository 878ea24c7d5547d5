export type { Bounds, MeshData } from './mesh-data';
export {
  accumulateFaceNormals,
  computeBounds,
  computeSmoothNormals,
  createIndexArray,
  normalizeNormals,
  toIndexArray,
} from './mesh-data';
export { bernstein, evaluateBezierPatch } from './bezier-patch';
export { createBoxGeometry } from './box';
export { createQuadGeometry } from './quad';
export { createSphereGeometry } from './sphere';
export { createTeapotGeometry, TEAPOT_MAX_SEGMENTS } from './teapot';
export { TEAPOT_PARTS, TEAPOT_PATCH_COUNT, TEAPOT_PATCHES, TEAPOT_VERTICES } from './teapot-patches';
export { OBJ_DEFAULT_MAX_BYTES, OBJ_DEFAULT_MAX_VERTICES, parseOBJ, type ParseOBJOptions } from './obj';
export { weldVertices, type WeldOptions } from './weld-vertices';
