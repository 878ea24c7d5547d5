import { mat3, mat4, vec3, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';

/** Where a ray met a mesh: the ray's parameter, the point and the unit normal (world space). */
export interface RayHit {
  t: number;
  readonly point: vec3;
  readonly normal: vec3;
}

/** A hit to fill in: t = Infinity (none yet). */
export function createRayHit(): RayHit {
  return { t: Infinity, point: vec3.create(), normal: vec3.create() };
}

const EPSILON = 1e-12;
const e1 = vec3.create();
const e2 = vec3.create();
const p = vec3.create();
const q = vec3.create();
const s = vec3.create();

/**
 * The nearest triangle of an indexed mesh that the ray `origin + t·direction` crosses with
 * 0 < t < `maxT`, both faces (Möller and Trumbore, "Fast, Minimum Storage Ray/Triangle
 * Intersection", 1997): returns its t and writes its first index's position in `indices` /3
 * into `triangle[0]`, or Infinity when none. `direction` need not be unit length: t is in its
 * units. Allocates nothing.
 */
export function rayMesh(positions: Float32Array, indices: Uint16Array | Uint32Array, origin: ReadonlyVec3, direction: ReadonlyVec3, maxT: number, triangle: number[]): number {
  let best = maxT;
  let found = -1;
  for (let i = 0; i < indices.length; i += 3) {
    const a = indices[i] * 3;
    const b = indices[i + 1] * 3;
    const c = indices[i + 2] * 3;
    vec3.set(e1, positions[b] - positions[a], positions[b + 1] - positions[a + 1], positions[b + 2] - positions[a + 2]);
    vec3.set(e2, positions[c] - positions[a], positions[c + 1] - positions[a + 1], positions[c + 2] - positions[a + 2]);
    vec3.cross(p, direction, e2);
    const det = vec3.dot(e1, p);
    if (Math.abs(det) < EPSILON) continue;
    const inv = 1 / det;
    vec3.set(s, origin[0] - positions[a], origin[1] - positions[a + 1], origin[2] - positions[a + 2]);
    const u = vec3.dot(s, p) * inv;
    if (u < 0 || u > 1) continue;
    vec3.cross(q, s, e1);
    const v = vec3.dot(direction, q) * inv;
    if (v < 0 || u + v > 1) continue;
    const t = vec3.dot(e2, q) * inv;
    if (t > 0 && t < best) {
      best = t;
      found = i;
    }
  }
  triangle[0] = found;
  return found < 0 ? Infinity : best;
}

const localOrigin = vec3.create();
const localDirection = vec3.create();
const inverse = mat4.create();
const normalMatrix = mat3.create();
const triangle = [0];

/**
 * The ray against a mesh placed by `world` (its model matrix): the mesh's own space is where the
 * triangles are tested (the ray taken there by the inverse matrix: t is the same along both).
 * Writes `hit` when this mesh is nearer than `hit.t` already says; returns whether it did.
 */
export function rayPlacedMesh(hit: RayHit, positions: Float32Array, indices: Uint16Array | Uint32Array, world: ReadonlyMat4, origin: ReadonlyVec3, direction: ReadonlyVec3): boolean {
  if (!mat4.invert(inverse, world)) return false;
  vec3.transformMat4(localOrigin, origin, inverse);
  // A direction is a difference of points: the matrix without its translation.
  vec3.set(localDirection, origin[0] + direction[0], origin[1] + direction[1], origin[2] + direction[2]);
  vec3.transformMat4(localDirection, localDirection, inverse);
  vec3.subtract(localDirection, localDirection, localOrigin);
  const t = rayMesh(positions, indices, localOrigin, localDirection, hit.t, triangle);
  if (t === Infinity) return false;
  hit.t = t;
  vec3.scaleAndAdd(hit.point, origin, direction, t);
  const i = triangle[0];
  const a = indices[i] * 3;
  const b = indices[i + 1] * 3;
  const c = indices[i + 2] * 3;
  vec3.set(e1, positions[b] - positions[a], positions[b + 1] - positions[a + 1], positions[b + 2] - positions[a + 2]);
  vec3.set(e2, positions[c] - positions[a], positions[c + 1] - positions[a + 1], positions[c + 2] - positions[a + 2]);
  vec3.cross(hit.normal, e1, e2);
  // Normals go by the inverse transpose; the side facing the ray's origin is the one seen.
  mat3.normalFromMat4(normalMatrix, world);
  vec3.transformMat3(hit.normal, hit.normal, normalMatrix);
  vec3.normalize(hit.normal, hit.normal);
  if (vec3.dot(hit.normal, direction) > 0) vec3.negate(hit.normal, hit.normal);
  return true;
}
