import { PlanarMirrorError } from '../errors.js';
import { describeValue } from './value-text.js';

// Checks of typed script values (a Mirror's options, a property set from script): numbers,
// lists, words and switches as values, never as text. Each returns the value (copied where it
// is a list) or throws a PlanarMirrorError naming `name`, the value (described, at most about
// 120 characters) and what is allowed. None reads an array-like past the length it must have:
// `{ length: 2 ** 32 }` is refused by its length alone.

/** A finite number from `min` to `max` (a whole one when `integer`). */
export function checkNumber(value: unknown, name: string, min = -Infinity, max = Infinity, integer = false): number {
  if (typeof value !== 'number' || !Number.isFinite(value)) throw new PlanarMirrorError(`${name} must be a finite number, got ${describeValue(value)}`);
  if (value < min || value > max) throw new PlanarMirrorError(`${name} ${value} must be from ${min} to ${max}`);
  if (integer && !Number.isInteger(value)) throw new PlanarMirrorError(`${name} ${value} must be a whole number`);
  return value;
}

/** Exactly `count` finite numbers from an array-like (array, typed array, gl-matrix vector), copied. */
export function checkList(value: unknown, count: number, name: string): number[] {
  const length = typeof value === 'object' && value !== null ? (value as { length?: unknown }).length : undefined;
  if (typeof length !== 'number') throw new PlanarMirrorError(`${name} must be ${count} numbers, got ${describeValue(value)}`);
  if (length !== count) throw new PlanarMirrorError(`${name} ${describeValue(value)} must have ${count} numbers, got ${length}`);
  const out: number[] = [];
  for (let i = 0; i < count; i++) {
    const item = (value as ArrayLike<unknown>)[i];
    if (typeof item !== 'number' || !Number.isFinite(item)) throw new PlanarMirrorError(`${name}[${i}] is ${describeValue(item)}, not a finite number`);
    out.push(item);
  }
  return out;
}

/** One of `choices`, exactly as written (a typed value is not trimmed or lower-cased: that is text's business). */
export function checkChoice<T extends string>(value: unknown, name: string, choices: readonly T[]): T {
  if (typeof value === 'string' && (choices as readonly string[]).includes(value)) return value as T;
  throw new PlanarMirrorError(`${name} ${describeValue(value)} is not one of ${choices.map((c) => JSON.stringify(c)).join(', ')}`);
}

/** `true` or `false`, nothing else (`'off'` and `1` are not booleans). */
export function checkBoolean(value: unknown, name: string): boolean {
  if (typeof value === 'boolean') return value;
  throw new PlanarMirrorError(`${name} must be true or false, got ${describeValue(value)}`);
}

/** A string (free text, a URL, a CSS colour: what it means is its reader's). */
export function checkString(value: unknown, name: string): string {
  if (typeof value === 'string') return value;
  throw new PlanarMirrorError(`${name} must be a string, got ${describeValue(value)}`);
}

/** The ways a list of 2D points may be given: `[[x, y], …]` or flat `[x0, y0, x1, y1, …]`. */
export type PointList = readonly (readonly [number, number])[] | readonly number[];

/**
 * Points given as pairs or a flat list, as one flat Float64Array `[x0, y0, x1, y1, …]`, at most
 * `maxPoints` (checked from the length before anything is read).
 */
export function checkPointList(value: unknown, name: string, maxPoints: number): Float64Array {
  const length = typeof value === 'object' && value !== null ? (value as { length?: unknown }).length : undefined;
  if (typeof length !== 'number' || !Number.isInteger(length) || length < 0) {
    throw new PlanarMirrorError(`${name} must be [[x, y], …] or [x0, y0, x1, y1, …], got ${describeValue(value)}`);
  }
  const items = value as ArrayLike<unknown>;
  const pairs = length > 0 && typeof items[0] === 'object' && items[0] !== null;
  const count = pairs ? length : length / 2;
  if (count > maxPoints || !Number.isInteger(count)) {
    throw new PlanarMirrorError(`${name} ${describeValue(value)}: ${pairs ? `${length} points` : `${length} numbers`}; at most ${maxPoints} points of two numbers are allowed`);
  }
  const out = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) {
    const [x, y] = pairs ? checkList(items[i], 2, `${name}[${i}]`) : [items[2 * i], items[2 * i + 1]];
    out[2 * i] = checkNumber(x, `${name}[${pairs ? i : 2 * i}]`);
    out[2 * i + 1] = checkNumber(y, `${name}[${pairs ? i : 2 * i + 1}]`);
  }
  return out;
}
