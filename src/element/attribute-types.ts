import { PlanarMirrorError } from '../errors.js';
import { parseCSSColor } from '../text/css-color.js';
import { parseChoice, parseNumberInRange } from '../text/attribute-parsers.js';
import { parseNumberList } from '../text/number-list.js';
import { parsePointsText } from '../text/points-text.js';
import { quoteText } from '../text/quote-text.js';
import { checkBoolean, checkChoice, checkList, checkNumber, checkPointList, checkString, type PointList } from '../text/typed-checks.js';

/**
 * How an attribute's text is read and what its property takes, for the manifest, the README and
 * the framework types:
 * - `list`: `count` numbers (the property takes an array-like of numbers, or the text);
 * - `number`: one number (or its text);
 * - `boolean`: an HTML boolean attribute, present or absent (the property takes true / false);
 * - `choice`: one of `choices` (a string);
 * - `text`: free text, a URL or a CSS colour (a string);
 * - `points`: polygon corners (pairs, a flat list of numbers, or the text).
 */
export type AttributeKind = 'list' | 'number' | 'boolean' | 'choice' | 'text' | 'points';

/**
 * One attribute's value type: the element's one place where text becomes a typed value. `parse`
 * reads the attribute's text; `accept` takes what script gives the property: the typed value,
 * checked as a value (a number is never formatted to text to be parsed again), or the
 * attribute's text, read by `parse`. Both throw a PlanarMirrorError naming the attribute, the
 * value and what is allowed. `format` writes a value as attribute text, for the docs' default
 * column and nothing else.
 */
export interface ValueType<T> {
  readonly kind: AttributeKind;
  /** For `list`: how many numbers. */
  readonly count?: number;
  /** For `choice`: the words allowed. */
  readonly choices?: readonly string[];
  /** For `number`: the range, inclusive. */
  readonly min?: number;
  readonly max?: number;
  /**
   * What its property takes beyond the type it reads, as TypeScript text, when that is not the
   * kind's usual (`string` for numbers and lists, their attribute text): the generated property
   * types use it.
   */
  readonly input?: string;
  parse(text: string, name: string): T;
  accept(value: unknown, name: string): T;
  format(value: T): string;
}

/** A number from `min` to `max` (whole, when `integer`), e.g. alpha="0.4". */
export function numberType(min: number, max: number, integer = false): ValueType<number> {
  const checked = (value: number, name: string, given: string): number => {
    if (integer && !Number.isInteger(value)) throw new PlanarMirrorError(`${name} ${given} must be a whole number`);
    return value;
  };
  const parse = (text: string, name: string): number => checked(parseNumberInRange(text, name, min, max), name, quoteText(text));
  return {
    kind: 'number',
    min,
    max,
    parse,
    accept: (value, name) => (typeof value === 'string' ? parse(value, name) : checkNumber(value, name, min, max, integer)),
    format: String,
  };
}

/** `count` numbers, then `check` (e.g. a non-zero direction): "0 1 0", or [0, 1, 0] from script. */
export function listType<T = number[]>(count: number, check: (values: number[], name: string) => T = (values) => values as T): ValueType<T> {
  const parse = (text: string, name: string): T => check(parseNumberList(text, count, name), name);
  return {
    kind: 'list',
    count,
    parse,
    accept: (value, name) => (typeof value === 'string' ? parse(value, name) : check(checkList(value, count, name), name)),
    format: (value) => (value as unknown as number[]).join(' '),
  };
}

/** One of `choices`; the text is read without regard to case or surrounding spaces. */
export function choiceType<T extends string>(choices: readonly T[]): ValueType<T> {
  return {
    kind: 'choice',
    choices,
    parse: (text, name) => parseChoice(text, name, choices),
    accept: (value, name) => (typeof value === 'string' ? parseChoice(value, name, choices) : checkChoice(value, name, choices)),
    format: String,
  };
}

/** An HTML boolean attribute: present (whatever its text) is true; the property takes true or false. */
export const booleanType: ValueType<boolean> = {
  kind: 'boolean',
  parse: () => true,
  accept: checkBoolean,
  format: () => '',
};

/** Free text as given (alt). */
export const textType: ValueType<string> = {
  kind: 'text',
  parse: (text) => text,
  accept: checkString,
  format: String,
};

/** A name, or none: empty text is none (animation-name; a name's spaces are kept). */
export const nameType: ValueType<string | null> = {
  kind: 'text',
  parse: (text) => (text === '' ? null : text),
  accept: (value, name) => (value === null || value === undefined ? null : checkString(value, name) || null),
  format: (value) => value ?? '',
};

/** A URL, or none: blank text is none (src, poster, environment-image). */
export const urlType: ValueType<string | null> = {
  kind: 'text',
  parse: (text) => text.trim() || null,
  accept: (value, name) => checkString(value, name).trim() || null,
  format: (value) => value ?? '',
};

/** A CSS colour as given, and its sRGB red, green, blue and alpha in 0..1. */
export interface GivenColor {
  readonly text: string;
  readonly rgba: readonly [number, number, number, number];
}

/** Any CSS colour (sun-color), kept with its text (what the property reads). */
export const colorType: ValueType<GivenColor> = {
  kind: 'text',
  parse: (text, name) => ({ text, rgba: parseCSSColor(text, name) }),
  accept: (value, name) => colorType.parse(checkString(value, name), name),
  format: (value) => value.text,
};

/** Polygon corners, "x y, x y, …", or pairs / a flat list from script, as a flat list (the mirror checks the polygon). */
export const pointsType: ValueType<Float64Array> = {
  kind: 'points',
  parse: (text) => parsePointsText(text),
  accept: (value, name) => (typeof value === 'string' ? parsePointsText(value) : checkPointList(value as PointList, name, Number.MAX_SAFE_INTEGER)),
  format: (value) => {
    const pairs: string[] = [];
    for (let i = 0; i < value.length; i += 2) pairs.push(`${value[i]} ${value[i + 1]}`);
    return pairs.join(', ');
  },
};
