import fc from 'fast-check';
import { mat4, vec4 } from 'gl-matrix';
import type { ReadonlyMat4, ReadonlyVec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { farCornerDot, obliqueChoice, obliqueProjectionNO } from '../../src/math/oblique';
import { transformPlane } from '../../src/math/plane';
import { plane as arbitraryPlane, RUNS, unitVector } from './helpers/arbitraries';
import { expectNear } from './helpers/near';

/** Rows 0, 1 and 3 of a column-major 4×4 (the ones the oblique projection must keep). */
const KEPT = [0, 4, 8, 12, 1, 5, 9, 13, 3, 7, 11, 15];

/** NDC z of homogeneous `v`, its clip w, and the size of the terms summed into clip z over w. */
function project(m: ReadonlyMat4, v: ReadonlyVec4) {
  const clip = vec4.transformMat4([0, 0, 0, 0], v, m);
  const terms =
    Math.abs(m[2] * v[0]) + Math.abs(m[6] * v[1]) + Math.abs(m[10] * v[2]) + Math.abs(m[14] * v[3]);
  return { z: clip[2] / clip[3], w: clip[3], scale: terms / Math.abs(clip[3]) };
}

/** The far corner q of TECHNIQUE.md stage 4, as a homogeneous eye-space point. */
function farCorner(m: ReadonlyMat4, c: ReadonlyVec4): number[] {
  return [
    (Math.sign(c[0]) + m[8]) / m[0],
    (Math.sign(c[1]) + m[9]) / m[5],
    -1,
    (1 + m[10]) / m[14],
  ];
}

describe('obliqueProjectionNO', () => {
  const projection = mat4.perspectiveNO(mat4.create(), Math.PI / 3, 1.5, 0.1, 100);
  const facing = [0, 0, -1, -5]; // keeps -z > 5: a plane parallel to the near plane at depth 5

  it('separate output: a plane parallel to the near plane gives perspectiveNO with that near', () => {
    const out = mat4.create();
    expect(obliqueProjectionNO(out, projection, facing)).toBe(out);
    expectNear(out, mat4.perspectiveNO(mat4.create(), Math.PI / 3, 1.5, 5, 100), 1e-5);
  });

  it('output aliases the projection: same result', () => {
    const expected = obliqueProjectionNO(mat4.create(), projection, facing);
    const m = mat4.clone(projection);
    expect(obliqueProjectionNO(m, m, facing)).toBe(m);
    expectNear(m, expected, 0);
  });

  it('inputs untouched', () => {
    const m = mat4.clone(projection);
    const c = [0.3, -0.4, -0.2, -2];
    obliqueProjectionNO(mat4.create(), m, c);
    expect(Array.from(m)).toEqual(Array.from(projection));
    expect(c).toEqual([0.3, -0.4, -0.2, -2]);
  });

  it('an off-centre frustum: plane points map to -1, q to +1, rows 0, 1, 3 kept', () => {
    const m = mat4.frustum(new Float64Array(16), -0.05, 0.15, -0.02, 0.08, 0.1, 50);
    const n = [0.2, 0.9, -0.3];
    const l = Math.hypot(n[0]!, n[1]!, n[2]!);
    const p = [0.5, 1, -6];
    const c = [n[0]! / l, n[1]! / l, n[2]! / l, -(n[0]! * p[0]! + n[1]! * p[1]! + n[2]! * p[2]!) / l];
    expect(c[3]).toBeLessThan(0); // the eye is behind the plane: a valid oblique frustum
    const out = obliqueProjectionNO(new Float64Array(16), m, c);
    expectNear(project(out, [...p, 1]).z, -1, 1e-12);
    expectNear(project(out, farCorner(m, c)).z, 1, 1e-12);
    for (const i of KEPT) expect(out[i]).toBe(m[i]);
  });

  /** A random perspectiveNO projection and a clip plane through a point inside its frustum. */
  const scenario = (makeMatrix: () => mat4) =>
    fc
      .record({
        fovy: fc.double({ min: 20, max: 100, noNaN: true }),
        aspect: fc.double({ min: 0.5, max: 3, noNaN: true }),
        near: fc.double({ min: 0.01, max: 1, noNaN: true }),
        farT: fc.double({ min: 0, max: 1, noNaN: true }),
        ndcX: fc.double({ min: -0.9, max: 0.9, noNaN: true }),
        ndcY: fc.double({ min: -0.9, max: 0.9, noNaN: true }),
        depthT: fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        normal: unitVector,
      })
      .map(({ fovy, aspect, near, farT, ndcX, ndcY, depthT, normal }) => {
        const far = near * 10 + farT * (1000 - near * 10);
        const tanHalf = Math.tan((fovy * Math.PI) / 360);
        const depth = near + depthT * (far - near);
        const p = [ndcX * depth * tanHalf * aspect, ndcY * depth * tanHalf, -depth];
        const np = normal[0] * p[0]! + normal[1] * p[1]! + normal[2] * p[2]!;
        const s = np < 0 ? -1 : 1; // orient so the eye is on the negative side: C.w = -n·p < 0
        const c = [s * normal[0], s * normal[1], s * normal[2], -s * np];
        const m = mat4.perspectiveNO(makeMatrix(), (fovy * Math.PI) / 180, aspect, near, far);
        return { m, c, p, depth };
      })
      .filter(({ c }) => c[3]! < -1e-3);

  describe('properties over random projections and clip planes (float64)', () => {
    const arb = scenario(() => new Float64Array(16));

    it('keeps rows 0, 1 and 3 unchanged', () => {
      fc.assert(
        fc.property(arb, ({ m, c }) => {
          const out = obliqueProjectionNO(new Float64Array(16), m, c);
          for (const i of KEPT) expect(out[i]).toBe(m[i]);
        }),
        { numRuns: RUNS },
      );
    });

    it('maps clip-plane points inside the view to NDC z = -1', () => {
      const offsets = fc.array(
        fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true })),
        { minLength: 1, maxLength: 4 },
      );
      fc.assert(
        fc.property(arb, offsets, ({ m, c, p, depth }, ab) => {
          expect(c[3]).toBeLessThan(0); // the eye is behind the plane: a valid oblique frustum
          const out = obliqueProjectionNO(new Float64Array(16), m, c);
          // An orthonormal basis (t1, t2) of the plane.
          const helper = Math.abs(c[0]!) < 0.9 ? [1, 0, 0] : [0, 1, 0];
          const t1 = cross(c, helper);
          const t2 = cross(c, t1);
          const points = [p, ...ab.map(([a, b]) => p.map((x, i) => x + depth * (a * t1[i]! + b * t2[i]!)))];
          for (const v of points) {
            const original = project(m, [...v, 1]);
            const inside = original.w > 0 && Math.abs(original.z) <= 1 && inView(m, v);
            if (!inside) continue;
            const { z, scale } = project(out, [...v, 1]);
            expectNear(z, -1, 1e-9 * Math.max(1, scale));
          }
        }),
        { numRuns: RUNS },
      );
    });

    it('maps the far corner q to NDC z = +1', () => {
      fc.assert(
        fc.property(arb, ({ m, c }) => {
          const out = obliqueProjectionNO(new Float64Array(16), m, c);
          const { z, scale } = project(out, farCorner(m, c));
          expectNear(z, 1, 1e-9 * Math.max(1, scale));
        }),
        { numRuns: RUNS },
      );
    });

    it('maps points behind the plane (C·v < 0, in front of the camera) below -1', () => {
      fc.assert(
        fc.property(arb, fc.double({ min: 0.001, max: 1, noNaN: true }), ({ m, c, p, depth }, k) => {
          const out = obliqueProjectionNO(new Float64Array(16), m, c);
          const v = p.map((x, i) => x - k * depth * c[i]!);
          if (!(-v[2]! > 1e-6)) return; // behind the camera: not a visible point
          const { z, w } = project(out, [...v, 1]);
          expect(w).toBeGreaterThan(0);
          expect(z).toBeLessThan(-1);
        }),
        { numRuns: RUNS },
      );
    });

    it('maps points strictly between the plane and q into (-1, 1)', () => {
      fc.assert(
        fc.property(arb, fc.double({ min: 0.01, max: 0.99, noNaN: true }), ({ m, c, p }, t) => {
          const out = obliqueProjectionNO(new Float64Array(16), m, c);
          const q = farCorner(m, c);
          const q3 = [q[0]! / q[3]!, q[1]! / q[3]!, q[2]! / q[3]!];
          const v = p.map((x, i) => (1 - t) * x + t * q3[i]!);
          const { z } = project(out, [...v, 1]);
          expect(z).toBeGreaterThan(-1);
          expect(z).toBeLessThan(1);
        }),
        { numRuns: RUNS },
      );
    });
  });

  it('property (float32, gl-matrix default): plane point to -1, q to +1, rows kept', () => {
    fc.assert(
      fc.property(scenario(() => mat4.create()), ({ m, c, p }) => {
        const out = obliqueProjectionNO(mat4.create(), m, c);
        for (const i of KEPT) expect(out[i]).toBe(m[i]);
        const onPlane = project(out, [...p, 1]);
        expectNear(onPlane.z, -1, 1e-6 * Math.max(1, onPlane.scale));
        const corner = project(out, farCorner(m, c));
        expectNear(corner.z, 1, 1e-6 * Math.max(1, corner.scale));
      }),
      { numRuns: RUNS },
    );
  });
});

