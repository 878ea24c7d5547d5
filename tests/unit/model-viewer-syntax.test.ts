import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { cameraOrbitType, cameraTargetType, elevationFromPolar, orbitLimitsType } from '../../src/element/camera-value-types';
import { angleType } from '../../src/element/single-term-type';
import { CameraRig } from '../../src/element/camera-rig';
import { hasUnits, parseLengthTriple, parseUnitTerms } from '../../src/text/css-units';

// model-viewer's value syntax at the attribute boundary: units, the two forms of camera-orbit
// (told apart by units), and what the rig makes of `auto` and `%` against the framing.

const orbit = (text: string) => cameraOrbitType.parse(text, 'camera-orbit');

describe('units', () => {
  it('angles in deg and rad, lengths in m, cm, mm, percentages as fractions, auto; any case', () => {
    expect(parseUnitTerms('30deg 0.5RAD 2m', 'x')).toEqual([
      { kind: 'number', value: 30, unit: 'deg' },
      { kind: 'number', value: 0.5, unit: 'rad' },
      { kind: 'number', value: 2, unit: 'm' },
    ]);
    expect(parseUnitTerms('25cm, 4mm 105%', 'x').map((t) => (t.kind === 'number' ? [t.value, t.unit] : t.kind))).toEqual([[0.25, 'm'], [0.004, 'm'], [1.05, '%']]);
    expect(parseUnitTerms('auto 1e1 -2.5', 'x').map((t) => (t.kind === 'number' ? t.value : t.kind))).toEqual(['auto', 10, -2.5]);
  });

  it('refuses what is not a number with a unit: other units, calc(), more than three terms', () => {
    for (const text of ['1em', '30 deg', 'calc(1m + 2m)', 'env(safe-area)', '1 2 3 4', '', 'deg', '1.2.3m']) {
      expect(() => parseUnitTerms(text, 'camera-orbit'), text).toThrow(PlanarMirrorError);
    }
    expect(() => parseUnitTerms('1em', 'camera-orbit')).toThrow('camera-orbit "1em": "1em" is not a number with deg, rad, m, cm, mm or %, nor auto');
  });

  it('a value is model-viewer\'s when one term has a unit; auto alone decides nothing', () => {
    expect(hasUnits(parseUnitTerms('0 75 9', 'x'))).toBe(false);
    expect(hasUnits(parseUnitTerms('auto auto auto', 'x'))).toBe(false);
    expect(hasUnits(parseUnitTerms('0 75deg 9', 'x'))).toBe(true);
  });

  it('a hotspot position: three lengths (bare numbers are metres)', () => {
    expect(parseLengthTriple('0.1m 20cm -3', 'data-position')).toEqual([0.1, 0.2, -3]);
    expect(() => parseLengthTriple('0 1', 'data-position')).toThrow('data-position "0 1" must be three lengths');
    expect(() => parseLengthTriple('0 auto 1', 'data-position')).toThrow(PlanarMirrorError);
    expect(() => parseLengthTriple('0 10deg 1', 'data-position')).toThrow('is not a length');
  });
});

