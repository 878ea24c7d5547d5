import { PlanarMirrorError } from '../errors.js';
import { parseDecimal } from './decimal-syntax.js';
import { quoteText } from './quote-text.js';

// model-viewer's value syntax (its CSS-like terms: `30deg`, `0.5rad`, `1.5m`, `20cm`, `105%`,
// `auto`), read once at the attribute boundary. Angles come out in degrees, lengths in metres
// (the scene's units: glTF's metre), a percentage as a fraction (105% → 1.05). A term with no
// unit is returned with unit null: the caller decides what a bare number means (in model-viewer's
// form it is radians for an angle and metres for a length, as model-viewer reads it).

/** One term of a value: a number with its unit (null: none given), or `auto`. */
export type UnitTerm =
  | { readonly kind: 'number'; readonly value: number; readonly unit: 'deg' | 'rad' | 'm' | '%' | null }
  | { readonly kind: 'auto' };

const AUTO: UnitTerm = Object.freeze({ kind: 'auto' });
const DEG_PER_RAD = 180 / Math.PI;

/** The units a term may carry, and what each multiplies its number by (to degrees, metres, fractions). */
const UNITS: readonly { readonly suffix: string; readonly unit: 'deg' | 'rad' | 'm' | '%'; readonly scale: number }[] = [
  { suffix: 'deg', unit: 'deg', scale: 1 },
  { suffix: 'rad', unit: 'rad', scale: 1 },
  { suffix: 'mm', unit: 'm', scale: 1e-3 },
  { suffix: 'cm', unit: 'm', scale: 1e-2 },
  { suffix: 'm', unit: 'm', scale: 1 },
  { suffix: '%', unit: '%', scale: 1e-2 },
];

/** The most terms a value has (camera-orbit's three); longer text is refused before it is split. */
const MAX_TERMS = 3;

/**
 * Splits `text` into its terms (spaces or commas between them) and reads each: a plain decimal
 * with an optional unit, or `auto` (any case). At most {@link MAX_TERMS} terms.
 *
 * @throws PlanarMirrorError naming `name`, the value and what is allowed
 */
export function parseUnitTerms(text: string, name: string): UnitTerm[] {
  const words = text.trim().split(/[\s,]+/, MAX_TERMS + 1);
  if (words.length > MAX_TERMS || words[0] === '') {
    throw new PlanarMirrorError(`${name} ${quoteText(text)} must be one to ${MAX_TERMS} values (numbers with deg, rad, m, cm, mm or %, or auto)`);
  }
  return words.map((word) => parseUnitTerm(word, name, text));
}

function parseUnitTerm(word: string, name: string, text: string): UnitTerm {
  const lower = word.toLowerCase();
  if (lower === 'auto') return AUTO;
  for (const { suffix, unit, scale } of UNITS) {
    if (!lower.endsWith(suffix)) continue;
    const value = parseDecimal(lower, 0, lower.length - suffix.length);
    if (Number.isFinite(value)) return { kind: 'number', value: value * scale, unit };
    break;
  }
  const value = parseDecimal(lower);
  if (Number.isFinite(value)) return { kind: 'number', value, unit: null };
  throw new PlanarMirrorError(`${name} ${quoteText(text)}: ${quoteText(word)} is not a number with deg, rad, m, cm, mm or %, nor auto (calc() and env() are not supported)`);
}

/**
 * Whether any term carries a unit: the value is in model-viewer's form, not our plain numbers.
 * `auto` alone decides nothing (both forms take it: "auto auto auto" means the same in each).
 */
export function hasUnits(terms: readonly UnitTerm[]): boolean {
  return terms.some((term) => term.kind === 'number' && term.unit !== null);
}

/** Whether any term is `auto`. */
export function hasAuto(terms: readonly UnitTerm[]): boolean {
  return terms.some((term) => term.kind === 'auto');
}

/**
 * An angle term in degrees (null: `auto`); a bare number is read as `bare` says (model-viewer's
 * form: radians; our plain form: degrees).
 *
 * @throws PlanarMirrorError for a length or a percentage
 */
export function termDegrees(term: UnitTerm, name: string, bare: 'deg' | 'rad'): number | null {
  if (term.kind === 'auto') return null;
  const unit = term.unit ?? bare;
  if (unit === 'deg') return term.value;
  if (unit === 'rad') return term.value * DEG_PER_RAD;
  throw new PlanarMirrorError(`${name}: ${formatTerm(term)} is not an angle (use deg or rad)`);
}

/** A length term: metres, or a fraction of a reference (`%`); null: `auto`. A bare number is metres. */
export type LengthValue = { readonly value: number; readonly relative: boolean } | null;

/**
 * A length term (null: `auto`): metres (m, cm, mm, or a bare number) or, where `relativeOK`, a
 * percentage as a fraction (relative).
 *
 * @throws PlanarMirrorError for an angle, or a percentage where none is allowed
 */
export function termLength(term: UnitTerm, name: string, relativeOK: boolean): LengthValue {
  if (term.kind === 'auto') return null;
  if (term.unit === 'deg' || term.unit === 'rad') throw new PlanarMirrorError(`${name}: ${formatTerm(term)} is not a length (use m, cm, mm${relativeOK ? ' or %' : ''})`);
  if (term.unit === '%' && !relativeOK) throw new PlanarMirrorError(`${name}: ${formatTerm(term)}: a percentage is not allowed here (use m, cm or mm)`);
  return { value: term.value, relative: term.unit === '%' };
}

function formatTerm(term: UnitTerm): string {
  if (term.kind === 'auto') return 'auto';
  return term.unit === '%' ? `${term.value * 100}%` : `${term.value}${term.unit ?? ''}`;
}

/**
 * Three lengths in metres, "0.1m 20cm 0" (model-viewer's data-position; a bare number is metres):
 * a hotspot's position, or its normal (which is a direction, read the same way).
 *
 * @throws PlanarMirrorError for anything but three finite lengths
 */
export function parseLengthTriple(text: string, name: string): [number, number, number] {
  const terms = parseUnitTerms(text, name);
  const values = terms.map((term) => termLength(term, name, false)?.value ?? NaN);
  if (values.length !== 3 || !values.every(Number.isFinite)) throw new PlanarMirrorError(`${name} ${quoteText(text)} must be three lengths x y z (numbers, m, cm or mm)`);
  return values as [number, number, number];
}
