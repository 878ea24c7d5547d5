import { PlanarMirrorError } from '../errors.js';
import { parseNumberList } from './number-list.js';

/**
 * Parses a mirror size "width height" (spaces and/or commas) into two positive finite numbers.
 * Allocates the returned pair: an attribute parser, not per-frame code.
 *
 * @throws PlanarMirrorError naming the text and the bad value
 */
export function parseSize(text: string): [number, number] {
  const [width, height] = parseNumberList(text, 2, 'size') as [number, number];
  if (!Number.isFinite(Math.fround(width)) || !Number.isFinite(Math.fround(height))) {
    throw new PlanarMirrorError(`size ${JSON.stringify(text)}: each number must be within 3.4e38 (float32)`);
  }
  // Positive after rounding to float32, as the GPU will see it (5e-324 rounds to 0).
  if (!(Math.fround(width) > 0) || !(Math.fround(height) > 0)) {
    const which = Math.fround(width) > 0 ? `height ${height}` : `width ${width}`;
    throw new PlanarMirrorError(
      `size ${JSON.stringify(text)}: ${which} must be a positive number (e.g. "8 8")`,
    );
  }
  return [width, height];
}
