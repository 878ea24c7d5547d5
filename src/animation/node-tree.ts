import { mat4, quat, vec3 } from 'gl-matrix';

/** Numbers per node in a TRS array: translation (3), rotation quaternion (4), scale (3). */
export const TRS = 10;

const q = quat.create();
const t = vec3.create();
const s = vec3.create();
const local = mat4.create();

/**
 * A model's node hierarchy as flat arrays, parents before children (index order is a
 * topological order), for posing without allocation: each node's local transform as TRS
 * (`rest`, the file's; `trs`, the current pose), its morph weights, and its matrix in the
 * model's space (`worlds`, 16 numbers a node), rebuilt by {@link NodeTree.updateWorlds} in one pass.
 */
export class NodeTree {
  readonly count: number;
  /** Each node's parent index (lower than its own), -1 for a root. */
  readonly parents: Int32Array;
  /** The file's TRS of every node. */
  readonly rest: Float32Array;
  /** The current TRS of every node (a pose writes here; {@link NodeTree.resetPose} copies `rest`). */
  readonly trs: Float32Array;
  /** Every node's matrix in the model's space (16 numbers a node, column-major). */
  readonly worlds: Float32Array;
  /** Each node's morph weights now (null: its mesh has no targets), and the file's. */
  readonly weights: (Float32Array | null)[];
  readonly restWeights: (Float32Array | null)[];
  /** Each node's name in the file ('' when none). */
  readonly names: readonly string[];

  /**
   * @param parents parents before children: `parents[i] < i` for every node with a parent
   * @param rest TRS per node
   * @param weights each node's default morph weights (null for none)
   * @throws Error when the order is not topological (a bug of the caller's, not a file's)
   */
  constructor(parents: Int32Array, rest: Float32Array, weights: (Float32Array | null)[], names: readonly string[]) {
    this.count = parents.length;
    for (let i = 0; i < this.count; i++) if (parents[i] >= i) throw new Error(`NodeTree: node ${i}'s parent ${parents[i]} does not come before it`);
    this.parents = parents;
    this.rest = rest;
    this.trs = rest.slice();
    this.worlds = new Float32Array(16 * this.count);
    this.restWeights = weights;
    this.weights = weights.map((w) => (w ? w.slice() : null));
    this.names = names;
    this.updateWorlds();
  }

  /** The rest pose: every TRS and weight as the file gives them. */
  resetPose(): void {
    this.trs.set(this.rest);
    for (let i = 0; i < this.count; i++) {
      const weights = this.weights[i];
      if (weights) weights.set(this.restWeights[i]!);
    }
  }

  /** Rebuilds every node's model-space matrix from the TRS, parents first (no allocation). */
  updateWorlds(): void {
    const { trs, worlds, parents } = this;
    for (let i = 0; i < this.count; i++) {
      const o = i * TRS;
      vec3.set(t, trs[o], trs[o + 1], trs[o + 2]);
      quat.set(q, trs[o + 3], trs[o + 4], trs[o + 5], trs[o + 6]);
      vec3.set(s, trs[o + 7], trs[o + 8], trs[o + 9]);
      mat4.fromRotationTranslationScale(local, q, t, s);
      const parent = parents[i];
      if (parent < 0) worlds.set(local, 16 * i);
      else multiplyAt(worlds, 16 * i, worlds, 16 * parent, local);
    }
  }

  /** Copies node `i`'s model-space matrix into `out`. */
  worldInto(out: mat4, i: number): mat4 {
    const w = this.worlds;
    const o = 16 * i;
    for (let k = 0; k < 16; k++) out[k] = w[o + k];
    return out;
  }
}

/**
 * `out[o..o+16] = a[ao..ao+16] · b[bo..bo+16]` (column-major 4 x 4 matrices inside flat arrays,
 * so no subarray view is made per multiply). `out` must not overlap `b`'s matrix.
 */
export function multiplyAt(out: Float32Array, o: number, a: Float32Array, ao: number, b: ArrayLike<number>, bo = 0): void {
  for (let col = 0; col < 4; col++) {
    const b0 = b[bo + 4 * col];
    const b1 = b[bo + 4 * col + 1];
    const b2 = b[bo + 4 * col + 2];
    const b3 = b[bo + 4 * col + 3];
    for (let row = 0; row < 4; row++) {
      out[o + 4 * col + row] = a[ao + row] * b0 + a[ao + 4 + row] * b1 + a[ao + 8 + row] * b2 + a[ao + 12 + row] * b3;
    }
  }
}
