import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { MIRROR_ATTRIBUTE_SPECS, PLANAR_MIRROR_ATTRIBUTE_SPECS } from '../../src/element/attribute-table';
import { PlanarMirrorError } from '../../src/errors';
import { Mirror } from '../../src/render/mirror';

// Every attribute's value type, fed garbage text: it returns a value that obeys its contract
// (a number in its range, a list of its count, one of its words), or throws a
// PlanarMirrorError that names the attribute. Nothing else escapes. A mirror attribute that is
// refused, by its type or by the mirror, changes nothing.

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

const finite = (values: ArrayLike<number>) => Array.from(values).every(Number.isFinite);

describe('attribute value types under fuzzing', () => {
  for (const spec of PLANAR_MIRROR_ATTRIBUTE_SPECS) {
    it(`${spec.name}: a valid value or a PlanarMirrorError naming it`, () => {
      const { type } = spec;
      fc.assert(
        fc.property(text, (value) => {
          let parsed: unknown;
          try {
            parsed = type.parse(value, spec.name);
          } catch (error) {
            expect(error).toBeInstanceOf(PlanarMirrorError);
            expect((error as Error).message).toContain(spec.name);
            return;
          }
          if (type.kind === 'number') expect((parsed as number) >= type.min! && (parsed as number) <= type.max!).toBe(true);
          if (type.kind === 'list' && parsed !== 'none') expect((parsed as number[]).length === type.count && finite(parsed as number[])).toBe(true);
          if (type.kind === 'choice') expect(type.choices).toContain(parsed);
          if (type.kind === 'points') expect(finite(parsed as Float64Array)).toBe(true);
        }),
        { numRuns: RUNS / 4 },
      );
    });
  }

  it('a mirror attribute that is refused, by its text or by the mirror, changes nothing', () => {
    const spec = fc.constantFrom(...MIRROR_ATTRIBUTE_SPECS);
    fc.assert(
      fc.property(spec, text, (row, value) => {
        const mirror = new Mirror({ plane: [0, 1, 0, -0.5], size: [3, 2], alpha: 0.3, clipping: 'discard', up: [0, 0, 1], center: [1, 0.5, -2], fresnel: true });
        const before = JSON.stringify(snapshot(mirror));
        try {
          row.set(mirror, row.type.parse(value, row.name));
        } catch (error) {
          expect(error).toBeInstanceOf(PlanarMirrorError);
          expect(JSON.stringify(snapshot(mirror))).toBe(before);
          return;
        }
        expect(finite(mirror.plane) && finite(mirror.size) && Number.isFinite(mirror.alpha)).toBe(true);
        expect(finite(mirror.center)).toBe(true);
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
