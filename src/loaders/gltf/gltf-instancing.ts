import type { Node } from '@gltf-transform/core';
import type { InstancedMesh as GLTFInstancedMesh } from '@gltf-transform/extensions';
import { mat4, quat, vec3 } from 'gl-matrix';
import { PlanarMirrorError } from '../../errors.js';
import { MeshInstances } from '../../scene/mesh-instances.js';

const translation = vec3.create();
const rotation = quat.create();
const scale = vec3.create();
const matrix = mat4.create();

/**
 * A node's copies under EXT_mesh_gpu_instancing: its TRANSLATION, ROTATION and SCALE accessors
 * (each optional; normalised integer rotations are decoded by the parser) as one matrix a copy
 * in the node's space; null when the node has none. `maxCopies` is what the model's triangle
 * limit leaves room for, checked before the matrices are made.
 *
 * @throws PlanarMirrorError naming the node when the accessors disagree in count, a value is not
 *   finite, or the copies are more than `maxCopies`
 */
export function readNodeInstances(node: Node, where: string, maxCopies: number): MeshInstances | null {
  const extension = node.getExtension<GLTFInstancedMesh>('EXT_mesh_gpu_instancing');
  if (!extension) return null;
  const t = extension.getAttribute('TRANSLATION');
  const r = extension.getAttribute('ROTATION');
  const s = extension.getAttribute('SCALE');
  const counts = [t, r, s].filter((a) => a !== null).map((a) => a!.getCount());
  if (counts.length === 0) return null;
  const count = counts[0];
  if (counts.some((c) => c !== count)) throw new PlanarMirrorError(`${where}: EXT_mesh_gpu_instancing's attributes disagree in count (${counts.join(', ')})`);
  if (count > maxCopies) throw new PlanarMirrorError(`${where}: ${count} copies (EXT_mesh_gpu_instancing) take the model over its triangle limit (room for ${maxCopies})`);
  const matrices = new Float32Array(16 * count);
  const element: number[] = [];
  for (let i = 0; i < count; i++) {
    vec3.set(translation, 0, 0, 0);
    quat.identity(rotation);
    vec3.set(scale, 1, 1, 1);
    if (t) vec3.copy(translation, t.getElement(i, element) as unknown as vec3);
    if (r) quat.normalize(rotation, r.getElement(i, element) as unknown as quat);
    if (s) vec3.copy(scale, s.getElement(i, element) as unknown as vec3);
    mat4.fromRotationTranslationScale(matrix, rotation, translation, scale);
    matrices.set(matrix, 16 * i);
  }
  try {
    return new MeshInstances(matrices);
  } catch (error) {
    throw new PlanarMirrorError(`${where}: EXT_mesh_gpu_instancing: ${(error as Error).message}`);
  }
}
