import fc from 'fast-check';
import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { panelLighting } from '../../src/programs/panel-lighting';
import type { LightingSettings } from '../../src/scene/lighting';
import { unitVector } from './helpers/arbitraries';

const light = (sky: number[], ground: number[], hemisphereIntensity: number, directionalIntensity: number): LightingSettings => ({
  sky: sky as [number, number, number],
  ground: ground as [number, number, number],
  hemisphereIntensity,
  directionalIntensity,
});

function terms(color: number[], normal: number[], lightDirection: number[], up: number[], lighting: LightingSettings) {
  const ambient = vec3.create();
  const direct = vec3.create();
  panelLighting(ambient, direct, color as vec3, normal as vec3, lightDirection as vec3, up as vec3, lighting);
  return { ambient: Array.from(ambient), direct: Array.from(direct) };
}

describe('panelLighting', () => {
  it('facing the light and the sky: ambient = colour × sky, direct = colour × light', () => {
    const { ambient, direct } = terms([0.5, 0.25, 0], [0, 1, 0], [0, 1, 0], [0, 1, 0], light([0.4, 0.4, 0.8], [0, 0, 0], 1, 2));
    expect(ambient[0]).toBeCloseTo(0.2, 6);
    expect(ambient[1]).toBeCloseTo(0.1, 6);
    expect(ambient[2]).toBe(0);
    expect(direct[0]).toBeCloseTo(1, 6);
    expect(direct[1]).toBeCloseTo(0.5, 6);
  });

  it('turned from the light and the sky: the ground colour only, no direct light', () => {
    const { ambient, direct } = terms([1, 1, 1], [0, -1, 0], [0, 1, 0], [0, 1, 0], light([1, 1, 1], [0.2, 0.4, 0.6], 0.5, 3));
    expect(ambient[0]).toBeCloseTo(0.1, 6);
    expect(ambient[1]).toBeCloseTo(0.2, 6);
    expect(ambient[2]).toBeCloseTo(0.3, 6);
    expect(direct).toEqual([0, 0, 0]);
  });

  it('a wall lit at 60 degrees: half the directional light, sky and ground half each', () => {
    const toLight = [Math.cos(Math.PI / 3), Math.sin(Math.PI / 3), 0];
    const { ambient, direct } = terms([0.4, 0.4, 0.4], [1, 0, 0], toLight, [0, 1, 0], light([1, 1, 1], [0.2, 0.2, 0.2], 1, 2));
    expect(ambient[0]).toBeCloseTo(0.4 * 0.6, 6);
    expect(direct[0]).toBeCloseTo(0.4 * 2 * 0.5, 6);
  });

  it('property: non-negative, and the direct term largest when the panel faces the light', () => {
    const lighting = light([0.4, 0.4, 0.44], [0.08, 0.08, 0.08], 1, 1.6);
    fc.assert(
      fc.property(unitVector, unitVector, unitVector, fc.double({ min: 0, max: 1, noNaN: true }), (n, toLight, up, albedo) => {
        const color = [albedo, albedo, albedo];
        const facing = terms(color, n, n, up, lighting);
        const other = terms(color, n, toLight, up, lighting);
        for (let i = 0; i < 3; i++) {
          expect(other.ambient[i]).toBeGreaterThanOrEqual(0);
          expect(other.direct[i]).toBeGreaterThanOrEqual(0);
          expect(facing.direct[i]).toBeGreaterThanOrEqual(other.direct[i] - 1e-6);
          expect(facing.ambient[i]).toBeCloseTo(other.ambient[i], 6);
        }
      }),
      { numRuns: 500 },
    );
  });
});