describe('farCornerDot', () => {
  it('is C·q for the far corner q of TECHNIQUE.md stage 4', () => {
    fc.assert(
      fc.property(arbitraryProjection, arbitraryPlane, (m, c) => {
        const q = farCorner(m, c);
        const expected = c[0] * q[0]! + c[1] * q[1]! + c[2] * q[2]! + c[3] * q[3]!;
        expectNear(farCornerDot(c, m), expected, 1e-9 * (1 + Math.abs(c[3])));
      }),
      { numRuns: RUNS },
    );
  });
});

describe('obliqueChoice', () => {
  it('an eye on the kept side, or on the plane, falls back to the discard plane', () => {
    const m = mat4.perspectiveNO(new Float64Array(16), Math.PI / 4, 4 / 3, 0.1, 100);
    expect(obliqueChoice([0, 1, 0, 2], m)).toBe('discard');
    expect(obliqueChoice([0, 0, -1, 5], m)).toBe('discard');
    expect(obliqueChoice([0, 1, 0, 0], m)).toBe('discard');
    expect(obliqueChoice([0, 1, 0, -0], m)).toBe('discard');
    // On a plane whose kept side is behind the camera: still the conservative answer.
    expect(obliqueChoice([0, 0, 1, 0], m)).toBe('discard');
    expect(obliqueChoice([0, 0, 1, -0], m)).toBe('discard');
  });

  it('a plane the view lies wholly in front of (kept side behind the camera) is skipped', () => {
    const m = mat4.perspectiveNO(new Float64Array(16), Math.PI / 4, 4 / 3, 0.1, 100);
    // Keeps z > 5: behind the camera, which looks down -z.
    expect(obliqueChoice([0, 0, 1, -5], m)).toBe('skip');
    // Keeps x > 200: beside the frustum, past its far corners (x < 100 tan(fovx / 2) there).
    expect(obliqueChoice([1, 0, 0, -200], m)).toBe('skip');
    // Edge-on: the kept side starts exactly at the far corner (C·q = 0).
    const q = farCorner(m, [1, 0, 0, -1]);
    expect(obliqueChoice([1, 0, 0, -q[0]! / q[3]!], m)).toBe('skip');
  });

  it('a floor mirror h below the eye, 30 units ahead: oblique down to h = 0.05, discard below', () => {
    // The measurement: 24-bit depth steps for 5 cm at 30 units. The choice must take
    // the projection with more steps.
    const m = mat4.perspectiveNO(new Float64Array(16), Math.PI / 4, 4 / 3, 0.1, 100);
    const rows = [4, 0.1, 0.05, 0.001, 1e-5].map((h) => {
      const view = mat4.lookAt(new Float64Array(16), [0, h, 0], [0, 0, -30], [0, 1, 0]);
      // The reflected pass keeps what is below the floor.
      const c = transformPlane(new Float64Array(4), [0, -1, 0, 0], view);
      const oblique = obliqueProjectionNO(new Float64Array(16), m, c);
      const ray = [0, -h, -30].map((x) => x / Math.hypot(h, 30));
      const at = (t: number) => vec4.transformMat4([0, 0, 0, 0], [ray[0]! * t, h + ray[1]! * t, ray[2]! * t, 1], view);
      const steps = (p: ReadonlyMat4) => ((project(p, at(30.05)).z - project(p, at(30)).z) / 2) * 2 ** 24;
      return { h, choice: obliqueChoice(c, m), standard: Math.round(steps(m)), oblique: Math.round(steps(oblique)) };
    });
    expect(rows).toEqual([
      { h: 4, choice: 'oblique', standard: 93, oblique: 7404 },
      { h: 0.1, choice: 'oblique', standard: 93, oblique: 223 },
      { h: 0.05, choice: 'oblique', standard: 93, oblique: 112 },
      { h: 0.001, choice: 'discard', standard: 93, oblique: 2 },
      { h: 1e-5, choice: 'discard', standard: 93, oblique: 0 },
    ]);
  });

  describe('properties over random projections and planes', () => {
    it('an eye on the kept side always falls back to the discard plane', () => {
      fc.assert(
        fc.property(arbitraryProjection, arbitraryPlane, (m, c) => {
          if (c[3] >= 0) expect(obliqueChoice(c, m)).toBe('discard');
        }),
        { numRuns: RUNS },
      );
    });

    it('with the eye behind the plane, skips exactly when no corner of the frustum is kept', () => {
      fc.assert(
        fc.property(arbitraryProjection, planeBehindEye, (m, c) => {
          const inverse = mat4.invert(new Float64Array(16), m)!;
          let most = -Infinity;
          for (const x of [-1, 1]) {
            for (const y of [-1, 1]) {
              for (const z of [-1, 1]) {
                const v = vec4.transformMat4([0, 0, 0, 0], [x, y, z, 1], inverse);
                most = Math.max(most, (c[0] * v[0] + c[1] * v[1] + c[2] * v[2]) / v[3] + c[3]);
              }
            }
          }
          if (Math.abs(most) < 1e-6 * (1 + Math.abs(c[3]))) return; // a tie: either answer
          expect(obliqueChoice(c, m) === 'skip').toBe(most <= 0);
        }),
        { numRuns: RUNS },
      );
    });

    it('takes the oblique projection exactly when it resolves depth at least as finely', () => {
      fc.assert(
        fc.property(arbitraryProjection, planeBehindEye, uniform(0.2, 0.8), (m, c, t) => {
          const choice = obliqueChoice(c, m);
          if (choice === 'skip') return;
          const oblique = obliqueProjectionNO(new Float64Array(16), m, c);
          // NDC depth per unit of eye depth, along the view axis half-way into the frustum:
          // both projections' slopes scale as 1 / w² along any ray, so one ray tells.
          const far = m[14] / (m[10] + 1);
          const near = m[14] / (m[10] - 1);
          const w = near + t * (far - near);
          const dw = w * 1e-6;
          const slope = (p: ReadonlyMat4) => Math.abs(project(p, [0, 0, -w - dw, 1]).z - project(p, [0, 0, -w, 1]).z);
          const ratio = slope(oblique) / slope(m);
          if (Math.abs(ratio - 1) < 1e-3) return; // a tie
          expect(choice).toBe(ratio > 1 ? 'oblique' : 'discard');
        }),
        { numRuns: RUNS },
      );
    });

    it('when it takes the oblique projection, that projection is finite', () => {
      fc.assert(
        fc.property(arbitraryProjection, arbitraryPlane, (m, c) => {
          if (obliqueChoice(c, m) !== 'oblique') return;
          const out = obliqueProjectionNO(new Float64Array(16), m, c);
          for (let i = 0; i < 16; i++) expect(Number.isFinite(out[i])).toBe(true);
        }),
        { numRuns: RUNS },
      );
    });
  });
});

