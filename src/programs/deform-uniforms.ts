import type { GLDevice } from '../gl/gl-device.js';
import type { GpuDeformation } from '../gl/gpu-deformation.js';
import type { GpuMesh } from '../gl/gpu-mesh.js';
import { ATTRIBUTE_JOINTS0, ATTRIBUTE_JOINTS1, type Program } from '../gl/program.js';

/** The texture units of the deformation's textures (past the material maps, 4 to 8). */
const JOINT_MATRICES_UNIT = 9;
const MORPH_WEIGHTS_UNIT = 10;
const MORPH_DELTAS_UNIT = 11;

/**
 * The uniforms of a program variant compiled with the deform chunk (shaders/deform-chunk.ts),
 * shared by the lit and depth programs so both feed the one vertex path the same way.
 */
export class DeformUniforms {
  private readonly skinSets: WebGLUniformLocation | null;
  private readonly morphTargets: WebGLUniformLocation | null;
  private readonly morphVertices: WebGLUniformLocation | null;
  private readonly morphAttributes: WebGLUniformLocation | null;
  private readonly morphWidth: WebGLUniformLocation | null;

  constructor(
    private readonly device: GLDevice,
    program: Program,
  ) {
    const gl = device.gl;
    this.skinSets = program.uniform('uSkinSets');
    this.morphTargets = program.uniform('uMorphTargets');
    this.morphVertices = program.uniform('uMorphVertices');
    this.morphAttributes = program.uniform('uMorphAttributes');
    this.morphWidth = program.uniform('uMorphWidth');
    program.use();
    gl.uniform1i(program.uniform('uJointMatrices'), JOINT_MATRICES_UNIT);
    gl.uniform1i(program.uniform('uMorphWeights'), MORPH_WEIGHTS_UNIT);
    gl.uniform1i(program.uniform('uMorphDeltas'), MORPH_DELTAS_UNIT);
    // A disabled attribute's constant must have the shader's type, or WebGL refuses the draw: the
    // joints are unsigned integers, and a morphed mesh without a skin leaves them disabled.
    gl.vertexAttribI4ui(ATTRIBUTE_JOINTS0, 0, 0, 0, 0);
    gl.vertexAttribI4ui(ATTRIBUTE_JOINTS1, 0, 0, 0, 0);
  }

  /** Points the vertex path at `mesh`'s joints and targets and `deformation`'s pose (uploaded first if it moved). */
  set(mesh: GpuMesh, deformation: GpuDeformation): void {
    const gl = this.device.gl;
    const state = this.device.state;
    deformation.update();
    const skinned = mesh.skinSets > 0 && deformation.joints !== null;
    gl.uniform1i(this.skinSets, skinned ? mesh.skinSets : 0);
    if (skinned) state.bindTexture(JOINT_MATRICES_UNIT, gl.TEXTURE_2D, deformation.joints);
    const morph = mesh.morphTargets;
    const targets = morph !== null && deformation.weights !== null ? Math.min(morph.targets, deformation.weightCount) : 0;
    gl.uniform1i(this.morphTargets, targets);
    if (targets === 0) return;
    gl.uniform1i(this.morphVertices, morph!.vertices);
    gl.uniform1i(this.morphAttributes, morph!.attributes);
    gl.uniform1i(this.morphWidth, morph!.width);
    state.bindTexture(MORPH_WEIGHTS_UNIT, gl.TEXTURE_2D, deformation.weights);
    state.bindTexture(MORPH_DELTAS_UNIT, gl.TEXTURE_2D, morph!.texture);
  }
}
