import { PlanarMirrorError } from '../errors.js';
import { MAX_CAMERA_DISTANCE } from '../limits.js';
import { hasAuto, hasUnits, parseUnitTerms, termDegrees, termLength, type LengthValue, type UnitTerm } from '../text/css-units.js';
import { parseNumberInRange } from '../text/attribute-parsers.js';
import { parseNumberList } from '../text/number-list.js';
import { quoteText } from '../text/quote-text.js';
import { checkList, checkString } from '../text/typed-checks.js';
import { describeValue } from '../text/value-text.js';
import type { ValueType } from './attribute-types.js';

// The camera's attributes in both of their forms. Our plain form is numbers only: camera-orbit
// "azimuth elevation distance" in degrees, degrees above the horizon and units. model-viewer's
// form is told apart by its units: as soon as one term carries deg, rad, m, cm, mm or %, or is
// `auto`, the whole value is read as model-viewer reads it: theta, then phi, the polar angle
// from +Y (elevation = 90° − phi), then the radius; a bare number in it is radians or metres.
// `%` is of the framed distance (the camera's default with no camera-orbit, which frames the
// model and its reflection). Everything becomes degrees and units here, once.

/** The elevation the camera may take, degrees either side of the horizon (the orbit's poles are excluded). */
export const MAX_ELEVATION = 89;

/** A camera-orbit: each entry null where it is `auto` (the default orbit's). */
export interface CameraOrbitValue {
  /** Degrees about +Y from +Z (model-viewer's theta). */
  readonly azimuth: number | null;
  /** Degrees above the horizon (90° − model-viewer's phi), within ±{@link MAX_ELEVATION}. */
  readonly elevation: number | null;
  /** Units, or (relative) a fraction of the framed distance. */
  readonly distance: LengthValue;
}

function checkDistance(distance: LengthValue, name: string, given: string): LengthValue {
  if (distance === null) return null;
  if (!(distance.value > 0) || (!distance.relative && distance.value > MAX_CAMERA_DISTANCE) || distance.value > 1e6) {
    throw new PlanarMirrorError(`${name} ${given}: distance must be above 0 and at most ${MAX_CAMERA_DISTANCE}`);
  }
  return distance;
}

/** The plain form's three numbers: azimuth, elevation (±89), distance (0..MAX_CAMERA_DISTANCE]. */
function plainOrbit(values: readonly number[], name: string): CameraOrbitValue {
  const [azimuth, elevation, distance] = values;
  if (!Number.isFinite(azimuth)) throw new PlanarMirrorError(`${name} ${describeValue(values)}: azimuth must be finite`);
  if (!(elevation >= -MAX_ELEVATION && elevation <= MAX_ELEVATION)) {
    throw new PlanarMirrorError(`${name} ${describeValue(values)}: elevation must be from -${MAX_ELEVATION} to ${MAX_ELEVATION} degrees (model-viewer's polar angle needs a unit: 75deg)`);
  }
  checkDistance({ value: distance, relative: false }, name, describeValue(values));
  return { azimuth, elevation, distance: { value: distance, relative: false } };
}

/** model-viewer's polar angle (degrees from +Y) as our elevation, within the orbit's range. */
export function elevationFromPolar(phiDegrees: number): number {
  return Math.max(-MAX_ELEVATION, Math.min(MAX_ELEVATION, 90 - phiDegrees));
}

/**
 * Terms with units (model-viewer's form): theta, phi (polar; a bare number is radians), radius
 * (a bare number is metres; % of the framed distance). Missing terms are `auto`.
 */
function polarTerms(terms: readonly UnitTerm[], name: string, text: string): CameraOrbitValue {
  const theta = terms[0] ? termDegrees(terms[0], name, 'rad') : null;
  const phi = terms[1] ? termDegrees(terms[1], name, 'rad') : null;
  if (theta !== null && !Number.isFinite(theta)) throw new PlanarMirrorError(`${name} ${quoteText(text)}: theta must be finite`);
  if (phi !== null && !(phi >= -360 && phi <= 360)) throw new PlanarMirrorError(`${name} ${quoteText(text)}: phi must be from 0deg to 180deg`);
  const distance = checkDistance(terms[2] ? termLength(terms[2], name, true) : null, name, quoteText(text));
  return { azimuth: theta, elevation: phi === null ? null : elevationFromPolar(phi), distance };
}

/** The plain form with `auto` entries: three terms, numbers as degrees, degrees of elevation and units. */
function plainTermsWithAuto(terms: readonly UnitTerm[], name: string, text: string): CameraOrbitValue {
  if (terms.length !== 3) throw new PlanarMirrorError(`${name} ${quoteText(text)} must be three values, azimuth elevation distance, each a number or auto`);
  const [a, e, d] = terms.map((term) => (term.kind === 'auto' ? null : term.value));
  if (e !== null && !(e >= -MAX_ELEVATION && e <= MAX_ELEVATION)) {
    throw new PlanarMirrorError(`${name} ${quoteText(text)}: elevation must be from -${MAX_ELEVATION} to ${MAX_ELEVATION} degrees (model-viewer's polar angle needs a unit: 75deg)`);
  }
  return { azimuth: a, elevation: e, distance: checkDistance(d === null ? null : { value: d, relative: false }, name, quoteText(text)) };
}

