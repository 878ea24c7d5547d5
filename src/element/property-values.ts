import { pointsValueText } from '../text/points-text.js';
import { listValueText, numberValueText, stringValueText, switchValueText } from '../text/value-text.js';

/** How a typed property's value becomes its attribute's text (then parsed by the attribute's parser). */
type Converter = (value: unknown, name: string) => string | null;

const list =
  (count: number): Converter =>
  (value, name) =>
    listValueText(value, count, name);

/**
 * Each property's converter, by attribute name. Lists take an array-like of numbers or the
 * attribute's text; numbers a number or text; switches a boolean or text read as the
 * attribute's (so `'off'` and `'false'` are off, as in markup); words and `alt` a string.
 * null and undefined restore the default, as removing the attribute does.
 */
const CONVERTERS: Readonly<Record<string, Converter>> = {
  plane: list(4),
  size: list(2),
  up: list(3),
  center: list(3),
  'camera-orbit': list(3),
  'camera-target': list(3),
  points: pointsValueText,
  alpha: numberValueText,
  recursion: numberValueText,
  'shadow-map-size': numberValueText,
  time: numberValueText,
  fresnel: switchValueText,
  shadows: switchValueText,
  paused: switchValueText,
  'camera-controls': switchValueText,
  clipping: stringValueText,
  shape: stringValueText,
  masking: stringValueText,
  preset: stringValueText,
  alt: stringValueText,
  background: stringValueText,
  'sun-color': stringValueText,
  exposure: numberValueText,
  'environment-intensity': numberValueText,
  'environment-image': stringValueText,
  'sun-intensity': numberValueText,
  'shadow-intensity': numberValueText,
  'sun-direction': list(3),
};

/**
 * The attribute text a property value stands for, or null for "restore the default".
 *
 * @throws PlanarMirrorError for a value of the wrong type (e.g. `plane = 5`, `shadows = 1`)
 */
export function propertyText(attribute: string, value: unknown): string | null {
  const convert = CONVERTERS[attribute] ?? stringValueText;
  return convert(value, attribute);
}
