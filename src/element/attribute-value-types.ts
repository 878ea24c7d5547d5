import { PlanarMirrorError } from '../errors.js';
import { MAX_CAMERA_DISTANCE } from '../limits.js';
import { parseCSSColor } from '../text/css-color.js';
import { parseNumberInRange } from '../text/attribute-parsers.js';
import { quoteText } from '../text/quote-text.js';
import { checkString } from '../text/typed-checks.js';
import { describeValue } from '../text/value-text.js';
import { listType, numberType, type ValueType } from './attribute-types.js';

// The value types of the element's attributes that are more than a number, a word or a list:
// each parses its text once and checks a script's typed value without turning it into text.

/** Three numbers within float32's range (the GPU's), e.g. camera-target="0 0.5 0". */
export const vector3Type = listType(3, (values, name) => {
  if (!values.every((v) => Number.isFinite(Math.fround(v)))) {
    throw new PlanarMirrorError(`${name} ${describeValue(values)}: each number must be within ±3.4e38 (float32)`);
  }
  return values as [number, number, number];
});

/** A direction: three numbers, not the zero vector (sun-direction). */
export const directionType = listType(3, (values, name) => {
  const v = vector3Type.accept(values, name);
  if (Math.hypot(v[0], v[1], v[2]) < 1e-8) throw new PlanarMirrorError(`${name} ${describeValue(values)} must not be the zero vector`);
  return v;
});

/** camera-orbit: azimuth (degrees), elevation (degrees, -89..89), distance (above 0, at most MAX_CAMERA_DISTANCE). */
export const orbitType = listType(3, (values, name) => {
  const [azimuth, elevation, distance] = values;
  if (elevation < -89 || elevation > 89) throw new PlanarMirrorError(`${name} ${describeValue(values)}: elevation must be from -89 to 89 degrees`);
  if (distance <= 0 || distance > MAX_CAMERA_DISTANCE) {
    throw new PlanarMirrorError(`${name} ${describeValue(values)}: distance must be above 0 and at most ${MAX_CAMERA_DISTANCE}`);
  }
  return [azimuth, elevation, distance] as [number, number, number];
});

/** The shadow map's size: a power of two from 128 to 4096. */
export const shadowMapSizeType: ValueType<number> = (() => {
  const whole = numberType(128, 4096, true);
  const check = (value: number, name: string): number => {
    if ((value & (value - 1)) !== 0) throw new PlanarMirrorError(`${name} ${value} must be a power of two (256, 512, 1024, 2048...)`);
    return value;
  };
  return { ...whole, parse: (text, name) => check(whole.parse(text, name), name), accept: (value, name) => check(whole.accept(value, name), name) };
})();

/** The background as given, and what it asks of the renderer. */
export interface Background {
  readonly text: string;
  /** The clear colour: sRGB, premultiplied by its alpha ((0, 0, 0, 0) transparent). */
  readonly clearColor: readonly [number, number, number, number];
  /** background="environment": the environment behind everything. */
  readonly sky: boolean;
}

/** `transparent`, `environment` or any CSS colour. */
export const backgroundType: ValueType<Background> = {
  kind: 'text',
  parse(text, name) {
    const word = text.trim().toLowerCase();
    // The sky covers every pixel; under it, an opaque black.
    if (word === 'environment') return { text, clearColor: [0, 0, 0, 1], sky: true };
    const [r, g, b, a] = word === 'transparent' ? [0, 0, 0, 0] : parseBackground(text, name);
    return { text, clearColor: [r * a, g * a, b * a, a], sky: false };
  },
  accept: (value, name) => backgroundType.parse(checkString(value, name), name),
  format: (value) => value.text,
};

function parseBackground(text: string, name: string): [number, number, number, number] {
  try {
    return parseCSSColor(text, name);
  } catch {
    throw new PlanarMirrorError(`${name} ${quoteText(text)} is not a CSS colour, "transparent" or "environment"`);
  }
}

/** Orbit limits as given, and each entry's number (null: `auto`). */
export interface OrbitLimits {
  readonly text: string;
  readonly values: readonly [number | null, number | null, number | null];
}

/** The range each entry of an orbit limit may take: azimuth any, elevation -89..89, distance 0.01..MAX_CAMERA_DISTANCE. */
const LIMIT_RANGES: readonly (readonly [number, number])[] = [[-Infinity, Infinity], [-89, 89], [0.01, MAX_CAMERA_DISTANCE]];

/** min-camera-orbit / max-camera-orbit: "azimuth elevation distance", each a number or `auto`. */
export const orbitLimitsType: ValueType<OrbitLimits> = {
  kind: 'text',
  parse(text, name) {
    const words = text.trim().split(/[\s,]+/);
    if (words.length !== 3) throw new PlanarMirrorError(`${name} ${quoteText(text)} must be three values, azimuth elevation distance, each a number or auto`);
    const values = words.map((word, i) => (word.toLowerCase() === 'auto' ? null : parseNumberInRange(word, name, LIMIT_RANGES[i][0], LIMIT_RANGES[i][1])));
    return { text, values: values as [number | null, number | null, number | null] };
  },
  accept: (value, name) => orbitLimitsType.parse(checkString(value, name), name),
  format: (value) => value.text,
};
