import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { boundingSphere, transformSphere } from '../../src/geometry/bounding-sphere';

describe('boundingSphere', () => {
  it('centres on the bounding box and reaches the farthest point', () => {
    const s = boundingSphere(vec4.create(), [0, 0, 0, 2, 0, 0, 0, 4, 0]);
    expect(Array.from(s).slice(0, 3)).toEqual([1, 2, 0]);
    expect(s[3]).toBeCloseTo(Math.hypot(1, 2), 6);
  });

  it('gives the point sphere at the origin for no positions', () => {
    expect(Array.from(boundingSphere(vec4.fromValues(9, 9, 9, 9), []))).toEqual([0, 0, 0, 0]);
  });
});

describe('transformSphere', () => {
  it('moves the centre and stretches the radius by the largest axis scale', () => {
    const m = mat4.create();
    mat4.translate(m, m, [1, 2, 3]);
    mat4.rotateY(m, m, 0.7);
    mat4.scale(m, m, [2, 5, 3]);
    const out = transformSphere(vec4.create(), vec4.fromValues(1, 0, 0, 0.5), m);
    expect(out[3]).toBeCloseTo(2.5, 6);
    // (1, 0, 0) scaled by 2, turned 0.7 rad about +Y, moved by (1, 2, 3).
    expect(out[0]).toBeCloseTo(1 + 2 * Math.cos(0.7), 6);
    expect(out[1]).toBeCloseTo(2, 6);
    expect(out[2]).toBeCloseTo(3 - 2 * Math.sin(0.7), 6);
  });

  it('holds every transformed point of the sphere', () => {
    const m = mat4.fromValues(1, 0.5, 0, 0, 0, 2, 0.3, 0, 0.2, 0, 0.7, 0, 4, -1, 2, 1);
    const sphere = vec4.fromValues(0.3, -0.2, 0.1, 1.5);
    const out = transformSphere(vec4.create(), sphere, m);
    for (let k = 0; k < 200; k++) {
      const theta = k * 2.39996, z = 1 - (2 * (k + 0.5)) / 200, r = Math.sqrt(1 - z * z);
      const p = [sphere[0] + 1.5 * r * Math.cos(theta), sphere[1] + 1.5 * r * Math.sin(theta), sphere[2] + 1.5 * z];
      const q = [0, 1, 2].map((i) => m[i] * p[0] + m[4 + i] * p[1] + m[8 + i] * p[2] + m[12 + i]);
      expect(Math.hypot(q[0] - out[0], q[1] - out[1], q[2] - out[2])).toBeLessThanOrEqual(out[3] + 1e-9);
    }
  });
});

describe('transformSphere on a rotation and scale', () => {
  it('is exact: the radius times the largest scale, not more', () => {
    const m = mat4.fromRotationTranslationScale(mat4.create(), [0.2, 0.3, 0.1, Math.sqrt(1 - 0.14)], [0, 0, 0], [1, 3, 2]);
    expect(transformSphere(vec4.create(), vec4.fromValues(0, 0, 0, 1), m)[3]).toBeCloseTo(3, 5);
  });
});
