import fc from 'fast-check';
import { mat4, vec3, vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import {
  DEFAULT_FAR,
  DEFAULT_NEAR,
  fitDepthRange,
  frustumCornerCos,
  MAX_DEPTH_RATIO,
  ViewContent,
} from '../../src/math/depth-range';
import { mirrorQuadCorners } from '../../src/math/mirror-quad';
import { reflectionMatrix } from '../../src/math/reflection';
import { OrbitCamera } from '../../src/render/orbit-camera';
import { plane as planeArbitrary, unitVector } from './helpers/arbitraries';

const FOV = Math.PI / 4;
const TEAPOT = vec4.fromValues(0, 1.5, 0, 2.1); // about the built-in teapot's bounds at t = 1.5
const FLOOR = { plane: [0, 1, 0, 0], size: 8 } as const;

interface MirrorSpec {
  plane: readonly number[];
  size: number;
  center?: readonly number[];
  up?: readonly number[];
}

function content(spheres: readonly ArrayLike<number>[], mirrors: readonly MirrorSpec[]): ViewContent {
  const c = new ViewContent();
  for (const s of spheres) c.addSphere(s as unknown as vec4);
  for (const m of mirrors) {
    const corners = mirrorQuadCorners(new Float32Array(12), m.plane as vec4, m.size, m.size, m.up as vec3 | undefined, m.center as vec3 | undefined);
    const length = Math.hypot(m.plane[0], m.plane[1], m.plane[2]);
    c.addMirror(corners, m.plane.map((v) => v / length) as vec4);
  }
  return c;
}

/** The range for an orbit camera at `orbit` (azimuth, elevation, distance) around `target`. */
function rangeFor(c: ViewContent, orbit: readonly number[], bounces: number, target = [0, 0.5, 0], aspect = 4 / 3) {
  const camera = new OrbitCamera();
  [camera.azimuth, camera.elevation, camera.distance] = orbit;
  vec3.set(camera.target, target[0], target[1], target[2]);
  camera.update(aspect);
  const [near, far] = fitDepthRange(new Float64Array(2), c, camera.position, camera.forward, camera.cornerCos(), bounces);
  return { near, far, camera };
}

function depth(eye: vec3, forward: vec3, p: ArrayLike<number>): number {
  return (p[0] - eye[0]) * forward[0] + (p[1] - eye[1]) * forward[1] + (p[2] - eye[2]) * forward[2];
}

describe('frustumCornerCos', () => {
  it('is the cosine between the axis and the corner ray of the frustum', () => {
    for (const aspect of [0.5, 1, 4 / 3, 16 / 9, 3]) {
      const projection = mat4.perspectiveNO(mat4.create(), FOV, aspect, 1, 10);
      const inverse = mat4.invert(mat4.create(), projection) as mat4;
      const corner = vec4.transformMat4(vec4.create(), [1, 1, 1, 1], inverse);
      const ray = vec3.normalize(vec3.create(), [corner[0] / corner[3], corner[1] / corner[3], corner[2] / corner[3]]);
      expect(frustumCornerCos(FOV, aspect)).toBeCloseTo(-ray[2], 6); // gl-matrix works in float32
    }
  });
});

describe('fitDepthRange: the default scene', () => {
  const scene = content([TEAPOT], [FLOOR]);

  /** The nearest depth of the floor in view (a 201² grid on it), with a 4:3 view. */
  function nearest(camera: OrbitCamera): number {
    const viewProjection = mat4.multiply(mat4.create(), camera.projection, camera.view);
    let min = Infinity;
    for (let i = 0; i <= 200; i++) {
      for (let j = 0; j <= 200; j++) {
        const p = [-4 + i / 25, 0, -4 + j / 25];
        const clip = vec4.transformMat4(vec4.create(), [p[0], 0, p[2], 1], viewProjection);
        if (clip[3] > 0 && Math.abs(clip[0]) <= clip[3] && Math.abs(clip[1]) <= clip[3]) {
          min = Math.min(min, depth(camera.position, camera.forward, p));
        }
      }
    }
    return min;
  }

  it('fits the default view: near 4.34 (the floor in view starts at 5.39), far past the reflection', () => {
    const { near, far, camera } = rangeFor(scene, [30, 25, 9], 1);
    // The floor's front edge, 5.4 units ahead, is the nearest thing in view (the fixed near
    // plane was at 0.1); the floor's corner (4, 0, 4) is nearer, 4.26, but outside the view.
    // The bound, the corner's distance times the cosine of the frustum's corner angle, is 4.34.
    expect(nearest(camera)).toBeCloseTo(5.39, 2);
    expect(near).toBeCloseTo(4.34, 2);
    // The teapot's image reaches y = -3.6: depth 12.7. The fixed range was 0.1..100.
    expect(far).toBeGreaterThan(depth(camera.position, camera.forward, [0, -1.5, 0]) + TEAPOT[3]);
    expect(far).toBeLessThan(25);
  });

  it('camera-orbit="30 25 150": far passes the scene, 150 units away (it was fixed at 100)', () => {
    const { near, far, camera } = rangeFor(scene, [30, 25, 150], 1);
    expect(far).toBeGreaterThan(depth(camera.position, camera.forward, TEAPOT) + 3 * TEAPOT[3]);
    expect(near).toBeLessThanOrEqual(nearest(camera));
    expect(near).toBeGreaterThan(0.99 * nearest(camera));
  });

  it('at the farthest orbit, 1000, the scene is inside the range', () => {
    const { near, far, camera } = rangeFor(scene, [30, 25, 1000], 8);
    expect(far).toBeGreaterThan(depth(camera.position, camera.forward, TEAPOT) + TEAPOT[3]);
    expect(near).toBeLessThan(depth(camera.position, camera.forward, [4, 0, 4]));
  });

  it('with the eye inside the teapot\'s bounds, near is the teapot\'s far side / MAX_DEPTH_RATIO', () => {
    const { near, far, camera } = rangeFor(scene, [30, 25, 1.5], 1);
    const teapotFar = depth(camera.position, camera.forward, TEAPOT) + TEAPOT[3];
    expect(near).toBeCloseTo(teapotFar / MAX_DEPTH_RATIO, 12);
    expect(far).toBeGreaterThan(teapotFar);
  });

  it('a 10,000-unit floor moves far out but leaves the close-up near plane alone', () => {
    const huge = content([TEAPOT], [{ plane: [0, 1, 0, 0], size: 1e4 }]);
    const close = rangeFor(huge, [30, 25, 1.5], 1);
    const small = rangeFor(scene, [30, 25, 1.5], 1);
    expect(close.near).toBe(small.near);
    expect(close.near).toBeLessThan(1e-3);
    // The floor's far corner is 7,000 units away.
    expect(close.far).toBeGreaterThan(7000);
  });
});

describe('fitDepthRange: reflections', () => {
  it('facing mirrors at recursion 8: far reaches the eighth image down the corridor', () => {
    const walls: MirrorSpec[] = [
      { plane: [1, 0, 0, 4], size: 8, center: [-4, 2, 0], up: [0, 1, 0] },
      { plane: [-1, 0, 0, 4], size: 8, center: [4, 2, 0], up: [0, 1, 0] },
    ];
    const scene = content([TEAPOT], walls);
    // Looking down the corridor (towards -x) from x = 3.
    const { far, camera } = rangeFor(scene, [90, 0, 3], 8, [0, 1.5, 0]);
    // The view through the wall ahead (x = -4) and back: level 8 draws R_left · R_right · ... ·
    // R_right · p, so the teapot's image 8 bounces deep is at x = 8, -16, 24, ..., -64.
    const image = vec3.fromValues(TEAPOT[0], TEAPOT[1], TEAPOT[2]);
    const left = reflectionMatrix(mat4.create(), vec4.fromValues(1, 0, 0, 4));
    const right = reflectionMatrix(mat4.create(), vec4.fromValues(-1, 0, 0, 4));
    for (let k = 0; k < 8; k++) vec3.transformMat4(image, image, k % 2 === 0 ? right : left);
    expect(image[0]).toBeCloseTo(-64, 9);
    expect(far).toBeGreaterThan(depth(camera.position, camera.forward, image) + TEAPOT[3]);
    // Fewer bounces, less far: the range follows the recursion.
    expect(rangeFor(scene, [90, 0, 3], 1, [0, 1.5, 0]).far).toBeLessThan(far / 3);
  });

  it('a mirror far from the objects: their image, behind the camera\'s back, is inside far', () => {
    const wall = { plane: [0, 0, 1, 80], size: 60, center: [0, 1, -80], up: [0, 1, 0] };
    const sphere = [0, 1, 0, 5];
    const scene = content([sphere], [wall]);
    const { near, far, camera } = rangeFor(scene, [0, 0, 9], 1, [0, 1, -50]);
    expect(far).toBeGreaterThan(depth(camera.position, camera.forward, [0, 1, -160]) + 5);
    // The sphere is behind the eye: near comes from the wall, 39 units ahead.
    expect(near).toBeGreaterThan(30);
    expect(near).toBeLessThan(depth(camera.position, camera.forward, [0, 1, -80]));
  });
});

describe('fitDepthRange: random scenes', () => {
  const sphere = fc
    .tuple(fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: -10, max: 10, noNaN: true }), fc.double({ min: 0.1, max: 3, noNaN: true }))
    .map((s) => s as number[]);
  const mirror = fc
    .tuple(planeArbitrary.map(([a, b, c, d]) => [a, b, c, d / 5]), fc.double({ min: 0.5, max: 20, noNaN: true }))
    .map(([plane, size]) => ({ plane, size }));
  const eye = fc.tuple(fc.double({ min: -40, max: 40, noNaN: true }), fc.double({ min: -40, max: 40, noNaN: true }), fc.double({ min: -40, max: 40, noNaN: true }));
  const sample = fc.array(fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }), unitVector), { minLength: 8, maxLength: 8 });
  const scene = fc.record({
    spheres: fc.array(sphere, { minLength: 1, maxLength: 4 }),
    mirrors: fc.array(mirror, { minLength: 0, maxLength: 3 }),
    eye,
    forward: unitVector,
    aspect: fc.double({ min: 0.5, max: 2.5, noNaN: true }),
    bounces: fc.integer({ min: 0, max: 4 }),
    path: fc.array(fc.nat(), { minLength: 4, maxLength: 4 }),
    samples: sample,
  });

  /** Sample points of the content: in each sphere and on each quad. */
  function points(c: ViewContent, samples: [number, number, number[]][]): number[][] {
    const out: number[][] = [];
    for (let i = 0; i < c.sphereCount; i++) {
      const s = c.spheres.subarray(4 * i, 4 * i + 4);
      for (const [t, , u] of samples) out.push([s[0] + s[3] * t * u[0], s[1] + s[3] * t * u[1], s[2] + s[3] * t * u[2]]);
    }
    for (let m = 0; m < c.mirrorCount; m++) {
      const k = c.corners.subarray(12 * m, 12 * m + 12);
      for (const [a, b] of samples) {
        out.push([0, 1, 2].map((i) => k[i] + a * (k[3 + i] - k[i]) + b * (k[9 + i] - k[i])));
      }
    }
    return out;
  }

  it('everything, and its images after up to `bounces` reflections, is nearer than far', () => {
    fc.assert(
      fc.property(scene, ({ spheres, mirrors, eye, forward, aspect, bounces, path, samples }) => {
        const c = content(spheres, mirrors);
        const e = vec3.fromValues(...eye);
        const f = vec3.fromValues(...forward);
        const [, far] = fitDepthRange(new Float64Array(2), c, e, f, frustumCornerCos(FOV, aspect), bounces);
        const matrices = mirrors.length > 0 ? mirrors.map((_, m) => reflectionMatrix(mat4.create(), c.planes.subarray(4 * m, 4 * m + 4) as unknown as vec4)) : [];
        for (const p of points(c, samples)) {
          const image = vec3.fromValues(p[0], p[1], p[2]);
          expect(depth(e, f, image)).toBeLessThanOrEqual(far);
          // One path of bounces through the mirrors, in the order `path` picks.
          for (let k = 0; k < Math.min(bounces, matrices.length > 0 ? 4 : 0); k++) {
            vec3.transformMat4(image, image, matrices[path[k] % matrices.length]);
            expect(depth(e, f, image)).toBeLessThanOrEqual(far);
          }
        }
      }),
      { numRuns: 300 },
    );
  });

  it('everything seen directly is beyond near, unless the eye is inside an object\'s bounds', () => {
    fc.assert(
      fc.property(scene, ({ spheres, mirrors, eye, forward, aspect, bounces, samples }) => {
        const c = content(spheres, mirrors);
        const e = vec3.fromValues(...eye);
        const f = vec3.fromValues(...forward);
        const [near, far] = fitDepthRange(new Float64Array(2), c, e, f, frustumCornerCos(FOV, aspect), bounces);
        expect(near).toBeGreaterThan(0);
        expect(far).toBeGreaterThan(near);
        const inside = spheres.some((s) => Math.hypot(s[0] - e[0], s[1] - e[1], s[2] - e[2]) <= s[3]);
        if (inside) return;
        const up = Math.abs(f[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
        const view = mat4.lookAt(mat4.create(), e, vec3.add(vec3.create(), e, f), up as vec3);
        const projection = mat4.perspectiveNO(mat4.create(), FOV, aspect, 1, 2);
        const viewProjection = mat4.multiply(mat4.create(), projection, view);
        for (const p of points(c, samples)) {
          const clip = vec4.transformMat4(vec4.create(), [p[0], p[1], p[2], 1], viewProjection);
          const inView = clip[3] > 0 && Math.abs(clip[0]) <= clip[3] && Math.abs(clip[1]) <= clip[3];
          if (inView) expect(depth(e, f, p)).toBeGreaterThanOrEqual(near);
        }
      }),
      { numRuns: 300 },
    );
  });
});

