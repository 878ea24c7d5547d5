import fc from 'fast-check';
import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { mirrorBasis, mirrorQuadCorners } from '../../src/math/mirror-quad';
import { planeDistance, planePoint } from '../../src/math/plane';
import { plane as planeArb, RUNS } from './helpers/arbitraries';
import { expectNear } from './helpers/near';

const corner = (c: Float32Array, i: number) => [c[3 * i]!, c[3 * i + 1]!, c[3 * i + 2]!];
const sub = (a: number[], b: number[]) => [a[0]! - b[0]!, a[1]! - b[1]!, a[2]! - b[2]!];

describe('mirrorBasis', () => {
  it('separate output: a floor gets up = -Z, right = +X', () => {
    const [c, r, u] = [vec3.create(), vec3.create(), vec3.create()];
    mirrorBasis(c, r, u, [0, 1, 0, -2]);
    expectNear(c, [0, 2, 0]);
    expectNear(r, [1, 0, 0]);
    expectNear(u, [0, 0, -1]);
  });

  it('a wall facing +Z gets up = +Y, right = +X', () => {
    const [c, r, u] = [vec3.create(), vec3.create(), vec3.create()];
    mirrorBasis(c, r, u, [0, 0, 1, 3]);
    expectNear(c, [0, 0, -3]);
    expectNear(r, [1, 0, 0]);
    expectNear(u, [0, 1, 0]);
  });

  it('projects a custom up hint into the plane', () => {
    const [c, r, u] = [vec3.create(), vec3.create(), vec3.create()];
    mirrorBasis(c, r, u, [0, 0, 1, 0], [1, 1, 5]);
    expectNear(u, [Math.SQRT1_2, Math.SQRT1_2, 0], 1e-6);
    expectNear(r, [Math.SQRT1_2, -Math.SQRT1_2, 0], 1e-6);
  });

  it('falls back to -Z, then +Y, when the hint is parallel to the normal', () => {
    const [c, r, u] = [vec3.create(), vec3.create(), vec3.create()];
    mirrorBasis(c, r, u, [1, 0, 0, 0], [-2, 0, 0]);
    expectNear(u, [0, 0, -1]);
    mirrorBasis(c, r, u, [0, 0, 1, 0], [0, 0, 1]);
    expectNear(u, [0, 1, 0]);
  });

  it('output aliases the up hint: same result', () => {
    const [c, r, u] = [vec3.create(), vec3.create(), vec3.create()];
    mirrorBasis(c, r, u, [0, 0, 1, 0], [1, 1, 5]);
    const [c2, r2] = [vec3.create(), vec3.create()];
    const hint = vec3.fromValues(1, 1, 5);
    mirrorBasis(c2, r2, hint, [0, 0, 1, 0], hint);
    expectNear(hint, u, 0);
    expectNear(r2, r, 0);
  });

  it('inputs untouched', () => {
    const plane = [0, 2, 0, -4];
    const hint = [1, 1, 5];
    mirrorBasis(vec3.create(), vec3.create(), vec3.create(), plane, hint);
    expect(plane).toEqual([0, 2, 0, -4]);
    expect(hint).toEqual([1, 1, 5]);
  });

  it('throws on a zero normal or a zero hint', () => {
    const v = () => vec3.create();
    expect(() => mirrorBasis(v(), v(), v(), [0, 0, 0, 1])).toThrow(PlanarMirrorError);
    expect(() => mirrorBasis(v(), v(), v(), [0, 1, 0, 0], [0, 0, 0])).toThrow('(0, 0, 0)');
  });

  it('keeps right × up = n for a hint nearly parallel to the normal (found by npm run fuzz)', () => {
    const n = [0, -0.9987668052237976, -0.049647444879355906] as const;
    const [c, r, u] = [vec3.create(), vec3.create(), vec3.create()];
    mirrorBasis(c, r, u, [n[0], n[1], n[2], 0]);
    expectNear(vec3.cross(vec3.create(), r, u), n, 1e-6);
    expectNear(vec3.dot(r, u), 0, 1e-6);
  });

  it('property: orthonormal, right × up = n, up along the hint', () => {
    const hint = fc.option(
      fc.tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
      ).filter((h) => Math.hypot(...h) > 1e-3),
      { nil: undefined },
    );
    fc.assert(
      fc.property(planeArb, hint, (p, h) => {
        const [c, r, u] = [vec3.create(), vec3.create(), vec3.create()];
        mirrorBasis(c, r, u, p, h);
        expectNear(c, planePoint(vec3.create(), p), 1e-5);
        expectNear(vec3.length(r), 1, 1e-6);
        expectNear(vec3.length(u), 1, 1e-6);
        expectNear(vec3.dot(r, u), 0, 1e-6);
        expectNear(vec3.cross(vec3.create(), r, u), [p[0], p[1], p[2]], 1e-6);
        const hv = h ?? [0, 1, 0];
        const cos = vec3.dot(hv, [p[0], p[1], p[2]]) / Math.hypot(...hv);
        if (Math.abs(cos) <= 0.999) expect(vec3.dot(u, hv)).toBeGreaterThan(0);
      }),
      { numRuns: RUNS },
    );
  });
});

