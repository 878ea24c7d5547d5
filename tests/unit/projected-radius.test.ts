import { mat4, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { pixelScale, projectedRadius } from '../../src/math/projected-radius';

describe('projectedRadius', () => {
  // 90 degrees vertical on a 200-pixel view: at distance d, y = d fills half the view (100 px).
  const projection = mat4.perspective(mat4.create(), Math.PI / 2, 1, 0.1, 100);
  const view = mat4.lookAt(mat4.create(), [0, 0, 0], [0, 0, -1], [0, 1, 0]);
  const viewProjection = mat4.multiply(mat4.create(), projection, view);
  const scale = pixelScale(projection[5], 200);

  it('scales with the view: pixels per unit of y / w', () => {
    expect(scale).toBeCloseTo(100, 6);
    expect(pixelScale(-projection[5], 200)).toBeCloseTo(100, 6);
  });

  it('divides by the distance to the near side, so it never says less than the sphere shows', () => {
    // A sphere of radius 1 at 10: the near side at 9, 100 / 9 px; its true silhouette ~ 100 / sqrt(99).
    expect(projectedRadius(viewProjection, vec3.fromValues(0, 0, -10), 1, scale)).toBeCloseTo(100 / 9, 6);
    expect(projectedRadius(viewProjection, vec3.fromValues(0, 0, -10), 1, scale)).toBeGreaterThan(100 / Math.sqrt(99));
    // Off the axis it is measured by depth (clip w), as far: the same.
    expect(projectedRadius(viewProjection, vec3.fromValues(5, 0, -10), 1, scale)).toBeCloseTo(100 / 9, 6);
    // Twice as far, about half.
    expect(projectedRadius(viewProjection, vec3.fromValues(0, 0, -20), 1, scale)).toBeCloseTo(100 / 19, 6);
  });

  it('is Infinity once the eye is within a radius of the sphere, or behind it', () => {
    expect(projectedRadius(viewProjection, vec3.fromValues(0, 0, -0.5), 1, scale)).toBe(Infinity);
    expect(projectedRadius(viewProjection, vec3.fromValues(0, 0, 10), 1, scale)).toBe(Infinity);
  });
});
