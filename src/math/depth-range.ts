import type { ReadonlyVec3, ReadonlyVec4 } from 'gl-matrix';

// The camera's near and far planes, fitted to what a frame can show: the objects, the mirrors,
// and the images in the mirrors up to the recursion depth. A fixed range blanks a scene seen
// from further away than its far plane and wastes depth precision on a small one; fitted, the
// near plane is as far out as nothing visible crosses it (precision is set by the near plane:
// a depth step at distance z is about z² / (near · 2^24) with 24-bit depth, whatever the far).

/** Far / near is kept under this when the eye is inside an object's bounds (near would be 0). */
export const MAX_DEPTH_RATIO = 1e4;
/** The range for an empty view, and the least range kept when an object reports no bounds. */
export const DEFAULT_NEAR = 0.1;
export const DEFAULT_FAR = 100;
/** Relative slack on both planes: float32 vertices and matrices round. */
const MARGIN = 1e-3;

/**
 * What a frame may show, collected each frame without allocating once it has grown: bounding
 * spheres (world space) and mirror quads (4 corners and the plane).
 */
export class ViewContent {
  /** x, y, z, radius per sphere. */
  spheres: Float64Array = new Float64Array(64);
  sphereCount = 0;
  /** 12 floats per mirror: bottom-left, bottom-right, top-right, top-left (a rectangle). */
  corners: Float64Array = new Float64Array(48);
  /** a, b, c, d per mirror. */
  planes: Float64Array = new Float64Array(16);
  mirrorCount = 0;
  /** Some object has no bounds: it could be anywhere, so the default range is kept as well. */
  unbounded = false;

  clear(): void {
    this.sphereCount = 0;
    this.mirrorCount = 0;
    this.unbounded = false;
  }

  /** Adds a sphere `(x, y, z, radius)`. */
  addSphere(sphere: ReadonlyVec4): void {
    // Stryker disable next-line EqualityOperator: growing one sphere early only allocates sooner.
    if (4 * (this.sphereCount + 1) > this.spheres.length) this.spheres = grow(this.spheres);
    this.spheres.set(sphere as ArrayLike<number>, 4 * this.sphereCount++);
  }

  /** Adds a rectangular mirror: its corners (12 floats, in order round the quad) and its plane. */
  addMirror(corners: ArrayLike<number>, plane: ReadonlyVec4): void {
    // Stryker disable next-line EqualityOperator: growing one mirror early only allocates sooner.
    if (12 * (this.mirrorCount + 1) > this.corners.length) {
      this.corners = grow(this.corners);
      this.planes = grow(this.planes);
    }
    // Stryker disable EqualityOperator: one more value lands in the next mirror's first slot, which
    // is read only once that mirror is added, writing over it (or past the end, where it is dropped).
    for (let i = 0; i < 12; i++) this.corners[12 * this.mirrorCount + i] = corners[i];
    for (let i = 0; i < 4; i++) this.planes[4 * this.mirrorCount + i] = plane[i];
    // Stryker restore EqualityOperator
    this.mirrorCount++;
  }
}

function grow(array: Float64Array): Float64Array<ArrayBuffer> {
  const larger = new Float64Array(array.length * 2);
  larger.set(array);
  return larger;
}

/**
 * The cosine of the angle between a perspective frustum's axis and its corner rays: every point
 * `p` in the frustum has eye depth at least `|p - eye|` times this.
 *
 * @param fovY vertical field of view, radians
 * @param aspect width / height
 */
export function frustumCornerCos(fovY: number, aspect: number): number {
  const t = Math.tan(fovY / 2);
  return 1 / Math.sqrt(1 + t * t * (1 + aspect * aspect));
}

// Scratch for the enclosing spheres: centre xyz and radius.
const all = new Float64Array(4);

