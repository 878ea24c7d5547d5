import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { parseColor } from '../../src/text/css-color';
import { Mirror } from '../../src/render/mirror';
import { MIRROR_DEFAULTS, MIRROR_OPTION_NAMES, resolveMirrorOptions } from '../../src/render/mirror-options';

// addMirror / Mirror.set options: typed values (numbers, vectors, words, booleans; a colour any
// CSS colour), each checked as a value, the whole object before anything is applied, errors
// naming the option and the value. Attribute text is the element's to read (attribute-types.ts).

/** What a mirror looks like from outside: enough to see that nothing changed. */
function snapshot(m: Mirror): string {
  return JSON.stringify({
    plane: Array.from(m.plane),
    size: Array.from(m.size),
    up: [m.hasUpHint, Array.from(m.up)],
    center: [m.hasCenter, Array.from(m.center)],
    alpha: m.alpha,
    clipping: m.clipping,
    fresnel: m.material.fresnel,
    color: Array.from(m.material.color),
    reflection: Array.from(m.reflection),
    corners: Array.from(m.corners),
  });
}

describe('resolveMirrorOptions: typed values', () => {
  it('plane is normalised; sizes, vectors, words and booleans are taken as they are', () => {
    expect(Array.from(resolveMirrorOptions({ plane: [1, 0, 0, 4] }).plane!)).toEqual([1, 0, 0, 4]);
    expect(Array.from(resolveMirrorOptions({ plane: [0, 2, 0, 0] }).plane!)).toEqual([0, 1, 0, 0]);
    expect(Array.from(resolveMirrorOptions({ plane: new Float32Array([0, 0, 3, 6]) }).plane!)).toEqual([0, 0, 1, 2]);
    expect(resolveMirrorOptions({ alpha: 0.25, size: [6, 3], up: [0, 0, 1], center: [-4, 2, 0], clipping: 'discard', fresnel: true })).toEqual({
      alpha: 0.25,
      size: [6, 3],
      up: new Float32Array([0, 0, 1]),
      center: new Float32Array([-4, 2, 0]),
      clipping: 'discard',
      fresnel: true,
    });
    expect(Array.from(resolveMirrorOptions({ color: '#ff0000' }).color!)).toEqual(Array.from(parseColor('#ff0000')));
    expect(Array.from(resolveMirrorOptions({ color: [1, 0, 0] }).color!)).toEqual(Array.from(parseColor('#ff0000')));
  });
  it('null restores the default; undefined leaves the option out', () => {
    const r = resolveMirrorOptions({ plane: null, size: null, alpha: null, clipping: null, up: null, center: null, fresnel: null, color: null });
    expect(Array.from(r.plane!)).toEqual([...MIRROR_DEFAULTS.plane]);
    expect(r).toMatchObject({ size: [...MIRROR_DEFAULTS.size], alpha: MIRROR_DEFAULTS.alpha, clipping: MIRROR_DEFAULTS.clipping, up: null, center: null, fresnel: false });
    expect(resolveMirrorOptions({ plane: undefined })).toEqual({});
  });
});

