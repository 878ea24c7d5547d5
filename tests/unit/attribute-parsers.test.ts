import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { directionType, shadowMapSizeType } from '../../src/element/attribute-value-types';
import { cameraOrbitType, orbitLimitsType } from '../../src/element/camera-value-types';
import { parseChoice, parseInteger, parseNumberInRange } from '../../src/text/attribute-parsers';

// The attribute parsers and value types at the edges of what they accept (the fuzz suite checks
// that anything else gives a PlanarMirrorError; these say exactly where the edges are).

describe('attribute parsers: the edges of what they accept', () => {
  it('a number in range includes both ends', () => {
    expect(parseNumberInRange('0', 'alpha', 0, 1)).toBe(0);
    expect(parseNumberInRange('1', 'alpha', 0, 1)).toBe(1);
    expect(() => parseNumberInRange('1.0001', 'alpha', 0, 1)).toThrow('alpha "1.0001" must be from 0 to 1');
    expect(() => parseNumberInRange('-0.0001', 'alpha', 0, 1)).toThrow('alpha "-0.0001" must be from 0 to 1');
  });

  it('choices ignore case and surrounding spaces', () => {
    expect(parseChoice(' Oblique ', 'clipping', ['oblique', 'none'])).toBe('oblique');
    expect(() => parseChoice('obliq', 'clipping', ['oblique', 'none'])).toThrow('clipping "obliq" is not one of "oblique", "none"');
  });

  it('whole numbers, and shadow map sizes that are powers of two from 128 to 4096', () => {
    expect(parseInteger('3', 'recursion', 1, 8)).toBe(3);
    expect(() => parseInteger('2.5', 'recursion', 1, 8)).toThrow('recursion "2.5" must be a whole number');
    const size = (text: string) => shadowMapSizeType.parse(text, 'shadow-map-size');
    expect([128, 256, 1024, 4096].map((n) => size(String(n)))).toEqual([128, 256, 1024, 4096]);
    expect(() => size('1000')).toThrow('must be a power of two');
    expect(() => size('3072')).toThrow('must be a power of two');
    expect(() => size('8192')).toThrow('must be from 128 to 4096');
    expect(shadowMapSizeType.accept(512, 'shadow-map-size')).toBe(512);
    expect(() => shadowMapSizeType.accept(500, 'shadow-map-size')).toThrow('shadow-map-size 500 must be a power of two');
  });

  it('a direction 1e-8 long is accepted; a shorter one is the zero vector', () => {
    expect(directionType.parse('1e-8 0 0', 'sun-direction')).toEqual([1e-8, 0, 0]);
    expect(() => directionType.parse('0 9e-9 0', 'sun-direction')).toThrow('sun-direction [0, 9e-9, 0] must not be the zero vector');
  });

  it('camera-orbit: elevation from -89 to 89, distance above 0 and at most 1000', () => {
    const orbit = (text: string) => {
      const { azimuth, elevation, distance } = cameraOrbitType.parse(text, 'camera-orbit');
      return [azimuth, elevation, distance?.value];
    };
    expect(orbit('30 25 9')).toEqual([30, 25, 9]);
    expect(orbit('0 -89 1000')).toEqual([0, -89, 1000]);
    expect(orbit('0 89 0.001')).toEqual([0, 89, 0.001]);
    for (const text of ['0 -89.5 9', '0 89.5 9', '0 -90 9']) {
      expect(() => orbit(text)).toThrow(/camera-orbit \[.*\]: elevation must be from -89 to 89 degrees/);
    }
    for (const text of ['0 0 0', '0 0 -1', '0 0 1000.5']) {
      expect(() => orbit(text)).toThrow(/camera-orbit \[.*\]: distance must be above 0 and at most 1000/);
    }
    expect(() => orbit('0 0')).toThrow(PlanarMirrorError);
  });

  it('orbit limits: three entries, each a number in its range or auto', () => {
    const limits = (text: string) => orbitLimitsType.parse(text, 'min-camera-orbit');
    expect(limits('-90 auto 2')).toEqual({ text: '-90 auto 2', azimuth: -90, elevation: null, polar: false, distance: { value: 2, relative: false } });
    expect(limits('AUTO auto auto')).toMatchObject({ azimuth: null, elevation: null, distance: null });
    expect(() => limits('0 0')).toThrow('min-camera-orbit "0 0" must be three values');
    expect(() => limits('0 95 1')).toThrow('min-camera-orbit "95" must be from -89 to 89');
    expect(() => limits('0 0 0')).toThrow('min-camera-orbit "0" must be from 0.01 to 1000');
  });
});
