/** The pure math layer: planes, reflections, oblique projections and mirror quads. */
export { parseNumberList } from './number-list.js';
export {
  MIN_NORMAL_LENGTH,
  normalizePlane,
  parsePlane,
  planeDistance,
  planePoint,
  transformPlane,
  keepsAll,
  KEEP_ALL_PLANE,
} from './plane.js';
export { reflectionMatrix } from './reflection.js';
export { farCornerDot, obliqueChoice, obliqueProjectionNO, type ObliqueChoice } from './oblique.js';
export { UP_HINT_PARALLEL_COS, mirrorBasis, mirrorQuadCorners } from './mirror-quad.js';
export { parseSize } from './size.js';
