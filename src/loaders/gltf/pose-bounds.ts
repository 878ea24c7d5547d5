import { mat4, type ReadonlyMat4 } from 'gl-matrix';
import type { Skin } from '../../animation/skin.js';
import type { NodeTree } from '../../animation/node-tree.js';
import type { Bounds } from '../../geometry/mesh-data.js';
import type { ModelPart } from './model-part.js';

/** Min x, y, z then max x, y, z. */
const BOX = 6;

/** What a part's bounds in a pose are computed from (made once at load). */
interface PartShape {
  readonly part: ModelPart;
  /** The mesh's box in its own space. */
  readonly box: Float32Array;
  /** A skinned part: per joint, the box of the vertices it moves (weight above 0); empty boxes have min > max. */
  readonly jointBoxes: Float32Array | null;
  /** A morphed part: per target, the least and greatest delta on each axis. */
  readonly morphRanges: Float32Array | null;
  /** A skinned part's joint matrices in the pose being measured. */
  readonly jointMatrices: Float32Array | null;
}

const expanded = new Float32Array(BOX);
const partMatrix = mat4.create();
const instanceMatrix = mat4.create();

/**
 * A model's bounds in any pose, cheaply enough to sample a clip at hundreds of times: each
 * rigid part's box under its node's matrix; each skinned part's per-joint boxes under the joint
 * matrices (a skinned vertex is a weighted mean of the points its joints carry it to, so it lies
 * in the box of those joints' boxes); morph targets widen a box by the weighted extremes of their
 * deltas. Conservative, never smaller than the posed mesh; {@link add}'s `exact` measures rigid
 * parts vertex by vertex instead (once, for a pose a script asks about).
 */
export class PoseBounds {
  private readonly shapes: PartShape[];

  constructor(
    parts: readonly ModelPart[],
    private readonly skins: readonly Skin[],
  ) {
    this.shapes = parts.map((part) => shapeOf(part, part.skin >= 0 ? skins[part.skin].jointCount : 0));
  }

  /**
   * Widens `min` / `max` by the bounds of every part as `nodes` is posed now, in the model's
   * space, then under `model` when given.
   */
  add(min: number[], max: number[], nodes: NodeTree, model: ReadonlyMat4 | null, exact = false): void {
    for (const shape of this.shapes) {
      const { part } = shape;
      const weights = nodes.weights[part.node];
      if (shape.jointMatrices && shape.jointBoxes) {
        this.skins[part.skin].jointMatrices(shape.jointMatrices, nodes);
        const boxes = shape.jointBoxes;
        for (let j = 0; j < boxes.length / BOX; j++) {
          if (boxes[j * BOX] > boxes[j * BOX + 3]) continue;
          morphWidened(expanded, boxes, j * BOX, shape.morphRanges, weights);
          const joint = shape.jointMatrices.subarray(16 * j, 16 * j + 16) as unknown as mat4;
          addBox(min, max, expanded, model ? mat4.multiply(partMatrix, model, joint) : joint);
        }
        continue;
      }
      if (shape.box[0] > shape.box[3]) continue;
      nodes.worldInto(partMatrix, part.node);
      if (model) mat4.multiply(partMatrix, model, partMatrix);
      if (exact && !shape.morphRanges && !part.instances) {
        addPoints(min, max, part.mesh.positions, partMatrix);
        continue;
      }
      morphWidened(expanded, shape.box, 0, shape.morphRanges, weights);
      const instances = part.instances;
      if (instances) {
        // Every copy's box (EXT_mesh_gpu_instancing): the copy's matrix, then the node's.
        const m = instances.matrices;
        for (let k = 0; k < m.length; k += 16) {
          addBox(min, max, expanded, mat4.multiply(instanceMatrix, partMatrix, m.subarray(k, k + 16) as unknown as mat4));
        }
        continue;
      }
      addBox(min, max, expanded, partMatrix);
    }
  }

  /** The bounds of the model as `nodes` is posed now (its own space; under `model` when given). */
  measure(nodes: NodeTree, model: ReadonlyMat4 | null = null, exact = true): Bounds {
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    this.add(min, max, nodes, model, exact);
    return toBounds(min, max);
  }
}

/** `min` / `max` as Bounds; nothing measured gives min = max = (0, 0, 0). */
export function toBounds(min: number[], max: number[]): Bounds {
  if (!(min[0] <= max[0])) return { min: [0, 0, 0], max: [0, 0, 0] };
  return { min: [min[0], min[1], min[2]], max: [max[0], max[1], max[2]] };
}

