import type { mat4 } from 'gl-matrix';
import type { MeshData } from '../../geometry/mesh-data.js';
import type { MeshDeformation } from '../../scene/mesh-deformation.js';
import type { MeshMaterial } from '../../scene/material.js';
import type { MeshInstances } from '../../scene/mesh-instances.js';

/** One glTF primitive under one node: what a model draws with one `drawMesh`. */
export interface ModelPart {
  readonly mesh: MeshData;
  /** The material drawn now: its own, or a variant's (the model's `setVariant`). */
  material: MeshMaterial;
  /** KHR_materials_variants: its own material, kept while a variant's is drawn; absent without variants. */
  readonly ownMaterial?: MeshMaterial;
  /** KHR_materials_variants: the material of each of the model's variants, null where it keeps its own. */
  readonly variants?: readonly (MeshMaterial | null)[];
  /** The node it hangs on: an index into the model's `nodes`. */
  readonly node: number;
  /** The skin that poses it (an index into the model's `skins`), or -1. */
  readonly skin: number;
  /** The node's matrix in the model's space, in the pose shown (the product of its ancestors' transforms and its own). */
  readonly matrix: mat4;
  /**
   * What it is drawn with: `model · matrix`, or for a skinned part the model's own matrix (glTF
   * places a skinned mesh by its joints alone). Rebuilt only when the model moves or is posed.
   */
  readonly world: mat4;
  /** Its joint matrices and morph weights in the pose shown; null for a rigid part. */
  readonly deformation: MeshDeformation | null;
  /**
   * Its node's copies (EXT_mesh_gpu_instancing): a matrix a copy in the node's space, drawn in
   * one call a pass; null for a single mesh. Shared by the node's primitives.
   */
  readonly instances: MeshInstances | null;
}
