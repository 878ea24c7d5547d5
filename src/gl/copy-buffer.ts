import type { GLDevice } from './gl-device.js';

/**
 * The copy table slots of a pass's gathered draws (render/copy-groups.ts) on the GPU: one
 * buffer, given new storage at each upload, since the draws of the pass before may still read
 * the old.
 */
export class CopyBuffer {
  private buffer: WebGLBuffer | null = null;

  constructor(private readonly device: GLDevice) {}

  /** Uploads the first `length` numbers of `values` (made on first use); the buffer to draw from. */
  upload(values: Uint32Array, length: number): WebGLBuffer {
    const device = this.device;
    const gl = device.gl;
    this.buffer ??= device.resources.track(gl.createBuffer(), 'a buffer of gathered draws');
    // No vertex array is bound while uploading, so none picks up this binding by accident.
    device.state.bindVertexArray(null);
    gl.bindBuffer(gl.ARRAY_BUFFER, this.buffer);
    gl.bufferData(gl.ARRAY_BUFFER, values, gl.DYNAMIC_DRAW, 0, length);
    return this.buffer;
  }

  /** Deletes the buffer; safe to call twice. */
  dispose(): void {
    if (this.buffer === null) return;
    this.device.gl.deleteBuffer(this.buffer);
    this.device.resources.release();
    this.buffer = null;
  }
}
