import { readNodeInstances } from './gltf-instancing.js';
import type { MeshInstances } from '../../scene/mesh-instances.js';
import type { Document, Node, Primitive, Skin as GLTFSkin } from '@gltf-transform/core';
import { mat4 } from 'gl-matrix';
import type { MeshData } from '../../geometry/mesh-data.js';
import type { TaskSlicer } from '../task-slicer.js';
import type { MaterialConverter } from './gltf-materials.js';
import { primitiveVariants } from './gltf-variants.js';
import type { ModelPart } from './model-part.js';
import { NodeTree, TRS } from '../../animation/node-tree.js';
import { Skin } from '../../animation/skin.js';
import { MeshDeformation } from '../../scene/mesh-deformation.js';
import { PlanarMirrorError } from '../../errors.js';
import { quoteText } from '../../text/quote-text.js';
import type { DrawLimits } from './gltf-totals.js';
import { primitiveToMesh } from './primitive-mesh.js';
import { MORPH_TEXTURE_ROWS, MORPH_TEXTURE_WIDTH, morphTexels } from '../../geometry/morph-layout.js';

/** The most joints a skin may have: its joint matrices are a 4 x joints float texture (WebGL2 guarantees 2048 texels a side). */
export const MAX_SKIN_JOINTS = 1024;
/**
 * The most morph targets a primitive is drawn with: the vertex stage loops over them (skipping
 * those weighted 0); a face rig has 50 to 150. Past it, or past the deltas' texture (4096 x 2048
 * texels), the first that fit are kept and the rest reported.
 */
export const MAX_MORPH_TARGETS = 256;

/** What documentToModel finds: the parts and the nodes and skins they hang on (the animations are read apart). */
export interface ModelStructure {
  readonly parts: ModelPart[];
  readonly nodes: NodeTree;
  /** Each document node's index in {@link nodes}. */
  readonly nodeIndex: ReadonlyMap<Node, number>;
  readonly skins: Skin[];
  /** What was left out (morph targets past the limits), a sentence each. */
  readonly problems: string[];
}

/**
 * The document as a model: every node in a {@link NodeTree} (parents first; its TRS and morph
 * weights as the file gives them), the skins (joints as tree indices, inverse bind matrices), and
 * the parts of its scene (its default scene, else its first; a file without scenes gives its root
 * nodes): every triangle primitive under every node, skinned where its node has a skin and its
 * mesh JOINTS_0 / WEIGHTS_0, morphed where it has targets. Walks the hierarchy without recursion
 * (a deep chain cannot overflow the stack); a primitive used by several nodes is converted once.
 * A part whose node mirrors (negative determinant) keeps its data: the renderer turns the
 * winding of a draw whose model matrix mirrors, in any pose. Cameras and lights are not drawn.
 *
 * The totals were checked from the JSON (gltf-totals.ts); they are counted again here from the
 * decoded arrays, before each primitive is converted, since a Draco or meshopt stream decodes to
 * what it holds, not to what its accessor declared.
 *
 * @throws PlanarMirrorError for a skin of more than {@link MAX_SKIN_JOINTS} joints, and as primitiveToMesh
 */