describe('camera-orbit in both forms', () => {
  it('plain numbers: azimuth, elevation, distance, as before', () => {
    expect(orbit('30 25 9')).toEqual({ azimuth: 30, elevation: 25, distance: { value: 9, relative: false } });
    expect(() => orbit('0 95 9')).toThrow(/elevation must be from -89 to 89 degrees \(model-viewer's polar angle needs a unit: 75deg\)/);
  });

  it("model-viewer's form: theta, phi (polar: elevation = 90 - phi), radius; bare numbers radians and metres", () => {
    expect(orbit('0deg 75deg 105%')).toEqual({ azimuth: 0, elevation: 15, distance: { value: 1.05, relative: true } });
    const radians = orbit(`${Math.PI / 2} ${Math.PI / 3}rad 2m`);
    expect(radians.azimuth).toBeCloseTo(90, 10);
    expect(radians.elevation).toBeCloseTo(30, 10);
    expect(radians.distance).toEqual({ value: 2, relative: false });
    expect(orbit('45deg 120deg 50cm')).toEqual({ azimuth: 45, elevation: -30, distance: { value: 0.5, relative: false } });
  });

  it('auto and missing terms take the default; a phi at a pole is held at ±89° elevation', () => {
    expect(orbit('auto 60deg')).toEqual({ azimuth: null, elevation: 30, distance: null });
    expect(orbit('auto auto auto')).toEqual({ azimuth: null, elevation: null, distance: null });
    expect(orbit('10deg')).toEqual({ azimuth: 10, elevation: null, distance: null });
    expect(orbit('0deg 0deg 1m').elevation).toBe(89);
    expect(orbit('0deg 180deg 1m').elevation).toBe(-89);
    expect(elevationFromPolar(90)).toBe(0);
  });

  it('refuses angles for the radius, lengths for the angles, and no distance', () => {
    expect(() => orbit('0deg 75deg 10deg')).toThrow('camera-orbit: 10deg is not a length');
    expect(() => orbit('1m 75deg 1m')).toThrow('camera-orbit: 1m is not an angle');
    expect(() => orbit('0deg 75deg 0%')).toThrow(/distance must be above 0/);
    expect(() => orbit('0deg 75deg 2000m')).toThrow(/at most 1000/);
  });
});

describe('camera-target, field of view, limits', () => {
  it('camera-target: plain numbers, or m / cm / mm / auto per term', () => {
    expect(cameraTargetType.parse('0 0.5 0', 'camera-target')).toEqual([0, 0.5, 0]);
    expect(cameraTargetType.parse('0m 150cm auto', 'camera-target')).toEqual([0, 1.5, null]);
    expect(() => cameraTargetType.parse('0m 50% 0m', 'camera-target')).toThrow('a percentage is not allowed here');
  });

  it('field-of-view: 30deg, 0.5rad, degrees, auto; within 1..170', () => {
    const fov = angleType(1, 170, true);
    expect(fov.parse('30deg', 'field-of-view')).toBe(30);
    expect(fov.parse('0.5rad', 'field-of-view')).toBeCloseTo(28.6479, 3);
    expect(fov.parse('45', 'field-of-view')).toBe(45);
    expect(fov.parse('auto', 'field-of-view')).toBeNull();
    expect(fov.accept(60, 'field-of-view')).toBe(60);
    expect(() => fov.parse('180deg', 'field-of-view')).toThrow('field-of-view "180deg" must be from 1deg to 170deg');
    expect(() => fov.parse('1m', 'field-of-view')).toThrow('is not an angle');
  });

  it("limits in model-viewer's form: a least phi bounds the elevation from above", () => {
    const min = orbitLimitsType.parse('auto 30deg 80%', 'min-camera-orbit');
    expect(min).toEqual({ text: 'auto 30deg 80%', azimuth: null, elevation: 60, polar: true, distance: { value: 0.8, relative: true } });
    const rig = newRig();
    rig.setLimits('min', min);
    rig.setLimits('max', orbitLimitsType.parse('auto 100deg 200%', 'max-camera-orbit'));
    rig.frame(10, [0, 1, 0]);
    expect([rig.min[1], rig.max[1]]).toEqual([-10, 60]);
    expect([rig.min[2], rig.max[2]]).toEqual([8, 20]);
  });
});

function newRig(): CameraRig {
  const rig = new CameraRig();
  rig.decay = 0;
  rig.autoRotate = false;
  rig.rotationPerSecond = 32;
  rig.autoRotateDelay = 3000;
  rig.orbitSensitivity = 1;
  rig.setLimits('min', orbitLimitsType.parse('auto auto auto', 'min-camera-orbit'));
  rig.setLimits('max', orbitLimitsType.parse('auto auto auto', 'max-camera-orbit'));
  return rig;
}

describe('the rig resolves auto and % against the framing', () => {
  it('105% is of the framed distance, again when a model is framed', () => {
    const rig = newRig();
    rig.setOrbit(orbit('0deg 75deg 105%'));
    expect(rig.orbit()).toEqual([0, 15, 9 * 1.05]);
    rig.frame(4, [0, 1, 0]);
    expect(rig.orbit()[2]).toBeCloseTo(4.2, 12);
    rig.setOrbit(orbit('auto auto 2m'));
    rig.frame(6, null);
    expect(rig.orbit()).toEqual([30, 25, 2]);
  });

  it('camera-target auto entries are the framing\'s', () => {
    const rig = newRig();
    rig.setTarget(cameraTargetType.parse('1m auto auto', 'camera-target'));
    rig.frame(4, [0, 2, 3]);
    expect([...rig.target]).toEqual([1, 2, 3]);
  });

  it('zoom: distance to its limit, then the field of view to min-field-of-view; out again the same way back', () => {
    const rig = newRig();
    rig.setOrbit(orbit('0 0 1'));
    rig.setFieldOfView('fov', 45);
    rig.zoom(0.25);
    // 1 → 0.5 (the least distance), the other half narrows the field of view: 45 → 25 (its least).
    expect(rig.goal.distance).toBe(0.5);
    expect(rig.goalFov).toBe(25);
    rig.zoom(1.2);
    expect(rig.goal.distance).toBe(0.5);
    expect(rig.goalFov).toBeCloseTo(30, 12);
    rig.zoom(2);
    expect(rig.goalFov).toBe(45);
    expect(rig.goal.distance).toBeCloseTo(0.5 * 2 / 1.5, 12);
  });

  it('auto-rotate waits auto-rotate-delay, turns at rotation-per-second and announces automatic changes', () => {
    const rig = newRig();
    rig.setOrbit(orbit('0 10 5'));
    expect(rig.takeChange()).toBe('none');
    rig.autoRotate = true;
    rig.step(2, false);
    expect(rig.orbit()[0]).toBe(0);
    expect(rig.takeChange()).toBeNull();
    rig.step(1, false);
    expect(rig.orbit()[0]).toBe(32);
    expect(rig.takeChange()).toBe('automatic');
    rig.interacted();
    rig.step(1, false);
    expect(rig.orbit()[0]).toBe(32);
  });
});
