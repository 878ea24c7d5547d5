import { PlanarMirrorError } from '../errors.js';
import { parseNumberList } from './number-list.js';
import { quoteText } from './quote-text.js';

// Parsers for the element's attribute text. Each returns the typed value or throws a
// PlanarMirrorError naming the attribute, the value and what is allowed; the element turns
// that into a warning and an `error` event and keeps the last good value. Messages quote at
// most 200 characters of the value (quoteText), so a 1 MB value gives a short warning.

/** A number from `min` to `max`, e.g. alpha="0.4". */
export function parseNumberInRange(text: string, attribute: string, min: number, max: number): number {
  const [value] = parseNumberList(text, 1, attribute);
  if (value < min || value > max) {
    throw new PlanarMirrorError(`${attribute} ${quoteText(text)} must be from ${min} to ${max}`);
  }
  return value;
}

/** One of a fixed list of words, e.g. clipping="oblique". */
export function parseChoice<T extends string>(text: string, attribute: string, allowed: readonly T[]): T {
  const word = text.trim().toLowerCase();
  if ((allowed as readonly string[]).includes(word)) return word as T;
  throw new PlanarMirrorError(
    `${attribute} ${quoteText(text)} is not one of ${allowed.map((a) => JSON.stringify(a)).join(', ')}`,
  );
}

/** A whole number from `min` to `max`. */
export function parseInteger(text: string, attribute: string, min: number, max: number): number {
  const value = parseNumberInRange(text, attribute, min, max);
  if (!Number.isInteger(value)) throw new PlanarMirrorError(`${attribute} ${quoteText(text)} must be a whole number`);
  return value;
}