/**
 * Fits `out = [near, far]` (eye depths, along `forward`) to `content` seen from `eye`, so that
 * everything the frame shows lies between them:
 *
 * - far: the farthest sphere or mirror corner, and the images after up to `bounces`
 *   reflections. Reflecting a point across a plane at distance `D` from a centre `C` moves it
 *   at most `2D` further from `C` (`|Rp - C| <= |p - C| + 2D`), so every image after `k`
 *   bounces lies within `R + 2kD` of the centre of a sphere of radius `R` around everything,
 *   with `D` the largest distance from that centre to a mirror plane. (The oblique frustum of a
 *   reflected pass keeps all of the standard frustum on its kept side: Lengyel's far corner.)
 * - near: the nearest depth of anything seen directly, bounded below per sphere by
 *   `max(depth(c) - r, (|c - eye| - r) · cornerCos)` and per mirror by the nearest corner depth
 *   and the distance to the quad times `cornerCos`; spheres wholly behind the eye or outside
 *   the view's cone, and mirrors wholly behind the eye, do not count. Images need no near
 *   plane: they lie behind their mirror, which is in front of it (the oblique pass replaces it).
 * - when the eye is inside an object's bounds, near would be 0: it is kept at least
 *   (the objects' far side) / {@link MAX_DEPTH_RATIO}. That far leaves the mirrors and the
 *   images out, so a large floor or a distant mirror does not push the near plane into an
 *   object the eye is close to; the reflected passes clip at their mirror (oblique), not at it.
 * - an object without bounds keeps at least {@link DEFAULT_NEAR}..{@link DEFAULT_FAR};
 *   nothing in front of the eye gives that default range.
 *
 * @param forward the unit view direction (eye space -z)
 * @param cornerCos `frustumCornerCos` of the projection
 * @param bounces the deepest reflection drawn (0: none)
 */
export function fitDepthRange(
  out: Float64Array,
  content: ViewContent,
  eye: ReadonlyVec3,
  forward: ReadonlyVec3,
  cornerCos: number,
  bounces: number,
): Float64Array {
  const ex = eye[0];
  const ey = eye[1];
  const ez = eye[2];
  const fx = forward[0];
  const fy = forward[1];
  const fz = forward[2];
  const halfAngle = Math.acos(Math.min(1, Math.max(0, cornerCos)));
  const s = content.spheres;
  const c = content.corners;
  const sphereCount = content.sphereCount;
  const mirrorCount = content.mirrorCount;
  let nearest = Infinity;
  let objectsFar = -Infinity;

  for (let i = 0; i < 4 * sphereCount; i += 4) {
    const dx = s[i] - ex;
    const dy = s[i + 1] - ey;
    const dz = s[i + 2] - ez;
    const r = s[i + 3];
    const depth = dx * fx + dy * fy + dz * fz;
    objectsFar = Math.max(objectsFar, depth + r);
    if (depth + r <= 0) continue;
    const distance = Math.hypot(dx, dy, dz);
    if (distance <= r) {
      nearest = 0;
      continue;
    }
    // Outside the cone round the frustum: the angle to the centre less the sphere's half-angle.
    const angle = Math.acos(Math.min(1, Math.max(-1, depth / distance)));
    if (angle - Math.asin(r / distance) > halfAngle) continue;
    nearest = Math.min(nearest, Math.max(depth - r, (distance - r) * cornerCos));
  }

  let farthest = objectsFar;
  for (let m = 0; m < 12 * mirrorCount; m += 12) {
    let minDepth = Infinity;
    let maxDepth = -Infinity;
    for (let k = m; k < m + 12; k += 3) {
      const depth = (c[k] - ex) * fx + (c[k + 1] - ey) * fy + (c[k + 2] - ez) * fz;
      minDepth = Math.min(minDepth, depth);
      maxDepth = Math.max(maxDepth, depth);
    }
    farthest = Math.max(farthest, maxDepth);
    if (maxDepth <= 0) continue;
    nearest = Math.min(nearest, Math.max(minDepth, rectangleDistance(c, m, ex, ey, ez) * cornerCos));
  }

  if (mirrorCount > 0 && bounces > 0) {
    enclose(all, content);
    farthest = Math.max(farthest, imageFar(all, content, eye, forward, bounces));
  }
  const ratioFar = objectsFar > 0 ? objectsFar : farthest;

  let near = DEFAULT_NEAR;
  let far = DEFAULT_FAR;
  if (ratioFar > 0) {
    far = farthest * (1 + MARGIN);
    near = Math.max(nearest * (1 - MARGIN), ratioFar / MAX_DEPTH_RATIO);
    // Nothing seen directly (behind the eye or outside the view): only the ratio limits near.
    if (!(near < far)) near = far / MAX_DEPTH_RATIO;
  }
  if (content.unbounded) {
    near = Math.min(near, DEFAULT_NEAR);
    far = Math.max(far, DEFAULT_FAR);
  }
  out[0] = near;
  out[1] = far;
  return out;
}

