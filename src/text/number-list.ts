import { PlanarMirrorError } from '../errors.js';
import { isSpace, parseDecimal } from './decimal-syntax.js';
import { quoteText } from './quote-text.js';

/**
 * The longest text a number list may be: no list of a few numbers needs more, and a longer
 * value (a 1 MB attribute) is refused before it is read.
 */
export const NUMBER_LIST_MAX_LENGTH = 4096;

const ALLOWED = 'decimal numbers such as 1, -0.5, +2 or 1e-3, separated by spaces and/or commas';
const COMMA = 0x2c;

/**
 * Parses exactly `count` finite numbers separated by whitespace and/or single commas
 * ("0 1 0 0", "0,1,0,0", " 0, 1 ,0 0 "). Hex, units, `NaN`, `Infinity` and empty entries
 * ("0,,1") are rejected. This allocates: it is an attribute parser, not per-frame code.
 * It reads each character once (no backtracking), and refuses text over
 * {@link NUMBER_LIST_MAX_LENGTH} characters up front; messages quote at most 200 characters.
 *
 * @param text the text to parse
 * @param count how many numbers it must hold
 * @param what what the text describes, named first in error messages (e.g. `plane`)
 * @throws PlanarMirrorError naming `what`, the text in quotes and what is allowed
 */
export function parseNumberList(text: string, count: number, what: string): number[] {
  if (typeof text !== 'string') {
    throw new PlanarMirrorError(`${what} must be a string of ${count} numbers, got ${String(text)}`);
  }
  const quoted = quoteText(text);
  if (text.length > NUMBER_LIST_MAX_LENGTH) {
    throw new PlanarMirrorError(
      `${what} ${quoted} is longer than ${NUMBER_LIST_MAX_LENGTH} characters (allowed: ${count} ${ALLOWED})`,
    );
  }
  // Trailing spaces need no trimming: the loop below skips the spaces after each entry. Past the
  // end, charCodeAt gives NaN, neither a space nor a comma, so the `i < end` guards of the space
  // and comma tests only save a call.
  const end = text.length;
  let i = 0;
  // Stryker disable next-line ConditionalExpression,EqualityOperator: see above
  while (i < end && isSpace(text.charCodeAt(i))) i++;
  const values: number[] = [];
  // Entries and separators alternate: an entry (possibly empty, which is an error) runs to the
  // next space or comma; a separator is a run of spaces with at most one comma in it.
  while (i < end) {
    const start = i;
    while (i < end && !isSpace(text.charCodeAt(i)) && text.charCodeAt(i) !== COMMA) i++;
    const value = parseDecimal(text, start, i);
    if (!Number.isFinite(value)) {
      throw new PlanarMirrorError(
        `${what} ${quoted}: ${quoteText(text.slice(start, i))} is not a finite number (allowed: ${ALLOWED})`,
      );
    }
    values.push(value);
    // Stryker disable next-line ConditionalExpression,EqualityOperator: see above
    while (i < end && isSpace(text.charCodeAt(i))) i++;
    // Stryker disable next-line ConditionalExpression,EqualityOperator: see above
    if (i < end && text.charCodeAt(i) === COMMA) {
      i++;
      // Stryker disable next-line ConditionalExpression,EqualityOperator: see above
      while (i < end && isSpace(text.charCodeAt(i))) i++;
      if (i === end) {
        throw new PlanarMirrorError(`${what} ${quoted}: "" is not a finite number (allowed: ${ALLOWED})`);
      }
    }
  }
  if (values.length !== count) {
    throw new PlanarMirrorError(
      `${what} ${quoted} must have ${count} numbers, got ${values.length} (allowed: ${ALLOWED})`,
    );
  }
  return values;
}
