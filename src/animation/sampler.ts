import { quat } from 'gl-matrix';

/** glTF's interpolations (glTF 2.0, 3.11.2 "Animation Samplers" and Appendix C). */
export type Interpolation = 'LINEAR' | 'STEP' | 'CUBICSPLINE';

/**
 * One animation sampler: key times and their values, `components` numbers a key (3 for a
 * translation or scale, 4 for a rotation quaternion, the morph target count for weights). For
 * CUBICSPLINE each key holds an in-tangent, the value and an out-tangent, in that order
 * (3 × components numbers a key). `rotation` marks quaternions: LINEAR interpolates them by
 * shortest-path spherical interpolation, CUBICSPLINE normalises its result.
 */
export interface Sampler {
  readonly times: Float32Array;
  readonly values: Float32Array;
  readonly interpolation: Interpolation;
  readonly components: number;
  readonly rotation: boolean;
}

const qa = quat.create();
const qb = quat.create();
const qo = quat.create();

/**
 * The index of the last key at or before `time` (0 before the first key): a binary search, or
 * the `hint`'s neighbourhood when the time moved little since the last call (playback).
 */
export function keyIndex(times: Float32Array, time: number, hint = 0): number {
  const last = times.length - 1;
  if (last <= 0 || time <= times[0]) return 0;
  if (time >= times[last]) return last;
  const i = hint >= 0 && hint < last ? hint : 0;
  // Playback moves forward a key at a time: look at the hint and the next one first.
  if (times[i] <= time && time < times[i + 1]) return i;
  if (i + 2 <= last && times[i + 1] <= time && time < times[i + 2]) return i + 1;
  let lo = 0;
  let hi = last;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= time) lo = mid;
    else hi = mid;
  }
  return lo;
}

/**
 * Writes the sampler's value at `time` into `out` from `offset` (`components` numbers), as glTF
 * defines it: before the first key the first value, after the last the last; STEP the value of
 * the key at or before `time`; LINEAR the straight line between two keys (a rotation: the
 * shortest-path slerp); CUBICSPLINE the Hermite spline through the values with the keys'
 * tangents scaled by the keys' spacing (a rotation normalised). Allocates nothing.
 *
 * @param hint the key index found by the last call for this sampler (any index works)
 * @returns the key index found, to pass as the next call's hint
 */
export function sampleInto(out: Float32Array | number[], offset: number, sampler: Sampler, time: number, hint = 0): number {
  const { times, values, components: n } = sampler;
  const cubic = sampler.interpolation === 'CUBICSPLINE';
  const stride = cubic ? 3 * n : n;
  const i = keyIndex(times, time, hint);
  const last = times.length - 1;
  if (last === 0 || time <= times[0] || time >= times[last] || sampler.interpolation === 'STEP') {
    // Where a key's value starts: after the in-tangent for a spline.
    const from = (time >= times[last] ? last : i) * stride + (cubic ? n : 0);
    for (let c = 0; c < n; c++) out[offset + c] = values[from + c];
    return i;
  }
  const t0 = times[i];
  const dt = times[i + 1] - t0;
  const s = (time - t0) / dt;
  if (!cubic) {
    const a = i * n;
    const b = a + n;
    if (sampler.rotation) {
      quat.set(qa, values[a], values[a + 1], values[a + 2], values[a + 3]);
      quat.set(qb, values[b], values[b + 1], values[b + 2], values[b + 3]);
      // gl-matrix's slerp takes the shorter way round (it negates b when the dot is negative).
      quat.slerp(qo, qa, qb, s);
      for (let c = 0; c < 4; c++) out[offset + c] = qo[c];
    } else {
      for (let c = 0; c < n; c++) out[offset + c] = values[a + c] + (values[b + c] - values[a + c]) * s;
    }
    return i;
  }
  // Hermite basis (glTF 2.0 Appendix C): p(s) = h00 v0 + h10 dt b0 + h01 v1 + h11 dt a1, with
  // b0 the out-tangent of key i and a1 the in-tangent of key i + 1.
  const s2 = s * s;
  const s3 = s2 * s;
  const h00 = 2 * s3 - 3 * s2 + 1;
  const h10 = s3 - 2 * s2 + s;
  const h01 = -2 * s3 + 3 * s2;
  const h11 = s3 - s2;
  const v0 = i * stride + n;
  const out0 = v0 + n;
  const in1 = (i + 1) * stride;
  const v1 = in1 + n;
  for (let c = 0; c < n; c++) {
    out[offset + c] = h00 * values[v0 + c] + h10 * dt * values[out0 + c] + h01 * values[v1 + c] + h11 * dt * values[in1 + c];
  }
  if (sampler.rotation) {
    const length = Math.hypot(out[offset], out[offset + 1], out[offset + 2], out[offset + 3]);
    if (length > 0) for (let c = 0; c < 4; c++) out[offset + c] /= length;
  }
  return i;
}
