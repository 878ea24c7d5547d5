import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { parseSize } from '../../src/math/size';

describe('parseSize', () => {
  it.each([
    ['8 8', [8, 8]],
    ['2,3.5', [2, 3.5]],
    [' 1e1 , .5 ', [10, 0.5]],
  ])('parses %j', (text, expected) => {
    expect(parseSize(text)).toEqual(expected);
  });

  it.each([
    ['8', 'must have 2 numbers, got 1'],
    ['8 8 8', 'must have 2 numbers, got 3'],
    ['', 'must have 2 numbers, got 0'],
    ['8px 8', '"8px" is not a finite number'],
    ['Infinity 1', '"Infinity" is not a finite number'],
    ['0 1', 'width 0 must be a positive number'],
    ['-1 2', 'width -1 must be a positive number'],
    ['1 -2', 'height -2 must be a positive number'],
    ['-0 2', 'width 0 must be a positive number'],
  ])('rejects %j', (text, message) => {
    const call = () => parseSize(text);
    expect(call).toThrow(PlanarMirrorError);
    expect(call).toThrow(`size ${JSON.stringify(text)}`);
    expect(call).toThrow(message);
  });
});

describe('parseSize at the edges of float32', () => {
  it('rejects a number that rounds to 0 in float32 (found by fuzzing)', () => {
    expect(() => parseSize('9007199254740991 5e-324')).toThrow(/height 5e-324 must be a positive number/);
    expect(() => parseSize('1e-50 2')).toThrow(/width 1e-50/);
  });
});
