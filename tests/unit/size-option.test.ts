import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { MAX_CAMERA_DISTANCE, MAX_MIRROR_SIZE } from '../../src/limits';
import { listType } from '../../src/element/attribute-types';
import { resolveMirrorOptions } from '../../src/render/mirror-options';

// A mirror's size from attribute text: two numbers (the row's type), then the mirror's check.
const parseSize = (text: string) => resolveMirrorOptions({ size: listType(2).parse(text, 'size') }).size;

describe('size: text to a checked size', () => {
  it.each([
    ['8 8', [8, 8]],
    ['2,3.5', [2, 3.5]],
    [' 1e1 , .5 ', [10, 0.5]],
    ['1e4 10000', [1e4, 1e4]],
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
    // Past float32's reach on the GPU (issue 16, bug 7): refused, not drawn wrong.
    ['1e6 1e6', 'width 1000000 is larger than 10000'],
    ['8 10000.5', 'height 10000.5 is larger than 10000'],
    ['1e9 1', 'width 1000000000 is larger than 10000'],
    ['1e39 1', 'width 1e+39 is larger than 10000'],
  ])('rejects %j', (text, message) => {
    const call = () => parseSize(text);
    expect(call).toThrow(PlanarMirrorError);
    expect(call).toThrow(/^planar-mirror: size/);
    expect(call).toThrow(message);
  });
});

describe('MAX_MIRROR_SIZE', () => {
  it('is ten times the farthest camera distance', () => {
    expect(MAX_MIRROR_SIZE).toBe(10 * MAX_CAMERA_DISTANCE);
    expect(MAX_MIRROR_SIZE).toBe(10000);
  });
});

describe('parseSize at the edges of float32', () => {
  it('rejects a number that rounds to 0 in float32 (found by fuzzing)', () => {
    expect(() => parseSize('9007199254740991 5e-324')).toThrow(/height 5e-324 must be a positive number/);
    expect(() => parseSize('1e-50 2')).toThrow(/width 1e-50/);
  });
});

// Found by mutation testing (npm run mutate): the message names the number that is too large.
describe('parseSize names the oversized side', () => {
  it('a width of exactly MAX_MIRROR_SIZE is fine: the height is the one named', () => {
    expect(() => parseSize(`${MAX_MIRROR_SIZE} 20000`)).toThrow('height 20000 is larger than 10000');
  });
});
