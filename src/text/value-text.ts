import { PlanarMirrorError } from '../errors.js';
import { quoteText } from './quote-text.js';

// Script values (property sets, addMirror / Mirror.set options) turned into the text an
// attribute would hold, so that one set of parsers (attribute-parsers.ts, plane-text.ts,
// size-text.ts) decides what is valid, whichever way a value arrives. Each function returns the
// text, or null for null / undefined (the caller restores the default, as removing the
// attribute does), or throws a PlanarMirrorError naming `name` and the value. None of them
// allocates in proportion to a length it was handed: `{ length: 2 ** 32 }` is refused by its
// length alone.

/**
 * A list of `count` numbers: attribute text as it is, or an array-like (array, typed array,
 * gl-matrix vector) of exactly `count` numbers.
 */
export function listValueText(value: unknown, count: number, name: string): string | null {
  if (value === null || value === undefined) return null;
  if (typeof value === 'string') return value;
  // A number, boolean, symbol or bigint has no length, so the next line refuses it too.
  const length = (value as { length?: unknown }).length;
  if (typeof length !== 'number') throw wrongType(name, value, `${count} numbers`);
  if (length !== count) {
    throw new PlanarMirrorError(`${name} ${describeValue(value)} must have ${count} numbers, got ${length}`);
  }
  const parts: string[] = [];
  for (let i = 0; i < count; i++) {
    const item = (value as ArrayLike<unknown>)[i];
    if (typeof item !== 'number') {
      throw new PlanarMirrorError(`${name}[${i}] is ${describeValue(item)}, not a number`);
    }
    // String() of a number reads back as the same number (shortest round trip); NaN and
    // Infinity give "NaN" / "Infinity", which the parsers refuse by name.
    parts.push(String(item));
  }
  return parts.join(' ');
}

/** One number, or its attribute text. */
export function numberValueText(value: unknown, name: string): string | null {
  if (value === null || value === undefined) return null;
  if (typeof value === 'string') return value;
  if (typeof value === 'number') return String(value);
  throw wrongType(name, value, 'a number');
}

/**
 * A switch (HTML's boolean rule, with our attribute words): `true` / `false`, or text read as
 * the attribute reads it ('' / 'on' / 'true' → on; 'off' / 'false' / 'none' → off; others
 * refused by the parser). Any other type is refused: `'off'` is never truthy.
 */
export function switchValueText(value: unknown, name: string): string | null {
  if (value === null || value === undefined) return null;
  if (typeof value === 'boolean') return value ? 'on' : 'off';
  if (typeof value === 'string') return value;
  throw wrongType(name, value, 'true, false or on/off');
}

/** A word (a choice such as clipping) or free text (alt): strings only. */
export function stringValueText(value: unknown, name: string): string | null {
  if (value === null || value === undefined) return null;
  if (typeof value === 'string') return value;
  throw wrongType(name, value, 'a string');
}

function wrongType(name: string, value: unknown, wanted: string): PlanarMirrorError {
  return new PlanarMirrorError(`${name} must be ${wanted}, got ${describeValue(value)}`);
}

const MAX_DESCRIBED_ITEMS = 8;
const MAX_DESCRIBED_CHARS = 80;

/**
 * A short, safe description of any value for a message: never throws (no toString of the
 * page's objects is called), never longer than about 120 characters.
 */
export function describeValue(value: unknown): string {
  switch (typeof value) {
    case 'string':
      return quoteText(value, MAX_DESCRIBED_CHARS);
    case 'number':
    case 'boolean':
    case 'bigint':
    case 'undefined':
      return String(value);
    case 'symbol':
      return 'a symbol';
    case 'function':
      return 'a function';
  }
  if (value === null) return 'null';
  try {
    const length = (value as { length?: unknown }).length;
    if (typeof length === 'number') {
      if (!(length >= 0 && length <= MAX_DESCRIBED_ITEMS && Number.isInteger(length))) return `an array-like of length ${length}`;
      const items: string[] = [];
      for (let i = 0; i < length; i++) {
        const item = (value as ArrayLike<unknown>)[i];
        items.push(typeof item === 'object' && item !== null ? 'an object' : describeValue(item));
      }
      return `[${items.join(', ')}]`;
    }
  } catch {
    // A getter of the page's that throws: describe it by its type only.
  }
  return 'an object';
}
