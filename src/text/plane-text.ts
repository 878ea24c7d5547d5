import { vec4 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import { MIN_NORMAL_LENGTH, normalizeComponents } from '../math/plane.js';
import { parseNumberList } from './number-list.js';

/** Scratch for the normalised plane before it is stored (float32 in a vec4). */
const scratch = new Float64Array(4);

/**
 * Parses "a b c d" (spaces and/or commas) into a normalised plane.
 *
 * @param out receives the plane; a new vec4 when omitted
 * @throws PlanarMirrorError on a bad number list, a (near-)zero normal, or an offset too large
 */
export function parsePlane(text: string, out: vec4 = vec4.create()): vec4 {
  const [a, b, c, d] = parseNumberList(text, 4, 'plane') as [number, number, number, number];
  const length = normalizeComponents(scratch, a, b, c, d);
  if (!(length >= MIN_NORMAL_LENGTH)) {
    throw new PlanarMirrorError(
      `plane ${JSON.stringify(text)}: the normal (${a}, ${b}, ${c}) has length ${length}; ` +
        `it must be at least ${MIN_NORMAL_LENGTH} (e.g. "0 1 0 0" is the floor y = 0)`,
    );
  }
  if (!Number.isFinite(Math.fround(scratch[3]))) {
    throw new PlanarMirrorError(
      `plane ${JSON.stringify(text)}: its distance from the origin (${scratch[3]}) is too large`,
    );
  }
  return vec4.set(out, scratch[0], scratch[1], scratch[2], scratch[3]);
}
