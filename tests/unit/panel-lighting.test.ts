import fc from 'fast-check';
import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { panelLighting } from '../../src/programs/panel-lighting';
import { defaultLighting, type LightingSettings } from '../../src/scene/lighting';
import { unitVector } from './helpers/arbitraries';

const light = (sunColor: number[], sunIntensity: number): LightingSettings => ({
  ...defaultLighting(),
  sunColor: sunColor as [number, number, number],
  sunIntensity,
});

function direct(color: number[], normal: number[], lightDirection: number[], lighting: LightingSettings): number[] {
  const out = vec3.create();
  panelLighting(out, color as vec3, normal as vec3, lightDirection as vec3, lighting);
  return Array.from(out);
}

describe('panelLighting', () => {
  it('facing the sun: colour × sun colour × intensity / π (Lambert)', () => {
    const out = direct([0.5, 0.25, 0], [0, 1, 0], [0, 1, 0], light([1, 0.5, 1], 2));
    expect(out[0]).toBeCloseTo((0.5 * 2) / Math.PI, 6);
    expect(out[1]).toBeCloseTo((0.25 * 0.5 * 2) / Math.PI, 6);
    expect(out[2]).toBe(0);
  });

  it('turned from the sun: nothing', () => {
    expect(direct([1, 1, 1], [0, -1, 0], [0, 1, 0], light([1, 1, 1], 3))).toEqual([0, 0, 0]);
  });

  it('a wall lit at 60 degrees from its normal gets half', () => {
    const toLight = [Math.cos(Math.PI / 3), Math.sin(Math.PI / 3), 0];
    expect(direct([0.4, 0.4, 0.4], [1, 0, 0], toLight, light([1, 1, 1], 3))[0]).toBeCloseTo((0.4 * 3 * 0.5) / Math.PI, 6);
  });

  it('property: non-negative, and largest when the panel faces the sun', () => {
    const lighting = defaultLighting();
    fc.assert(
      fc.property(unitVector, unitVector, fc.double({ min: 0, max: 1, noNaN: true }), (n, toLight, albedo) => {
        const color = [albedo, albedo, albedo];
        const facing = direct(color, n, n, lighting);
        const other = direct(color, n, toLight, lighting);
        for (let i = 0; i < 3; i++) {
          expect(other[i]).toBeGreaterThanOrEqual(0);
          expect(facing[i]).toBeGreaterThanOrEqual(other[i] - 1e-6);
        }
      }),
      { numRuns: 500 },
    );
  });
});
