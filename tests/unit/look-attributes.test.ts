import { describe, expect, it } from 'vitest';
import { applyLookAttribute, defaultLook, DEFAULT_SUN_DIRECTION, isLookAttribute } from '../../src/element/look-attributes';
import { defaultLighting } from '../../src/scene/lighting';

describe('look attributes', () => {
  it('start transparent, with the default light and the sun towards (3, 8, 4)', () => {
    const look = defaultLook();
    expect(look.clearColor).toEqual([0, 0, 0, 0]);
    expect(look.lighting).toEqual(defaultLighting());
    const length = Math.hypot(...DEFAULT_SUN_DIRECTION);
    look.sunDirection.forEach((v, i) => expect(v).toBeCloseTo(DEFAULT_SUN_DIRECTION[i] / length, 12));
  });

  it('parse numbers and directions, and restore defaults on null', () => {
    const look = defaultLook();
    applyLookAttribute(look, 'exposure', '2.5');
    applyLookAttribute(look, 'environment-intensity', '0');
    applyLookAttribute(look, 'sun-intensity', '12');
    applyLookAttribute(look, 'shadow-intensity', '0.25');
    applyLookAttribute(look, 'sun-direction', '0 2 0');
    expect(look.lighting).toMatchObject({ exposure: 2.5, environmentIntensity: 0, sunIntensity: 12, shadowIntensity: 0.25 });
    expect(look.sunDirection).toEqual([0, 1, 0]);
    for (const name of ['exposure', 'environment-intensity', 'sun-intensity', 'shadow-intensity', 'sun-direction'] as const) {
      applyLookAttribute(look, name, null);
    }
    expect(look).toEqual(defaultLook());
  });

  it('refuse out-of-range values, changing nothing', () => {
    const look = defaultLook();
    expect(() => applyLookAttribute(look, 'exposure', '-1')).toThrow(/exposure "-1" must be from 0 to 100/);
    expect(() => applyLookAttribute(look, 'shadow-intensity', '1.5')).toThrow(/shadow-intensity "1.5" must be from 0 to 1/);
    expect(() => applyLookAttribute(look, 'sun-intensity', 'bright')).toThrow(/sun-intensity/);
    expect(() => applyLookAttribute(look, 'sun-direction', '0 0 0')).toThrow(/must not be the zero vector/);
    expect(look).toEqual(defaultLook());
  });

  it('background "transparent" (any case) needs no colour parser', () => {
    const look = defaultLook();
    look.clearColor.splice(0, 4, 1, 1, 1, 1);
    applyLookAttribute(look, 'background', ' Transparent ');
    expect(look.clearColor).toEqual([0, 0, 0, 0]);
    expect(isLookAttribute('background')).toBe(true);
    expect(isLookAttribute('plane')).toBe(false);
  });
});
