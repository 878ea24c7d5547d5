import { vec3, vec4, type ReadonlyVec3 } from 'gl-matrix';
import { rayPlacedMesh, type RayHit } from '../math/ray-mesh.js';
import { InstancedMesh } from './instanced-mesh.js';
import { MeshObject } from './mesh-object.js';
import type { SceneObject } from './scene-object.js';

const sphere = vec4.create();
const toCenter = vec3.create();

/**
 * The ray `origin + t·direction`, 0 < t < `hit.t`, against the triangles of every visible
 * {@link MeshObject} among `objects` (the built-in shapes, the teapot preset, a page's meshes),
 * each placed by its model matrix; an object whose bounding sphere the ray misses is not
 * opened. Writes `hit` for the nearest one met and returns whether any was. Instanced meshes
 * and objects with a shader of their own are not tested (their triangles are not known here).
 * Allocates nothing.
 */
export function rayMeshObjects(hit: RayHit, objects: readonly SceneObject[], origin: ReadonlyVec3, direction: ReadonlyVec3): boolean {
  let any = false;
  const lengthSquared = vec3.dot(direction, direction);
  if (!(lengthSquared > 0)) return false;
  for (let i = 0; i < objects.length; i++) {
    const object = objects[i];
    if (!(object instanceof MeshObject) || object instanceof InstancedMesh || !object.visible) continue;
    object.getBoundingSphere(sphere);
    // The sphere's nearest approach to the segment still to search.
    vec3.set(toCenter, sphere[0] - origin[0], sphere[1] - origin[1], sphere[2] - origin[2]);
    const t = Math.min(Math.max(vec3.dot(toCenter, direction) / lengthSquared, 0), hit.t);
    const dx = toCenter[0] - t * direction[0], dy = toCenter[1] - t * direction[1], dz = toCenter[2] - t * direction[2];
    if (dx * dx + dy * dy + dz * dz > sphere[3] * sphere[3]) continue;
    const mesh = object.geometry;
    if (rayPlacedMesh(hit, mesh.positions, mesh.indices, object.modelMatrix(), origin, direction)) any = true;
  }
  return any;
}