/** A uniform number in [min, max] (fast-check's doubles crowd at the ends and at zero). */
const uniform = (min: number, max: number) => fc.integer({ min: 0, max: 1_000_000 }).map((i) => min + ((max - min) * i) / 1_000_000);

/** A perspectiveNO projection (float64): field of view, aspect, near from 0.01 to 10, far / near from 2 to 10⁴. */
const arbitraryProjection = fc
  .record({ fovy: uniform(20, 100), aspect: uniform(0.5, 3), logNear: uniform(-2, 1), logRatio: uniform(0.3, 4) })
  .map(({ fovy, aspect, logNear, logRatio }) => {
    const near = 10 ** logNear;
    return mat4.perspectiveNO(new Float64Array(16), (fovy * Math.PI) / 180, aspect, near, near * 10 ** logRatio);
  });

/** A normalised eye-space plane with the eye behind it by 10⁻⁴ to 10² units (`C.w < 0`). */
const planeBehindEye = fc
  .tuple(unitVector, uniform(-4, 2))
  .map(([n, logH]): [number, number, number, number] => [n[0], n[1], n[2], -(10 ** logH)]);

function cross(a: ArrayLike<number>, b: ArrayLike<number>): number[] {
  const x = a[1]! * b[2]! - a[2]! * b[1]!;
  const y = a[2]! * b[0]! - a[0]! * b[2]!;
  const z = a[0]! * b[1]! - a[1]! * b[0]!;
  const l = Math.hypot(x, y, z);
  return [x / l, y / l, z / l];
}

/** Whether eye-space `v` is inside the original view volume in x and y. */
function inView(m: ReadonlyMat4, v: number[]): boolean {
  const clip = vec4.transformMat4([0, 0, 0, 0], [...v, 1], m);
  return Math.abs(clip[0]) <= clip[3] && Math.abs(clip[1]) <= clip[3];
}
