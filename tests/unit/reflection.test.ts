import fc from 'fast-check';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { planeDistance } from '../../src/math/plane';
import { reflectionMatrix } from '../../src/math/reflection';
import { plane as planeArb, point as pointArb, RUNS } from './helpers/arbitraries';
import { expectNear } from './helpers/near';

const IDENTITY = Array.from(mat4.create());

describe('reflectionMatrix', () => {
  it('separate output: the floor y = 2 reflects y to 4 - y', () => {
    const out = mat4.create();
    expect(reflectionMatrix(out, [0, 1, 0, -2])).toBe(out);
    expectNear(out, [1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 0, 0, 4, 0, 1]);
    expectNear(vec3.transformMat4(vec3.create(), [1, 0, 3], out), [1, 4, 3]);
  });

  it('the plane x = 1 (normal -X) reflects x to 2 - x', () => {
    const r = reflectionMatrix(mat4.create(), [-1, 0, 0, 1]);
    expectNear(vec3.transformMat4(vec3.create(), [5, 2, 3], r), [-3, 2, 3]);
  });

  it('output aliases the plane storage: same result', () => {
    const p = [0.6, 0, 0.8, -3];
    const shared = [...p, ...new Array<number>(12).fill(7)];
    const expected = reflectionMatrix(new Array<number>(16), p);
    expect(reflectionMatrix(shared, shared)).toBe(shared);
    expectNear(shared, expected, 0);
  });

  it('inputs untouched', () => {
    const p = [0.6, 0, 0.8, -3];
    reflectionMatrix(mat4.create(), p);
    expect(p).toEqual([0.6, 0, 0.8, -3]);
  });

  describe.each([
    ['float64', () => new Float64Array(16), 1e-12],
    ['float32 (gl-matrix default)', () => mat4.create(), 2e-6],
  ])('properties over random planes, %s', (_name, make, eps) => {
    it('is an involution: R·R = I', () => {
      fc.assert(
        fc.property(planeArb, (p) => {
          const r = reflectionMatrix(make(), p);
          expectNear(mat4.multiply(make(), r, r), IDENTITY, eps * (1 + Math.abs(p[3])));
        }),
        { numRuns: RUNS },
      );
    });

    it('has determinant -1', () => {
      fc.assert(
        fc.property(planeArb, (p) => {
          expectNear(mat4.determinant(reflectionMatrix(make(), p)), -1, eps * 10);
        }),
        { numRuns: RUNS },
      );
    });

    it('fixes points of the plane', () => {
      fc.assert(
        fc.property(planeArb, pointArb, (p, x) => {
          const dist = planeDistance(p, x);
          const onPlane = [x[0] - dist * p[0], x[1] - dist * p[1], x[2] - dist * p[2]];
          const image = vec3.transformMat4([0, 0, 0], onPlane, reflectionMatrix(make(), p));
          expectNear(image, onPlane, eps * 200);
        }),
        { numRuns: RUNS },
      );
    });

    it('maps a point to the opposite side at the same distance', () => {
      fc.assert(
        fc.property(planeArb, pointArb, (p, x) => {
          const image = vec3.transformMat4([0, 0, 0], x, reflectionMatrix(make(), p));
          expectNear(planeDistance(p, image), -planeDistance(p, x), eps * 500);
        }),
        { numRuns: RUNS },
      );
    });

    it('flips the normal (as a direction) and keeps directions in the plane', () => {
      fc.assert(
        fc.property(planeArb, pointArb, (p, v) => {
          const r = reflectionMatrix(make(), p);
          const n = vec4.transformMat4([0, 0, 0, 0], [p[0], p[1], p[2], 0], r);
          expectNear(n, [-p[0], -p[1], -p[2], 0], eps);
          const along = v[0] * p[0] + v[1] * p[1] + v[2] * p[2];
          const inPlane = [v[0] - along * p[0], v[1] - along * p[1], v[2] - along * p[2], 0];
          expectNear(vec4.transformMat4([0, 0, 0, 0], inPlane, r), inPlane, eps * 200);
        }),
        { numRuns: RUNS },
      );
    });
  });
});
