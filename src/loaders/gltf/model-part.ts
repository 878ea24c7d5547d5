import type { mat4 } from 'gl-matrix';
import type { MeshData } from '../../geometry/mesh-data.js';
import type { MeshMaterial } from '../../scene/material.js';

/** One glTF primitive under one node: what a model draws with one `drawMesh`. */
export interface ModelPart {
  readonly mesh: MeshData;
  readonly material: MeshMaterial;
  /** The node's matrix in the model's space (the product of its ancestors' transforms and its own). */
  readonly matrix: mat4;
  /** `model · matrix`, kept by the model for drawing (rebuilt only when the model moves). */
  readonly world: mat4;
}
