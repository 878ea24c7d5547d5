import { ATTRIBUTE_INSTANCE_MATRIX, type GpuInstances } from './gpu-instances.js';
import type { MeshData } from '../geometry/mesh-data.js';
import type { GLDevice } from './gl-device.js';
import { computeTangents } from '../geometry/tangents.js';
import { GpuMorphTargets } from './gpu-morph-targets.js';
import {
  ATTRIBUTE_COLOR,
  ATTRIBUTE_JOINTS0,
  ATTRIBUTE_JOINTS1,
  ATTRIBUTE_NORMAL,
  ATTRIBUTE_POSITION,
  ATTRIBUTE_TANGENT,
  ATTRIBUTE_UV,
  ATTRIBUTE_UV1,
  ATTRIBUTE_WEIGHTS0,
  ATTRIBUTE_WEIGHTS1,
} from './program.js';

/**
 * Indexed triangles on the GPU: one vertex array with positions, normals, the optional
 * attributes and indices; a skinned mesh's joints and weights as attributes, a morphed mesh's
 * target deltas as a texture ({@link GpuMorphTargets}).
 */
export class GpuMesh {
  readonly indexCount: number;
  /** Whether the mesh has texture coordinates (without, textures are not applied). */
  readonly hasUvs: boolean;
  /** Whether the mesh has a second set of texture coordinates (`uvs1`). */
  readonly hasUvs1: boolean;
  /** Whether the mesh has vertex colours (the shader ignores the attribute otherwise). */
  readonly hasColors: boolean;
  /** 0: not skinned; 1: JOINTS_0 / WEIGHTS_0; 2: and JOINTS_1 / WEIGHTS_1. */
  readonly skinSets: 0 | 1 | 2;
  /** The morph targets' deltas, or null for a mesh without targets. */
  readonly morphTargets: GpuMorphTargets | null;
  private readonly vertexArray: WebGLVertexArrayObject;
  private readonly buffers: WebGLBuffer[] = [];
  private readonly indexType: number;
  /** Whether the tangent attribute is filled (the file's, or derived on the first normal-mapped draw). */
  private hasTangents: boolean;
  /** Whether the instance matrix attributes (four locations) were switched on in the vertex array. */
  private matrixAttributes = false;
  /** Whether the gathered copies' slot attribute was switched on in the vertex array. */
  private slotAttribute = false;
  /** The buffer and first slot the slot attribute points at (null: pointed elsewhere or not yet). */
  private slotsFrom: WebGLBuffer | null = null;
  private slotsFirst = 0;
  /** What the buffers hold, counted in `resources.dataBytes` while they live. */
  private bytes = 0;
  private disposed = false;

