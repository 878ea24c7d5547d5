import { PlanarMirrorError } from '../errors.js';
import { parseUnitTerms, termLength } from '../text/css-units.js';
import { quoteText } from '../text/quote-text.js';
import { checkString } from '../text/typed-checks.js';
import type { ValueType } from './attribute-types.js';

/**
 * One length in metres from `min` to `max`, in model-viewer's syntax (skybox-height="1.5m",
 * "150cm", "1500mm", or a bare number of metres); script may give the number.
 */
export function lengthType(min: number, max: number): ValueType<number> {
  const check = (metres: number, name: string, given: string): number => {
    if (!(metres >= min && metres <= max)) throw new PlanarMirrorError(`${name} ${given} must be a length from ${min}m to ${max}m`);
    return metres;
  };
  const type: ValueType<number> = {
    kind: 'number',
    min,
    max,
    input: 'number | string',
    parse(text, name) {
      const terms = parseUnitTerms(text, name);
      const length = terms.length === 1 ? termLength(terms[0], name, false) : null;
      if (length === null) throw new PlanarMirrorError(`${name} ${quoteText(text)} must be one length (1.5m, 150cm, 1500mm or metres)`);
      return check(length.value, name, quoteText(text));
    },
    accept: (value, name) => (typeof value === 'number' ? check(value, name, String(value)) : type.parse(checkString(value, name), name)),
    format: (value) => `${value}m`,
  };
  return type;
}
