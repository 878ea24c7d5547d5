import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import {
  parseCameraOrbit,
  parseChoice,
  parseDirection,
  parseInteger,
  parseNumberInRange,
  parseShadowMapSize,
  parseSwitch,
} from '../../src/text/attribute-parsers';

// The attribute parsers at the edges of what they accept (the fuzz suite checks that anything
// else gives a PlanarMirrorError; these say exactly where the edges are).

describe('attribute parsers: the edges of what they accept', () => {
  it('a number in range includes both ends', () => {
    expect(parseNumberInRange('0', 'alpha', 0, 1)).toBe(0);
    expect(parseNumberInRange('1', 'alpha', 0, 1)).toBe(1);
    expect(() => parseNumberInRange('1.0001', 'alpha', 0, 1)).toThrow('alpha "1.0001" must be from 0 to 1');
    expect(() => parseNumberInRange('-0.0001', 'alpha', 0, 1)).toThrow('alpha "-0.0001" must be from 0 to 1');
  });

  it('choices and switches ignore case and surrounding spaces', () => {
    expect(parseChoice(' Oblique ', 'clipping', ['oblique', 'none'])).toBe('oblique');
    expect(() => parseChoice('obliq', 'clipping', ['oblique', 'none'])).toThrow('clipping "obliq" is not one of "oblique", "none"');
    expect(parseSwitch(' ON ', 'shadows')).toBe(true);
    expect(parseSwitch('\tOff', 'shadows')).toBe(false);
    expect(() => parseSwitch('maybe', 'shadows')).toThrow('shadows "maybe" must be on/off (or true/false)');
  });

  it('whole numbers, and shadow map sizes that are powers of two from 128 to 4096', () => {
    expect(parseInteger('3', 'recursion', 1, 8)).toBe(3);
    expect(() => parseInteger('2.5', 'recursion', 1, 8)).toThrow('recursion "2.5" must be a whole number');
    expect([128, 256, 1024, 4096].map((n) => parseShadowMapSize(String(n), 'shadow-map-size'))).toEqual([128, 256, 1024, 4096]);
    expect(() => parseShadowMapSize('1000', 'shadow-map-size')).toThrow('must be a power of two');
    expect(() => parseShadowMapSize('3072', 'shadow-map-size')).toThrow('must be a power of two');
    expect(() => parseShadowMapSize('8192', 'shadow-map-size')).toThrow('must be from 128 to 4096');
  });

  it('a direction 1e-8 long is accepted; a shorter one is the zero vector', () => {
    expect(parseDirection('1e-8 0 0', 'up')).toEqual([1e-8, 0, 0]);
    expect(() => parseDirection('0 9e-9 0', 'up')).toThrow('up "0 9e-9 0" must not be the zero vector');
  });

  it('camera-orbit: elevation from -89 to 89, distance above 0 and at most 1000', () => {
    expect(parseCameraOrbit('30 25 9', 'camera-orbit')).toEqual([30, 25, 9]);
    expect(parseCameraOrbit('0 -89 1000', 'camera-orbit')).toEqual([0, -89, 1000]);
    expect(parseCameraOrbit('0 89 0.001', 'camera-orbit')).toEqual([0, 89, 0.001]);
    for (const text of ['0 -89.5 9', '0 89.5 9', '0 -90 9']) {
      expect(() => parseCameraOrbit(text, 'camera-orbit')).toThrow(`camera-orbit "${text}": elevation must be from -89 to 89 degrees`);
    }
    for (const text of ['0 0 0', '0 0 -1', '0 0 1000.5']) {
      expect(() => parseCameraOrbit(text, 'camera-orbit')).toThrow(`camera-orbit "${text}": distance must be above 0 and at most 1000`);
    }
    expect(() => parseCameraOrbit('0 0', 'camera-orbit')).toThrow(PlanarMirrorError);
  });
});
