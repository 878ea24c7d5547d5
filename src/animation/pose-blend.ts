import { quat } from 'gl-matrix';
import type { AnimationClip } from './animation-clip.js';
import { TRS, type NodeTree } from './node-tree.js';

const qa = quat.create();
const qb = quat.create();
/** The TRS entries mixed linearly: translation and scale (the rotation is slerped). */
const LINEAR = new Uint8Array([0, 1, 2, 7, 8, 9]);

/**
 * Crossfades two clips on one tree, for `animation-crossfade-duration`: each sampled from the
 * rest pose, then every node's translation and scale mixed linearly, its rotation by the
 * shortest-path slerp, its morph weights linearly. Holds scratch of the tree's shape: posing
 * allocates nothing.
 */
export class PoseBlender {
  private readonly trs: Float32Array;
  private readonly weights: (Float32Array | null)[];

  constructor(tree: NodeTree) {
    this.trs = new Float32Array(tree.trs.length);
    this.weights = tree.weights.map((w) => (w ? new Float32Array(w.length) : null));
  }

  /** Poses `tree` as `from` at `fromTime` mixed with `to` at `toTime`, `amount` of the way (0: all `from`, 1: all `to`). */
  pose(tree: NodeTree, from: AnimationClip, fromTime: number, to: AnimationClip, toTime: number, amount: number): void {
    const { trs, weights } = this;
    trs.set(tree.rest);
    for (let i = 0; i < weights.length; i++) weights[i]?.set(tree.restWeights[i]!);
    from.sampleInto(trs, weights, fromTime);
    tree.resetPose();
    to.sampleInto(tree.trs, tree.weights, toTime);
    const out = tree.trs;
    const k = Math.min(1, Math.max(0, amount));
    for (let n = 0; n < tree.count; n++) {
      const o = n * TRS;
      for (let l = 0; l < LINEAR.length; l++) {
        const c = o + LINEAR[l];
        out[c] = trs[c] + (out[c] - trs[c]) * k;
      }
      quat.set(qa, trs[o + 3], trs[o + 4], trs[o + 5], trs[o + 6]);
      quat.set(qb, out[o + 3], out[o + 4], out[o + 5], out[o + 6]);
      quat.slerp(qb, qa, qb, k);
      for (let c = 0; c < 4; c++) out[o + 3 + c] = qb[c];
      const a = weights[n];
      const b = tree.weights[n];
      if (a && b) for (let c = 0; c < b.length; c++) b[c] = a[c] + (b[c] - a[c]) * k;
    }
    tree.updateWorlds();
  }
}
