import type { ReadonlyMat4, ReadonlyVec4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { Program } from '../gl/program.js';
import { keepsAll } from '../math/plane.js';
import type { GpuTexture } from '../gl/gpu-texture.js';
import type { MeshMaterial } from '../scene/material.js';
import {
  DEPTH_FRAGMENT,
  DEPTH_FRAGMENT_DISCARD,
  DEPTH_FRAGMENT_MASK,
  DEPTH_VERTEX,
  DEPTH_VERTEX_DISCARD,
  DEPTH_VERTEX_MASK,
} from '../shaders/depth-shader.js';
import { withDefines } from '../shaders/shader-defines.js';
import { COPY_TABLE_UNIT } from '../gl/copy-texture.js';
import { GATHERED, type Instancing } from './lit-variant-program.js';
import type { GpuDeformation } from '../gl/gpu-deformation.js';
import type { GpuMesh } from '../gl/gpu-mesh.js';
import { DeformUniforms } from './deform-uniforms.js';

/** The texture unit of the masked variant's base colour map (the lit program's, too). */
const MASK_MAP_UNIT = 4;
const IDENTITY_UV = new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1]);

/** One compiled variant of the depth program, with its uniform locations. */
class DepthVariant {
  readonly model: WebGLUniformLocation | null;
  readonly viewProjection: WebGLUniformLocation | null;
  readonly color: WebGLUniformLocation | null;
  readonly clipPlane: WebGLUniformLocation | null;
  /** The skinning and morphing uniforms of a deform variant; null for the others. */
  readonly deform: DeformUniforms | null;

  constructor(readonly program: Program, device: GLDevice | null = null) {
    this.deform = device ? new DeformUniforms(device, program) : null;
    this.model = program.uniform('uModel');
    this.viewProjection = program.uniform('uViewProjection');
    this.color = program.uniform('uColor');
    this.clipPlane = program.uniform('uClipPlane');
  }
}

/** Points a COPIES variant's copy table sampler at its unit, once, as it is made. */
function readCopyTable(variant: DepthVariant, device: GLDevice): void {
  variant.program.use();
  device.gl.uniform1i(variant.program.uniform('uCopies'), COPY_TABLE_UNIT);
}

/** The alpha-mask variant: the depth variant plus what decides a cut-out. */
class MaskVariant extends DepthVariant {
  readonly opacity: WebGLUniformLocation | null;
  readonly alphaCutoff: WebGLUniformLocation | null;
  readonly hasMap: WebGLUniformLocation | null;
  readonly hasVertexColors: WebGLUniformLocation | null;
  readonly uvSet: WebGLUniformLocation | null;
  readonly uvTransform: WebGLUniformLocation | null;

  constructor(device: GLDevice, program: Program, deforms: boolean) {
    super(program, deforms ? device : null);
    this.opacity = program.uniform('uOpacity');
    this.alphaCutoff = program.uniform('uAlphaCutoff');
    this.hasMap = program.uniform('uHasBaseColorMap');
    this.hasVertexColors = program.uniform('uHasVertexColors');
    this.uvSet = program.uniform('uUvSet');
    this.uvTransform = program.uniform('uUvTransform');
    program.use();
    device.gl.uniform1i(program.uniform('uBaseColorMap'), MASK_MAP_UNIT);
  }
}

/**
 * The position-only program (one per device, from its GPU cache): the shadow map's depth pass
 * and the mirrors' stencil passes (tagging, depth reset). Its discard variant, compiled on
 * first use, serves the stencil passes of a pass with a discard plane; only those use it,
 * since a shader that can discard makes the rasterizer test depth and stencil after shading.
 * The shadow map's variants (plain and alpha-masked) have twins with the deform vertex path,
 * for skinned and morphed casters.
 */
export class DepthProgram {
  private readonly plain: DepthVariant;
  private discarding: DepthVariant | null = null;
  private masking: MaskVariant | null = null;
  private deforming: DepthVariant | null = null;
  private maskingDeformed: MaskVariant | null = null;
  /**
   * The shadow map's variants that read a matrix a copy: [plain, deform, mask, mask + deform],
   * then those of gathered copies (their matrices in the copy table): [plain, mask].
   */
  private readonly instanced: (DepthVariant | null)[] = [null, null, null, null, null, null];
  private current: DepthVariant;

  constructor(private readonly device: GLDevice) {
    this.plain = new DepthVariant(new Program(device, 'depth', DEPTH_VERTEX, DEPTH_FRAGMENT));
    this.current = this.plain;
  }

  /**
   * Binds the variant for `clipPlane` (rendered space; (0, 0, 0, 1), the default, discards
   * nothing) and sets the pass's clip-from-rendered matrix.
   */
  bind(viewProjection: ReadonlyMat4, clipPlane?: ReadonlyVec4): void {
    const gl = this.device.gl;
    const discards = clipPlane !== undefined && !keepsAll(clipPlane);
    const v = discards
      ? (this.discarding ??= new DepthVariant(new Program(this.device, 'depth (discard)', DEPTH_VERTEX_DISCARD, DEPTH_FRAGMENT_DISCARD)))
      : this.plain;
    this.use(v, viewProjection);
    if (discards) gl.uniform4fv(v.clipPlane, clipPlane);
  }

