import { PlanarMirrorError } from '../errors.js';

/** Throws unless `value` is a finite number > 0. `where` names the function and argument. */
export function requirePositiveFinite(where: string, name: string, value: number): number {
  if (typeof value !== 'number' || !Number.isFinite(value) || value <= 0) {
    throw new PlanarMirrorError(`${where}: ${name} must be a positive finite number, got ${describe(value)}.`);
  }
  return value;
}

/** Throws unless `value` is an integer in [min, max]. */
export function requireIntegerInRange(where: string, name: string, value: number, min: number, max: number): number {
  if (typeof value !== 'number' || !Number.isInteger(value) || value < min || value > max) {
    throw new PlanarMirrorError(`${where}: ${name} must be an integer from ${min} to ${max}, got ${describe(value)}.`);
  }
  return value;
}

/** A value as it should appear in an error message: strings quoted, everything else as String(). */
export function describe(value: unknown): string {
  return typeof value === 'string' ? JSON.stringify(value) : String(value);
}
