import fc from 'fast-check';
import { vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { PLANE_TYPE } from '../../src/element/mirror-attribute-table';
import { resolveMirrorOptions } from '../../src/render/mirror-options';

// The plane's way from attribute text to a mirror: four numbers (the row's type), then the
// mirror's check, which normalises it (render/mirror-options.ts).

/** `plane="text"` as the element reads it, written into `out`. */
function parsePlane(text: string, out = vec4.create()): vec4 {
  return vec4.copy(out, resolveMirrorOptions({ plane: PLANE_TYPE.parse(text, 'plane') }).plane!);
}
import { RUNS } from './helpers/arbitraries';
import { expectNear } from './helpers/near';

describe('plane: text to a normalised plane', () => {
  it.each([
    ['0 1 0 0', [0, 1, 0, 0]],
    ['0,1,0,0', [0, 1, 0, 0]],
    [' 0, 1 ,0 0 ', [0, 1, 0, 0]],
    ['0\t2\n0 -4', [0, 1, 0, -2]],
    ['-.5 0 0 +2', [-1, 0, 0, 4]],
    ['3 0 4 1e1', [0.6, 0, 0.8, 2]],
    ['1e-3 0 0 1e-3', [1, 0, 0, 1]],
  ])('parses and normalises %j', (text, expected) => {
    expectNear(parsePlane(text), expected, 1e-7);
  });

  it('writes into and returns out', () => {
    const out = vec4.create();
    expect(parsePlane('0 0 2 1', out)).toBe(out);
    expectNear(out, [0, 0, 1, 0.5]);
  });

  it.each([
    ['0 1 0', 'must have 4 numbers, got 3'],
    ['0 1 0 0 0', 'must have 4 numbers, got 5'],
    ['', 'must have 4 numbers, got 0'],
    ['0 abc 0 0', '"abc" is not a finite number'],
    ['0 NaN 0 0', '"NaN" is not a finite number'],
    ['0 Infinity 0 0', '"Infinity" is not a finite number'],
    ['0 1 0 1e999', '"1e999" is not a finite number'],
    ['0 1px 0 0', '"1px" is not a finite number'],
    ['0 0x1 0 0', '"0x1" is not a finite number'],
    ['floor', '"floor" is not a finite number'],
    ['0 0 0 1', 'the normal (0, 0, 0) has length 0'],
    ['1e-9 0 0 1', 'the normal (1e-9, 0, 0) has length 1e-9'],
    ['0 1e-8 0 1e38', 'distance from the origin'],
  ])('rejects %j', (text, message) => {
    const call = () => parsePlane(text);
    expect(call).toThrow(PlanarMirrorError);
    expect(call).toThrow(/^planar-mirror: plane/);
    expect(call).toThrow(message);
  });

  it.each([
    // Math.hypot of these overflows to Infinity; dividing by it used to give a zero normal.
    ['1e+308 0 1.4938877491736455e+308 0', [0.5563, 0, 0.8310, 0]],
    ['-1.7e308 1.7e308 1.7e308 1e308', [-0.57735, 0.57735, 0.57735, 0.33962]],
    // and tiny but accepted normals must not underflow on the way
    ['0 0 3e-8 3e-8', [0, 0, 1, 1]],
  ])('normalises %j without overflow', (text, expected) => {
    expectNear(parsePlane(text), expected, 1e-4);
  });

  it('leaves out untouched when it throws', () => {
    const out = vec4.fromValues(1, 2, 3, 4);
    expect(() => parsePlane('0 0 0 1', out)).toThrow(PlanarMirrorError);
    expect(Array.from(out)).toEqual([1, 2, 3, 4]);
  });

  const checkParse = (text: string) => {
    try {
      const p = parsePlane(text);
      expectNear(Math.hypot(p[0], p[1], p[2]), 1, 1e-6);
      expect(Number.isFinite(p[3])).toBe(true);
    } catch (error) {
      expect(error).toBeInstanceOf(PlanarMirrorError);
      expect((error as Error).message).toMatch(/^planar-mirror: plane/);
    }
  };

  it('fuzz: arbitrary text gives a normalised plane or a PlanarMirrorError', () => {
    fc.assert(fc.property(fc.string(), checkParse), { numRuns: RUNS });
  });

  it('fuzz: near-valid text gives a normalised plane or a PlanarMirrorError', () => {
    const token = fc.oneof(
      fc.double({ noNaN: true }).map(String),
      fc.integer({ min: -3, max: 3 }).map(String),
      fc.constantFrom('NaN', '1px', '', '-', '.', 'e', '1e', '0x1', '1..2', '+-1', '1e-400'),
    );
    const separator = fc.constantFrom(' ', ',', ', ', ',,', '\t', '');
    const text = fc
      .array(fc.tuple(token, separator), { maxLength: 6 })
      .map((items) => items.map(([t, s]) => t + s).join(''));
    fc.assert(fc.property(text, checkParse), { numRuns: RUNS });
  });
});

// Cases that mutation testing (npm run mutate) showed missing: each fails with one mutant.
describe('plane: messages and the MIN_NORMAL_LENGTH boundary', () => {
  it('says what is allowed', () => {
    expect(() => parsePlane('0 0 0 1')).toThrow('it must be at least 1e-8 (e.g. [0, 1, 0, 0] is the floor y = 0)');
  });

  it('accepts a normal whose length, not each component, reaches MIN_NORMAL_LENGTH', () => {
    expectNear(parsePlane('0 0.7e-8 0.72e-8 0'), [0, 0.6971, 0.7170, 0], 1e-4);
  });
});
