import { PlanarMirrorError } from '../errors.js';
import { parseCSSColor } from '../text/css-color.js';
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
