import { PlanarMirrorError } from '../errors.js';
import { parseUnitTerms, termDegrees, termLength, type UnitTerm } from '../text/css-units.js';
import { quoteText } from '../text/quote-text.js';
import { checkString } from '../text/typed-checks.js';
import type { ValueType } from './attribute-types.js';

/** How one term is read: its unit's name, examples for messages, and the reading (null: `auto`). */
interface TermReading {
  readonly unit: string;
  readonly what: string;
  readonly examples: string;
  read(term: UnitTerm, name: string): number | null;
}

const ANGLE: TermReading = { unit: 'deg', what: 'angle', examples: '30deg, 0.5rad or degrees', read: (term, name) => termDegrees(term, name, 'deg') };
const LENGTH: TermReading = { unit: 'm', what: 'length', examples: '1.5m, 150cm, 1500mm or metres', read: (term, name) => termLength(term, name, false)?.value ?? null };

/**
 * One value in model-viewer's syntax, from `min` to `max` in `reading`'s unit, or null for
 * `auto` where `allowAuto`; script may give the number.
 */
function singleTermType(reading: TermReading, min: number, max: number, allowAuto: boolean): ValueType<number | null> {
  const check = (value: number, name: string, given: string): number => {
    if (!(value >= min && value <= max)) throw new PlanarMirrorError(`${name} ${given} must be from ${min}${reading.unit} to ${max}${reading.unit}`);
    return value;
  };
  const type: ValueType<number | null> = {
    kind: 'number',
    min,
    max,
    input: 'number | string',
    parse(text, name) {
      const terms = parseUnitTerms(text, name);
      const one = `one ${reading.what} (${reading.examples}${allowAuto ? ', or auto' : ''})`;
      if (terms.length !== 1) throw new PlanarMirrorError(`${name} ${quoteText(text)} must be ${one}`);
      const value = reading.read(terms[0], name);
      if (value === null) {
        if (!allowAuto) throw new PlanarMirrorError(`${name} ${quoteText(text)} must be ${one}`);
        return null;
      }
      return check(value, name, quoteText(text));
    },
    accept: (value, name) => (typeof value === 'number' ? check(value, name, String(value)) : type.parse(checkString(value, name), name)),
    format: (value) => (value === null ? 'auto' : `${value}${reading.unit}`),
  };
  return type;
}

/** An angle in degrees, or null for `auto`: field-of-view, min/max-field-of-view, rotation-per-second. */
export function angleType(min: number, max: number, allowAuto: boolean): ValueType<number | null> {
  return singleTermType(ANGLE, min, max, allowAuto);
}

/** A length in metres (skybox-height="1.5m", "150cm", "1500mm" or metres); never null (no `auto`). */
export function lengthType(min: number, max: number): ValueType<number | null> {
  return singleTermType(LENGTH, min, max, false);
}