  constructor(
    private readonly device: GLDevice,
    private readonly data: MeshData,
  ) {
    const gl = device.gl;
    const resources = device.resources;
    this.vertexArray = resources.track(gl.createVertexArray(), 'a vertex array');
    device.state.bindVertexArray(this.vertexArray);
    this.attribute(ATTRIBUTE_POSITION, data.positions);
    this.attribute(ATTRIBUTE_NORMAL, data.normals);
    // Without uvs the attribute stays disabled: the shader reads the constant (0, 0).
    this.hasUvs = data.uvs !== undefined;
    if (data.uvs) this.attribute(ATTRIBUTE_UV, data.uvs, 2);
    this.hasUvs1 = data.uvs1 !== undefined;
    if (data.uvs1) this.attribute(ATTRIBUTE_UV1, data.uvs1, 2);
    this.hasColors = data.colors !== undefined;
    if (data.colors) this.attribute(ATTRIBUTE_COLOR, data.colors, 4);
    this.hasTangents = data.tangents !== undefined;
    if (data.tangents) this.attribute(ATTRIBUTE_TANGENT, data.tangents, 4);
    this.skinSets = data.joints && data.weights ? (data.joints1 && data.weights1 ? 2 : 1) : 0;
    if (this.skinSets > 0) {
      this.jointAttribute(ATTRIBUTE_JOINTS0, data.joints!);
      this.attribute(ATTRIBUTE_WEIGHTS0, data.weights!, 4);
    }
    if (this.skinSets > 1) {
      this.jointAttribute(ATTRIBUTE_JOINTS1, data.joints1!);
      this.attribute(ATTRIBUTE_WEIGHTS1, data.weights1!, 4);
    }
    const indexBuffer = resources.track(gl.createBuffer(), 'an index buffer');
    this.buffers.push(indexBuffer);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, indexBuffer);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, data.indices, gl.STATIC_DRAW);
    this.counted(data.indices.byteLength);
    device.state.bindVertexArray(null);
    this.indexCount = data.indices.length;
    this.indexType = data.indices instanceof Uint32Array ? gl.UNSIGNED_INT : gl.UNSIGNED_SHORT;
    const targets = data.morphTargets;
    this.morphTargets = targets && targets.length > 0 ? new GpuMorphTargets(device, targets, data.positions.length / 3) : null;
  }

  /**
   * Fills the tangent attribute for a normal map, deriving tangents from the uvs of `uvSet`
   * when the mesh brought none (once; meshes never drawn with a normal map pay nothing).
   */
  ensureTangents(uvSet: 0 | 1): void {
    if (this.hasTangents) return;
    this.hasTangents = true;
    const data = this.data;
    const uvs = uvSet === 1 ? data.uvs1 : data.uvs;
    if (!uvs) return;
    this.device.state.bindVertexArray(this.vertexArray);
    this.attribute(ATTRIBUTE_TANGENT, computeTangents(data.positions, data.normals, uvs, data.indices), 4);
    this.device.state.bindVertexArray(null);
  }

  /** Binds this mesh and draws all of its triangles with the current program and state. */
  draw(): void {
    // Left out of an unseen first frame that is to be drawn again (warm-budget.ts).
    if (this.device.warm.skipsDraws) return;
    this.device.state.bindVertexArray(this.vertexArray);
    this.device.gl.drawElements(this.device.gl.TRIANGLES, this.indexCount, this.indexType, 0);
    this.device.stats.drawCalls++;
    this.device.stats.triangles += this.indexCount / 3;
  }

  /**
   * Binds this mesh and draws `rangeCount` runs of its triangles: run k is `counts[k]` indices
   * from byte `offsets[k]` of the index buffer. One call with `WEBGL_multi_draw`, else one a run.
   */
  drawRanges(counts: Int32Array, offsets: Int32Array, rangeCount: number): void {
    if (rangeCount === 0 || this.device.warm.skipsDraws) return;
    const device = this.device;
    const gl = device.gl;
    device.state.bindVertexArray(this.vertexArray);
    const multiDraw = device.multiDraw;
    if (multiDraw) {
      multiDraw.multiDrawElementsWEBGL(gl.TRIANGLES, counts, 0, this.indexType, offsets, 0, rangeCount);
      device.stats.drawCalls++;
    } else {
      for (let k = 0; k < rangeCount; k++) gl.drawElements(gl.TRIANGLES, counts[k], this.indexType, offsets[k]);
      device.stats.drawCalls += rangeCount;
    }
    let indices = 0;
    for (let k = 0; k < rangeCount; k++) indices += counts[k];
    device.stats.triangles += indices / 3;
  }

  /**
   * Binds this mesh and draws every copy of `instances` (uploaded) in one call: the copy's matrix
   * at ATTRIBUTE_INSTANCE_MATRIX (four locations, one column each, advancing once a copy). The
   * copy attributes stay switched on in the mesh's vertex array once set up (a program that does
   * not read them ignores them, WebGL's rule for attributes a program does not use).
   */
  drawInstanced(instances: GpuInstances): void {
    const gl = this.device.gl;
    const count = instances.instances.count;
    if (count === 0 || this.device.warm.skipsDraws) return;
    this.device.state.bindVertexArray(this.vertexArray);
    if (!this.matrixAttributes) {
      this.matrixAttributes = true;
      for (let column = 0; column < 4; column++) {
        gl.enableVertexAttribArray(ATTRIBUTE_INSTANCE_MATRIX + column);
        gl.vertexAttribDivisor(ATTRIBUTE_INSTANCE_MATRIX + column, 1);
      }
    }
    gl.bindBuffer(gl.ARRAY_BUFFER, instances.buffer);
    for (let column = 0; column < 4; column++) gl.vertexAttribPointer(ATTRIBUTE_INSTANCE_MATRIX + column, 4, gl.FLOAT, false, 64, column * 16);
    this.slotsFrom = null;
    gl.drawElementsInstanced(gl.TRIANGLES, this.indexCount, this.indexType, 0, count);
    this.device.stats.drawCalls++;
    this.device.stats.triangles += (this.indexCount / 3) * count;
  }

  /**
   * Binds this mesh and draws `count` gathered copies in one call, copy k in the copy table's
   * slot at `first + k` of `buffer` (one unsigned integer a copy, at ATTRIBUTE_INSTANCE_MATRIX,
   * which the COPIES variants read as the slot). The pointer is set only when it moved: a draw
   * of the same buffer and offset as this mesh's last one only draws.
   */
  drawCopies(buffer: WebGLBuffer, first: number, count: number): void {
    const gl = this.device.gl;
    if (count === 0 || this.device.warm.skipsDraws) return;
    this.device.state.bindVertexArray(this.vertexArray);
    if (!this.slotAttribute) {
      this.slotAttribute = true;
      gl.enableVertexAttribArray(ATTRIBUTE_INSTANCE_MATRIX);
      gl.vertexAttribDivisor(ATTRIBUTE_INSTANCE_MATRIX, 1);
    }
    if (this.slotsFrom !== buffer || this.slotsFirst !== first) {
      gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
      gl.vertexAttribIPointer(ATTRIBUTE_INSTANCE_MATRIX, 1, gl.UNSIGNED_INT, 4, first * 4);
      this.slotsFrom = buffer;
      this.slotsFirst = first;
    }
    gl.drawElementsInstanced(gl.TRIANGLES, this.indexCount, this.indexType, 0, count);
    this.device.stats.drawCalls++;
    this.device.stats.triangles += (this.indexCount / 3) * count;
  }

  /** Deletes the buffers and the vertex array; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const gl = this.device.gl;
    this.device.state.forget(this.vertexArray);
    gl.deleteVertexArray(this.vertexArray);
    this.device.resources.release();
    for (const buffer of this.buffers) {
      gl.deleteBuffer(buffer);
      this.device.resources.release();
    }
    this.buffers.length = 0;
    this.counted(-this.bytes);
    this.morphTargets?.dispose();
  }

  private counted(bytes: number): void {
    this.bytes += bytes;
    this.device.resources.dataBytes += bytes;
  }

  /** Four joint indices a vertex, read as unsigned integers (`uvec4` in the shader). */
  private jointAttribute(location: number, joints: Uint16Array): void {
    this.upload(location, joints);
    this.device.gl.vertexAttribIPointer(location, 4, this.device.gl.UNSIGNED_SHORT, 0, 0);
  }

  private attribute(location: number, values: Float32Array, size = 3): void {
    this.upload(location, values);
    this.device.gl.vertexAttribPointer(location, size, this.device.gl.FLOAT, false, 0, 0);
  }

  /** A buffer of `values` bound as the array buffer, its attribute enabled (the pointer is the caller's). */
  private upload(location: number, values: Float32Array | Uint16Array): void {
    const gl = this.device.gl;
    const buffer = this.device.resources.track(gl.createBuffer(), 'a vertex buffer');
    this.buffers.push(buffer);
    gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
    gl.bufferData(gl.ARRAY_BUFFER, values, gl.STATIC_DRAW);
    this.counted(values.byteLength);
    gl.enableVertexAttribArray(location);
  }
}
