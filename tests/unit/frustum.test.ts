import fc from 'fast-check';
import { mat4, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { createFrustumPlanes, frustumPlanes, sphereInFrustum, sphereInsideFrustum } from '../../src/math/frustum';
import { expectNear } from './helpers/near';

const projection = mat4.perspectiveNO(mat4.create(), Math.PI / 4, 16 / 9, 0.1, 100);
const view = mat4.lookAt(mat4.create(), [6, 3, 6], [0, 0.5, 0], [0, 1, 0]);
const viewProjection = mat4.multiply(mat4.create(), projection, view);
const inverse = mat4.invert(mat4.create(), viewProjection) as mat4;

/** The world point at NDC (x, y, z). */
function unproject(x: number, y: number, z: number): [number, number, number] {
  const p = vec4.transformMat4(vec4.create(), [x, y, z, 1], inverse);
  return [p[0] / p[3], p[1] / p[3], p[2] / p[3]];
}

const depth = fc.double({ min: -0.99, max: 0.99, noNaN: true });

describe('frustumPlanes', () => {
  it('a point is inside all six planes exactly when its NDC lies within the cube', () => {
    const planes = frustumPlanes(createFrustumPlanes(), viewProjection);
    const offGrid = fc.integer({ min: -1500, max: 1499 }).map((i) => (i + 0.5) / 1000);
    fc.assert(
      fc.property(offGrid, offGrid, depth, (x, y, z) => {
        const inside = Math.abs(x) < 1 && Math.abs(y) < 1;
        expect(sphereInFrustum(planes, unproject(x, y, z), 0)).toBe(inside);
      }),
      { numRuns: 2000 },
    );
  });

  it('narrowed to a sub-rectangle: inside exactly when the NDC lies within it', () => {
    // Edges on a 1/1000 grid, points half-way between grid lines: never on an edge.
    const edge = fc.integer({ min: -1000, max: 1000 }).map((i) => i / 1000);
    const offGrid = fc.integer({ min: -1500, max: 1499 }).map((i) => (i + 0.5) / 1000);
    const rect = fc.tuple(edge, edge, edge, edge).filter(([a, b, c, d]) => a !== b && c !== d);
    fc.assert(
      fc.property(rect, offGrid, offGrid, depth, ([a, b, c, d], x, y, z) => {
        const [left, right, bottom, top] = [Math.min(a, b), Math.max(a, b), Math.min(c, d), Math.max(c, d)];
        const planes = frustumPlanes(createFrustumPlanes(), viewProjection, left, right, bottom, top);
        const inside = x > left && x < right && y > bottom && y < top;
        expect(sphereInFrustum(planes, unproject(x, y, z), 0)).toBe(inside);
      }),
      { numRuns: 2000 },
    );
  });

  it('the default rectangle is the whole view', () => {
    const a = frustumPlanes(createFrustumPlanes(), viewProjection);
    const b = frustumPlanes(createFrustumPlanes(), viewProjection, -1, 1, -1, 1);
    expect(Array.from(a)).toEqual(Array.from(b));
  });

  it('leaves the matrix untouched and returns out', () => {
    const copy = mat4.clone(viewProjection);
    const out = createFrustumPlanes();
    expect(frustumPlanes(out, viewProjection, -0.5, 0.5, -0.5, 0.5)).toBe(out);
    expect(Array.from(viewProjection)).toEqual(Array.from(copy));
  });
});

describe('sphereInFrustum', () => {
  const planes = frustumPlanes(createFrustumPlanes(), viewProjection, -0.2, 0.2, -0.2, 0.2);

  it('keeps a sphere that straddles a side plane and drops one wholly outside it', () => {
    const edge = unproject(0.2, 0, 0.9);
    // Distance of the edge point from the right plane is 0: a small sphere there touches it.
    expect(sphereInFrustum(planes, edge, 0.01)).toBe(true);
    const outside = unproject(0.6, 0, 0.9);
    const distance = planes[4] * outside[0] + planes[5] * outside[1] + planes[6] * outside[2] + planes[7];
    expect(distance).toBeLessThan(0);
    expect(sphereInFrustum(planes, outside, -distance * 0.99)).toBe(false);
    expect(sphereInFrustum(planes, outside, -distance * 1.01)).toBe(true);
  });
});

// Cases that mutation testing (npm run mutate) showed missing: each fails with one mutant.
describe('frustumPlanes: near, far and unit normals', () => {
  // Planes made inside each test: Stryker activates a mutant for the tests, not for the
  // describe body that collects them.
  it('drops points in front of the near plane and beyond the far plane', () => {
    const planes = frustumPlanes(createFrustumPlanes(), viewProjection);
    expect(sphereInFrustum(planes, unproject(0, 0, -0.999), 0)).toBe(true);
    expect(sphereInFrustum(planes, unproject(0, 0, 0.999), 0)).toBe(true);
    expect(sphereInFrustum(planes, unproject(0, 0, -1.001), 0)).toBe(false);
    expect(sphereInFrustum(planes, unproject(0, 0, 1.001), 0)).toBe(false);
  });

  it('normalises every plane, so a radius is measured in world units', () => {
    const planes = frustumPlanes(createFrustumPlanes(), viewProjection);
    for (let k = 0; k < 24; k += 4) expectNear(Math.hypot(planes[k]!, planes[k + 1]!, planes[k + 2]!), 1, 1e-6);
  });

  it('a degenerate plane (zero normal) keeps everything rather than turning NaN', () => {
    // Rows 0-2 zero, row 3 (0, 0, 0, 1): every plane is 0·p + 1 >= 0.
    const degenerate = new Float32Array(16);
    degenerate[15] = 1;
    const out = frustumPlanes(createFrustumPlanes(), degenerate);
    expect(Array.from(out)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1]);
  });
});