/**
 * camera-orbit: "30 25 9" (azimuth, elevation, distance: degrees, degrees above the horizon,
 * units; any may be `auto`) or model-viewer's "0deg 75deg 105%" (theta, phi the polar angle,
 * radius; any `auto`, missing terms auto), told apart by the units: one term with a unit makes
 * the value model-viewer's. From script also [azimuth, elevation, distance]. A phi beyond the
 * orbit's range (1deg..179deg) is held at ±89° elevation, as model-viewer holds it within its limits.
 */
export const cameraOrbitType: ValueType<CameraOrbitValue> = {
  kind: 'list',
  count: 3,
  parse(text, name) {
    const terms = parseUnitTerms(text, name);
    if (hasUnits(terms)) return polarTerms(terms, name, text);
    if (hasAuto(terms)) return plainTermsWithAuto(terms, name, text);
    return plainOrbit(parseNumberList(text, 3, name), name);
  },
  accept: (value, name) => (typeof value === 'string' ? cameraOrbitType.parse(value, name) : plainOrbit(checkList(value, 3, name), name)),
  format: (value) => [value.azimuth ?? 'auto', value.elevation ?? 'auto', value.distance === null ? 'auto' : value.distance.value].join(' '),
};

/** camera-target: each coordinate in units (null: `auto`, the framed target's). */
export type CameraTargetValue = readonly [number | null, number | null, number | null];

function finiteTarget(values: readonly (number | null)[], name: string): CameraTargetValue {
  for (const v of values) {
    if (v !== null && !Number.isFinite(Math.fround(v))) throw new PlanarMirrorError(`${name} ${describeValue(values)}: each number must be within ±3.4e38 (float32)`);
  }
  return values as unknown as CameraTargetValue;
}

/** camera-target: "0 0.5 0" (units), or model-viewer's "0m 1.5m auto" (m, cm, mm; auto: the framed target's coordinate). */
export const cameraTargetType: ValueType<CameraTargetValue> = {
  kind: 'list',
  count: 3,
  parse(text, name) {
    const terms = parseUnitTerms(text, name);
    if (!hasUnits(terms) && !hasAuto(terms)) return finiteTarget(parseNumberList(text, 3, name), name);
    if (terms.length !== 3) throw new PlanarMirrorError(`${name} ${quoteText(text)} must be three values, x y z (m, cm, mm or auto)`);
    return finiteTarget(terms.map((term) => termLength(term, name, false)?.value ?? null), name);
  },
  accept: (value, name) => (typeof value === 'string' ? cameraTargetType.parse(value, name) : finiteTarget(checkList(value, 3, name), name)),
  format: (value) => value.map((v) => v ?? 'auto').join(' '),
};

/** min-camera-orbit / max-camera-orbit as given: each entry null where `auto`. */
export interface OrbitLimits {
  readonly text: string;
  readonly azimuth: number | null;
  /** Degrees above the horizon; in model-viewer's form a phi bound, which bounds the other side of the elevation. */
  readonly elevation: number | null;
  /** Whether the entries came in model-viewer's form (a minimum phi is a maximum elevation). */
  readonly polar: boolean;
  readonly distance: LengthValue;
}

/** The range a plain limit's entry may take: azimuth any, elevation ±89, distance 0.01..MAX_CAMERA_DISTANCE. */
const LIMIT_RANGES: readonly (readonly [number, number])[] = [[-Infinity, Infinity], [-MAX_ELEVATION, MAX_ELEVATION], [0.01, MAX_CAMERA_DISTANCE]];

function plainLimits(text: string, name: string): OrbitLimits {
  const words = text.trim().split(/[\s,]+/);
  if (words.length !== 3) throw new PlanarMirrorError(`${name} ${quoteText(text)} must be three values, azimuth elevation distance, each a number or auto`);
  const values = words.map((word, i) => (word.toLowerCase() === 'auto' ? null : parseNumberInRange(word, name, LIMIT_RANGES[i][0], LIMIT_RANGES[i][1])));
  const distance = values[2] === null ? null : { value: values[2], relative: false };
  return { text, azimuth: values[0], elevation: values[1], polar: false, distance };
}

/**
 * min-camera-orbit / max-camera-orbit: "azimuth elevation distance", numbers (degrees, degrees,
 * units), or model-viewer's "auto 30deg 80%" (theta, phi, radius, any `auto`).
 */
export const orbitLimitsType: ValueType<OrbitLimits> = {
  kind: 'text',
  parse(text, name) {
    const terms = parseUnitTerms(text, name);
    if (!hasUnits(terms)) return plainLimits(text, name);
    const orbit = polarTerms(terms, name, text);
    return { text, azimuth: orbit.azimuth, elevation: orbit.elevation, polar: true, distance: orbit.distance };
  },
  accept: (value, name) => orbitLimitsType.parse(checkString(value, name), name),
  format: (value) => value.text,
};

/** The narrowest and widest field of view, degrees. */
export const FIELD_OF_VIEW_RANGE: readonly [number, number] = [1, 170];

