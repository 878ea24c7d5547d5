import { PlanarMirrorError } from '../errors.js';
import { MAX_MIRROR_SIZE } from '../limits.js';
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
 * Parses a polygon mirror's corners, `"x y, x y, …"`, into a flat array `[x0, y0, x1, y1, …]` in
 * the mirror's own 2D frame (x along its right edge, y along its up edge, both from its centre).
 * Commas separate the points, spaces the two numbers of one; each number is finite and within
 * half of {@link MAX_MIRROR_SIZE} of the centre, so the polygon fits the largest rectangle.
 * Between 3 and {@link MAX_POLYGON_POINTS} points; whether they make a simple polygon is the
 * geometry's to check (geometry/polygon-outline.ts). Allocates: an attribute parser.
 *
 * @throws PlanarMirrorError naming `points`, the text in quotes, the point at fault and what is allowed
 */
export function parsePoints(text: string): Float64Array {
  if (typeof text !== 'string') throw new PlanarMirrorError(`points must be ${ALLOWED}, got ${describeValue(text)}`);
  const quoted = quoteText(text);
  if (text.length > POINTS_MAX_LENGTH) {
    throw new PlanarMirrorError(`points ${quoted} is longer than ${POINTS_MAX_LENGTH} characters (allowed: ${ALLOWED})`);
  }
  const pieces = text.split(COMMA);
  // "x y, x y," with a trailing comma: the empty last piece is not a point.
  if (pieces.length > 1 && pieces[pieces.length - 1].trim() === '') pieces.pop();
  if (pieces.length < 3 || pieces.length > MAX_POLYGON_POINTS) {
    throw new PlanarMirrorError(
      `points ${quoted} has ${pieces.length} point${pieces.length === 1 ? '' : 's'}: from 3 to ${MAX_POLYGON_POINTS} are allowed (${ALLOWED})`,
    );
  }
  const out = new Float64Array(2 * pieces.length);
  const limit = MAX_MIRROR_SIZE / 2;
  for (let i = 0; i < pieces.length; i++) {
    let x: number;
    let y: number;
    try {
      [x, y] = parseNumberList(pieces[i].trim(), 2, `point ${i + 1}`);
    } catch (error) {
      const reason = error instanceof PlanarMirrorError ? error.message.replace(/^planar-mirror: /, '') : String(error);
      throw new PlanarMirrorError(`points ${quoted}: ${reason}`);
    }
    if (Math.abs(x) > limit || Math.abs(y) > limit) {
      throw new PlanarMirrorError(
        `points ${quoted}: point ${i + 1} (${x} ${y}) is more than ${limit} from the centre (the largest mirror is ${MAX_MIRROR_SIZE} across)`,
      );
    }
    out[2 * i] = x;
    out[2 * i + 1] = y;
  }
  return out;
}

/**
 * A script value for `points` as the attribute's text: the text itself, an array of `[x, y]`
 * pairs, or a flat array-like of numbers `[x0, y0, x1, y1, …]`; null / undefined: null (the
 * default). Refuses other types, and an array longer than the parser allows, by its length
 * alone (before reading it).
 *
 * @throws PlanarMirrorError naming `name` and the value
 */
export function pointsValueText(value: unknown, name: string): string | null {
  if (value === null || value === undefined) return null;
  if (typeof value === 'string') return value;
  const length = typeof value === 'object' ? (value as { length?: unknown }).length : undefined;
  if (typeof length !== 'number' || !Number.isInteger(length) || length < 0) {
    throw new PlanarMirrorError(`${name} must be "x y, x y, …", [[x, y], …] or [x0, y0, x1, y1, …], got ${describeValue(value)}`);
  }
  const items = value as ArrayLike<unknown>;
  const pairs = length > 0 && typeof items[0] === 'object' && items[0] !== null;
  const count = pairs ? length : length / 2;
  if (count > MAX_POLYGON_POINTS || !Number.isInteger(count)) {
    throw new PlanarMirrorError(
      `${name} ${describeValue(value)}: ${pairs ? `${length} points` : `${length} numbers`}; from 3 to ${MAX_POLYGON_POINTS} points of two numbers are allowed`,
    );
  }
  const parts: string[] = [];
  for (let i = 0; i < count; i++) {
    let x: unknown;
    let y: unknown;
    if (pairs) {
      const pair = items[i] as ArrayLike<unknown> | null;
      if (typeof pair !== 'object' || pair === null || pair.length !== 2) {
        throw new PlanarMirrorError(`${name}[${i}] is ${describeValue(pair)}, not a pair [x, y]`);
      }
      [x, y] = [pair[0], pair[1]];
    } else {
      [x, y] = [items[2 * i], items[2 * i + 1]];
    }
    if (typeof x !== 'number' || typeof y !== 'number') {
      throw new PlanarMirrorError(`${name}: point ${i + 1} is (${describeValue(x)}, ${describeValue(y)}), not two numbers`);
    }
    // String() reads back as the same number; NaN and Infinity are refused by the parser.
    parts.push(`${String(x)} ${String(y)}`);
  }
  return parts.join(', ');
}