/** The distance from (x, y, z) to the rectangle with corners `c[m..m+11]` (in order round it). */
function rectangleDistance(c: Float64Array, m: number, x: number, y: number, z: number): number {
  const ox = c[m];
  const oy = c[m + 1];
  const oz = c[m + 2];
  const ux = c[m + 3] - ox;
  const uy = c[m + 4] - oy;
  const uz = c[m + 5] - oz;
  const vx = c[m + 9] - ox;
  const vy = c[m + 10] - oy;
  const vz = c[m + 11] - oz;
  const px = x - ox;
  const py = y - oy;
  const pz = z - oz;
  const uu = ux * ux + uy * uy + uz * uz;
  const vv = vx * vx + vy * vy + vz * vz;
  // The sides are perpendicular, so the nearest point clamps each coordinate on its own.
  const a = uu > 0 ? Math.min(1, Math.max(0, (px * ux + py * uy + pz * uz) / uu)) : 0;
  const b = vv > 0 ? Math.min(1, Math.max(0, (px * vx + py * vy + pz * vz) / vv)) : 0;
  return Math.hypot(px - a * ux - b * vx, py - a * uy - b * vy, pz - a * uz - b * vz);
}

/**
 * A sphere `out` round the content's spheres and mirror corners, centred on their bounding
 * box (not the smallest sphere, which costs more and gains little).
 */
function enclose(out: Float64Array, content: ViewContent): void {
  const s = content.spheres;
  const c = content.corners;
  let minX = Infinity;
  let minY = Infinity;
  let minZ = Infinity;
  let maxX = -Infinity;
  let maxY = -Infinity;
  let maxZ = -Infinity;
  for (let i = 0; i < 4 * content.sphereCount; i += 4) {
    const r = s[i + 3];
    minX = Math.min(minX, s[i] - r);
    minY = Math.min(minY, s[i + 1] - r);
    minZ = Math.min(minZ, s[i + 2] - r);
    maxX = Math.max(maxX, s[i] + r);
    maxY = Math.max(maxY, s[i + 1] + r);
    maxZ = Math.max(maxZ, s[i + 2] + r);
  }
  const corners = 12 * content.mirrorCount;
  for (let k = 0; k < corners; k += 3) {
    minX = Math.min(minX, c[k]);
    minY = Math.min(minY, c[k + 1]);
    minZ = Math.min(minZ, c[k + 2]);
    maxX = Math.max(maxX, c[k]);
    maxY = Math.max(maxY, c[k + 1]);
    maxZ = Math.max(maxZ, c[k + 2]);
  }
  const x = (minX + maxX) / 2;
  const y = (minY + maxY) / 2;
  const z = (minZ + maxZ) / 2;
  let radius = 0;
  for (let i = 0; i < 4 * content.sphereCount; i += 4) {
    radius = Math.max(radius, Math.hypot(s[i] - x, s[i + 1] - y, s[i + 2] - z) + s[i + 3]);
  }
  for (let k = 0; k < corners; k += 3) radius = Math.max(radius, Math.hypot(c[k] - x, c[k + 1] - y, c[k + 2] - z));
  out[0] = x;
  out[1] = y;
  out[2] = z;
  out[3] = radius;
}

/** The farthest eye depth of any image, after up to `bounces` reflections, of the sphere `around`. */
function imageFar(around: Float64Array, content: ViewContent, eye: ReadonlyVec3, forward: ReadonlyVec3, bounces: number): number {
  const p = content.planes;
  let planeDistance = 0;
  for (let i = 0; i < 4 * content.mirrorCount; i += 4) {
    const length = Math.hypot(p[i], p[i + 1], p[i + 2]);
    planeDistance = Math.max(planeDistance, Math.abs(p[i] * around[0] + p[i + 1] * around[1] + p[i + 2] * around[2] + p[i + 3]) / length);
  }
  const depth = (around[0] - eye[0]) * forward[0] + (around[1] - eye[1]) * forward[1] + (around[2] - eye[2]) * forward[2];
  return depth + around[3] + 2 * bounces * planeDistance;
}
