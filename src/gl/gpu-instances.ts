import type { MeshInstances } from '../scene/mesh-instances.js';
import type { GLDevice } from './gl-device.js';
import type { GpuResource } from './gpu-cache.js';

/** The first of the four attribute locations of the per-copy matrix (a mat4 takes four). */
export const ATTRIBUTE_INSTANCE_MATRIX = 12;

/**
 * One {@link MeshInstances} on the GPU: its matrices in one buffer, read by the vertex shaders'
 * INSTANCED variants as a mat4 attribute advancing once a copy. Uploaded when the instances'
 * version moved, once however many passes draw them in a frame.
 */
export class GpuInstances implements GpuResource {
  readonly buffer: WebGLBuffer;
  private version = -1;
  private disposed = false;

  constructor(
    private readonly device: GLDevice,
    readonly instances: MeshInstances,
  ) {
    const gl = device.gl;
    this.buffer = device.resources.track(gl.createBuffer(), 'an instance buffer');
    device.resources.dataBytes += instances.matrices.byteLength;
  }

  /** Uploads the matrices if they changed since the last upload. */
  update(): void {
    if (this.instances.version === this.version) return;
    const gl = this.device.gl;
    // No vertex array is bound while uploading, so none picks up this binding by accident.
    this.device.state.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    if (this.version === -1) gl.bufferData(gl.ARRAY_BUFFER, this.instances.matrices, gl.DYNAMIC_DRAW);
    else gl.bufferSubData(gl.ARRAY_BUFFER, 0, this.instances.matrices);
    this.version = this.instances.version;
  }

  /** Deletes the buffer; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.device.gl.deleteBuffer(this.buffer);
    this.device.resources.release();
    this.device.resources.dataBytes -= this.instances.matrices.byteLength;
  }
}
