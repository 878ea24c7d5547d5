/** The pure math layer: planes, reflections, oblique projections and mirror quads. */
export { parseNumberList } from './number-list';
export {
  MIN_NORMAL_LENGTH,
  normalizePlane,
  parsePlane,
  planeDistance,
  planePoint,
  transformPlane,
  transformPlaneInverseTranspose,
} from './plane';
export { reflectionMatrix } from './reflection';
export { OBLIQUE_MIN_EYE_DISTANCE, obliqueApplies, obliqueProjectionNO } from './oblique';
export { UP_HINT_PARALLEL_COS, mirrorBasis, mirrorQuadCorners } from './mirror-quad';
export { parseSize } from './size';
