import { describe, expect, it, vi } from 'vitest';
import { isInteger, isSpace, parseDecimal } from '../../src/text/decimal-syntax';

// The scanners on their own. The OBJ suites reach them too, but Stryker's run leaves those out
// (vitest.stryker.config.ts), so every edge of the syntax is stated here, in numbers.

/** Object.is, so that -0 and NaN are told apart from 0 and each other. */
const same = (text: string, expected: number, start?: number, end?: number) =>
  expect(Object.is(parseDecimal(text, start, end), expected), `${JSON.stringify(text)} → ${parseDecimal(text, start, end)}`).toBe(true);

describe('parseDecimal: the plain decimal syntax', () => {
  it.each([
    ['1', 1],
    ['-0.5', -0.5],
    ['+2', 2],
    ['3.', 3],
    ['.5', 0.5],
    ['-.5e-3', -0.0005],
    ['+.25E+2', 25],
    ['1e-3', 0.001],
    ['1E3', 1000],
    ['007', 7],
    ['-0', -0],
    ['0.0', 0],
    ['-0e5', -0],
    ['10.25', 10.25],
    ['1e0', 1],
    ['2e+0', 2],
    ['5e-0', 5],
  ])('reads %j as %d', (text, expected) => {
    same(text, expected);
  });

  it.each([
    '', '+', '-', '.', '+.', '-.e1', 'e5', 'E5', '1e', '1e+', '1E-', '1e+-1', '1_0', '1_000', ' 1', '1 ', '\t1', '1\n',
    '0x10', '1px', 'Infinity', '-Infinity', 'NaN', '1..2', '1.2.3', '++1', '+-1', '1e1.5', '1e1/', '1e2.', '1e3e4',
    '1/', '1:', '.5/', '5./', '1e1:', '٣', '１',
  ])('refuses %j (NaN)', (text) => {
    same(text, NaN);
  });

  it('gives ±Infinity and ±0 where the exponent runs out of range, as Number() does', () => {
    same('1e999', Infinity);
    same('-1e999', -Infinity);
    same('1e-999', 0);
    same('-1e-999', -0);
    same(`1e${'9'.repeat(30)}`, Infinity);
    same(`1e-${'9'.repeat(30)}`, 0);
    same(`0e${'9'.repeat(30)}`, 0);
  });

  it('reads only text[start, end): a sign, a point or an exponent outside it is not seen', () => {
    same('v 1.5 2', 1.5, 2, 5);
    same('x-2y', -2, 1, 3);
    same('12345', 234, 1, 4);
    same('1e5', 1, 0, 1);
    same('1e5', NaN, 0, 2); // "1e": an exponent without digits
    same('1.5', 1, 0, 1);
    same('1.5', 1, 0, 2); // "1."
    same('-5', NaN, 0, 1); // "-"
    same('5', NaN, 1, 1); // empty
    same('ab12', 12, 2);
  });

  it('is exact on the fast path: 15 significant digits and powers of ten up to ±22', () => {
    same('123456789012345', 123456789012345);
    same('0.000000000000000000001', 1e-21); // leading zeros are not significant
    same('0000000000000000000012', 12);
    same('1.00000000000000000000', 1);
    same('1e22', 1e22);
    same('1e-22', 1e-22);
    same('12e21', 1.2e22);
    same('1.5e-21', 1.5e-21);
    same('4.35', 4.35);
    same('0.1', 0.1);
    same('123.456e-2', 1.23456);
  });

  it('cuts the text out (for Number()) only off the fast path', () => {
    // The fast path is what keeps a 1M-vertex OBJ file from allocating a string per number.
    const slices = (text: string) => {
      const slice = vi.spyOn(String.prototype, 'slice');
      try {
        parseDecimal(text);
        return slice.mock.calls.length;
      } finally {
        slice.mockRestore();
      }
    };
    const fast = ['123456789012345', '-0.000000000000000012345', '1e22', '1e-22', '12e21', '0.1e-21', '1.5e-21', '000000000000000000001e22'];
    const slow = ['1234567890123456', '0.1234567890123456', '1e23', '1e-23', '0.1e-22', '0.5e-22', '1.5e-22', '5e23'];
    expect(fast.map(slices)).toEqual(fast.map(() => 0));
    expect(slow.map(slices)).toEqual(slow.map(() => 1));
  });

  it('hands anything else to Number(), which rounds it right', () => {
    same('1234567890123456', 1234567890123456);
    same('9007199254740993', 9007199254740992); // 2^53 + 1 rounds to even
    same('1e23', 1e23);
    same('1e-23', 1e-23);
    same('123e21', 1.23e23);
    same('0.1e-22', 1e-23);
    same('1.7976931348623157e308', Number.MAX_VALUE);
    same('5e-324', Number.MIN_VALUE);
  });
});

describe('isInteger', () => {
  it.each([
    ['0', true],
    ['42', true],
    ['-7', true],
    ['+7', true],
    ['007', true],
    ['9', true],
    ['1234567890', true],
    ['', false],
    ['+', false],
    ['-', false],
    ['1.0', false],
    ['1e3', false],
    ['1a', false],
    ['a1', false],
    [' 1', false],
    ['1 ', false],
    ['--1', false],
    ['1/', false],
    ['1:', false],
    ['/1', false],
  ])('%j: %s', (text, expected) => {
    expect(isInteger(text)).toBe(expected);
  });

  it('reads only text[start, end)', () => {
    expect(isInteger('f 12/3', 2, 4)).toBe(true);
    expect(isInteger('f 12/3', 2, 5)).toBe(false);
    expect(isInteger('f 12/3', 5)).toBe(true);
    expect(isInteger('f -/3', 2, 3)).toBe(false);
    expect(isInteger('12', 1, 1)).toBe(false);
    expect(isInteger('1-', 1, 1)).toBe(false); // a sign just past an empty range is not read
  });
});

describe('isSpace', () => {
  it('is true for exactly the 25 code units that \\s matches and trim() removes', () => {
    const spaces: number[] = [];
    for (let code = 0; code <= 0xffff; code++) {
      const char = String.fromCharCode(code);
      const expected = /\s/.test(char);
      if (isSpace(code) !== expected || (char.trim() === '') !== expected) {
        throw new Error(`0x${code.toString(16)}: isSpace ${isSpace(code)}, \\s ${expected}, trimmed ${char.trim() === ''}`);
      }
      if (expected) spaces.push(code);
    }
    expect(spaces).toEqual([
      0x09, 0x0a, 0x0b, 0x0c, 0x0d, 0x20, 0xa0, 0x1680, 0x2000, 0x2001, 0x2002, 0x2003, 0x2004, 0x2005, 0x2006,
      0x2007, 0x2008, 0x2009, 0x200a, 0x2028, 0x2029, 0x202f, 0x205f, 0x3000, 0xfeff,
    ]);
  });

  it('is false past the end of a text (charCodeAt gives NaN)', () => {
    expect(isSpace(''.charCodeAt(0))).toBe(false);
  });
});
