import { mat4, quat, vec3 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { AnimationClip } from '../../src/animation/animation-clip';
import { NodeTree, TRS } from '../../src/animation/node-tree';
import { PoseBlender } from '../../src/animation/pose-blend';
import { keyIndex, sampleInto, type Interpolation, type Sampler } from '../../src/animation/sampler';
import { Skin } from '../../src/animation/skin';
import { expectNear } from './helpers/near';

// glTF animation sampling (glTF 2.0, 3.11 and Appendix C) against values computed by hand, the
// joint matrices of a two-bone chain, morph weights and crossfades.

const sampler = (times: number[], values: number[], interpolation: Interpolation, components: number, rotation = false): Sampler => ({
  times: new Float32Array(times),
  values: new Float32Array(values),
  interpolation,
  components,
  rotation,
});

const at = (s: Sampler, time: number): number[] => {
  const out = new Array<number>(s.components).fill(NaN);
  sampleInto(out, 0, s, time);
  return out;
};

const Z90 = [0, 0, Math.SQRT1_2, Math.SQRT1_2];

describe('sampleInto', () => {
  const translation = sampler([0, 1, 3], [0, 0, 0, 2, 4, 6, 2, 0, 0], 'LINEAR', 3);

  it('LINEAR: the straight line between the keys around the time', () => {
    expectNear(at(translation, 0.5), [1, 2, 3]);
    expectNear(at(translation, 2), [2, 2, 3]);
    expectNear(at(translation, 1), [2, 4, 6]);
  });

  it('before the first key the first value, after the last the last', () => {
    expectNear(at(translation, -1), [0, 0, 0]);
    expectNear(at(translation, 5), [2, 0, 0]);
  });

  it('STEP: the value of the key at or before the time', () => {
    const step = sampler([0, 1, 3], [0, 0, 0, 2, 4, 6, 2, 0, 0], 'STEP', 3);
    expectNear(at(step, 0.999), [0, 0, 0]);
    expectNear(at(step, 1), [2, 4, 6]);
    expectNear(at(step, 2.9), [2, 4, 6]);
    expectNear(at(step, 3), [2, 0, 0]);
  });

  it('LINEAR rotation: the shortest-path slerp, whatever the sign of the second key', () => {
    const half = [0, 0, Math.sin(Math.PI / 8), Math.cos(Math.PI / 8)];
    expectNear(at(sampler([0, 1], [0, 0, 0, 1, ...Z90], 'LINEAR', 4, true), 0.5), half);
    // -q is the same rotation: the interpolation still takes the 45° way, not the 315° one.
    const flipped = at(sampler([0, 1], [0, 0, 0, 1, ...Z90.map((v) => -v)], 'LINEAR', 4, true), 0.5);
    const sign = Math.sign(flipped[3]);
    expectNear(flipped.map((v) => v * sign), half);
  });

  it('CUBICSPLINE: the Hermite spline with tangents scaled by the key spacing', () => {
    // Keys at 0 and 2; key 0: in 0, value 0, out 2; key 1: in 0, value 1, out 0. At s = 0.5
    // (t = 1): h00·0 + h10·dt·2 + h01·1 + h11·dt·0 = 0.125·2·2 + 0.5 = 1.
    const spline = sampler([0, 2], [0, 0, 2, 0, 1, 0], 'CUBICSPLINE', 1);
    expectNear(at(spline, 1), [1]);
    expectNear(at(spline, 0), [0]);
    expectNear(at(spline, 2), [1]);
    // s = 0.25 (t = 0.5): h10 = 0.140625, h01 = 0.15625 → 0.140625·2·2 + 0.15625 = 0.71875.
    expectNear(at(spline, 0.5), [0.71875]);
  });

  it('CUBICSPLINE rotation: the result is normalised', () => {
    // Zero tangents: the spline between two unit quaternions dips inside the sphere; normalised, it is a unit quaternion.
    const rotation = sampler([0, 1], [0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, ...Z90, 0, 0, 0, 0], 'CUBICSPLINE', 4, true);
    const q = at(rotation, 0.5);
    expect(Math.hypot(...q)).toBeCloseTo(1, 6);
    expect(q[2]).toBeGreaterThan(0);
  });

  it('a clip of one key holds its value at every time', () => {
    const one = sampler([0.5], [7, 8, 9], 'LINEAR', 3);
    for (const time of [-1, 0, 0.5, 10]) expectNear(at(one, time), [7, 8, 9]);
  });

  it('keyIndex finds the key by bisection, and from a hint as playback moves on', () => {
    const times = new Float32Array([0, 1, 2, 3, 4, 5]);
    expect([-1, 0, 0.5, 2.5, 4.99, 5, 9].map((t) => keyIndex(times, t))).toEqual([0, 0, 0, 2, 4, 5, 5]);
    expect(keyIndex(times, 2.5, 1)).toBe(2);
    expect(keyIndex(times, 2.5, 4)).toBe(2);
  });
});

/** A two-bone chain: joint 0 at the origin, joint 1 one unit up, the second rotated `degrees` about Z. */
function chain(degrees: number): { tree: NodeTree; skin: Skin } {
  const rest = new Float32Array(2 * TRS);
  rest.set([0, 0, 0, 0, 0, 0, 1, 1, 1, 1], 0);
  const r = quat.setAxisAngle(quat.create(), [0, 0, 1], (degrees * Math.PI) / 180);
  rest.set([0, 1, 0, r[0], r[1], r[2], r[3], 1, 1, 1], TRS);
  const tree = new NodeTree(new Int32Array([-1, 0]), rest, [null, null], ['root', 'tip']);
  // The inverse bind matrices of the chain standing straight: the identity, and one unit down.
  const ibm = new Float32Array(32);
  ibm.set(mat4.create(), 0);
  ibm.set(mat4.fromTranslation(mat4.create(), [0, -1, 0]), 16);
  return { tree, skin: new Skin(new Int32Array([0, 1]), ibm) };
}

describe('skins', () => {
  it('the joint matrices of a two-bone chain bent by 90° carry a tip vertex round the elbow', () => {
    const { tree, skin } = chain(90);
    const joints = new Float32Array(32);
    skin.jointMatrices(joints, tree);
    // Bound to joint 0: the root does not move.
    expectNear(vec3.transformMat4(vec3.create(), [0, 0.5, 0], joints.subarray(0, 16) as unknown as mat4), [0, 0.5, 0]);
    // Bound to joint 1 at (0, 2, 0): one unit above the elbow, turned 90° about Z, it points to -x.
    expectNear(vec3.transformMat4(vec3.create(), [0, 2, 0], joints.subarray(16, 32) as unknown as mat4), [-1, 1, 0], 1e-6);
  });

  it('in the bind pose every joint matrix is the identity', () => {
    const { tree, skin } = chain(0);
    const joints = new Float32Array(32);
    skin.jointMatrices(joints, tree);
    expectNear(Array.from(joints), [...mat4.create(), ...mat4.create()], 1e-7);
  });
});

describe('clips: nodes and morph weights', () => {
  it('a clip poses its nodes and leaves the others at rest; weights are sampled per target', () => {
    const rest = new Float32Array(2 * TRS);
    rest.set([0, 0, 0, 0, 0, 0, 1, 1, 1, 1], 0);
    rest.set([5, 0, 0, 0, 0, 0, 1, 2, 2, 2], TRS);
    const tree = new NodeTree(new Int32Array([-1, 0]), rest, [null, new Float32Array([0, 0])], ['a', 'b']);
    const clip = new AnimationClip('move', [
      { node: 0, path: 'translation', sampler: sampler([0, 2], [0, 0, 0, 0, 4, 0], 'LINEAR', 3) },
      { node: 1, path: 'weights', sampler: sampler([0, 1], [0, 0, 1, 0.5], 'LINEAR', 2) },
    ]);
    expect(clip.duration).toBe(2);
    clip.pose(tree, 0.5);
    expectNear(Array.from(tree.trs.subarray(0, 3)), [0, 1, 0]);
    expectNear(Array.from(tree.weights[1]!), [0.5, 0.25]);
    // The child keeps its own translation and scale, under its parent's.
    expectNear(Array.from(tree.worldInto(mat4.create(), 1)), Array.from(mat4.fromRotationTranslationScale(mat4.create(), [0, 0, 0, 1], [5, 1, 0], [2, 2, 2])));
    tree.resetPose();
    expectNear(Array.from(tree.weights[1]!), [0, 0]);
  });

  it('a crossfade mixes two clips: all of the first at 0, all of the second at 1, halfway between', () => {
    const rest = new Float32Array(TRS);
    rest.set([0, 0, 0, 0, 0, 0, 1, 1, 1, 1]);
    const tree = new NodeTree(new Int32Array([-1]), rest, [null], ['n']);
    const left = new AnimationClip('left', [{ node: 0, path: 'translation', sampler: sampler([0], [-2, 0, 0], 'STEP', 3) }]);
    const spin = new AnimationClip('spin', [
      { node: 0, path: 'translation', sampler: sampler([0], [2, 0, 0], 'STEP', 3) },
      { node: 0, path: 'rotation', sampler: sampler([0], Z90, 'STEP', 4, true) },
    ]);
    const blender = new PoseBlender(tree);
    blender.pose(tree, left, 0, spin, 0, 0);
    expectNear(Array.from(tree.trs.subarray(0, 7)), [-2, 0, 0, 0, 0, 0, 1]);
    blender.pose(tree, left, 0, spin, 0, 1);
    expectNear(Array.from(tree.trs.subarray(0, 7)), [2, 0, 0, ...Z90]);
    blender.pose(tree, left, 0, spin, 0, 0.5);
    expectNear(Array.from(tree.trs.subarray(0, 7)), [0, 0, 0, 0, 0, Math.sin(Math.PI / 8), Math.cos(Math.PI / 8)]);
  });
});
