import { PlanarMirrorError } from '../errors.js';
import { pointsValueText } from '../text/points-text.js';
import { describeValue, listValueText, numberValueText, stringValueText } from '../text/value-text.js';
import type { AttributeSpec } from './attribute-spec.js';
import { PLANAR_MIRROR_ATTRIBUTE_SPECS } from './attribute-table.js';

/**
 * A boolean property: `true` is the attribute present (''), `false` absent (null), as HTML's
 * boolean attributes. Nothing else is a boolean: `'off'` or `1` is refused, not read as truthy.
 */
function booleanValueText(value: unknown, name: string): string | null {
  if (value === null || value === undefined || value === false) return null;
  if (value === true) return '';
  throw new PlanarMirrorError(`${name} must be true or false, got ${describeValue(value)}`);
}

/**
 * The attribute text a property value of `spec` stands for, or null for "the attribute absent"
 * (its default). Lists take an array-like of numbers or the attribute's text; numbers a number
 * or text; booleans true / false; words, URLs, colours and `alt` a string.
 *
 * @throws PlanarMirrorError for a value of the wrong type (e.g. `plane = 5`, `paused = 'off'`)
 */
export function specValueText(spec: AttributeSpec, value: unknown): string | null {
  const name = spec.name;
  switch (spec.kind) {
    case 'list':
      return listValueText(value, spec.count ?? 0, name);
    case 'number':
      return numberValueText(value, name);
    case 'boolean':
      return booleanValueText(value, name);
    case 'points':
      return pointsValueText(value, name);
    case 'choice':
    case 'text':
      return stringValueText(value, name);
  }
}

/** {@link specValueText} for `<planar-mirror>`'s attribute `attribute` (tests, the playground). */
export function propertyText(attribute: string, value: unknown): string | null {
  const spec = PLANAR_MIRROR_ATTRIBUTE_SPECS.find((s) => s.name === attribute);
  if (!spec) throw new PlanarMirrorError(`no attribute ${describeValue(attribute)}`);
  return specValueText(spec, value);
}
