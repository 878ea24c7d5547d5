import { quoteText } from './quote-text.js';

// A short, safe description of a script's value for messages.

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