describe('sphereInFrustum at the boundary', () => {
  it('keeps a sphere that touches a plane from outside (distance exactly -radius)', () => {
    // The identity's planes are the NDC cube's faces: x >= -1 is (1, 0, 0, 1).
    const planes = frustumPlanes(createFrustumPlanes(), mat4.create());
    expect(sphereInFrustum(planes, [-2, 0, 0], 1)).toBe(true);
    expect(sphereInFrustum(planes, [-2, 0, 0], 0.999)).toBe(false);
  });
});

describe('sphereInsideFrustum', () => {
  it('is true only when the sphere clears every plane by its radius', () => {
    // The identity's planes are the NDC cube's faces: the unit cube about the origin.
    const planes = frustumPlanes(createFrustumPlanes(), mat4.create());
    expect(sphereInsideFrustum(planes, [0, 0, 0], 1)).toBe(true);
    expect(sphereInsideFrustum(planes, [0, 0, 0], 1.001)).toBe(false);
    expect(sphereInsideFrustum(planes, [0.5, 0, 0], 0.5)).toBe(true);
    expect(sphereInsideFrustum(planes, [0.5, 0, 0], 0.501)).toBe(false);
    expect(sphereInsideFrustum(planes, [0, 0, -0.5], 0.501)).toBe(false); // the near plane
    expect(sphereInsideFrustum(planes, [0, 0.9, 0], 0.2)).toBe(false); // the top plane
  });

  it('implies sphereInFrustum, for any sphere', () => {
    const planes = frustumPlanes(createFrustumPlanes(), viewProjection, -0.3, 0.5, -0.6, 0.2);
    const coordinate = fc.double({ min: -1.5, max: 1.5, noNaN: true });
    fc.assert(
      fc.property(coordinate, coordinate, depth, fc.double({ min: 0, max: 5, noNaN: true }), (x, y, z, radius) => {
        const center = unproject(x, y, z);
        if (sphereInsideFrustum(planes, center, radius)) expect(sphereInFrustum(planes, center, radius)).toBe(true);
      }),
      { numRuns: 1000 },
    );
  });
});
