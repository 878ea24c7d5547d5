import { vec4, type ReadonlyVec4 } from 'gl-matrix';
import type { SceneObject } from '../scene/scene-object.js';
import type { FrameBounds } from './frame-bounds.js';

const sphere = vec4.create();

/**
 * A world-space sphere around every visible shadow caster that has bounds (the box of their
 * spheres, and its sphere), into `out`; null when none has. What the sun's shadow frustum grows
 * to hold (DirectionalLight.update). Reads the frame's spheres from `frameBounds` where given.
 * Allocates nothing.
 */
export function casterSphere(out: vec4, objects: readonly SceneObject[], frameBounds: FrameBounds | null = null): ReadonlyVec4 | null {
  let minX = Infinity, minY = Infinity, minZ = Infinity;
  let maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
  for (let i = 0; i < objects.length; i++) {
    const object = objects[i];
    if (!object.visible || !object.castsShadow) continue;
    if (!(frameBounds ? frameBounds.sphere(i, object, sphere) : object.getBoundingSphere(sphere))) continue;
    const r = sphere[3];
    if (!(r >= 0) || !Number.isFinite(r)) continue;
    minX = Math.min(minX, sphere[0] - r);
    maxX = Math.max(maxX, sphere[0] + r);
    minY = Math.min(minY, sphere[1] - r);
    maxY = Math.max(maxY, sphere[1] + r);
    minZ = Math.min(minZ, sphere[2] - r);
    maxZ = Math.max(maxZ, sphere[2] + r);
  }
  if (!(minX <= maxX)) return null;
  out[0] = (minX + maxX) / 2;
  out[1] = (minY + maxY) / 2;
  out[2] = (minZ + maxZ) / 2;
  out[3] = Math.hypot(maxX - minX, maxY - minY, maxZ - minZ) / 2;
  return out;
}
