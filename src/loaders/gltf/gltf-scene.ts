import type { Document, Node, Primitive } from '@gltf-transform/core';
import { mat4 } from 'gl-matrix';
import type { MeshData } from '../../geometry/mesh-data.js';
import type { TaskSlicer } from '../task-slicer.js';
import type { MaterialConverter } from './gltf-materials.js';
import type { ModelPart } from './model-part.js';
import { PlanarMirrorError } from '../../errors.js';
import { quoteText } from '../../text/quote-text.js';
import type { DrawLimits } from './gltf-totals.js';
import { primitiveToMesh } from './primitive-mesh.js';

/**
 * The parts of a document's scene (its default scene, else its first; a file without scenes
 * gives its root nodes): every triangle primitive under every node, with the node's matrix in
 * the model's space. Walks the hierarchy without recursion (a deep chain cannot overflow the
 * stack); a primitive used by several nodes is converted once. A node whose matrix mirrors
 * (negative determinant) gets the primitive with its winding reversed, so its front faces stay
 * front faces. Cameras, lights, skins and morph targets are not drawn.
 *
 * The totals were checked from the JSON (gltf-totals.ts); they are counted again here from the
 * decoded arrays, before each primitive is converted, since a Draco or meshopt stream decodes to
 * what it holds, not to what its accessor declared.
 */
export async function documentToParts(
  document: Document,
  materials: MaterialConverter,
  limits: DrawLimits,
  name: string,
  slicer: TaskSlicer,
): Promise<ModelPart[]> {
  const root = document.getRoot();
  const scene = root.getDefaultScene() ?? root.listScenes()[0] ?? null;
  const roots = scene !== null ? scene.listChildren() : root.listNodes().filter((node) => node.getParentNode() === null);
  const meshIndex = new Map(root.listMeshes().map((mesh, i) => [mesh, i]));
  const converted = new Map<Primitive, MeshData | null>();
  /** Each converted primitive's vertices as the file has them (a primitive without normals is unwelded to more). */
  const fileVertices = new Map<Primitive, number>();
  const mirrored = new Map<MeshData, MeshData>();
  const parts: ModelPart[] = [];
  let vertices = 0;
  let triangles = 0;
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
        const where = `glTF ${name}: mesh ${meshIndex.get(mesh)}${mesh.getName() ? ` (${quoteText(mesh.getName())})` : ''} primitive ${p}`;
        let data = converted.get(primitive);
        if (data === undefined) {
          checkDecodedTotals(primitive, vertices, triangles, limits, where);
          data = primitiveToMesh(primitive, where);
          converted.set(primitive, data);
          fileVertices.set(primitive, primitive.getAttribute('POSITION')?.getCount() ?? 0);
          if (slicer.due) await slicer.yield();
        }
        if (data === null) continue;
        vertices += fileVertices.get(primitive)!;
        triangles += data.indices.length / 3;
        if (vertices > limits.maxVertices) throw new PlanarMirrorError(`${where} takes the vertices drawn to ${vertices}, over the limit of ${limits.maxVertices} (maxVertices)`);
        if (triangles > limits.maxTriangles) throw new PlanarMirrorError(`${where} takes the triangles drawn to ${triangles}, over the limit of ${limits.maxTriangles} (maxTriangles)`);
        if (mat4.determinant(matrix) < 0) data = mirroredMesh(mirrored, data);
        parts.push({ mesh: data, material: await materials.convert(primitive.getMaterial()), matrix, world: mat4.create() });
      }
    }
    const children = node.listChildren();
    for (let i = children.length - 1; i >= 0; i--) stack.push([children[i], matrix]);
  }
  return parts;
}

/** Refuses a primitive whose decoded arrays would take the totals past the limits, before converting it. */
function checkDecodedTotals(primitive: Primitive, vertices: number, triangles: number, limits: DrawLimits, where: string): void {
  const count = primitive.getAttribute('POSITION')?.getCount() ?? 0;
  const indices = primitive.getIndices()?.getCount() ?? count;
  // A list has a triangle per three indices; a strip or a fan one per index but the first two.
  const most = primitive.getMode() === 4 ? Math.floor(indices / 3) : Math.max(indices - 2, 0);
  if (vertices + count > limits.maxVertices) throw new PlanarMirrorError(`${where} decodes to ${count} vertices, taking the model past the limit of ${limits.maxVertices} (maxVertices)`);
  if (triangles + most > limits.maxTriangles) throw new PlanarMirrorError(`${where} decodes to ${indices} indices, taking the model past the limit of ${limits.maxTriangles} triangles (maxTriangles)`);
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
