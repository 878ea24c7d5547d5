import fc from 'fast-check';
import { vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { mirrorBasis, mirrorQuadCorners } from '../../src/math/mirror-quad';
import { MIN_NORMAL_LENGTH, planeDistance, planePoint } from '../../src/math/plane';
import { plane as planeArb, point as pointArb, RUNS } from './helpers/arbitraries';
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

  it('a centre off the plane is projected onto it; the frame is unchanged', () => {
    const [c, r, u] = [vec3.create(), vec3.create(), vec3.create()];
    // The wall x = -4 (plane 1 0 0 4), centre hint 1.5 in front of it.
    mirrorBasis(c, r, u, [1, 0, 0, 4], undefined, [-2.5, 2, 1]);
    expectNear(c, [-4, 2, 1]);
    expectNear(planeDistance([1, 0, 0, 4], c), 0);
    const [c0, r0, u0] = [vec3.create(), vec3.create(), vec3.create()];
    mirrorBasis(c0, r0, u0, [1, 0, 0, 4]);
    expectNear(r, r0, 0);
    expectNear(u, u0, 0);
  });

  it('projects with the unit normal when the plane is not normalised', () => {
    const [c, r, u] = [vec3.create(), vec3.create(), vec3.create()];
    mirrorBasis(c, r, u, [0, 2, 0, -4], undefined, [3, 7, -1]);
    expectNear(c, [3, 2, -1]);
  });

  it('output aliases the centre hint: same result', () => {
    const [c, r, u] = [vec3.create(), vec3.create(), vec3.create()];
    mirrorBasis(c, r, u, [0, 0, 1, 3], [0, 1, 1], [1, 2, 3]);
    for (const which of [0, 1, 2]) {
      const outs = [vec3.create(), vec3.create(), vec3.create()];
      vec3.set(outs[which]!, 1, 2, 3);
      mirrorBasis(outs[0]!, outs[1]!, outs[2]!, [0, 0, 1, 3], [0, 1, 1], outs[which]!);
      expectNear(outs[0]!, c, 0);
      expectNear(outs[1]!, r, 0);
      expectNear(outs[2]!, u, 0);
    }
  });

  it('centre hint untouched', () => {
    const center = [1, 2, 3];
    mirrorBasis(vec3.create(), vec3.create(), vec3.create(), [0, 1, 0, 0], undefined, center);
    expect(center).toEqual([1, 2, 3]);
  });

  it('throws on a non-finite centre, naming it', () => {
    const v = () => vec3.create();
    const call = () => mirrorBasis(v(), v(), v(), [0, 1, 0, 0], undefined, [0, NaN, 1]);
    expect(call).toThrow(PlanarMirrorError);
    expect(call).toThrow('mirror centre (0, NaN, 1)');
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

  it('a wall 1 0 0 4, 8 × 4, centred at (-4, 2, 0): x = -4, y 0..4, z -4..4 (on the floor)', () => {
    const out = mirrorQuadCorners(new Float32Array(12), [1, 0, 0, 4], 8, 4, undefined, [-4, 2, 0]);
    // Normal +X, up +Y, right = up × n = -Z: bottom-left is at +Z.
    expectNear(out, [-4, 0, 4, -4, 0, -4, -4, 4, -4, -4, 4, 4]);
    const uncentred = mirrorQuadCorners(new Float32Array(12), [1, 0, 0, 4], 8, 4);
    expectNear(uncentred[1]!, -2); // without a centre, half of it is below the floor
  });

  it('centre hint untouched, and a centre that is the output array works', () => {
    const center = [0, 5, 1];
    const expected = mirrorQuadCorners(new Float32Array(12), [0, 0, 1, 0], 2, 2, undefined, center);
    expect(center).toEqual([0, 5, 1]);
    const out = new Float32Array(12);
    out.set(center);
    mirrorQuadCorners(out, [0, 0, 1, 0], 2, 2, undefined, out);
    expectNear(out, expected, 0);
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

  it('property: centred on the centre hint projected onto the plane, which lies on the plane', () => {
    const size = fc.double({ min: 0.01, max: 100, noNaN: true });
    fc.assert(
      fc.property(planeArb, pointArb, size, size, (p, centre, w, h) => {
        const before = [...centre];
        const out = mirrorQuadCorners(new Float32Array(12), p, w, h, undefined, centre);
        expect(centre).toEqual(before);
        const cs = [0, 1, 2, 3].map((i) => corner(out, i));
        const mean = [0, 1, 2].map((k) => (cs[0]![k]! + cs[1]![k]! + cs[2]![k]! + cs[3]![k]!) / 4);
        const distance = planeDistance(p, centre);
        const projected = [0, 1, 2].map((k) => centre[k]! - distance * p[k]!);
        const eps = 2e-5 * (1 + Math.abs(p[3]) + Math.hypot(...centre) + w + h);
        expectNear(planeDistance(p, projected), 0, 1e-9 * (1 + Math.abs(p[3]) + Math.hypot(...centre)));
        expectNear(mean, projected, eps);
        expectNear(planeDistance(p, mean), 0, eps);
        for (const c of cs) expectNear(planeDistance(p, c), 0, eps);
        const sides = [0, 1, 2, 3].map((i) => vec3.length(sub(cs[(i + 1) % 4]!, cs[i]!)));
        expectNear(sides, [w, h, w, h], eps);
      }),
      { numRuns: RUNS },
    );
  });
});

// Cases that mutation testing (npm run mutate) showed missing: each fails with one mutant.
describe('mirrorBasis and mirrorQuadCorners at their documented edges', () => {
  const v = () => vec3.create();

  it('a zero normal is refused with its own message, with or without a centre hint', () => {
    // Without a centre, planePoint would throw too; the hint makes sure this check is the one.
    expect(() => mirrorBasis(v(), v(), v(), [0, 0, 0, 1])).toThrow('mirror plane (0, 0, 0, 1) has a zero normal');
    expect(() => mirrorBasis(v(), v(), v(), [0, 0, 0, 1], undefined, [1, 2, 3])).toThrow('has a zero normal');
  });

  it('a normal and a hint exactly MIN_NORMAL_LENGTH long are accepted', () => {
    const [c, r, u] = [v(), v(), v()];
    mirrorBasis(c, r, u, [MIN_NORMAL_LENGTH, 0, 0, 0], [0, 0, MIN_NORMAL_LENGTH]);
    expectNear(u, [0, 0, 1]);
    expectNear(r, [0, 1, 0]);
  });

  it('a scaled plane gives the frame and centre of the normalised one', () => {
    const scale = fc.double({ min: 1e-3, max: 1e3, noNaN: true });
    fc.assert(
      fc.property(planeArb, pointArb, scale, (p, centre, k) => {
        const expected = [v(), v(), v()];
        mirrorBasis(expected[0]!, expected[1]!, expected[2]!, p, undefined, centre);
        const actual = [v(), v(), v()];
        mirrorBasis(actual[0]!, actual[1]!, actual[2]!, [k * p[0], k * p[1], k * p[2], k * p[3]], undefined, centre);
        const eps = 1e-4 * (1 + Math.abs(p[3]) + Math.hypot(...centre));
        for (let i = 0; i < 3; i++) expectNear(actual[i]!, expected[i]!, eps);
      }),
      { numRuns: RUNS },
    );
  });

  it('a hint at |cos| = 0.999 exactly is still used; only above it is it parallel', () => {
    const hint = [Math.sqrt(1 - 0.999 ** 2), 0.999, 0];
    expect(hint[1]! / Math.hypot(...hint)).toBe(0.999);
    const [c, r, u] = [v(), v(), v()];
    mirrorBasis(c, r, u, [0, 1, 0, 0], hint);
    expectNear(u, [1, 0, 0]);
    mirrorBasis(c, r, u, [0, 1, 0, 0], [Math.sqrt(1 - 0.9991 ** 2), 0.9991, 0]);
    expectNear(u, [0, 0, -1]);
  });

  it('a zero height is refused like a zero width', () => {
    const call = () => mirrorQuadCorners(new Float32Array(12), [0, 1, 0, 0], 1, 0);
    expect(call).toThrow(PlanarMirrorError);
    expect(call).toThrow('mirror size 1 × 0');
  });
});