export async function documentToModel(
  document: Document,
  materials: MaterialConverter,
  limits: DrawLimits,
  name: string,
  slicer: TaskSlicer,
): Promise<ModelStructure> {
  const root = document.getRoot();
  const { nodes, nodeIndex } = nodeTreeOf(root.listNodes());
  const skinIndex = new Map<GLTFSkin, number>();
  const skins: Skin[] = [];
  const skinOf = (skin: GLTFSkin): number => {
    let index = skinIndex.get(skin);
    if (index === undefined) {
      index = skins.length;
      skins.push(toSkin(skin, nodeIndex, `glTF ${name}: skin ${root.listSkins().indexOf(skin)}`));
      skinIndex.set(skin, index);
    }
    return index;
  };
  const scene = root.getDefaultScene() ?? root.listScenes()[0] ?? null;
  const roots = scene !== null ? scene.listChildren() : root.listNodes().filter((node) => node.getParentNode() === null);
  const meshIndex = new Map(root.listMeshes().map((mesh, i) => [mesh, i]));
  const converted = new Map<Primitive, MeshData | null>();
  /** Each converted primitive's vertices as the file has them (a primitive without normals is unwelded to more). */
  const fileVertices = new Map<Primitive, number>();
  const parts: ModelPart[] = [];
  const deformations = new Map<string, MeshDeformation>();
  /** Each node's copies, read once for all its primitives (null: none, or a skinned node's, which are not drawn as copies). */
  const instancesRead = new Map<number, MeshInstances | null>();
  const problems: string[] = [];
  let vertices = 0;
  let triangles = 0;
  const stack: Node[] = [...roots].reverse();
  while (stack.length > 0) {
    const node = stack.pop()!;
    const index = nodeIndex.get(node)!;
    const matrix = nodes.worldInto(mat4.create(), index);
    const mesh = node.getMesh();
    const skin = node.getSkin();
    if (mesh !== null) {
      const primitives = mesh.listPrimitives();
      for (let p = 0; p < primitives.length; p++) {
        const primitive = primitives[p];
        const where = `glTF ${name}: mesh ${meshIndex.get(mesh)}${mesh.getName() ? ` (${quoteText(mesh.getName())})` : ''} primitive ${p}`;
        let data = converted.get(primitive);
        if (data === undefined) {
          checkDecodedTotals(primitive, vertices, triangles, limits, where);
          data = primitiveToMesh(primitive, where);
          if (data !== null) data = withDrawableTargets(data, where, problems);
          converted.set(primitive, data);
          fileVertices.set(primitive, primitive.getAttribute('POSITION')?.getCount() ?? 0);
          if (slicer.due) await slicer.yield();
        }
        if (data === null) continue;
        // The node's copies (EXT_mesh_gpu_instancing) count as many times as they are drawn.
        if (!instancesRead.has(index)) {
          const room = Math.floor((limits.maxTriangles - triangles) / Math.max(1, data.indices.length / 3));
          instancesRead.set(index, skin !== null ? null : readNodeInstances(node, `glTF ${name}: node ${index}`, room));
        }
        const instances = instancesRead.get(index) ?? null;
        const copies = instances ? instances.count : 1;
        vertices += fileVertices.get(primitive)! * copies;
        triangles += (data.indices.length / 3) * copies;
        if (vertices > limits.maxVertices) throw new PlanarMirrorError(`${where} takes the vertices drawn to ${vertices}, over the limit of ${limits.maxVertices} (maxVertices)`);
        if (triangles > limits.maxTriangles) throw new PlanarMirrorError(`${where} takes the triangles drawn to ${triangles}, over the limit of ${limits.maxTriangles} (maxTriangles)`);
        const skinned = skin !== null && data.joints !== undefined;
        if (skinned) checkJointIndices(data, skin.listJoints().length, where);
        const skinAt = skinned ? skinOf(skin) : -1;
        const targets = data.morphTargets?.length ?? 0;
        // The primitives of one node share its pose: one set of joint matrices and weights, uploaded once.
        const key = `${index} ${skinAt} ${targets}`;
        let deformation = skinned || targets > 0 ? (deformations.get(key) ?? null) : null;
        if ((skinned || targets > 0) && deformation === null) {
          deformation = new MeshDeformation(skinned ? new Float32Array(16 * skins[skinAt].jointCount) : null, targets > 0 ? new Float32Array(targets) : null);
          deformations.set(key, deformation);
        }
        const material = await materials.convert(primitive.getMaterial());
        const variants = await primitiveVariants(document, primitive, materials);
        parts.push({ mesh: data, material, node: index, skin: skinAt, matrix, world: mat4.create(), deformation, instances, ...(variants && { ownMaterial: material, variants }) });
      }
    }
    const children = node.listChildren();
    for (let i = children.length - 1; i >= 0; i--) stack.push(children[i]);
  }
  return { parts, nodes, nodeIndex, skins, problems };
}

