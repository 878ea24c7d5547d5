import { mat4, vec3, vec4, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';
import { frustumPlanes } from '../math/frustum.js';
import { obliqueChoice, obliqueProjectionNO } from '../math/oblique.js';
import { planeDistance, transformPlane } from '../math/plane.js';
import { polygonScreenRect } from '../math/screen-rect.js';
import type { Mirror } from './mirror.js';
import type { ReflectionLevel } from './reflection-level.js';

// Setting up recursion level k + 1 from level k and a mirror seen in it: pure math on the
// levels' scratch storage (no GL), so Node tests it and the frame loop allocates nothing.

/** What the set-up needs of the camera (an OrbitCamera after its update). */
export interface ChildCamera {
  readonly view: ReadonlyMat4;
  readonly projection: ReadonlyMat4;
  readonly position: ReadonlyVec3;
}

/**
 * What a mirror seen at a level costs: `'culled'` nothing (off the level's rectangle, or wholly
 * on the clipped side of the level's kept plane), `'back'` a plain panel (seen from behind),
 * `'front'` a reflection, or a panel past the recursion limit.
 */
export type MirrorVisibility = 'culled' | 'back' | 'front';

const corner = vec3.create();
const eyePlane = vec4.create();

/**
 * Examines `mirror` as level `parent` sees it, writing into `child` its corners and plane in
 * the parent's rendered space and its screen rectangle (clamped to the parent's).
 *
 * @param width the drawing buffer's width in pixels
 * @param height the drawing buffer's height in pixels
 */
export function examineChild(
  child: ReflectionLevel,
  parent: ReflectionLevel,
  mirror: Mirror,
  camera: ChildCamera,
  width: number,
  height: number,
): MirrorVisibility {
  const corners = child.corners;
  const kept = parent.keptPlane;
  let anyKept = false;
  for (let i = 0; i < 12; i += 3) {
    vec3.set(corner, mirror.corners[i], mirror.corners[i + 1], mirror.corners[i + 2]);
    vec3.transformMat4(corner, corner, parent.reflection);
    corners[i] = corner[0];
    corners[i + 1] = corner[1];
    corners[i + 2] = corner[2];
    if (planeDistance(kept, corner) > 0) anyKept = true;
  }
  // Wholly behind the mirror the parent is seen through: clipped away, whatever its mask.
  if (!anyKept) return 'culled';
  if (!polygonScreenRect(child.rect, corners, parent.viewProjection, width, height, parent.rect)) return 'culled';
  transformPlane(child.plane, mirror.plane, parent.reflection);
  return planeDistance(child.plane, camera.position) > 0 ? 'front' : 'back';
}

/**
 * Sets up `child` as the scene seen through `mirror` from `parent`, after {@link examineChild}
 * found it `'front'` (its plane and rectangle are used): the product of the reflections, the
 * kept half-space (behind the virtual mirror: what was in front of it, now mirrored), how it
 * is clipped there, the projection and the culling frustum. Clipping is Lengyel's oblique near
 * plane for clipping="oblique", falling back to the discard plane where that would cost depth
 * precision or be invalid (`obliqueChoice`); the discard plane for clipping="discard";
 * nothing for "none". Returns false when nothing of the reflection can show (the plane is seen
 * edge-on): the mirror is then skipped.
 */
export function setUpChild(
  child: ReflectionLevel,
  parent: ReflectionLevel,
  mirror: Mirror,
  camera: ChildCamera,
  width: number,
  height: number,
): boolean {
  child.mirror = mirror;
  mat4.multiply(child.reflection, parent.reflection, mirror.reflection);
  const kept = child.keptPlane;
  mat4.copy(child.projection, camera.projection);
  vec4.set(child.discardPlane, 0, 0, 0, 1);
  let discards = false;
  if (mirror.clipping === 'none') {
    vec4.set(kept, 0, 0, 0, 1);
  } else {
    vec4.negate(kept, child.plane);
    transformPlane(eyePlane, kept, camera.view);
    const choice = obliqueChoice(eyePlane, camera.projection);
    if (choice === 'skip') return false;
    if (choice === 'oblique' && mirror.clipping === 'oblique') {
      obliqueProjectionNO(child.projection, camera.projection, eyePlane);
    } else {
      vec4.copy(child.discardPlane, kept);
      discards = true;
    }
  }
  mat4.multiply(child.viewProjection, child.projection, camera.view);
  // Culled against the child's scissor rectangle, not the whole view: what projects outside
  // the mirror's screen bounds is scissored away anyway, and its vertices cost time too.
  const rect = child.rect;
  const frustum = child.frustum;
  frustumPlanes(frustum, child.viewProjection, (2 * rect[0]) / width - 1, (2 * (rect[0] + rect[2])) / width - 1, (2 * rect[1]) / height - 1, (2 * (rect[1] + rect[3])) / height - 1);
  // Where the shader clips, cull as an oblique projection would: the near plane is the kept one.
  if (discards) for (let i = 0; i < 4; i++) frustum[16 + i] = kept[i];
  return true;
}
