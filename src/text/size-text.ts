import { PlanarMirrorError } from '../errors.js';
import { MAX_MIRROR_SIZE } from '../limits.js';
import { parseNumberList } from './number-list.js';
import { quoteText } from './quote-text.js';

/**
 * Parses a mirror size "width height" (spaces and/or commas) into two positive numbers, each at
 * most {@link MAX_MIRROR_SIZE}. Allocates the returned pair: an attribute parser, not per-frame
 * code.
 *
 * @throws PlanarMirrorError naming the text and the bad value
 */
export function parseSize(text: string): [number, number] {
  const [width, height] = parseNumberList(text, 2, 'size') as [number, number];
  // Positive after rounding to float32, as the GPU will see it (5e-324 rounds to 0).
  if (!(Math.fround(width) > 0) || !(Math.fround(height) > 0)) {
    const which = Math.fround(width) > 0 ? `height ${height}` : `width ${width}`;
    throw new PlanarMirrorError(
      `size ${quoteText(text)}: ${which} must be a positive number (e.g. "8 8")`,
    );
  }
  if (width > MAX_MIRROR_SIZE || height > MAX_MIRROR_SIZE) {
    const which = width > MAX_MIRROR_SIZE ? `width ${width}` : `height ${height}`;
    throw new PlanarMirrorError(
      `size ${quoteText(text)}: ${which} is larger than ${MAX_MIRROR_SIZE} (the largest mirror drawn right in float32)`,
    );
  }
  return [width, height];
}
