import { vec3, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { panelLighting } from '../../src/programs/panel-lighting';
import { surfaceLighting, surfaceShaderApplies } from '../../src/programs/surface-lighting';
import { defaultLighting } from '../../src/scene/lighting';
import type { MeshMaterial } from '../../src/scene/material';

const film = (changes: Partial<MeshMaterial> = {}): MeshMaterial => ({
  color: vec3.fromValues(0.6, 0.3, 0.1),
  opacity: 0.4,
  metalness: 0,
  roughness: 1,
  emissive: vec3.create(),
  ...changes,
});

function terms(material: MeshMaterial, normal: number[], toSun: number[]) {
  const direct = vec3.create();
  const diffuse = vec3.create();
  const sunLit = surfaceLighting(direct, diffuse, material, normal as vec3, toSun as vec3, defaultLighting());
  return { direct: Array.from(direct), diffuse: Array.from(diffuse), sunLit };
}

describe('surfaceShaderApplies', () => {
  it('a lit surface in a pass without a discard plane: yes', () => {
    expect(surfaceShaderApplies(film(), vec4.fromValues(0, 0, 0, 1))).toBe(true);
  });

  it('a pass with a discard plane: no (the surface shader does not discard)', () => {
    expect(surfaceShaderApplies(film(), vec4.fromValues(0, 1, 0, -0.5))).toBe(false);
  });

  it('an unlit material: no (the lit shader shows its colour without light)', () => {
    expect(surfaceShaderApplies(film({ unlit: true }), vec4.fromValues(0, 0, 0, 1))).toBe(false);
  });
});

describe('surfaceLighting', () => {
  it('a matte film facing the sun: the panel lighting of its colour, and the shadow taps taken', () => {
    const material = film();
    const out = terms(material, [0, 1, 0], [0, 1, 0]);
    const expected = vec3.create();
    panelLighting(expected, material.color, [0, 1, 0], [0, 1, 0], defaultLighting());
    expect(out.diffuse).toEqual(Array.from(material.color).map(Math.fround));
    for (let i = 0; i < 3; i++) expect(out.direct[i]).toBeCloseTo(expected[i], 6);
    expect(out.direct[0]).toBeGreaterThan(0);
    expect(out.sunLit).toBe(true);
  });

  it('metalness darkens the film as the lit shader does: colour × (1 − metalness)', () => {
    const out = terms(film({ metalness: 0.75 }), [0, 1, 0], [0, 1, 0]);
    expect(out.diffuse[0]).toBeCloseTo(0.6 * 0.25, 6);
    expect(out.diffuse[1]).toBeCloseTo(0.3 * 0.25, 6);
    expect(out.direct[0]).toBeCloseTo((0.6 * 0.25 * defaultLighting().sunIntensity * defaultLighting().sunColor[0]) / Math.PI, 6);
  });

  it('turned from the sun (or edge-on to it): no direct light and no shadow taps, the environment still', () => {
    for (const toSun of [[0, -1, 0], [1, 0, 0]]) {
      const out = terms(film(), [0, 1, 0], toSun);
      expect(out.direct).toEqual([0, 0, 0]);
      expect(out.sunLit).toBe(false);
      expect(out.diffuse[0]).toBeCloseTo(0.6, 6);
    }
  });
});
