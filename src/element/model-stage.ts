import type { Bounds } from '../geometry/mesh-data.js';
import { frameBounds } from '../gltf/model-bounds.js';

/** Where the element puts a `src` model, and how it frames it. */
export interface ModelStage {
  /** The model's position: its lowest point on the floor, its footprint centred on the origin. */
  readonly position: [number, number, number];
  /** The default camera target: the centre of the model and its mirror image together. */
  readonly target: [number, number, number];
  /** The default camera distance at which both fit the view. */
  readonly distance: number;
  /** The default mirror width and height: three times the model's footprint. */
  readonly mirrorSize: number;
}

/** The framed distance times this: the model and its image with some room around them. */
export const FRAMING_MARGIN = 1.25;

/** A model's mirror is at least this large (a thin or tiny model still gets a floor to stand on). */
const MIN_MIRROR_SIZE = 1e-3;

/**
 * Stands a model (its bounds in its own space, at scale 1) on the floor at height `floorY`,
 * centred on the origin in x and z, and frames it as model-viewer frames its models, but with
 * its reflection: the camera, at vertical field of view `fovY` (radians) on a canvas of aspect
 * `aspect` (width / height), fits the bounding sphere of the model and its mirror image below
 * the floor, whatever direction it looks from (a narrow canvas fits the horizontal field), from
 * {@link FRAMING_MARGIN} times the distance at which that sphere would touch the frame.
 */
export function stageModel(bounds: Bounds, floorY: number, fovY: number, aspect: number): ModelStage {
  const { min, max } = bounds;
  const position: [number, number, number] = [-(min[0] + max[0]) / 2, floorY - min[1], -(min[2] + max[2]) / 2];
  const height = max[1] - min[1];
  const halfWidth = (max[0] - min[0]) / 2;
  const halfDepth = (max[2] - min[2]) / 2;
  // The model from the floor up, and its image from the floor down.
  const withImage: Bounds = { min: [-halfWidth, floorY - height, -halfDepth], max: [halfWidth, floorY + height, halfDepth] };
  const horizontal = 2 * Math.atan(Math.tan(fovY / 2) * (aspect > 0 ? aspect : 1));
  const framing = frameBounds(withImage, Math.min(fovY, horizontal));
  return {
    position,
    target: framing.target,
    distance: framing.distance * FRAMING_MARGIN,
    mirrorSize: Math.max(3 * Math.max(max[0] - min[0], max[2] - min[2]), MIN_MIRROR_SIZE),
  };
}