describe('resolveMirrorOptions: bad values are refused, naming the option and the value', () => {
  const BAD: [string, unknown, RegExp][] = [
    ['alpha', 7, /alpha 7 must be from 0 to 1/],
    ['alpha', -5, /alpha -5 must be from 0 to 1/],
    ['alpha', Number.NaN, /alpha must be a finite number, got NaN/],
    ['alpha', '0.3', /alpha must be a finite number, got "0.3"/],
    ['alpha', true, /alpha must be a finite number, got true/],
    ['clipping', 'bogus', /clipping "bogus" is not one of "oblique", "discard", "none"/],
    ['clipping', 'DISCARD', /clipping "DISCARD" is not one of/],
    ['clipping', 3, /clipping 3 is not one of/],
    ['fresnel', 'off', /fresnel must be true or false, got "off"/],
    ['fresnel', 1, /fresnel must be true or false, got 1/],
    ['plane', [0, 0, 0, 1], /plane \[0, 0, 0, 1\]: the normal \(0, 0, 0\) has length 0/],
    ['plane', [1, 0, 0, Number.NaN], /plane\[3\] is NaN, not a finite number/],
    ['plane', [1, 0, 0], /plane \[1, 0, 0\] must have 4 numbers, got 3/],
    ['plane', [0, 1, 0, 3e38], /plane \[0, 1, 0, 3e\+38\]: its distance from the origin .* overflows the reflection matrix/],
    ['plane', { length: 2 ** 32 }, /plane an array-like of length 4294967296 must have 4 numbers/],
    ['plane', ['1', 0, 0, 4], /plane\[0\] is "1", not a finite number/],
    ['plane', '1 0 0 4', /plane must be 4 numbers, got "1 0 0 4"/],
    ['plane', 5, /plane must be 4 numbers, got 5/],
    ['size', [-1, 1], /size \[-1, 1\]: width -1 must be a positive number/],
    ['size', [1e5, 1], /size \[100000, 1\]: width 100000 is larger than 10000/],
    ['up', [0, 0, 0], /up \[0, 0, 0\] must not be the zero vector/],
    ['center', [1, Number.POSITIVE_INFINITY, 0], /center\[1\] is Infinity, not a finite number/],
    ['center', [1, 1e39, 0], /center \[1, 1e\+39, 0\]: each number must be within/],
    ['color', 'not a colour', /color "not a colour" is not a CSS colour/],
    ['color', { length: 3 }, /color must be a CSS colour .* or \[r, g, b\] from 0 to 1, got/],
    ['points', [[0, 0], [1, 0]], /points \[an object, an object\] has 2 points: from 3 to 1024 are allowed/],
    ['points', [0, 0, 1, 0, 0, 1e5], /points: point 3 \(0 100000\) is more than 5000 from the centre/],
    ['shape', 'circle', /shape "circle" is not one of "rectangle", "ellipse", "polygon"/],
  ];
  for (const [name, value, message] of BAD) {
    it(`${name}: ${String(value)}`, () => {
      expect(() => resolveMirrorOptions({ [name]: value }, 'addMirror')).toThrow(PlanarMirrorError);
      expect(() => resolveMirrorOptions({ [name]: value }, 'addMirror')).toThrow(message);
      expect(() => resolveMirrorOptions({ [name]: value }, 'addMirror')).toThrow(/^planar-mirror: addMirror: /);
    });
  }
  it('an options value that is not an object, or an unknown option name', () => {
    for (const bad of [null, 5, 'plane', [1, 2]]) {
      expect(() => resolveMirrorOptions(bad, 'addMirror')).toThrow(/addMirror: mirror options must be an object/);
    }
    expect(() => resolveMirrorOptions({ plain: [1, 0, 0, 0] }, 'Mirror.set')).toThrow(/Mirror.set: "plain" is not a mirror option \(allowed: plane, size/);
  });
});

describe('Mirror.set is atomic', () => {
  it('one bad option changes nothing, even the good ones before it', () => {
    const mirror = new Mirror({ plane: [0, 1, 0, 0], size: [4, 4] });
    const before = snapshot(mirror);
    expect(() => mirror.set({ plane: [1, 0, 0, 3], size: [-1, 1] })).toThrow(/Mirror.set: size \[-1, 1\]/);
    expect(() => mirror.set({ alpha: 0.1, clipping: 'bogus' as 'none' })).toThrow(/clipping/);
    expect(snapshot(mirror)).toBe(before);
    // A later plane change moves the quad together with the reflection (the size is still 4 x 4).
    mirror.set({ plane: [1, 0, 0, 3] });
    expect(Array.from(mirror.size)).toEqual([4, 4]);
    for (let i = 0; i < 12; i += 3) expect(mirror.corners[i]).toBeCloseTo(-3, 6);
    expect(mirror.reflection[12]).toBeCloseTo(-6, 6);
  });

  it('random option objects: valid ones are applied, invalid ones throw a PlanarMirrorError and change nothing', () => {
    const number = fc.oneof(fc.double(), fc.integer({ min: -10, max: 10 }), fc.constantFrom(0, -0, 1e39, 3e38, Number.NaN));
    const value = fc.oneof(
      number,
      fc.array(number, { maxLength: 5 }),
      fc.constantFrom('', 'off', 'on', 'bogus', 'discard', '1 0 0 4', '6 3', '0 1 0', '#ff0000', '0.3', null, undefined, true, false, {}),
    );
    const options = fc.dictionary(fc.constantFrom(...MIRROR_OPTION_NAMES, 'bogus'), value, { maxKeys: 4 });
    fc.assert(
      fc.property(options, (o) => {
        const mirror = new Mirror();
        const before = snapshot(mirror);
        try {
          mirror.set(o);
        } catch (error) {
          expect(error).toBeInstanceOf(PlanarMirrorError);
          expect(snapshot(mirror)).toBe(before);
          return;
        }
        for (const v of mirror.reflection) expect(Number.isFinite(v)).toBe(true);
        for (const v of mirror.corners) expect(Number.isNaN(v)).toBe(false);
        expect(mirror.alpha >= 0 && mirror.alpha <= 1).toBe(true);
      }),
      { numRuns: 500 },
    );
  });
});
