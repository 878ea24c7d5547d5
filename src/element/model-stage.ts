import { PlanarMirrorError } from '../errors.js';
import type { Bounds } from '../geometry/mesh-data.js';
import { frameBounds } from '../loaders/gltf/model-bounds.js';
import { MAX_CAMERA_DISTANCE } from '../limits.js';

/** Where the element puts a `src` model, and how it frames it. */
export interface ModelStage {
  /** The model's uniform scale: 1, or less for a model too large to frame at its own size. */
  readonly scale: number;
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

/**
 * The farthest a model is framed from, a quarter of {@link MAX_CAMERA_DISTANCE}, so the controls
 * can still zoom out fourfold: a larger model (a CAD export in millimetres, a file 1e6 units wide)
 * is scaled down until it fits, rather than framed from beyond where the camera may go. Its floor
 * mirror (three times its footprint) then stays far inside the mirror size limit too.
 */
export const MAX_FRAMED_DISTANCE = MAX_CAMERA_DISTANCE / 4;

/** A model's mirror is at least this large (a thin or tiny model still gets a floor to stand on). */
const MIN_MIRROR_SIZE = 1e-3;

/**
 * Stands a model (its bounds in its own space, at scale 1) on the floor at height `floorY`,
 * centred on the origin in x and z, and frames it as model-viewer frames its models, but with
 * its reflection (unless `reflected` is false: nothing under the model shows one): the camera, at vertical field of view `fovY` (radians) on a canvas of aspect
 * `aspect` (width / height), fits the bounding sphere of the model and its mirror image below
 * the floor, whatever direction it looks from (a narrow canvas fits the horizontal field), from
 * {@link FRAMING_MARGIN} times the distance at which that sphere would touch the frame. A model
 * that would be framed from farther than {@link MAX_FRAMED_DISTANCE} is scaled down to be framed
 * from there.
 *
 * An animated model stands in its rest pose (`bounds`) and is framed over every pose of its
 * animations (`moving`, its motion bounds): its feet stay on the floor, and no swinging limb or
 * its reflection leaves the view or the mirror.
 *
 * @throws PlanarMirrorError for a model without extent (every vertex at one point, or bounds
 *   that are not finite): there is nothing to frame
 */
export function stageModel(bounds: Bounds, floorY: number, fovY: number, aspect: number, reflected = true, moving: Bounds = bounds): ModelStage {
  const { min, max } = bounds;
  const extent = Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2]);
  if (!(extent > 0 && Number.isFinite(extent))) {
    throw new PlanarMirrorError(`the model has no extent (every vertex at ${JSON.stringify(min)}): there is nothing to frame or to show`);
  }
  const atOwnSize = stageAt(bounds, moving, 1, floorY, fovY, aspect, reflected);
  if (atOwnSize.distance <= MAX_FRAMED_DISTANCE) return atOwnSize;
  return stageAt(bounds, moving, MAX_FRAMED_DISTANCE / atOwnSize.distance, floorY, fovY, aspect, reflected);
}

function stageAt({ min, max }: Bounds, moving: Bounds, scale: number, floorY: number, fovY: number, aspect: number, reflected: boolean): ModelStage {
  const position: [number, number, number] = [(-scale * (min[0] + max[0])) / 2, floorY - scale * min[1], (-scale * (min[2] + max[2])) / 2];
  // The moving bounds where the model stands: what must be in view, above the floor.
  const placed = (v: number, k: number) => scale * v + position[k];
  const height = Math.max(placed(moving.max[1], 1) - floorY, scale * (max[1] - min[1]));
  const halfWidth = Math.max(Math.abs(placed(moving.min[0], 0)), Math.abs(placed(moving.max[0], 0)));
  const halfDepth = Math.max(Math.abs(placed(moving.min[2], 2)), Math.abs(placed(moving.max[2], 2)));
  // The model from the floor up, and (on a mirror) its image from the floor down.
  const withImage: Bounds = { min: [-halfWidth, reflected ? floorY - height : floorY, -halfDepth], max: [halfWidth, floorY + height, halfDepth] };
  const horizontal = 2 * Math.atan(Math.tan(fovY / 2) * (aspect > 0 ? aspect : 1));
  const framing = frameBounds(withImage, Math.min(fovY, horizontal));
  return {
    scale,
    position,
    target: framing.target,
    distance: framing.distance * FRAMING_MARGIN,
    mirrorSize: Math.max(6 * Math.max(halfWidth, halfDepth), MIN_MIRROR_SIZE),
  };
}
