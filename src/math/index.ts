/**
 * The pure math layer: planes, reflections, oblique projections and mirror quads. Numbers only:
  * the text parsers live in src/text/ and the element (attribute-types.ts).
 */
export {
  MIN_NORMAL_LENGTH,
  normalizePlane,
  planeDistance,
  planePoint,
  transformPlane,
  keepsAll,
  KEEP_ALL_PLANE,
} from './plane.js';
export { reflectionMatrix } from './reflection.js';
export { farCornerDot, obliqueChoice, obliqueProjectionNO, type ObliqueChoice } from './oblique.js';
export { UP_HINT_PARALLEL_COS, mirrorBasis, mirrorQuadCorners } from './mirror-quad.js';