/** `mesh` with at most MAX_MORPH_TARGETS targets, and no more than fit the deltas' texture. */
function withDrawableTargets(mesh: MeshData, where: string, problems: string[]): MeshData {
  const targets = mesh.morphTargets;
  if (!targets || targets.length === 0) return mesh;
  const vertexCount = mesh.positions.length / 3;
  let kept = Math.min(targets.length, MAX_MORPH_TARGETS);
  while (kept > 0 && morphTexels(targets.slice(0, kept), vertexCount) > MORPH_TEXTURE_WIDTH * MORPH_TEXTURE_ROWS) kept--;
  if (kept === targets.length) return mesh;
  problems.push(`${where} has ${targets.length} morph targets; the first ${kept} are drawn (at most ${MAX_MORPH_TARGETS}, and ${MORPH_TEXTURE_WIDTH} x ${MORPH_TEXTURE_ROWS} texels of deltas)`);
  return { ...mesh, morphTargets: targets.slice(0, kept) };
}

/** Refuses joint indices past the skin's joints (glTF requires them to name one). */
function checkJointIndices(mesh: MeshData, joints: number, where: string): void {
  for (const [semantic, indices] of [['JOINTS_0', mesh.joints], ['JOINTS_1', mesh.joints1]] as const) {
    if (!indices) continue;
    for (let i = 0; i < indices.length; i++) {
      if (indices[i] >= joints) throw new PlanarMirrorError(`${where}: ${semantic} names joint ${indices[i]} (vertex ${i >> 2}), and its skin has ${joints}`);
    }
  }
}

/**
 * Every node of the document in a tree ordered parents first (a walk down from the roots), with
 * its TRS (glTF-Transform reads a `matrix` as its TRS, as glTF requires it to be decomposable)
 * and its morph weights: its own, else its mesh's, padded with zeros to its targets' count.
 */
function nodeTreeOf(all: readonly Node[]): { nodes: NodeTree; nodeIndex: Map<Node, number> } {
  const order: Node[] = all.filter((node) => node.getParentNode() === null);
  for (let head = 0; head < order.length; head++) order.push(...order[head].listChildren());
  const nodeIndex = new Map(order.map((node, i) => [node, i]));
  const parents = new Int32Array(order.length);
  const rest = new Float32Array(order.length * TRS);
  const weights: (Float32Array | null)[] = [];
  order.forEach((node, i) => {
    const parent = node.getParentNode();
    parents[i] = parent === null ? -1 : nodeIndex.get(parent)!;
    rest.set([...node.getTranslation(), ...node.getRotation(), ...node.getScale()], i * TRS);
    const mesh = node.getMesh();
    const targets = mesh ? Math.max(0, ...mesh.listPrimitives().map((primitive) => primitive.listTargets().length)) : 0;
    if (targets === 0) {
      weights.push(null);
      return;
    }
    const given = node.getWeights().length > 0 ? node.getWeights() : mesh!.getWeights();
    const w = new Float32Array(targets);
    for (let t = 0; t < targets; t++) w[t] = given[t] ?? 0;
    weights.push(w);
  });
  return { nodes: new NodeTree(parents, rest, weights, order.map((node) => node.getName())), nodeIndex };
}

/** A skin's joints as tree indices and its inverse bind matrices (the identity where the file has none). */
function toSkin(skin: GLTFSkin, nodeIndex: ReadonlyMap<Node, number>, where: string): Skin {
  const joints = skin.listJoints();
  if (joints.length > MAX_SKIN_JOINTS) throw new PlanarMirrorError(`${where} has ${joints.length} joints: at most ${MAX_SKIN_JOINTS} are drawn`);
  const inverseBind = new Float32Array(16 * joints.length);
  const accessor = skin.getInverseBindMatrices();
  if (accessor !== null && (accessor.getType() !== 'MAT4' || accessor.getCount() < joints.length)) {
    throw new PlanarMirrorError(`${where}: inverseBindMatrices must be MAT4, one per joint (${joints.length}); it is ${accessor.getType()} x ${accessor.getCount()}`);
  }
  const given = accessor?.getArray();
  for (let j = 0; j < joints.length; j++) {
    if (given) for (let k = 0; k < 16; k++) inverseBind[16 * j + k] = given[16 * j + k];
    else mat4.identity(inverseBind.subarray(16 * j, 16 * j + 16) as unknown as mat4);
  }
  return new Skin(Int32Array.from(joints, (joint) => nodeIndex.get(joint)!), inverseBind);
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

