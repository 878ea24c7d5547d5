import { describe, expect, it } from 'vitest';
import { PLANAR_MIRROR_ATTRIBUTE_SPECS } from '../../src/element/attribute-table';
import { specOf } from '../../src/element/attribute-spec';
import { checkDrawFrames, MAX_DRAW_FRAMES } from '../../src/element/draw-frames';
import { checkList } from '../../src/text/typed-checks';
import { describeValue } from '../../src/text/value-text';
import { PlanarMirrorError } from '../../src/errors';

// Property values are checked as values by their row's type (a number is never formatted to
// text to be parsed again; text is read as the attribute reads it); drawFrames checks its
// arguments before drawing anything.

const accept = (name: string, value: unknown) => specOf(PLANAR_MIRROR_ATTRIBUTE_SPECS, name).type.accept(value, name);

describe('a property value, through its row', () => {
  it('booleans: true or false only; text and numbers are refused', () => {
    expect(accept('disable-shadows', true)).toBe(true);
    expect(accept('disable-shadows', false)).toBe(false);
    expect(() => accept('disable-shadows', 'off')).toThrow(/disable-shadows must be true or false, got "off"/);
    expect(() => accept('paused', 'false')).toThrow(/paused must be true or false, got "false"/);
    expect(() => accept('paused', 1)).toThrow(/paused must be true or false, got 1/);
    expect(() => accept('paused', {})).toThrow(PlanarMirrorError);
  });
  it('lists: array-likes of numbers, kept as numbers, or the attribute text; a huge length is refused by its length alone', () => {
    expect(accept('plane', [1, 0, 0, 4])).toEqual([1, 0, 0, 4]);
    expect(accept('plane', new Float32Array([0, 1, 0, 0.5]))).toEqual([0, 1, 0, 0.5]);
    // 0.1 + 0.2 stays itself: no detour through text.
    expect(accept('camera-target', [0.1 + 0.2, 0, 0])).toEqual([0.30000000000000004, 0, 0]);
    expect(accept('camera-orbit', '1 2 3')).toEqual({ azimuth: 1, elevation: 2, distance: { value: 3, relative: false } });
    expect(() => accept('size', { length: 2 ** 32 })).toThrow(/size an array-like of length 4294967296 must have 2 numbers, got 4294967296/);
    expect(() => accept('camera-orbit', 5)).toThrow(/camera-orbit must be 3 numbers, got 5/);
    expect(() => accept('camera-target', [1, {}, 3])).toThrow(/camera-target\[1\] is an object, not a finite number/);
    expect(() => accept('camera-orbit', [0, 95, 3])).toThrow(/camera-orbit \[0, 95, 3\]: elevation must be from -89 to 89 degrees/);
  });
  it('numbers, words and alt', () => {
    expect(accept('alpha', 0.5)).toBe(0.5);
    expect(accept('alpha', '0.5')).toBe(0.5);
    expect(() => accept('alpha', Number.NaN)).toThrow(/alpha must be a finite number, got NaN/);
    expect(() => accept('alpha', 1.5)).toThrow(/alpha 1.5 must be from 0 to 1/);
    expect(accept('time', 1e-7)).toBe(1e-7);
    expect(() => accept('alpha', true)).toThrow(/alpha must be a finite number, got true/);
    expect(() => accept('recursion', 2.5)).toThrow(/recursion 2.5 must be a whole number/);
    expect(accept('alt', 'A teapot')).toBe('A teapot');
    expect(() => accept('alt', {})).toThrow(/alt must be a string, got an object/);
    expect(accept('clipping', ' Discard ')).toBe('discard');
    expect(() => accept('clipping', 2)).toThrow(/clipping 2 is not one of/);
    expect(accept('plane', 'none')).toBe('none');
  });
});

describe('checkList and describeValue never run the page\'s code for long or throw', () => {
  it('a list of the wrong length does not read its items', () => {
    let reads = 0;
    const proxy = new Proxy({ length: 1e9 }, { get: (target, key) => (key === 'length' ? target.length : (reads++, 0)) });
    expect(() => checkList(proxy, 3, 'up')).toThrow(PlanarMirrorError);
    expect(reads).toBe(0);
  });
  it('describes anything briefly', () => {
    expect(describeValue('x'.repeat(1000)).length).toBeLessThan(120);
    expect(describeValue({ length: 2 ** 32 })).toBe('an array-like of length 4294967296');
    expect(describeValue([1, Number.NaN, 'a'])).toBe('[1, NaN, "a"]');
    expect(describeValue(Symbol('s'))).toBe('a symbol');
    const hostile = { get length(): number { throw new Error('no'); } };
    expect(describeValue(hostile)).toBe('an object');
    expect(describeValue(null)).toBe('null');
  });
});

describe('checkDrawFrames', () => {
  it('accepts whole counts and finite steps ≥ 0', () => {
    expect(() => checkDrawFrames(0, 0, 0)).not.toThrow();
    expect(() => checkDrawFrames(5000, 1 / 60, 12)).not.toThrow();
    expect(() => checkDrawFrames(MAX_DRAW_FRAMES, 0, 0)).not.toThrow();
  });
  it('refuses NaN, infinite and negative steps, and counts that are not whole, negative or huge', () => {
    for (const step of [Number.NaN, Number.POSITIVE_INFINITY, -1, '1']) {
      expect(() => checkDrawFrames(1, step, 0)).toThrow(/drawFrames: step .* must be a finite number of seconds, 0 or more/);
    }
    for (const count of [Number.NaN, -1, 1.5, Number.POSITIVE_INFINITY, MAX_DRAW_FRAMES + 1, '3']) {
      expect(() => checkDrawFrames(count, 0.1, 0)).toThrow(/drawFrames: count .* must be a whole number from 0 to 100000/);
    }
    expect(() => checkDrawFrames(10, 2e8, 0)).toThrow(/past 1000000000 s/);
  });
});

// Cases that mutation testing (npm run mutate) showed missing: each fails with one mutant.
describe('listValueText and describeValue: exact messages', () => {
  it('a value that is not a list is named with what a list must hold', () => {
    expect(() => checkList(5, 3, 'up')).toThrow('up must be 3 numbers, got 5');
    expect(() => checkList(true, 2, 'size')).toThrow('size must be 2 numbers, got true');
    expect(() => checkList({}, 4, 'plane')).toThrow('plane must be 4 numbers, got an object');
  });

  it('describes every kind of value', () => {
    expect(describeValue(10n)).toBe('10');
    expect(describeValue(() => 0)).toBe('a function');
    expect(describeValue(Symbol('s'))).toBe('a symbol');
    expect(describeValue(undefined)).toBe('undefined');
    expect(describeValue([])).toBe('[]');
    expect(describeValue([{}, null, 'a', [1]])).toBe('[an object, null, "a", an object]');
    expect(describeValue([1, 2, 3, 4, 5, 6, 7, 8])).toBe('[1, 2, 3, 4, 5, 6, 7, 8]');
    expect(describeValue([1, 2, 3, 4, 5, 6, 7, 8, 9])).toBe('an array-like of length 9');
    expect(describeValue({ length: 2.5 })).toBe('an array-like of length 2.5');
    expect(describeValue({ length: -1 })).toBe('an array-like of length -1');
  });
});
