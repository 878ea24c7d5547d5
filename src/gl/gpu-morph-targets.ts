import type { MorphTarget } from '../geometry/mesh-data.js';
import { MORPH_TEXTURE_WIDTH, morphAttributes, morphTexels } from '../geometry/morph-layout.js';
import type { GLDevice } from './gl-device.js';

/**
 * A mesh's morph target deltas on the GPU, for the vertex stage to add (shaders/deform-chunk.ts):
 * an RGBA32F texture, texel `(target · vertices + vertex) · attributes + attribute` in row-major
 * order, xyz the delta. Attributes would cap the targets at a handful (16 slots, six in use); a
 * texture takes as many as fit in {@link MORPH_TEXTURE_ROWS} rows.
 */
export class GpuMorphTargets {
  readonly texture: WebGLTexture;
  readonly targets: number;
  readonly vertices: number;
  readonly attributes: 1 | 2 | 3;
  readonly width: number;
  readonly bytes: number;

  constructor(
    private readonly device: GLDevice,
    targets: readonly MorphTarget[],
    vertexCount: number,
  ) {
    const gl = device.gl;
    this.targets = targets.length;
    this.vertices = vertexCount;
    this.attributes = morphAttributes(targets);
    const texels = morphTexels(targets, vertexCount);
    this.width = Math.max(1, Math.min(MORPH_TEXTURE_WIDTH, texels));
    const rows = Math.max(1, Math.ceil(texels / this.width));
    const data = new Float32Array(this.width * rows * 4);
    const a = this.attributes;
    for (let t = 0; t < targets.length; t++) {
      const target = targets[t];
      const arrays = [target.positions, target.normals, target.tangents];
      for (let k = 0; k < a; k++) {
        const deltas = arrays[k]!;
        for (let v = 0; v < vertexCount; v++) {
          const at = ((t * vertexCount + v) * a + k) * 4;
          data[at] = deltas[3 * v];
          data[at + 1] = deltas[3 * v + 1];
          data[at + 2] = deltas[3 * v + 2];
        }
      }
    }
    this.texture = device.resources.track(gl.createTexture(), 'a morph target texture');
    device.state.bindTexture(0, gl.TEXTURE_2D, this.texture);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, this.width, rows, 0, gl.RGBA, gl.FLOAT, data);
    this.bytes = data.byteLength;
    device.resources.dataBytes += this.bytes;
  }

  private disposed = false;

  /** Deletes the texture; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const gl = this.device.gl;
    this.device.state.forget(this.texture);
    gl.deleteTexture(this.texture);
    this.device.resources.release();
    this.device.resources.dataBytes -= this.bytes;
  }
}
