import type { ReadonlyVec3, vec3 } from 'gl-matrix';

/**
 * skybox-height's ground-projected sky (model-viewer's, after three.js's GroundedSkybox): the
 * sky's image is taken to have been photographed from `height` above a flat ground, and is
 * projected back onto that ground and a dome round it, so the model stands on the image's floor
 * instead of floating in front of a sky at infinity.
 *
 * The shape is a sphere of `radius` about the centre (`height` above the ground, under the
 * camera's target) cut by the ground plane: a ray from the eye is followed to where it leaves
 * that shape, and the image is read in the direction from the centre to that point. Going down,
 * a ray leaves through the ground (near the centre the image's floor lies flat and undistorted);
 * otherwise through the dome, which is far enough (10 framed distances) that the sky keeps
 * almost its own directions. (GroundedSkybox rounds the join of floor and dome over a band;
 * here they meet at a crease near the horizon.)
 *
 * The rule holds in a reflection too, which is what makes the floor mirror consistent: its pass
 * follows the mirrored ray from the mirrored eye, below the ground, which rises through the
 * ground plane (entering the shape, not leaving it: the mirror lies in that plane) and leaves
 * through the dome. A floor mirror thus shows the projected sky over it, seen from each of its
 * points, and never the projected ground, as a polished patch of that ground would; a wall
 * mirror's mirrored rays still go down to the projected ground behind it.
 */
export interface GroundProjection {
  /** How far above the ground the image was taken, > 0; 0 (the default): no projection, the sky at infinity. */
  height: number;
  /** The ground's height, world y (the floor mirror's plane). */
  groundY: number;
  /** The centre's x, world (the camera's target's, as model-viewer's follows its target). */
  centerX: number;
  /** The centre's z, world (the camera's target's). */
  centerZ: number;
  /** The dome's radius about the centre, > height. */
  radius: number;
}

/** No projection: the sky at infinity. */
export function noGroundProjection(): GroundProjection {
  return { height: 0, groundY: 0, centerX: 0, centerZ: 0, radius: 1 };
}

/** The dome's radius for a scene framed at `framedDistance`: ten times it (model-viewer's is ten model radii), and beyond the centre's height. */
export function groundProjectionRadius(framedDistance: number, height: number): number {
  return Math.max(10 * framedDistance, 2 * height);
}

/**
 * The direction (world) the sky's image is read in for the ray from `origin` along unit
 * `direction` (world), as the sky shader computes it: `direction` itself with no projection
 * (height 0) or where the ray never leaves the shape ahead of it (an eye outside the dome looking away).
 *
 * @returns out, a unit vector
 */
export function groundProjectedDirection(out: vec3, origin: ReadonlyVec3, direction: ReadonlyVec3, p: GroundProjection): vec3 {
  out[0] = direction[0];
  out[1] = direction[1];
  out[2] = direction[2];
  if (!(p.height > 0)) return out;
  // The origin from the centre.
  const ox = origin[0] - p.centerX;
  const oy = origin[1] - (p.groundY + p.height);
  const oz = origin[2] - p.centerZ;
  const [dx, dy, dz] = direction;
  // The far root of |o + t·d| = radius: where the ray leaves the sphere.
  const b = ox * dx + oy * dy + oz * dz;
  const c = ox * ox + oy * oy + oz * oz - p.radius * p.radius;
  const discriminant = b * b - c;
  if (discriminant < 0) return out;
  let t = -b + Math.sqrt(discriminant);
  if (t <= 0) return out;
  // Going down, it may leave through the ground first (the ground is y = −height from the centre).
  if (dy < 0) {
    const ground = (-p.height - oy) / dy;
    if (ground > 0 && ground < t) t = ground;
  }
  const x = ox + t * dx;
  const y = oy + t * dy;
  const z = oz + t * dz;
  const length = Math.hypot(x, y, z);
  out[0] = x / length;
  out[1] = y / length;
  out[2] = z / length;
  return out;
}
