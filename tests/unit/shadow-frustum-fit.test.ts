import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { casterSphere } from '../../src/render/caster-bounds';
import { DirectionalLight } from '../../src/render/directional-light';
import type { SceneObject } from '../../src/scene/scene-object';

/** The clip-space extremes of a sphere's six axis points under the light's matrix. */
function clipExtremes(light: DirectionalLight, [x, y, z, r]: number[]): number {
  let most = 0;
  for (const [dx, dy, dz] of [[r, 0, 0], [-r, 0, 0], [0, r, 0], [0, -r, 0], [0, 0, r], [0, 0, -r]]) {
    const p = vec4.transformMat4(vec4.create(), [x + dx, y + dy, z + dz, 1], light.viewProjection);
    most = Math.max(most, Math.abs(p[0] / p[3]), Math.abs(p[1] / p[3]), Math.abs(p[2] / p[3]));
  }
  return most;
}

function caster(sphere: number[], castsShadow = true, visible = true): SceneObject {
  return { visible, castsShadow, getBoundingSphere: (out) => (vec4.copy(out, sphere as unknown as vec4), true), draw: () => {} };
}

describe('the sun\'s shadow frustum', () => {
  it('keeps its fixed frustum for casters inside it (the same map, the same image)', () => {
    const fixed = new DirectionalLight();
    fixed.update();
    const fitted = new DirectionalLight();
    fitted.update(vec4.fromValues(0.5, 1, -0.5, 2));
    expect(Array.from(fitted.viewProjection)).toEqual(Array.from(fixed.viewProjection));
  });

  it('grows to hold a model wider than ±5 units, and deeper than its near and far', () => {
    const light = new DirectionalLight();
    const wide = [14, 0.5, -3, 4];
    light.update();
    expect(clipExtremes(light, wide)).toBeGreaterThan(1);
    light.update(vec4.fromValues(wide[0], wide[1], wide[2], wide[3]));
    expect(clipExtremes(light, wide)).toBeLessThanOrEqual(1 + 1e-6);
    const deep = [-20, 30, -25, 3];
    light.update(vec4.fromValues(deep[0], deep[1], deep[2], deep[3]));
    expect(clipExtremes(light, deep)).toBeLessThanOrEqual(1 + 1e-6);
    expect(mat4.determinant(light.viewProjection)).not.toBe(0);
  });
});

describe('casterSphere', () => {
  it('holds every visible caster, and leaves out the hidden and those that cast none', () => {
    const out = vec4.create();
    const sphere = casterSphere(out, [caster([10, 0, 0, 1]), caster([-10, 0, 0, 1]), caster([0, 50, 0, 1], false), caster([0, -50, 0, 1], true, false)]);
    expect(sphere).not.toBeNull();
    expect(Array.from(sphere!).slice(0, 3)).toEqual([0, 0, 0]);
    expect(sphere![3]).toBeCloseTo(Math.hypot(22, 2, 2) / 2, 6);
    expect(casterSphere(out, [caster([0, 0, 0, 1], false)])).toBeNull();
  });
});
