import type { GLDevice } from './gl-device.js';

/** Images larger than this (texels) go up in strips when the frame may wait for no full upload. */
export const STRIPED_TEXELS = 1024 * 1024;
/** Texels a strip carries: 256 rows of a 2048-wide image (13-96 ms here, the whole image 0.2-0.8 s). */
const STRIP_TEXELS = 512 * 1024;

/**
 * A large image's level 0 uploaded a strip at a time (`texSubImage2D` with UNPACK_SKIP_ROWS
 * picking the rows out of the source, WebGL2's sub-rectangle of a TexImageSource), one strip an
 * animation frame before the element's first frame (gl/warm-budget.ts): a 2048² image in one
 * `texImage2D` was one 0.6-0.8 s task on this project's machine under load (issue #30). The
 * texels are the same as one upload's; the mipmaps are made once the last strip is in.
 */
export class TextureStrips {
  private rows = 0;

  constructor(
    private readonly device: GLDevice,
    private readonly texture: WebGLTexture,
    private image: TexImageSource | null,
    private readonly width: number,
    private readonly height: number,
  ) {}

  /** Whether every row is up (and the mipmaps made). */
  get done(): boolean {
    return this.image === null;
  }

  /** Uploads the next strip (the last one makes the mipmaps); nothing once {@link done}. */
  next(): void {
    const image = this.image;
    if (image === null) return;
    const gl = this.device.gl;
    const count = Math.min(this.height - this.rows, Math.max(1, Math.floor(STRIP_TEXELS / this.width)));
    this.device.state.bindTexture(0, gl.TEXTURE_2D, this.texture);
    // Uploads only: restored below, so nothing else sees them.
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    gl.pixelStorei(gl.UNPACK_SKIP_ROWS, this.rows);
    gl.texSubImage2D(gl.TEXTURE_2D, 0, 0, this.rows, this.width, count, gl.RGBA, gl.UNSIGNED_BYTE, image);
    gl.pixelStorei(gl.UNPACK_SKIP_ROWS, 0);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.BROWSER_DEFAULT_WEBGL);
    this.rows += count;
    if (this.rows < this.height) return;
    gl.generateMipmap(gl.TEXTURE_2D);
    this.image = null;
  }

  /** Uploads every row left at once (a frame that waits for everything). */
  finish(): void {
    while (!this.done) this.next();
  }
}
