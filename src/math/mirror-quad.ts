import { vec3 } from 'gl-matrix';
import type { ReadonlyVec3, ReadonlyVec4 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import { MIN_NORMAL_LENGTH, planePoint } from './plane.js';

/** Above this |cos| between the normal and an up hint, the hint is treated as parallel. */
export const UP_HINT_PARALLEL_COS = 0.999;

const WORLD_UP: ReadonlyVec3 = [0, 1, 0];

// Scratch in double precision: projecting a hint that is nearly parallel to the normal
// amplifies rounding by 1 / sin(angle), which float32 scratch would turn into visible error.
const normal = new Float64Array(3);
const projected = new Float64Array(3);
const quadCenter = vec3.create();
const right = vec3.create();
const up = vec3.create();

/** Writes the unit hint `(x, y, z)` projected into the plane of `n` into `out`; false if parallel. */
function projectHint(out: Float64Array, n: Float64Array, x: number, y: number, z: number): boolean {
  const length = Math.hypot(x, y, z);
  const cos = (n[0] * x + n[1] * y + n[2] * z) / length;
  if (Math.abs(cos) > UP_HINT_PARALLEL_COS) return false;
  const px = x / length - cos * n[0];
  const py = y / length - cos * n[1];
  const pz = z / length - cos * n[2];
  const projectedLength = Math.hypot(px, py, pz);
  out[0] = px / projectedLength;
  out[1] = py / projectedLength;
  out[2] = pz / projectedLength;
  return true;
}

/**
 * An orthonormal frame for a mirror on `plane`, with `right × up = n` (right-handed, `n` the
 * unit normal). `center` is the plane point closest to the origin, or, when `centerHint` is
 * given, that point projected onto the plane (`p - (n·p + d) n`), so a point a little off the
 * plane still works. `up` is `upHint` (default world +Y) projected into the plane; if the hint
 * is within |cos| > 0.999 of the normal, world -Z is used instead, and if that is parallel too,
 * world +Y. So a floor `0 1 0 0` gets up = -Z, right = +X. Then `right = up × n`.
 * The three outputs must be distinct; `upHint` and `centerHint` may be any of them.
 *
 * @throws PlanarMirrorError on a zero normal, a zero / non-finite up hint or a non-finite centre
 */
export function mirrorBasis(
  outCenter: vec3,
  outRight: vec3,
  outUp: vec3,
  plane: ReadonlyVec4,
  upHint: ReadonlyVec3 = WORLD_UP,
  centerHint?: ReadonlyVec3,
): void {
  const length = Math.hypot(plane[0], plane[1], plane[2]);
  if (!(length >= MIN_NORMAL_LENGTH)) {
    throw new PlanarMirrorError(
      `mirror plane (${plane[0]}, ${plane[1]}, ${plane[2]}, ${plane[3]}) has a zero normal`,
    );
  }
  const hx = upHint[0];
  const hy = upHint[1];
  const hz = upHint[2];
  const hintLength = Math.hypot(hx, hy, hz);
  if (!(hintLength >= MIN_NORMAL_LENGTH) || !Number.isFinite(hintLength)) {
    throw new PlanarMirrorError(`up hint (${hx}, ${hy}, ${hz}) must be a non-zero finite vector`);
  }
  // Read before any output is written: the hints may alias the outputs.
  const hasCenter = centerHint !== undefined;
  const cx = hasCenter ? centerHint[0] : 0;
  const cy = hasCenter ? centerHint[1] : 0;
  const cz = hasCenter ? centerHint[2] : 0;
  if (!Number.isFinite(cx) || !Number.isFinite(cy) || !Number.isFinite(cz)) {
    throw new PlanarMirrorError(`mirror centre (${cx}, ${cy}, ${cz}) must be finite`);
  }
  normal[0] = plane[0] / length;
  normal[1] = plane[1] / length;
  normal[2] = plane[2] / length;
  if (!projectHint(projected, normal, hx, hy, hz) && !projectHint(projected, normal, 0, 0, -1)) {
    projectHint(projected, normal, 0, 1, 0);
  }
  const ux = projected[0];
  const uy = projected[1];
  const uz = projected[2];
  const nx = normal[0];
  const ny = normal[1];
  const nz = normal[2];
  vec3.set(outRight, uy * nz - uz * ny, uz * nx - ux * nz, ux * ny - uy * nx);
  vec3.set(outUp, ux, uy, uz);
  if (!hasCenter) {
    planePoint(outCenter, plane);
    return;
  }
  // Signed distance of the hint from the plane, in double precision (d scaled like n).
  const distance = nx * cx + ny * cy + nz * cz + plane[3] / length;
  vec3.set(outCenter, cx - distance * nx, cy - distance * ny, cz - distance * nz);
}

/**
 * The four corners of a `width × height` mirror centred on {@link mirrorBasis}'s centre (the
 * plane point nearest the origin, or `centerHint` projected onto the plane), as
 * xyz triples in `out[0..11]`: bottom-left, bottom-right, top-right, top-left. That is
 * counter-clockwise seen from the reflecting side, so front-facing there with CCW front faces.
 *
 * @throws PlanarMirrorError when `out` holds fewer than 12 floats or a size is not positive
 */
export function mirrorQuadCorners(
  out: Float32Array,
  plane: ReadonlyVec4,
  width: number,
  height: number,
  upHint?: ReadonlyVec3,
  centerHint?: ReadonlyVec3,
): Float32Array {
  if (out.length < 12) {
    throw new PlanarMirrorError(`mirror corners need 12 floats, got an array of ${out.length}`);
  }
  if (!(width > 0) || !(height > 0) || !Number.isFinite(width) || !Number.isFinite(height)) {
    throw new PlanarMirrorError(
      `mirror size ${width} × ${height}: both must be positive finite numbers`,
    );
  }
  mirrorBasis(quadCenter, right, up, plane, upHint, centerHint);
  const hw = width / 2;
  const hh = height / 2;
  for (let corner = 0; corner < 4; corner++) {
    // bottom-left (-,-), bottom-right (+,-), top-right (+,+), top-left (-,+)
    const sx = corner === 1 || corner === 2 ? hw : -hw;
    const sy = corner >= 2 ? hh : -hh;
    for (let axis = 0; axis < 3; axis++) {
      out[3 * corner + axis] = quadCenter[axis] + sx * right[axis] + sy * up[axis];
    }
  }
  return out;
}
