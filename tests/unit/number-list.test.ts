import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { parseNumberList } from '../../src/math/number-list';
import { RUNS } from './helpers/arbitraries';

describe('parseNumberList', () => {
  it.each([
    ['0 1 0 0', [0, 1, 0, 0]],
    ['0,1,0,0', [0, 1, 0, 0]],
    [' 0, 1 ,0 0 ', [0, 1, 0, 0]],
    ['\t1\n2  3\r\n4', [1, 2, 3, 4]],
    ['1e-3 -.5 +2 3.', [1e-3, -0.5, 2, 3]],
    ['1E+2, -4e1 ,0.25 ,7', [100, -40, 0.25, 7]],
  ])('parses %j', (text, expected) => {
    expect(parseNumberList(text, 4, 'plane')).toEqual(expected);
  });

  it.each([
    ['1px 0 0 0', '"1px"'],
    ['NaN 0 0 0', '"NaN"'],
    ['Infinity 0 0 0', '"Infinity"'],
    ['-Infinity 0 0 0', '"-Infinity"'],
    ['0x10 0 0 0', '"0x10"'],
    ['1..2 0 0 0', '"1..2"'],
    ['1e400 0 0 0', '"1e400"'],
    ['0,,1,0', '""'],
    ['0 1 0 0,', '""'],
    ['. 0 0 0', '"."'],
    ['e5 0 0 0', '"e5"'],
    ['1_000 0 0 0', '"1_000"'],
  ])('rejects %j, naming the bad entry', (text, token) => {
    const call = () => parseNumberList(text, 4, 'plane');
    expect(call).toThrow(PlanarMirrorError);
    expect(call).toThrow(`plane ${JSON.stringify(text)}: ${token} is not a finite number`);
  });

  it.each([
    ['0 1 0', 3],
    ['', 0],
    ['   ', 0],
    ['0 1 0 0 5', 5],
  ])('rejects %j with the wrong count', (text, got) => {
    expect(() => parseNumberList(text, 4, 'plane')).toThrow(
      `plane ${JSON.stringify(text)} must have 4 numbers, got ${got}`,
    );
  });

  it('says what is allowed and carries the prefix', () => {
    expect(() => parseNumberList('a', 1, 'size')).toThrow(/^planar-mirror: size "a".*allowed/);
  });

  it('rejects a non-string', () => {
    expect(() => parseNumberList(null as unknown as string, 4, 'plane')).toThrow(
      PlanarMirrorError,
    );
  });

  it('round-trips any finite numbers with any separators', () => {
    const separator = fc.constantFrom(' ', ',', ', ', ' ,', '\t', '  ,  ', '\n');
    fc.assert(
      fc.property(
        fc.array(fc.tuple(fc.double({ noNaN: true, noDefaultInfinity: true }), separator), {
          minLength: 1,
          maxLength: 8,
        }),
        fc.constantFrom('', ' ', '\n '),
        (items, pad) => {
          const text = pad + items.map(([v, s], i) => (i ? s : '') + String(v)).join('') + pad;
          const parsed = parseNumberList(text, items.length, 'list');
          expect(parsed).toEqual(items.map(([v]) => v + 0));
        },
      ),
      { numRuns: RUNS },
    );
  });

  it('throws nothing but PlanarMirrorError on arbitrary text', () => {
    fc.assert(
      fc.property(fc.string(), fc.integer({ min: 0, max: 5 }), (text, count) => {
        try {
          const parsed = parseNumberList(text, count, 'list');
          expect(parsed).toHaveLength(count);
          for (const v of parsed) expect(Number.isFinite(v)).toBe(true);
        } catch (error) {
          expect(error).toBeInstanceOf(PlanarMirrorError);
          expect((error as Error).message).toContain(JSON.stringify(text));
        }
      }),
      { numRuns: RUNS },
    );
  });
});
