import type { GLDevice } from './gl-device.js';

/** The texture unit of the gathered copies' matrices (read by the vertex shaders' COPIES variants). */
export const COPY_TABLE_UNIT = 19;

/** Copies a texture row: 4 RGBA32F texels a copy (its matrix's columns), 2,048 texels a row. */
export const COPIES_PER_ROW = 512;

/**
 * The gathered copies' matrices on the GPU (render/copy-table.ts): copy k's four columns are
 * texels 4k..4k+3 of row k / COPIES_PER_ROW of an RGBA32F texture, which the COPIES variants
 * fetch by the copy's index. Only the rows that changed are uploaded; a larger table gets a new
 * texture, filled whole.
 */
export class CopyTexture {
  private texture: WebGLTexture | null = null;
  private rows = 0;

  constructor(private readonly device: GLDevice) {}

  /**
   * Uploads copies `first`..`last` (inclusive, whole texture rows around them) of `values` (16
   * numbers a copy, a whole number of rows long); all of them when the texture grows.
   */
  upload(values: Float32Array, first: number, last: number): void {
    const device = this.device;
    const gl = device.gl;
    const rows = values.length / (16 * COPIES_PER_ROW);
    if (rows > this.rows) {
      this.dispose();
      this.texture = device.resources.track(gl.createTexture(), 'the gathered copies\' matrices');
      device.state.bindTextureForUpload(gl.TEXTURE_2D, this.texture);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
      gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
      gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA32F, 4 * COPIES_PER_ROW, rows);
      this.rows = rows;
      first = 0;
      last = rows * COPIES_PER_ROW - 1;
    }
    const firstRow = Math.floor(first / COPIES_PER_ROW);
    const rowCount = Math.floor(last / COPIES_PER_ROW) - firstRow + 1;
    device.state.bindTextureForUpload(gl.TEXTURE_2D, this.texture!);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, firstRow, 4 * COPIES_PER_ROW, rowCount, gl.RGBA, gl.FLOAT, values, firstRow * 16 * COPIES_PER_ROW);
  }

  /** Binds the matrices for the COPIES variants' draws (nothing before the first upload). */
  bind(): void {
    this.device.state.bindTexture(COPY_TABLE_UNIT, this.device.gl.TEXTURE_2D, this.texture);
  }

  /** Deletes the texture; safe to call twice. */
  dispose(): void {
    if (this.texture === null) return;
    this.device.state.forget(this.texture);
    this.device.gl.deleteTexture(this.texture);
    this.device.resources.release();
    this.texture = null;
    this.rows = 0;
  }
}