describe('fitDepthRange: edge cases', () => {
  const eye = vec3.fromValues(0, 0, 10);
  const forward = vec3.fromValues(0, 0, -1);
  const cos = frustumCornerCos(FOV, 1);

  it('an empty view, or one with everything behind the eye, gets the default range', () => {
    expect(Array.from(fitDepthRange(new Float64Array(2), new ViewContent(), eye, forward, cos, 1))).toEqual([DEFAULT_NEAR, DEFAULT_FAR]);
    const behind = content([[0, 0, 20, 1]], []);
    expect(Array.from(fitDepthRange(new Float64Array(2), behind, eye, forward, cos, 1))).toEqual([DEFAULT_NEAR, DEFAULT_FAR]);
  });

  it('an object without bounds keeps at least the default range', () => {
    const c = content([[0, 0, -100, 1]], []);
    const [near] = fitDepthRange(new Float64Array(2), c, eye, forward, cos, 1);
    expect(near).toBeGreaterThan(100);
    c.unbounded = true;
    const [nearUnbounded, far] = fitDepthRange(new Float64Array(2), c, eye, forward, cos, 1);
    expect(nearUnbounded).toBe(DEFAULT_NEAR);
    expect(far).toBeGreaterThan(111);
  });

  it('spheres outside the view\'s cone do not pull near in', () => {
    // A sphere 5 units to the side, 1 ahead: well outside a 45° view; another 50 ahead.
    const c = content([[5, 0, 9, 1], [0, 0, -40, 1]], []);
    const [near] = fitDepthRange(new Float64Array(2), c, eye, forward, cos, 1);
    expect(near).toBeCloseTo(49 * (1 - 1e-3), 9);
  });

  it('a sphere off the axis: near stays short of its nearest point in view', () => {
    // 10 units away, 20° to the side (inside the 45° view), radius 1: its point nearest the
    // eye is in view at depth 9 cos 20° = 8.46, short of |c - eye| - r = 9.
    const angle = (20 * Math.PI) / 180;
    const c = content([[10 * Math.sin(angle), 0, 10 - 10 * Math.cos(angle), 1]], []);
    const [near] = fitDepthRange(new Float64Array(2), c, eye, forward, cos, 1);
    expect(near).toBeLessThanOrEqual(9 * Math.cos(angle));
    expect(near).toBeGreaterThan(8.3);
  });

  it('a mirror beside the eye counts by its distance, not its plane\'s', () => {
    // A wall mirror 2 × 2 at z = 0 facing +z, 10 ahead, its plane through the eye's x = 0.
    const c = content([], [{ plane: [0, 0, 1, 0], size: 2 }]);
    const [near] = fitDepthRange(new Float64Array(2), c, eye, forward, cos, 1);
    expect(near).toBeCloseTo(10 * (1 - 1e-3), 9);
  });

  it('ViewContent grows without losing what it holds, and clear() empties it', () => {
    const c = new ViewContent();
    for (let i = 0; i < 100; i++) c.addSphere(vec4.fromValues(i, 0, 0, 1));
    for (let i = 0; i < 20; i++) c.addMirror(new Float32Array(12).fill(i), vec4.fromValues(0, 1, 0, -i));
    expect(c.sphereCount).toBe(100);
    expect(Array.from(c.spheres.subarray(4 * 99, 4 * 100))).toEqual([99, 0, 0, 1]);
    expect(c.corners[12 * 19 + 11]).toBe(19);
    expect(c.planes[4 * 19 + 3]).toBe(-19);
    // Every mirror kept, across each growth (4 fit at first, then 8, 16, 32).
    for (let i = 0; i < 20; i++) {
      expect(Array.from(c.corners.subarray(12 * i, 12 * i + 12))).toEqual(new Array(12).fill(i));
      expect(Array.from(c.planes.subarray(4 * i, 4 * i + 4))).toEqual([0, 1, 0, -i]);
    }
    c.unbounded = true;
    c.clear();
    expect([c.sphereCount, c.mirrorCount, c.unbounded]).toEqual([0, 0, false]);
  });

  it('writes into out and returns it', () => {
    const out = new Float64Array(2);
    expect(fitDepthRange(out, content([[0, 0, 0, 1]], []), eye, forward, cos, 0)).toBe(out);
  });
});