function shapeOf(part: ModelPart, joints: number): PartShape {
  const { positions, morphTargets } = part.mesh;
  const box = emptyBoxes(1);
  for (let i = 0; i < positions.length; i += 3) widen(box, 0, positions[i], positions[i + 1], positions[i + 2]);
  let jointBoxes: Float32Array | null = null;
  const mesh = part.mesh;
  if (joints > 0 && mesh.joints && mesh.weights) {
    jointBoxes = emptyBoxes(joints);
    const sets: [Uint16Array, Float32Array][] = [[mesh.joints, mesh.weights]];
    if (mesh.joints1 && mesh.weights1) sets.push([mesh.joints1, mesh.weights1]);
    for (const [indices, weights] of sets) {
      for (let v = 0; v < positions.length / 3; v++) {
        for (let k = 0; k < 4; k++) {
          const joint = indices[4 * v + k];
          if (weights[4 * v + k] > 0 && joint < joints) widen(jointBoxes, joint * BOX, positions[3 * v], positions[3 * v + 1], positions[3 * v + 2]);
        }
      }
    }
  }
  let morphRanges: Float32Array | null = null;
  if (morphTargets && morphTargets.length > 0) {
    morphRanges = emptyBoxes(morphTargets.length);
    morphTargets.forEach((target, t) => {
      const d = target.positions;
      widen(morphRanges!, t * BOX, 0, 0, 0);
      for (let i = 0; i < d.length; i += 3) widen(morphRanges!, t * BOX, d[i], d[i + 1], d[i + 2]);
    });
  }
  return { part, box, jointBoxes, morphRanges, jointMatrices: jointBoxes ? new Float32Array(16 * joints) : null };
}

function emptyBoxes(count: number): Float32Array {
  const boxes = new Float32Array(count * BOX);
  for (let i = 0; i < count; i++) boxes.set([Infinity, Infinity, Infinity, -Infinity, -Infinity, -Infinity], i * BOX);
  return boxes;
}

function widen(boxes: Float32Array, o: number, x: number, y: number, z: number): void {
  if (x < boxes[o]) boxes[o] = x;
  if (y < boxes[o + 1]) boxes[o + 1] = y;
  if (z < boxes[o + 2]) boxes[o + 2] = z;
  if (x > boxes[o + 3]) boxes[o + 3] = x;
  if (y > boxes[o + 4]) boxes[o + 4] = y;
  if (z > boxes[o + 5]) boxes[o + 5] = z;
}

/** The box at `boxes[o]` widened by what the weighted targets can move a vertex (weights may be negative). */
function morphWidened(out: Float32Array, boxes: Float32Array, o: number, ranges: Float32Array | null, weights: Float32Array | null): void {
  for (let k = 0; k < BOX; k++) out[k] = boxes[o + k];
  if (!ranges || !weights) return;
  for (let t = 0; t < weights.length && t * BOX < ranges.length; t++) {
    const w = weights[t];
    if (w === 0) continue;
    for (let k = 0; k < 3; k++) {
      const a = w * ranges[t * BOX + k];
      const b = w * ranges[t * BOX + 3 + k];
      out[k] += Math.min(a, b);
      out[3 + k] += Math.max(a, b);
    }
  }
}

/** Widens min / max by the box under `m` (centre and extents: Arvo's method, exact for the box). */
function addBox(min: number[], max: number[], box: Float32Array, m: ReadonlyMat4): void {
  const cx = (box[0] + box[3]) / 2;
  const cy = (box[1] + box[4]) / 2;
  const cz = (box[2] + box[5]) / 2;
  const ex = (box[3] - box[0]) / 2;
  const ey = (box[4] - box[1]) / 2;
  const ez = (box[5] - box[2]) / 2;
  for (let r = 0; r < 3; r++) {
    const c = m[r] * cx + m[4 + r] * cy + m[8 + r] * cz + m[12 + r];
    const e = Math.abs(m[r]) * ex + Math.abs(m[4 + r]) * ey + Math.abs(m[8 + r]) * ez;
    if (c - e < min[r]) min[r] = c - e;
    if (c + e > max[r]) max[r] = c + e;
  }
}

function addPoints(min: number[], max: number[], p: Float32Array, m: ReadonlyMat4): void {
  for (let i = 0; i < p.length; i += 3) {
    const x = p[i];
    const y = p[i + 1];
    const z = p[i + 2];
    for (let r = 0; r < 3; r++) {
      const c = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r];
      if (c < min[r]) min[r] = c;
      if (c > max[r]) max[r] = c;
    }
  }
}
