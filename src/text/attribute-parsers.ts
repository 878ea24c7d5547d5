import { PlanarMirrorError } from '../errors.js';
import { MAX_CAMERA_DISTANCE } from '../limits.js';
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

const TRUE_WORDS = ['', 'true', 'on', 'yes', '1'];
const FALSE_WORDS = ['false', 'off', 'no', '0', 'none'];

/** An on/off attribute whose presence means on: shadows, shadows="off". */
export function parseSwitch(text: string, attribute: string): boolean {
  const word = text.trim().toLowerCase();
  if (TRUE_WORDS.includes(word)) return true;
  if (FALSE_WORDS.includes(word)) return false;
  throw new PlanarMirrorError(`${attribute} ${quoteText(text)} must be on/off (or true/false)`);
}

/** A whole number from `min` to `max`. */
export function parseInteger(text: string, attribute: string, min: number, max: number): number {
  const value = parseNumberInRange(text, attribute, min, max);
  if (!Number.isInteger(value)) throw new PlanarMirrorError(`${attribute} ${quoteText(text)} must be a whole number`);
  return value;
}

/** A power of two from 128 to 4096: the shadow map's size. */
export function parseShadowMapSize(text: string, attribute: string): number {
  const value = parseInteger(text, attribute, 128, 4096);
  if ((value & (value - 1)) !== 0) {
    throw new PlanarMirrorError(`${attribute} ${quoteText(text)} must be a power of two (256, 512, 1024, 2048...)`);
  }
  return value;
}

/** Three numbers, e.g. camera-target="0 0.5 0"; each within float32's range (the GPU's). */
export function parseVector3(text: string, attribute: string): [number, number, number] {
  const [x, y, z] = parseNumberList(text, 3, attribute);
  if (!Number.isFinite(Math.fround(x)) || !Number.isFinite(Math.fround(y)) || !Number.isFinite(Math.fround(z))) {
    throw new PlanarMirrorError(`${attribute} ${quoteText(text)}: each number must be within ±3.4e38 (float32)`);
  }
  return [x, y, z];
}

/** A non-zero direction, e.g. up="0 1 0". */
export function parseDirection(text: string, attribute: string): [number, number, number] {
  const v = parseVector3(text, attribute);
  if (Math.hypot(v[0], v[1], v[2]) < 1e-8) {
    throw new PlanarMirrorError(`${attribute} ${quoteText(text)} must not be the zero vector`);
  }
  return v;
}

/** camera-orbit="azimuth elevation distance": degrees, degrees (-89..89), units (> 0). */
export function parseCameraOrbit(text: string, attribute: string): [number, number, number] {
  const [azimuth, elevation, distance] = parseNumberList(text, 3, attribute);
  if (elevation < -89 || elevation > 89) {
    throw new PlanarMirrorError(`${attribute} ${quoteText(text)}: elevation must be from -89 to 89 degrees`);
  }
  if (distance <= 0 || distance > MAX_CAMERA_DISTANCE) {
    throw new PlanarMirrorError(`${attribute} ${quoteText(text)}: distance must be above 0 and at most ${MAX_CAMERA_DISTANCE}`);
  }
  return [azimuth, elevation, distance];
}