describe('mirrorQuadCorners', () => {
  it('a floor 8 × 8: corners (±4, 0, ±4), bottom-left first, counter-clockwise from above', () => {
    const out = new Float32Array(12);
    expect(mirrorQuadCorners(out, [0, 1, 0, 0], 8, 8)).toBe(out);
    expectNear(out, [-4, 0, 4, 4, 0, 4, 4, 0, -4, -4, 0, -4]);
  });

  it('writes only the first 12 floats', () => {
    const out = new Float32Array(16).fill(9);
    mirrorQuadCorners(out, [0, 0, 1, 0], 2, 4);
    expectNear(out, [-1, -2, 0, 1, -2, 0, 1, 2, 0, -1, 2, 0, 9, 9, 9, 9]);
  });

  it('inputs untouched', () => {
    const plane = [0, 2, 0, -4];
    const hint = [1, 0, 0];
    mirrorQuadCorners(new Float32Array(12), plane, 3, 2, hint);
    expect(plane).toEqual([0, 2, 0, -4]);
    expect(hint).toEqual([1, 0, 0]);
  });

  it.each([
    ['a short array', new Float32Array(11), 1, 1, '12 floats'],
    ['a zero width', new Float32Array(12), 0, 1, 'mirror size 0 × 1'],
    ['a negative height', new Float32Array(12), 1, -2, 'mirror size 1 × -2'],
    ['a NaN width', new Float32Array(12), NaN, 1, 'mirror size NaN × 1'],
    ['an infinite height', new Float32Array(12), 1, Infinity, 'mirror size 1 × Infinity'],
  ])('throws on %s', (_what, out, w, h, message) => {
    const call = () => mirrorQuadCorners(out, [0, 1, 0, 0], w, h);
    expect(call).toThrow(PlanarMirrorError);
    expect(call).toThrow(message);
  });

  it('property: on the plane, sides w and h, centred on planePoint, front-facing along n', () => {
    const size = fc.double({ min: 0.01, max: 100, noNaN: true });
    fc.assert(
      fc.property(planeArb, size, size, (p, w, h) => {
        const out = mirrorQuadCorners(new Float32Array(12), p, w, h);
        const cs = [0, 1, 2, 3].map((i) => corner(out, i));
        const eps = 2e-5 * (1 + Math.abs(p[3]) + w + h);
        for (const c of cs) expectNear(planeDistance(p, c), 0, eps);
        const sides = [0, 1, 2, 3].map((i) => vec3.length(sub(cs[(i + 1) % 4]!, cs[i]!)));
        expectNear(sides, [w, h, w, h], eps);
        const mean = [0, 1, 2].map((k) => (cs[0]![k]! + cs[1]![k]! + cs[2]![k]! + cs[3]![k]!) / 4);
        expectNear(mean, planePoint(vec3.create(), p), eps);
        const normal = vec3.cross(vec3.create(), sub(cs[1]!, cs[0]!), sub(cs[3]!, cs[0]!));
        vec3.normalize(normal, normal);
        expectNear(normal, [p[0], p[1], p[2]], 1e-3);
      }),
      { numRuns: RUNS },
    );
  });
});
