import { multiplyAt, type NodeTree } from './node-tree.js';

/**
 * A glTF skin: its joints (indices into the model's NodeTree) and their inverse bind matrices
 * (16 numbers a joint, column-major; the identity where the file gives none, as glTF says).
 */
export class Skin {
  readonly jointCount: number;

  constructor(
    readonly joints: Int32Array,
    readonly inverseBind: Float32Array,
  ) {
    this.jointCount = joints.length;
  }

  /**
   * The joint matrices of the current pose into `out` (16 numbers a joint): each joint's matrix
   * in the model's space times its inverse bind matrix, so that a vertex at its bind position
   * goes where its joints carry it, in the model's space. glTF ignores the transform of the node
   * the skinned mesh hangs on: the skinned vertex is placed by its joints alone. No allocation.
   */
  jointMatrices(out: Float32Array, tree: NodeTree): void {
    const joints = this.joints;
    const ibm = this.inverseBind;
    const worlds = tree.worlds;
    for (let j = 0; j < joints.length; j++) multiplyAt(out, 16 * j, worlds, 16 * joints[j], ibm, 16 * j);
  }
}
