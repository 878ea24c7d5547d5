import { PlanarMirrorError } from '../errors.js';

/** One separator: a comma with optional spaces around it, or a run of whitespace. */
const SEPARATOR = /\s*,\s*|\s+/;

/** A plain decimal number: optional sign, digits with an optional point, optional exponent. */
const DECIMAL = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;

const ALLOWED = 'decimal numbers such as 1, -0.5, +2 or 1e-3, separated by spaces and/or commas';

/**
 * Parses exactly `count` finite numbers separated by whitespace and/or single commas
 * ("0 1 0 0", "0,1,0,0", " 0, 1 ,0 0 "). Hex, units, `NaN`, `Infinity` and empty entries
 * ("0,,1") are rejected. This allocates: it is an attribute parser, not per-frame code.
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
  const quoted = JSON.stringify(text);
  const trimmed = text.trim();
  const tokens = trimmed === '' ? [] : trimmed.split(SEPARATOR);
  const values: number[] = [];
  for (const token of tokens) {
    const value = DECIMAL.test(token) ? Number(token) : NaN;
    if (!Number.isFinite(value)) {
      throw new PlanarMirrorError(
        `${what} ${quoted}: ${JSON.stringify(token)} is not a finite number (allowed: ${ALLOWED})`,
      );
    }
    values.push(value);
  }
  if (values.length !== count) {
    throw new PlanarMirrorError(
      `${what} ${quoted} must have ${count} numbers, got ${values.length} (allowed: ${ALLOWED})`,
    );
  }
  return values;
}
