import { sampleInto, type Sampler } from './sampler.js';
import { TRS, type NodeTree } from './node-tree.js';

/** What a channel animates: a node's translation, rotation, scale, or its mesh's morph weights. */
export type AnimationPath = 'translation' | 'rotation' | 'scale' | 'weights';

/** Where each path's numbers start in a node's TRS (weights live apart). */
const OFFSET: Readonly<Record<Exclude<AnimationPath, 'weights'>, number>> = { translation: 0, rotation: 3, scale: 7 };

/** One channel: a sampler driving one path of one node (an index into the model's NodeTree). */
export interface AnimationChannel {
  readonly node: number;
  readonly path: AnimationPath;
  readonly sampler: Sampler;
}

/**
 * One glTF animation, checked (gltf-animations.ts): its channels, and its duration, the last
 * key time of any of them (glTF's clips start at 0; a key before 0 is held there).
 */
export class AnimationClip {
  readonly duration: number;
  /** Each channel's last key index, a hint for the next sample (playback moves little a frame). */
  private readonly hints: Int32Array;

  constructor(
    readonly name: string,
    readonly channels: readonly AnimationChannel[],
  ) {
    let duration = 0;
    for (const channel of channels) duration = Math.max(duration, channel.sampler.times[channel.sampler.times.length - 1]);
    this.duration = duration;
    this.hints = new Int32Array(channels.length);
  }

  /**
   * Writes the clip's values at `time` (seconds, clamped to its keys) into `trs` and `weights`
   * (a NodeTree's arrays, or scratch of the same shape); what the clip does not animate keeps
   * its value. Allocates nothing.
   */
  sampleInto(trs: Float32Array, weights: readonly (Float32Array | null)[], time: number): void {
    const channels = this.channels;
    for (let c = 0; c < channels.length; c++) {
      const { node, path, sampler } = channels[c];
      if (path === 'weights') {
        const target = weights[node];
        if (target) this.hints[c] = sampleInto(target, 0, sampler, time, this.hints[c]);
      } else {
        this.hints[c] = sampleInto(trs, node * TRS + OFFSET[path], sampler, time, this.hints[c]);
      }
    }
  }

  /** Poses `tree` at `time`: the rest pose, then the clip's values, then the model-space matrices. */
  pose(tree: NodeTree, time: number): void {
    tree.resetPose();
    this.sampleInto(tree.trs, tree.weights, time);
    tree.updateWorlds();
  }

  /** Every key time of every channel, sorted and once each (the motion bounds sample at them). */
  keyTimes(): Float32Array {
    const all: number[] = [];
    for (const channel of this.channels) for (const time of channel.sampler.times) all.push(time);
    all.sort((a, b) => a - b);
    const out: number[] = [];
    for (const time of all) if (out.length === 0 || time !== out[out.length - 1]) out.push(time);
    return new Float32Array(out);
  }
}