  /** Binds the shadow map's variant with the deform vertex path (then call {@link setDeformation}). */
  bindDeformed(viewProjection: ReadonlyMat4): void {
    const v = (this.deforming ??= new DepthVariant(new Program(this.device, 'depth (deform)', withDefines(DEPTH_VERTEX, 'DEFORM'), DEPTH_FRAGMENT), this.device));
    this.use(v, viewProjection);
  }

  /**
   * Binds the shadow map's variant for an instanced draw (a matrix a copy), with the deform
   * vertex path if `deforms`; `copies`: a gathered draw's (never deformed), its matrices in the
   * copy table (bound by the caller).
   */
  bindInstanced(viewProjection: ReadonlyMat4, deforms: boolean, copies = false): void {
    const slot = copies ? 4 : deforms ? 1 : 0;
    let v = this.instanced[slot];
    if (v === null) {
      v = new DepthVariant(
        new Program(this.device, copies ? 'depth (gathered copies)' : deforms ? 'depth (instanced, deform)' : 'depth (instanced)', withDefines(DEPTH_VERTEX, 'INSTANCED', ...(copies ? ['COPIES'] : deforms ? ['DEFORM'] : [])), DEPTH_FRAGMENT),
        deforms ? this.device : null,
      );
      if (copies) readCopyTable(v, this.device);
      this.instanced[slot] = v;
    }
    this.use(v, viewProjection);
  }

  /** The alpha-masked variant that reads a matrix a copy (`copies`: from the copy table), made on first use. */
  private instancedMask(copies: boolean, deforms: boolean): MaskVariant {
    const slot = copies ? 5 : deforms ? 3 : 2;
    let v = this.instanced[slot] as MaskVariant | null;
    if (v === null) {
      v = new MaskVariant(
        this.device,
        new Program(this.device, copies ? 'depth (alpha mask, gathered copies)' : deforms ? 'depth (alpha mask, instanced, deform)' : 'depth (alpha mask, instanced)', withDefines(DEPTH_VERTEX_MASK, 'INSTANCED', ...(copies ? ['COPIES'] : deforms ? ['DEFORM'] : [])), DEPTH_FRAGMENT_MASK),
        deforms,
      );
      if (copies) readCopyTable(v, this.device);
      this.instanced[slot] = v;
    }
    return v;
  }

  private use(v: DepthVariant, viewProjection: ReadonlyMat4): void {
    this.current = v;
    v.program.use();
    this.device.gl.uniformMatrix4fv(v.viewProjection, false, viewProjection);
  }

  /**
   * Binds the shadow map's variant for an alpha-masked material (compiled on first use) and
   * sets what it cuts away by: opacity times the base colour map's alpha (`map`, null for none)
   * times the vertex colours' (when `vertexColors`), below `alphaCutoff`; `deforms`: with the
   * deform vertex path (then call {@link setDeformation}); `instancing`: reading a matrix a copy
   * (INSTANCES), or a gathered draw's from the copy table (GATHERED, never deformed).
   */
  bindMasked(viewProjection: ReadonlyMat4, material: MeshMaterial, map: GpuTexture | null, vertexColors: boolean, deforms = false, instancing: Instancing = 0): void {
    const gl = this.device.gl;
    const v = instancing !== 0
      ? this.instancedMask(instancing === GATHERED, deforms)
      : deforms
        ? (this.maskingDeformed ??= new MaskVariant(this.device, new Program(this.device, 'depth (alpha mask, deform)', withDefines(DEPTH_VERTEX_MASK, 'DEFORM'), DEPTH_FRAGMENT_MASK), true))
        : (this.masking ??= new MaskVariant(this.device, new Program(this.device, 'depth (alpha mask)', DEPTH_VERTEX_MASK, DEPTH_FRAGMENT_MASK), false));
    this.use(v, viewProjection);
    gl.uniform1f(v.opacity, material.opacity);
    gl.uniform1f(v.alphaCutoff, material.alphaCutoff ?? 0.5);
    gl.uniform1f(v.hasVertexColors, vertexColors ? 1 : 0);
    gl.uniform1f(v.hasMap, map ? 1 : 0);
    gl.uniform1i(v.uvSet, material.map?.uvSet ?? 0);
    gl.uniformMatrix3fv(v.uvTransform, false, material.map?.uvTransform ?? IDENTITY_UV);
    if (map) this.device.state.bindTexture(MASK_MAP_UNIT, gl.TEXTURE_2D, map.texture);
  }

  /** The skinned or morphed mesh's joints, targets and pose for the next draw; after a deform bind. */
  setDeformation(mesh: GpuMesh, deformation: GpuDeformation): void {
    this.current.deform?.set(mesh, deformation);
  }

  /** The rendered-from-model matrix of the next draw; call after {@link bind}. */
  setModel(model: ReadonlyMat4): void {
    this.device.gl.uniformMatrix4fv(this.current.model, false, model);
  }

  /** The flat colour written where colour writes are on (the depth reset paints the background). */
  setColor(rgba: readonly [number, number, number, number]): void {
    this.device.gl.uniform4f(this.current.color, rgba[0], rgba[1], rgba[2], rgba[3]);
  }

  /** Deletes every variant; safe to call twice. */
  dispose(): void {
    this.plain.program.dispose();
    for (const v of [this.discarding, this.masking, this.deforming, this.maskingDeformed, ...this.instanced]) v?.program.dispose();
    this.instanced.fill(null);
    this.discarding = null;
    this.masking = null;
    this.deforming = null;
    this.maskingDeformed = null;
  }
}
