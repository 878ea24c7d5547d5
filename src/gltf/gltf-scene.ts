import type { Document, Node, Primitive } from '@gltf-transform/core';
import { mat4 } from 'gl-matrix';
import type { MeshData } from '../geometry/mesh-data.js';
import type { TaskSlicer } from '../loaders/task-slicer.js';
import type { MaterialConverter } from './gltf-materials.js';
import type { ModelPart } from './model-part.js';
import { primitiveToMesh, type PrimitiveLimits } from './primitive-mesh.js';

/**
 * The parts of a document's scene (its default scene, else its first; a file without scenes
 * gives its root nodes): every triangle primitive under every node, with the node's matrix in
 * the model's space. Walks the hierarchy without recursion (a deep chain cannot overflow the
 * stack); a primitive used by several nodes is converted once. A node whose matrix mirrors
 * (negative determinant) gets the primitive with its winding reversed, so its front faces stay
 * front faces. Cameras, lights, skins and morph targets are not drawn.
 */
export async function documentToParts(
  document: Document,
  materials: MaterialConverter,
  limits: PrimitiveLimits,
  name: string,
  slicer: TaskSlicer,
): Promise<ModelPart[]> {
  const root = document.getRoot();
  const scene = root.getDefaultScene() ?? root.listScenes()[0] ?? null;
  const roots = scene !== null ? scene.listChildren() : root.listNodes().filter((node) => node.getParentNode() === null);
  const meshIndex = new Map(root.listMeshes().map((mesh, i) => [mesh, i]));
  const converted = new Map<Primitive, MeshData | null>();
  const mirrored = new Map<MeshData, MeshData>();
  const parts: ModelPart[] = [];
  const stack: [Node, mat4][] = roots.map((node) => [node, mat4.create()]);
  stack.reverse();
  while (stack.length > 0) {
    const [node, parent] = stack.pop()!;
    const matrix = mat4.multiply(mat4.create(), parent, node.getMatrix());
    const mesh = node.getMesh();
    if (mesh !== null) {
      const primitives = mesh.listPrimitives();
      for (let p = 0; p < primitives.length; p++) {
        const primitive = primitives[p];
        let data = converted.get(primitive);
        if (data === undefined) {
          const where = `glTF ${name}: mesh ${meshIndex.get(mesh)}${mesh.getName() ? ` (${JSON.stringify(mesh.getName())})` : ''} primitive ${p}`;
          data = primitiveToMesh(primitive, where, limits);
          converted.set(primitive, data);
          if (slicer.due) await slicer.yield();
        }
        if (data === null) continue;
        if (mat4.determinant(matrix) < 0) data = mirroredMesh(mirrored, data);
        parts.push({ mesh: data, material: await materials.convert(primitive.getMaterial()), matrix, world: mat4.create() });
      }
    }
    const children = node.listChildren();
    for (let i = children.length - 1; i >= 0; i--) stack.push([children[i], matrix]);
  }
  return parts;
}

/** `mesh` with every triangle's winding reversed (made once per mesh). */
function mirroredMesh(cache: Map<MeshData, MeshData>, mesh: MeshData): MeshData {
  let flipped = cache.get(mesh);
  if (flipped === undefined) {
    const indices = mesh.indices.slice();
    for (let i = 0; i < indices.length; i += 3) {
      const b = indices[i + 1];
      indices[i + 1] = indices[i + 2];
      indices[i + 2] = b;
    }
    flipped = { ...mesh, indices };
    cache.set(mesh, flipped);
  }
  return flipped;
}
