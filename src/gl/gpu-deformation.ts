import type { MeshDeformation } from '../scene/mesh-deformation.js';
import type { GLDevice } from './gl-device.js';
import type { GpuResource } from './gpu-cache.js';

/**
 * One posed instance's {@link MeshDeformation} on the GPU: its joint matrices as an RGBA32F
 * texture four texels wide (a matrix's columns), a row per joint, so a skin's joints are not
 * bounded by uniform slots (a mat4 array of 1024 joints would need 4096 vectors; WebGL2
 * promises 256); its morph weights as an R32F row. Uploaded when the deformation's version
 * moved, once however many passes draw it in a frame.
 */
export class GpuDeformation implements GpuResource {
  readonly joints: WebGLTexture | null;
  readonly weights: WebGLTexture | null;
  /** Texels in {@link weights}: the morph targets this instance weighs. */
  readonly weightCount: number;
  private version = -1;
  private readonly bytes: number;
  private disposed = false;

  constructor(
    private readonly device: GLDevice,
    private readonly deformation: MeshDeformation,
  ) {
    const gl = device.gl;
    const matrices = deformation.jointMatrices;
    const weights = deformation.morphWeights;
    this.joints = matrices ? this.texture(gl.RGBA32F, 4, matrices.length / 16) : null;
    this.weights = weights && weights.length > 0 ? this.texture(gl.R32F, weights.length, 1) : null;
    this.weightCount = this.weights ? weights!.length : 0;
    this.bytes = (matrices?.byteLength ?? 0) + (weights?.byteLength ?? 0);
    device.resources.dataBytes += this.bytes;
  }

  /** Uploads the matrices and weights if they changed since the last upload. */
  update(): void {
    const deformation = this.deformation;
    if (deformation.version === this.version) return;
    this.version = deformation.version;
    const gl = this.device.gl;
    const state = this.device.state;
    if (this.joints && deformation.jointMatrices) {
      state.bindTextureForUpload(gl.TEXTURE_2D, this.joints);
      gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, 4, deformation.jointMatrices.length / 16, gl.RGBA, gl.FLOAT, deformation.jointMatrices);
    }
    if (this.weights && deformation.morphWeights) {
      state.bindTextureForUpload(gl.TEXTURE_2D, this.weights);
      gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, 0, deformation.morphWeights.length, 1, gl.RED, gl.FLOAT, deformation.morphWeights);
    }
  }

  /** Deletes the textures; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const gl = this.device.gl;
    for (const texture of [this.joints, this.weights]) {
      if (texture === null) continue;
      this.device.state.forget(texture);
      gl.deleteTexture(texture);
      this.device.resources.release();
    }
    this.device.resources.dataBytes -= this.bytes;
  }

  private texture(format: number, width: number, height: number): WebGLTexture {
    const gl = this.device.gl;
    const texture = this.device.resources.track(gl.createTexture(), 'a deformation texture');
    this.device.state.bindTexture(0, gl.TEXTURE_2D, texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texStorage2D(gl.TEXTURE_2D, 1, format, width, height);
    return texture;
  }
}
