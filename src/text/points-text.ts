import { messageOf, PlanarMirrorError } from '../errors.js';
import { parseNumberList } from './number-list.js';
import { quoteText } from './quote-text.js';
import { describeValue } from './value-text.js';

/** The most corners a polygon mirror takes: an arch needs a few dozen; ear clipping is O(n²). */
export const MAX_POLYGON_POINTS = 1024;

/** The longest `points` text: 1024 points of two long decimals each fit easily. */
export const POINTS_MAX_LENGTH = 65536;

const ALLOWED = 'points "x y, x y, x y, …" (at least 3, two numbers each, points separated by commas)';
const COMMA = ',';

/**
 * Reads a polygon mirror's corners, `"x y, x y, …"`, as a flat array `[x0, y0, x1, y1, …]` in
 * the mirror's own 2D frame (x along its right edge, y along its up edge, both from its centre).
 * Commas separate the points, spaces the two numbers of one; each number finite; at most
 * {@link POINTS_MAX_LENGTH} characters, and at most the mirror's most corners (so a long text is
 * refused before it is split). How many corners, how far from the centre and whether they make
 * a simple polygon is the mirror's to check (render/mirror-options.ts). Allocates: an attribute
 * parser.
 *
 * @throws PlanarMirrorError naming `points`, the text in quotes, the point at fault and what is allowed
 */
export function parsePointsText(text: string): Float64Array {
  if (typeof text !== 'string') throw new PlanarMirrorError(`points must be ${ALLOWED}, got ${describeValue(text)}`);
  const quoted = quoteText(text);
  if (text.length > POINTS_MAX_LENGTH) {
    throw new PlanarMirrorError(`points ${quoted} is longer than ${POINTS_MAX_LENGTH} characters (allowed: ${ALLOWED})`);
  }
  const pieces = text.split(COMMA);
  // "x y, x y," with a trailing comma: the empty last piece is not a point.
  if (pieces.length > 1 && pieces[pieces.length - 1].trim() === '') pieces.pop();
  if (pieces.length > MAX_POLYGON_POINTS) {
    throw new PlanarMirrorError(`points ${quoted} has ${pieces.length} points: at most ${MAX_POLYGON_POINTS} are allowed (${ALLOWED})`);
  }
  const out = new Float64Array(2 * pieces.length);
  for (let i = 0; i < pieces.length; i++) {
    let x: number;
    let y: number;
    try {
      [x, y] = parseNumberList(pieces[i].trim(), 2, `point ${i + 1}`);
    } catch (error) {
      // The point is quoted (at most 200 characters), the whole text not again.
      throw new PlanarMirrorError(`points: ${messageOf(error)}`);
    }
    out[2 * i] = x;
    out[2 * i + 1] = y;
  }
  return out;
}
