import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { parseDecimal } from '../../src/text/decimal-syntax';
import { NUMBER_LIST_MAX_LENGTH, parseNumberList } from '../../src/text/number-list';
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

  it(`refuses text over ${NUMBER_LIST_MAX_LENGTH} characters up front, quoting 200 of them`, () => {
    expect(() => parseNumberList(`${'1'.repeat(40_000)}x 0 0`, 3, 'up')).toThrow(PlanarMirrorError);
    const message = (() => {
      try {
        parseNumberList(`<img src=x onerror=alert(1)>${' '.repeat(1_000_000)}`, 4, 'plane');
      } catch (error) {
        return (error as Error).message;
      }
      return '';
    })();
    expect(message).toContain('plane "<img src=x onerror=alert(1)>');
    expect(message).toContain(`…" (1000028 characters) is longer than ${NUMBER_LIST_MAX_LENGTH} characters`);
    expect(message.length).toBeLessThan(400);
    const longest = `${'0 '.repeat(NUMBER_LIST_MAX_LENGTH / 2 - 2)}0 1`;
    expect(longest.length).toBe(NUMBER_LIST_MAX_LENGTH - 1);
    expect(parseNumberList(longest, NUMBER_LIST_MAX_LENGTH / 2, 'list').at(-1)).toBe(1);
    expect(parseNumberList(`${longest} `, NUMBER_LIST_MAX_LENGTH / 2, 'list')).toHaveLength(NUMBER_LIST_MAX_LENGTH / 2); // exactly the limit
  });
});

describe('parseDecimal', () => {
  it('gives what Number() gives for every plain decimal, and NaN for anything else', () => {
    const digits = fc.string({ unit: fc.constantFrom(...'0123456789'), maxLength: 25 });
    const decimal = fc
      .tuple(fc.constantFrom('', '+', '-'), digits, fc.constantFrom('', '.'), digits, fc.constantFrom('', 'e', 'E', 'e+', 'e-', 'E-'), fc.string({ unit: fc.constantFrom(...'0123456789'), maxLength: 4 }))
      .map((parts) => parts.join(''));
    const plain = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/; // unambiguous: safe to use as the reference
    fc.assert(fc.property(fc.oneof(decimal, fc.string(), fc.double().map(String)), (text) => {
      const expected = plain.test(text) ? Number(text) : NaN;
      expect(Object.is(parseDecimal(text), expected)).toBe(true);
    }), { numRuns: RUNS * 5 });
  });

  it('reads a range of the text, and rounds as Number() does at the edges of its fast path', () => {
    expect(parseDecimal('v 1.5 2', 2, 5)).toBe(1.5);
    for (const text of ['123456789012345', '1234567890123456', '0.1', '1e22', '1e23', '9007199254740993', '1e-22', '4.35', '-0', '.5e1', '5.e-1']) {
      expect(Object.is(parseDecimal(text), Number(text))).toBe(true);
    }
  });
});


// Cases that mutation testing (npm run mutate) showed missing: each fails with one mutant.
describe('parseNumberList: a trailing comma, and a non-string, named', () => {
  it('rejects a trailing comma followed by spaces, as it does one at the very end', () => {
    expect(() => parseNumberList('0 1 0 0, ', 4, 'plane')).toThrow('plane "0 1 0 0, ": "" is not a finite number');
    expect(() => parseNumberList('0 1 0 0 ,\t', 4, 'plane')).toThrow('"" is not a finite number');
  });

  it('names what it got instead of a string', () => {
    expect(() => parseNumberList(null as unknown as string, 4, 'plane')).toThrow('plane must be a string of 4 numbers, got null');
  });
});