// Exact ranges, worked by hand from the formulas in fitDepthRange's TSDoc: the property tests
// above check that the range holds everything, these that it is no looser than it should be.
// Eye at the origin looking down -z, corner cosine 0.8 (a 36.87° half-angle).
describe('fitDepthRange: exact ranges', () => {
  const eye = vec3.fromValues(0, 0, 0);
  const forward = vec3.fromValues(0, 0, -1);
  const COS = 0.8;
  const fit = (c: ViewContent, bounces: number) => Array.from(fitDepthRange(new Float64Array(2), c, eye, forward, COS, bounces));
  const build = (spheres: readonly number[][], mirrors: readonly [readonly number[][], readonly number[]][]) => {
    const c = new ViewContent();
    for (const s of spheres) c.addSphere(s as unknown as vec4);
    for (const [corners, plane] of mirrors) c.addMirror(corners.flat(), plane as unknown as vec4);
    return c;
  };
  // 4 × 4 at z = -20 facing the eye, its plane given unnormalised (0, 0, 2, 40).
  const AHEAD: [number[][], number[]] = [[[1, 0, -20], [5, 0, -20], [5, 4, -20], [1, 4, -20]], [0, 0, 2, 40]];
  // A √5 × √45 rectangle on the tilted plane x + 2y + 2z + 30 = 0 (|n| = 3), sides (2, -1, 0), (2, 4, -5).
  const TILTED: [number[][], number[]] = [[[-6, 0, -12], [-4, -1, -12], [-2, 3, -17], [-4, 4, -17]], [1, 2, 2, 30]];
  const SPHERE = [3, 2, -10, 1]; // depth 10, distance 10.677: nearest max(10 - 1, 9.677 · 0.8) = 9

  it('two mirrors at recursion 2: far is the enclosing sphere\'s depth + radius + 2 · 2 · D', () => {
    // Bounding box x -6..5, y -1..4, z -20..-9: centre (-0.5, 1.5, -14.5). Radius: the farthest
    // corner, (5, 4, -20): √(5.5² + 2.5² + 5.5²) = 8.17007. D: the centre's distance to the
    // planes, |2 · -14.5 + 40| / 2 = 5.5 and |-0.5 + 3 - 29 + 30| / 3 = 1.1667. Far: (14.5 +
    // 8.17007 + 4 · 5.5) · 1.001; near: the sphere's 9 · 0.999.
    const [near, far] = fit(build([SPHERE], [TILTED, AHEAD]), 2);
    expect(near).toBeCloseTo(9 * 0.999, 12);
    expect(far).toBeCloseTo((14.5 + Math.hypot(5.5, 2.5, 5.5) + 22) * 1.001, 12);
    expect(far).toBeCloseTo(44.714737, 6);
  });

  it('at recursion 0, or with no mirror, far is the farthest thing itself', () => {
    // The mirror at depth 20; the images' bound (14.5 + 8.17 = 22.67) must not count.
    expect(fit(build([SPHERE], [TILTED, AHEAD]), 0)).toEqual([9 * 0.999, 20 * 1.001]);
    // Two spheres, far sides at 11 and 21; their enclosing sphere reaches 15 + √29 + 1 = 21.39.
    expect(fit(build([[0, 0, -10, 1], [4, 0, -20, 1]], []), 2)).toEqual([9 * 0.999, 21 * 1.001]);
  });

  it('a mirror straight ahead: near is its nearest corner\'s depth, 20, not its distance · 0.8', () => {
    const [near, far] = fit(build([], [AHEAD]), 1);
    expect(near).toBe(20 * 0.999);
    // The enclosing sphere: centre (3, 2, -20), radius √8, on the plane (D = 0).
    expect(far).toBeCloseTo((20 + Math.SQRT2 * 2) * 1.001, 12);
  });

  it('a tilted mirror the eye is 10 from, its foot inside the quad: near is 10 · 0.8', () => {
    // Plane x + 2y - 2z - 30 = 0, foot of the eye 10 · (1, 2, -2) / 3; sides u = (2, -2, -1),
    // v = (-2, -1, -2), the foot at 0.3 u + 0.6 v from the first corner. Corner depths 5.17 to 8.17.
    const foot = [10 / 3, 20 / 3, -20 / 3];
    const u = [2, -2, -1];
    const v = [-2, -1, -2];
    const c0 = foot.map((f, i) => f - 0.3 * u[i] - 0.6 * v[i]);
    const corners = [c0, c0.map((x, i) => x + u[i]), c0.map((x, i) => x + u[i] + v[i]), c0.map((x, i) => x + v[i])];
    const [near, far] = fit(build([], [[corners, [1, 2, -2, -30]]]), 0);
    expect(near).toBeCloseTo(8 * 0.999, 12);
    expect(far).toBeCloseTo((8 + 1 / 6) * 1.001, 12);
  });

  it('a mirror shrunk to a point counts as that point', () => {
    const point = [0, 0, -10];
    expect(fit(build([], [[[point, point, point, point], [0, 0, 1, 10]]]), 1)).toEqual([10 * 0.999, 10 * 1.001]);
  });

  it('a sphere whose centre is 33° off the axis, inside the 36.87° cone, counts', () => {
    // 33° less its own half-angle asin(1 / 10) = 5.74° is inside; 33° + 5.74° would not be.
    const angle = (33 * Math.PI) / 180;
    const [near] = fit(build([[10 * Math.sin(angle), 0, -10 * Math.cos(angle), 1]], []), 0);
    expect(near).toBeCloseTo((10 * Math.cos(angle) - 1) * 0.999, 12);
  });

  it('what touches the eye plane from behind does not count', () => {
    // A sphere behind, its surface through the eye (depth -5, radius 5): not "eye inside".
    expect(fit(build([[0, 0, 5, 5], [0, 0, -10, 1]], []), 0)).toEqual([9 * 0.999, 11 * 1.001]);
    // A mirror behind, 4 × 4 at depth -5 (its distance · 0.8 would be 4.08).
    expect(fit(build([[0, 0, -10, 1]], [[[[1, 0, 5], [5, 0, 5], [5, 4, 5], [1, 4, 5]], [0, 0, 1, -5]]]), 0)).toEqual([9 * 0.999, 11 * 1.001]);
    // A floor piece 3 below from depth 0 back to -2 (its distance · 0.8 would be 2.4).
    expect(fit(build([[0, 0, -10, 1]], [[[[-1, -3, 0], [1, -3, 0], [1, -3, 2], [-1, -3, 2]], [0, 1, 0, 3]]]), 0)).toEqual([9 * 0.999, 11 * 1.001]);
    // Only a sphere whose far side is the eye plane: nothing in front, the default range.
    expect(fit(build([[0, 0, 1, 1]], []), 0)).toEqual([DEFAULT_NEAR, DEFAULT_FAR]);
    // The same with a mirror ahead: the mirror sets the range (objects' far 0 is no ratio).
    expect(fit(build([[0, 0, 1, 1]], [AHEAD]), 0)).toEqual([20 * 0.999, 20 * 1.001]);
  });
});
