import { describe, expect, it } from 'vitest';
import { checkDrawFrames, MAX_DRAW_FRAMES } from '../../src/element/draw-frames';
import { propertyText } from '../../src/element/property-values';
import { describeValue, listValueText } from '../../src/text/value-text';
import { PlanarMirrorError } from '../../src/errors';

// Property values become attribute text (then parsed as the attribute is); drawFrames checks
// its arguments before drawing anything.

describe('propertyText', () => {
  it('null and undefined restore the default (null), whatever the property', () => {
    for (const name of ['plane', 'size', 'up', 'center', 'camera-orbit', 'camera-target', 'alpha', 'time', 'disable-shadows', 'paused', 'alt', 'preset']) {
      expect(propertyText(name, null)).toBeNull();
      expect(propertyText(name, undefined)).toBeNull();
    }
  });
  it('booleans: true is the attribute present (""), false absent (null); text and numbers are refused', () => {
    expect(propertyText('disable-shadows', false)).toBeNull();
    expect(propertyText('disable-shadows', true)).toBe('');
    expect(() => propertyText('disable-shadows', 'off')).toThrow(/disable-shadows must be true or false, got "off"/);
    expect(() => propertyText('paused', 'false')).toThrow(/paused must be true or false, got "false"/);
    expect(() => propertyText('paused', 1)).toThrow(/paused must be true or false, got 1/);
    expect(() => propertyText('paused', {})).toThrow(PlanarMirrorError);
  });
  it('lists: array-likes of numbers, or text; a huge length is refused by its length alone', () => {
    expect(propertyText('plane', [1, 0, 0, 4])).toBe('1 0 0 4');
    expect(propertyText('plane', new Float32Array([0, 1, 0, 0.5]))).toBe('0 1 0 0.5');
    expect(propertyText('camera-orbit', '1 2 3')).toBe('1 2 3');
    expect(() => propertyText('size', { length: 2 ** 32 })).toThrow(/size an array-like of length 4294967296 must have 2 numbers, got 4294967296/);
    expect(() => propertyText('camera-orbit', 5)).toThrow(/camera-orbit must be 3 numbers, got 5/);
    expect(() => propertyText('camera-target', [1, {}, 3])).toThrow(/camera-target\[1\] is an object, not a number/);
  });
  it('numbers, words and alt', () => {
    expect(propertyText('alpha', 0.5)).toBe('0.5');
    expect(propertyText('alpha', Number.NaN)).toBe('NaN');
    expect(propertyText('time', 1e-7)).toBe('1e-7');
    expect(() => propertyText('alpha', true)).toThrow(/alpha must be a number, got true/);
    expect(propertyText('alt', 'A teapot')).toBe('A teapot');
    expect(() => propertyText('alt', {})).toThrow(/alt must be a string, got an object/);
    expect(() => propertyText('clipping', 2)).toThrow(/clipping must be a string/);
  });
});

describe('listValueText and describeValue never run the page\'s code for long or throw', () => {
  it('a list of the wrong length does not read its items', () => {
    let reads = 0;
    const proxy = new Proxy({ length: 1e9 }, { get: (target, key) => (key === 'length' ? target.length : (reads++, 0)) });
    expect(() => listValueText(proxy, 3, 'up')).toThrow(PlanarMirrorError);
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
    expect(() => listValueText(5, 3, 'up')).toThrow('up must be 3 numbers, got 5');
    expect(() => listValueText(true, 2, 'size')).toThrow('size must be 2 numbers, got true');
    expect(() => listValueText({}, 4, 'plane')).toThrow('plane must be 4 numbers, got an object');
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
