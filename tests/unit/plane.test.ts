import fc from 'fast-check';
import { mat4, quat, vec3, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import {
  MIN_NORMAL_LENGTH,
  normalizePlane,
  planeDistance,
  planePoint,
  transformPlane,
  keepsAll,
  KEEP_ALL_PLANE,
} from '../../src/math/plane';
import { plane as planeArb, point as pointArb, RUNS, unitVector } from './helpers/arbitraries';
import { expectNear } from './helpers/near';

describe('normalizePlane', () => {
  it('separate output', () => {
    const out = vec4.create();
    expect(normalizePlane(out, [0, 3, 4, 10])).toBe(out);
    expectNear(out, [0, 0.6, 0.8, 2]);
  });

  it('output aliases the input', () => {
    const p = vec4.fromValues(0, 3, 4, 10);
    expect(normalizePlane(p, p)).toBe(p);
    expectNear(p, [0, 0.6, 0.8, 2]);
  });

  it('inputs untouched', () => {
    const p = [0, 3, 4, 10];
    normalizePlane(vec4.create(), p);
    expect(p).toEqual([0, 3, 4, 10]);
  });

  it('normalises components near the largest double without overflow', () => {
    const out = vec4.create();
    normalizePlane(out, [1.7e308, 0, 1.7e308, 1.7e308]);
    expectNear(out, [Math.SQRT1_2, 0, Math.SQRT1_2, Math.SQRT1_2], 1e-6);
  });

  it('throws on a non-finite normal', () => {
    expect(() => normalizePlane(vec4.create(), [Infinity, 0, 0, 0])).toThrow(PlanarMirrorError);
  });

  it('throws on a zero normal, naming the plane', () => {
    expect(() => normalizePlane(vec4.create(), [0, 0, 0, 1])).toThrow(PlanarMirrorError);
    expect(() => normalizePlane(vec4.create(), [0, 0, 0, 1])).toThrow('(0, 0, 0, 1)');
  });

  it('property: a unit normal, and the same set of points', () => {
    fc.assert(
      fc.property(planeArb, fc.double({ min: 0.01, max: 100, noNaN: true }), pointArb, (p, k, x) => {
        const scaled = [p[0] * k, p[1] * k, p[2] * k, p[3] * k];
        const n = normalizePlane([0, 0, 0, 0], scaled);
        expectNear(n, p, 1e-9);
        expectNear(planeDistance(n, x), planeDistance(scaled, x) / k, 1e-9);
      }),
      { numRuns: RUNS },
    );
  });
});

describe('planeDistance', () => {
  it('is signed: positive on the normal side', () => {
    const floorAt2 = [0, 1, 0, -2];
    expect(planeDistance(floorAt2, [5, 3, -1])).toBe(1);
    expect(planeDistance(floorAt2, [5, 2, -1])).toBe(0);
    expect(planeDistance(floorAt2, [5, -1, -1])).toBe(-3);
  });
});

describe('planePoint', () => {
  it('separate output', () => {
    const out = vec3.create();
    expect(planePoint(out, [0, 1, 0, -2])).toBe(out);
    expectNear(out, [0, 2, 0]);
  });

  it('handles an unnormalised plane', () => {
    expectNear(planePoint(vec3.create(), [0, 2, 0, -4]), [0, 2, 0]);
  });

  it('inputs untouched', () => {
    const p = [0, 2, 0, -4];
    planePoint(vec3.create(), p);
    expect(p).toEqual([0, 2, 0, -4]);
  });

  it('throws on a zero normal', () => {
    expect(() => planePoint(vec3.create(), [0, 0, 0, 1])).toThrow(PlanarMirrorError);
  });

  it('property: the closest plane point to the origin is -d·n', () => {
    fc.assert(
      fc.property(planeArb, (p) => {
        const x = planePoint([0, 0, 0], p);
        expectNear(planeDistance(p, x), 0, 1e-12);
        expectNear(x, [-p[3] * p[0], -p[3] * p[1], -p[3] * p[2]], 1e-12);
      }),
      { numRuns: RUNS },
    );
  });
});

/** A rigid transform (rotation about a random axis, then translation), optionally scaled. */
const transform = (scaled: boolean) =>
  fc
    .tuple(
      unitVector,
      fc.double({ min: -Math.PI, max: Math.PI, noNaN: true }),
      fc.tuple(
        fc.double({ min: -50, max: 50, noNaN: true }),
        fc.double({ min: -50, max: 50, noNaN: true }),
        fc.double({ min: -50, max: 50, noNaN: true }),
      ),
      fc.tuple(
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        fc.double({ min: 0.1, max: 10, noNaN: true }),
        fc.double({ min: 0.1, max: 10, noNaN: true }),
      ),
      fc.tuple(fc.boolean(), fc.boolean(), fc.boolean()),
    )
    .map(([axis, angle, t, s, flip]) => {
      const q = quat.setAxisAngle([0, 0, 0, 1], axis, angle);
      const scale = scaled ? s.map((v, i) => (flip[i] ? -v : v)) : [1, 1, 1];
      return mat4.fromRotationTranslationScale(new Float64Array(16), q, t, scale);
    });

describe('transformPlane', () => {
  const up3 = mat4.fromTranslation(mat4.create(), [0, 3, 0]);

  it('separate output', () => {
    const out = vec4.create();
    expect(transformPlane(out, [0, 1, 0, 0], up3)).toBe(out);
    expectNear(out, [0, 1, 0, -3]);
  });

  it('output aliases the plane', () => {
    const p = vec4.fromValues(0, 1, 0, 0);
    expect(transformPlane(p, p, up3)).toBe(p);
    expectNear(p, [0, 1, 0, -3]);
  });

  it('inputs untouched', () => {
    const p = [0, 1, 0, 0];
    const m = mat4.clone(up3);
    transformPlane(vec4.create(), p, m);
    expect(p).toEqual([0, 1, 0, 0]);
    expect(Array.from(m)).toEqual(Array.from(up3));
  });

  it('rotates the normal with the transform', () => {
    // A quarter turn about +Z takes the floor's +Y normal to -X.
    const rotation = mat4.fromZRotation(mat4.create(), Math.PI / 2);
    expectNear(transformPlane(vec4.create(), [0, 1, 0, -1], rotation), [-1, 0, 0, -1], 1e-7);
  });

  it('throws on a singular matrix', () => {
    const singular = mat4.fromScaling(mat4.create(), [1, 0, 1]);
    expect(() => transformPlane(vec4.create(), [0, 1, 0, 0], singular)).toThrow(
      PlanarMirrorError,
    );
  });

  it('property: rigid transforms keep distances exactly and the plane normalised', () => {
    fc.assert(
      fc.property(planeArb, transform(false), pointArb, (p, m, x) => {
        const out = transformPlane([0, 0, 0, 0], p, m);
        expectNear(Math.hypot(out[0], out[1], out[2]), 1, 1e-12);
        const mx = vec3.transformMat4([0, 0, 0], x, m);
        expectNear(planeDistance(out, mx), planeDistance(p, x), 1e-9);
      }),
      { numRuns: RUNS },
    );
  });

  it('property: scaled transforms keep the side of every point (and the plane equation value)', () => {
    fc.assert(
      fc.property(planeArb, transform(true), pointArb, (p, m, x) => {
        const out = transformPlane([0, 0, 0, 0], p, m);
        const mx = vec3.transformMat4([0, 0, 0], x, m);
        const before = planeDistance(p, x);
        const after = planeDistance(out, mx);
        expectNear(after, before, 1e-8 * (1 + Math.abs(before)));
        if (Math.abs(before) > 1e-6) expect(Math.sign(after)).toBe(Math.sign(before));
      }),
      { numRuns: RUNS },
    );
  });
});

describe('keepsAll', () => {
  it('is true for KEEP_ALL_PLANE and planes without a normal and a non-negative offset only', () => {
    expect(keepsAll(KEEP_ALL_PLANE)).toBe(true);
    expect(keepsAll([0, 0, 0, 0])).toBe(true);
    expect(keepsAll([0, 0, 0, -1])).toBe(false);
    expect(keepsAll([0, 1, 0, 0])).toBe(false);
    expect(keepsAll([1e-30, 0, 0, 1])).toBe(false);
  });
});

// Cases that mutation testing (npm run mutate) showed missing: each fails with one mutant.
describe('plane functions: messages and the MIN_NORMAL_LENGTH boundary', () => {
  it('normalizePlane names the length it found and the one it needs', () => {
    expect(() => normalizePlane(vec4.create(), [0, 0, 0, 1])).toThrow('its normal has length 0, at least 1e-8 is needed');
    expect(() => normalizePlane(vec4.create(), [Infinity, 0, 0, 0])).toThrow('its normal has length NaN');
  });

  it('a normal exactly MIN_NORMAL_LENGTH long is accepted; the length is the true one', () => {
    expectNear(normalizePlane(vec4.create(), [MIN_NORMAL_LENGTH, 0, 0, MIN_NORMAL_LENGTH]), [1, 0, 0, 1]);
    // Length √2 · 1e-8: accepted, although each component alone is at the limit.
    expectNear(normalizePlane(vec4.create(), [MIN_NORMAL_LENGTH, MIN_NORMAL_LENGTH, 0, 0]), [Math.SQRT1_2, Math.SQRT1_2, 0, 0]);
  });

  it('transformPlane and planePoint name their failures', () => {
    expect(() => transformPlane(vec4.create(), [0, 1, 0, 0], mat4.fromScaling(mat4.create(), [1, 0, 1]))).toThrow(
      'cannot transform a plane by a singular matrix (determinant 0)',
    );
    expect(() => planePoint(vec3.create(), [0, 0, 0, 1])).toThrow('plane (0, 0, 0, 1) has no point: its normal has length 0');
  });
});
