import { mat4, vec3, vec4 } from 'gl-matrix';
import type { ReadonlyMat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { createFrustumPlanes, frustumPlanes } from '../../src/math/frustum';
import { obliqueProjectionNO } from '../../src/math/oblique';
import { transformPlane } from '../../src/math/plane';
import { polygonScreenRect } from '../../src/math/screen-rect';
import { examineChild, setUpChild, type ChildCamera } from '../../src/render/child-level';
import { Mirror, type MirrorOptions } from '../../src/render/mirror';
import { ReflectionLevel } from '../../src/render/reflection-level';
import { expectNear } from './helpers/near';

const W = 320;
const H = 240;

/** A camera at `eye` looking at `target`, 45° field of view, depth 0.1 to 100. */
function camera(eye: [number, number, number], target: [number, number, number] = [0, 0.5, 0]): ChildCamera {
  return {
    position: vec3.fromValues(...eye),
    view: mat4.lookAt(mat4.create(), eye, target, [0, 1, 0]),
    projection: mat4.perspectiveNO(mat4.create(), Math.PI / 4, W / H, 0.1, 100),
  };
}

/** Level 0 as the renderer sets it up for `cam`. */
function root(cam: ChildCamera): ReflectionLevel {
  const level = new ReflectionLevel();
  mat4.copy(level.projection, cam.projection);
  mat4.multiply(level.viewProjection, cam.projection, cam.view);
  frustumPlanes(level.frustum, level.viewProjection);
  level.rect.set([0, 0, W, H]);
  return level;
}

const floor = (options: MirrorOptions = {}) => new Mirror({ plane: [0, 1, 0, 0], size: [8, 8], ...options });
/** A wall at x = -4 facing +x, standing on the floor (y from 0 to 4). */
const wall = (options: MirrorOptions = {}) => new Mirror({ plane: [1, 0, 0, 4], size: [8, 4], center: [-4, 2, 0], up: [0, 1, 0], ...options });

/**
 * Examines and, when it is seen from the front, sets up `mirror` from `parent`, in `level`
 * (default: a level first set up through a mirror of each other clipping mode, as the
 * renderer reuses its levels: nothing may be left over from them).
 */
function child(parent: ReflectionLevel, mirror: Mirror, cam: ChildCamera, level = usedLevel(parent, cam, mirror.clipping)) {
  const visibility = examineChild(level, parent, mirror, cam, W, H);
  const drawn = visibility === 'front' ? setUpChild(level, parent, mirror, cam, W, H) : false;
  return { level, visibility, drawn };
}

/** A level set up through floor mirrors of the two clipping modes other than `mode`. */
function usedLevel(parent: ReflectionLevel, cam: ChildCamera, mode: Mirror['clipping']): ReflectionLevel {
  const level = new ReflectionLevel();
  for (const clipping of ['oblique', 'discard', 'none'] as const) {
    if (clipping === mode) continue;
    const mirror = floor({ clipping });
    if (examineChild(level, parent, mirror, cam, W, H) === 'front') setUpChild(level, parent, mirror, cam, W, H);
  }
  return level;
}

/** NDC z of a rendered-space point. */
function ndcZ(m: ReadonlyMat4, p: readonly number[]): number {
  const c = vec4.transformMat4(vec4.create(), [p[0]!, p[1]!, p[2]!, 1], m);
  return c[2] / c[3];
}

const eye: [number, number, number] = [4, 4.3, 7];

describe('examineChild', () => {
  it('a floor seen from above: front, with its corners, plane and screen rectangle', () => {
    const cam = camera(eye);
    const parent = root(cam);
    const mirror = floor();
    const level = new ReflectionLevel();
    expect(examineChild(level, parent, mirror, cam, W, H)).toBe('front');
    expectNear(level.corners, mirror.corners, 0);
    expectNear(level.plane, [0, 1, 0, 0], 1e-7);
    const expected = new Int32Array(4);
    polygonScreenRect(expected, mirror.corners, parent.viewProjection, W, H, parent.rect);
    expect(Array.from(level.rect)).toEqual(Array.from(expected));
    expect(level.rect[2]! * level.rect[3]!).toBeGreaterThan(0);
  });

  it('seen from behind: back; off screen: culled; the same mirror in view again: front', () => {
    const cam = camera(eye);
    const parent = root(cam);
    const level = new ReflectionLevel();
    expect(examineChild(level, parent, floor({ plane: [0, -1, 0, 0] }), cam, W, H)).toBe('back');
    expect(examineChild(level, parent, new Mirror({ plane: [1, 0, 0, 60], size: [4, 4] }), cam, W, H)).toBe('culled');
    expect(examineChild(level, parent, wall(), cam, W, H)).toBe('front');
    // With the camera on the wall's plane, it is seen edge-on: not from the front.
    expect(examineChild(level, parent, wall(), camera([-4, 4, 7]), W, H)).toBe('back');
  });

  it('moves the mirror into the parent\'s rendered space (the floor seen in the floor)', () => {
    const cam = camera(eye);
    const parent = child(root(cam), floor(), cam).level;
    const level = new ReflectionLevel();
    // In the floor's reflection the wall hangs from the floor downwards, still facing +x.
    expect(examineChild(level, parent, wall(), cam, W, H)).toBe('front');
    const mirror = wall();
    for (let i = 0; i < 12; i += 3) {
      expectNear(Array.from(level.corners.subarray(i, i + 3)), [mirror.corners[i]!, -mirror.corners[i + 1]!, mirror.corners[i + 2]!], 1e-6);
    }
    expectNear(level.plane, [1, 0, 0, 4], 1e-6);
  });

  it('a mirror wholly behind the mirror its level is seen through is culled', () => {
    const cam = camera(eye);
    // In the floor's reflection (which keeps y < 0, rendered), with either clipping: the
    // discard level's standard projection does not cull it by its screen rectangle.
    for (const clipping of ['oblique', 'discard'] as const) {
      const parent = child(root(cam), floor({ clipping }), cam).level;
      const level = new ReflectionLevel();
      // Under the floor, facing down: in the reflection it floats above the floor, facing up.
      const under = new Mirror({ plane: [0, -1, 0, -2], size: [2, 2], up: [0, 0, -1] });
      expect(examineChild(level, parent, under, cam, W, H), clipping).toBe('culled');
      // Reaching 1 unit under the floor (y from -1 to 3; -3 to 1 in the reflection): seen.
      expect(examineChild(level, parent, wall({ center: [-4, 1, 0] }), cam, W, H), clipping).toBe('front');
      // Wholly under the floor, touching it (y from -4 to 0): culled.
      expect(examineChild(level, parent, wall({ center: [-4, -2, 0] }), cam, W, H), clipping).toBe('culled');
    }
    // With clipping="none" the level keeps everything, and the mirror under the floor counts.
    const unclipped = child(root(cam), floor({ clipping: 'none' }), cam).level;
    const under = new Mirror({ plane: [0, -1, 0, -2], size: [2, 2], up: [0, 0, -1] });
    expect(examineChild(new ReflectionLevel(), unclipped, under, cam, W, H)).toBe('front');
  });
});

describe('setUpChild', () => {
  it('oblique: the product of reflections, the kept plane, Lengyel\'s projection, no discard plane', () => {
    const cam = camera(eye);
    const parent = root(cam);
    const { level, drawn } = child(parent, floor(), cam);
    expect(drawn).toBe(true);
    expectNear(level.reflection, floor().reflection, 0);
    expectNear(level.keptPlane, [0, -1, 0, 0], 1e-7);
    expect(Array.from(level.discardPlane)).toEqual([0, 0, 0, 1]);
    const eyePlane = transformPlane(vec4.create(), level.keptPlane, cam.view);
    expectNear(level.projection, obliqueProjectionNO(mat4.create(), cam.projection, eyePlane), 1e-6);
    expectNear(level.viewProjection, mat4.multiply(mat4.create(), level.projection, cam.view), 1e-6);
    // Below the floor is kept (NDC z > -1), above it clipped.
    expect(ndcZ(level.viewProjection, [0, -1, 0])).toBeGreaterThan(-1);
    expect(ndcZ(level.viewProjection, [0, 1, 0])).toBeLessThan(-1);
  });

  it('records the mirror it is seen through', () => {
    const cam = camera(eye);
    const mirror = floor();
    const level = new ReflectionLevel();
    examineChild(level, root(cam), mirror, cam, W, H);
    setUpChild(level, root(cam), mirror, cam, W, H);
    expect(level.mirror).toBe(mirror);
  });

  it('discard: the standard projection, the kept plane as the discard plane and the near plane', () => {
    const cam = camera(eye);
    const { level, drawn } = child(root(cam), floor({ clipping: 'discard' }), cam);
    expect(drawn).toBe(true);
    expectNear(level.keptPlane, [0, -1, 0, 0], 1e-7);
    expect(Array.from(level.discardPlane)).toEqual(Array.from(level.keptPlane));
    expect(Array.from(level.projection)).toEqual(Array.from(cam.projection));
    // Culled as the oblique pass culls: what lies above the floor is outside the frustum.
    expect(Array.from(level.frustum.subarray(16, 20))).toEqual(Array.from(level.keptPlane));
    const planes = frustumPlanes(createFrustumPlanes(), level.viewProjection, ...ndcRect(level.rect));
    expect(Array.from(level.frustum.subarray(0, 16))).toEqual(Array.from(planes.subarray(0, 16)));
    expect(Array.from(level.frustum.subarray(20, 24))).toEqual(Array.from(planes.subarray(20, 24)));
  });

  it('none: nothing kept out, no discard plane, the standard projection', () => {
    const cam = camera(eye);
    const { level, drawn } = child(root(cam), floor({ clipping: 'none' }), cam);
    expect(drawn).toBe(true);
    expect(Array.from(level.keptPlane)).toEqual([0, 0, 0, 1]);
    expect(Array.from(level.discardPlane)).toEqual([0, 0, 0, 1]);
    expect(Array.from(level.projection)).toEqual(Array.from(cam.projection));
  });

  it('oblique with the eye nearer the plane than the near distance falls back to the discard plane', () => {
    const cam = camera([4, 0.01, 7], [0, 0, 0]);
    const { level, drawn } = child(root(cam), floor(), cam);
    expect(drawn).toBe(true);
    expect(Array.from(level.discardPlane)).toEqual(Array.from(level.keptPlane));
    expect(Array.from(level.projection)).toEqual(Array.from(cam.projection));
    // A little higher, the oblique projection resolves depth better and is used.
    const higher = camera([4, 0.1, 7], [0, 0, 0]);
    const oblique = child(root(higher), floor(), higher).level;
    expect(Array.from(oblique.discardPlane)).toEqual([0, 0, 0, 1]);
    expect(oblique.projection[10]).not.toBe(higher.projection[10]);
  });

  it('nothing of the reflection in view (its kept side behind the camera): skipped', () => {
    // The camera at the origin looks down -z at a wall mirror at z = -5 ... turned around: the
    // mirror at z = +5 faces the camera (normal -z) from behind it.
    const cam = camera([0, 0, 0], [0, 0, -1]);
    const parent = root(cam);
    const mirror = new Mirror({ plane: [0, 0, -1, 5], size: [4, 4] });
    const level = new ReflectionLevel();
    vec4.copy(level.plane, mirror.plane); // as examineChild would leave it (the mirror is off screen)
    level.rect.set(parent.rect);
    expect(setUpChild(level, parent, mirror, cam, W, H)).toBe(false);
    expect(setUpChild(level, parent, new Mirror({ plane: [0, 0, -1, 5], size: [4, 4], clipping: 'discard' }), cam, W, H)).toBe(false);
    expect(setUpChild(level, parent, new Mirror({ plane: [0, 0, -1, 5], size: [4, 4], clipping: 'none' }), cam, W, H)).toBe(true);
  });

  it('culls against the mirror\'s screen rectangle, not the whole view', () => {
    const cam = camera(eye);
    const { level } = child(root(cam), floor({ size: [3, 3] }), cam);
    const planes = frustumPlanes(createFrustumPlanes(), level.viewProjection, ...ndcRect(level.rect));
    expect(Array.from(level.frustum)).toEqual(Array.from(planes));
    expect(level.rect[2]).toBeLessThan(W / 2);
    // A rectangle of 80 x 60 at (40, 30) of 320 x 240 is NDC x -0.75..-0.25, y -0.75..-0.25.
    level.rect.set([40, 30, 80, 60]);
    setUpChild(level, root(cam), floor({ size: [3, 3] }), cam, W, H);
    frustumPlanes(planes, level.viewProjection, -0.75, -0.25, -0.75, -0.25);
    expect(Array.from(level.frustum)).toEqual(Array.from(planes));
  });

  it('two levels down (the wall seen in the floor): reflections multiply, the wall\'s plane clips', () => {
    const cam = camera(eye);
    const first = child(root(cam), floor(), cam).level;
    const { level, visibility, drawn } = child(first, wall({ center: [-4, -1, 0] }), cam);
    expect(visibility).toBe('front');
    expect(drawn).toBe(true);
    expectNear(level.reflection, mat4.multiply(mat4.create(), floor().reflection, wall().reflection), 1e-6);
    // Kept: behind the wall (x < -4), whatever the height.
    expectNear(level.keptPlane, [-1, 0, 0, -4], 1e-6);
    expect(ndcZ(level.viewProjection, [-5, -1, 0])).toBeGreaterThan(-1);
    expect(ndcZ(level.viewProjection, [-3, -1, 0])).toBeLessThan(-1);
  });

});

/** A pixel rectangle as NDC left, right, bottom, top. */
function ndcRect(rect: Int32Array): [number, number, number, number] {
  return [(2 * rect[0]!) / W - 1, (2 * (rect[0]! + rect[2]!)) / W - 1, (2 * rect[1]!) / H - 1, (2 * (rect[1]! + rect[3]!)) / H - 1];
}
