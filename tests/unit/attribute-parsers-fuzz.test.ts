import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  parseCameraOrbit,
  parseChoice,
  parseDirection,
  parseInteger,
  parseNumberInRange,
  parseShadowMapSize,
  parseSwitch,
  parseVector3,
} from '../../src/text/attribute-parsers';
import { applyMirrorAttribute, MIRROR_ATTRIBUTES } from '../../src/element/mirror-attributes';
import { PlanarMirrorError } from '../../src/errors';
import { parsePlane } from '../../src/text/plane-text';
import { parseSize } from '../../src/text/size-text';
import { Mirror } from '../../src/render/mirror';

// Every attribute parser, fed garbage: it returns a value that obeys its contract, or throws a
// PlanarMirrorError that names the attribute and quotes the text. Nothing else escapes.

const RUNS = 1000;

const SPECIAL = ['', ' ', 'NaN', 'Infinity', '-Infinity', '1e400', '-1e400', '1e-400', '0', '-0', '0 0 0', '0 0 0 0', '0 0 0 1', ',', '1,,2', '0x10', '1px', 'true', 'null', 'undefined', '\u0000', '٣', '１', '<img src=x onerror=alert(1)>'];

const number = fc.oneof(
  fc.double(),
  fc.integer({ min: -5000, max: 5000 }),
  fc.constantFrom(0, -0, 1, 128, 256, 4096, 1e308, 5e-324, Number.MAX_SAFE_INTEGER),
);

/** Garbage, and lists of numbers of the wrong (or right) count, with every separator. */
const text: fc.Arbitrary<string> = fc.oneof(
  fc.string(),
  fc.string({ unit: 'binary' }),
  fc.constantFrom(...SPECIAL),
  number.map(String),
  fc
    .tuple(fc.array(number, { maxLength: 6 }), fc.constantFrom(' ', ',', ', ', '  ', '\t', ' ,'))
    .map(([values, separator]) => values.map(String).join(separator)),
);

/** Calls `parse`; a rejection must be a PlanarMirrorError naming `attribute` and the quoted text. */
function check<T>(attribute: string, value: string, parse: () => T, valid: (result: T) => boolean): void {
  let result: T;
  try {
    result = parse();
  } catch (error) {
    expect(error).toBeInstanceOf(PlanarMirrorError);
    expect((error as Error).message).toContain(`${attribute} ${JSON.stringify(value)}`);
    return;
  }
  expect(valid(result), `${attribute}=${JSON.stringify(value)} gave ${JSON.stringify(result)}`).toBe(true);
}

const finite = (values: readonly number[]) => values.every(Number.isFinite);

const PARSERS: [string, (value: string) => void][] = [
  ['alpha', (v) => check('alpha', v, () => parseNumberInRange(v, 'alpha', 0, 1), (x) => x >= 0 && x <= 1)],
  ['time', (v) => check('time', v, () => parseNumberInRange(v, 'time', 0, 1e9), (x) => x >= 0 && x <= 1e9)],
  ['clipping', (v) => check('clipping', v, () => parseChoice(v, 'clipping', ['oblique', 'discard', 'none']), (x) => ['oblique', 'discard', 'none'].includes(x))],
  ['paused', (v) => check('paused', v, () => parseSwitch(v, 'paused'), (x) => typeof x === 'boolean')],
  ['recursion', (v) => check('recursion', v, () => parseInteger(v, 'recursion', 1, Number.MAX_SAFE_INTEGER), (x) => Number.isSafeInteger(x) && x >= 1)],
  ['shadow-map-size', (v) => check('shadow-map-size', v, () => parseShadowMapSize(v, 'shadow-map-size'), (x) => x >= 128 && x <= 4096 && (x & (x - 1)) === 0)],
  ['camera-target', (v) => check('camera-target', v, () => parseVector3(v, 'camera-target'), (x) => x.length === 3 && finite(x))],
  ['center', (v) => check('center', v, () => parseVector3(v, 'center'), (x) => x.length === 3 && x.every((c) => Number.isFinite(Math.fround(c))))],
  ['up', (v) => check('up', v, () => parseDirection(v, 'up'), (x) => x.length === 3 && finite(x) && Math.hypot(...x) > 0)],
  ['camera-orbit', (v) => check('camera-orbit', v, () => parseCameraOrbit(v, 'camera-orbit'), ([a, e, d]) => Number.isFinite(a) && e >= -89 && e <= 89 && d > 0 && d <= 1000)],
  ['plane', (v) => check('plane', v, () => parsePlane(v), (p) => finite(Array.from(p)) && Math.abs(Math.hypot(p[0], p[1], p[2]) - 1) < 1e-6)],
  ['size', (v) => check('size', v, () => parseSize(v), (s) => finite(s) && s[0] > 0 && s[1] > 0)],
];

describe('attribute parsers under fuzzing', () => {
  for (const [attribute, run] of PARSERS) {
    it(`${attribute}: a valid value or a PlanarMirrorError naming it`, () => {
      fc.assert(fc.property(text, (value) => run(value)), { numRuns: RUNS });
    });
  }

  it('a mirror attribute that is rejected changes nothing', () => {
    const attribute = fc.constantFrom(...MIRROR_ATTRIBUTES);
    fc.assert(
      fc.property(attribute, text, (name, value) => {
        const mirror = new Mirror({ plane: [0, 1, 0, -0.5], size: [3, 2], alpha: 0.3, clipping: 'discard', up: [0, 0, 1], center: [1, 0.5, -2], fresnel: true });
        const before = JSON.stringify(snapshot(mirror));
        try {
          applyMirrorAttribute(mirror, name, value);
        } catch (error) {
          // The element's warning names the attribute and value; the mirror's own checks (e.g. a
          // size past float32's range) state the problem in numbers.
          expect(error).toBeInstanceOf(PlanarMirrorError);
          expect(JSON.stringify(snapshot(mirror))).toBe(before);
          return;
        }
        expect(finite(Array.from(mirror.plane)) && finite(Array.from(mirror.size)) && Number.isFinite(mirror.alpha)).toBe(true);
        expect(finite(Array.from(mirror.center))).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });
});

function snapshot(mirror: Mirror): unknown {
  return {
    plane: Array.from(mirror.plane),
    size: Array.from(mirror.size),
    alpha: mirror.alpha,
    clipping: mirror.clipping,
    up: Array.from(mirror.up),
    hasUpHint: mirror.hasUpHint,
    center: Array.from(mirror.center),
    hasCenter: mirror.hasCenter,
    corners: Array.from(mirror.corners),
    fresnel: mirror.material.fresnel,
  };
}
