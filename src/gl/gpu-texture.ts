import type { Texture, TextureWrap } from '../scene/texture.js';
import type { GLDevice } from './gl-device.js';
import type { GpuResource } from './gpu-cache.js';
import { isKTX2Image, uploadKTX2 } from './ktx2-upload.js';

const MAX_ANISOTROPY = 8;
/** EXT_texture_filter_anisotropic's enum (the same in every implementation). */
const TEXTURE_MAX_ANISOTROPY_EXT = 0x84fe;

/**
 * A {@link Texture} on the GPU: mipmapped, trilinear, anisotropic (up to 8x) where
 * EXT_texture_filter_anisotropic exists; sRGB images in SRGB8_ALPHA8, so sampling returns
 * linear light. Not premultiplied: the lit shader multiplies alpha itself.
 */
export class GpuTexture implements GpuResource {
  readonly texture: WebGLTexture;
  /**
   * RGBA8 texels and their mipmap chain (a third more), or a KTX2 image's transcoded levels,
   * counted in `resources.dataBytes` and `stats.textureBytes` while it lives.
   */
  private readonly bytes: number;
  private disposed = false;

  constructor(
    private readonly device: GLDevice,
    source: Texture,
  ) {
    const gl = device.gl;
    // Asked (once per device) before the upload: asked after it, the answer waited for the
    // upload to finish in the GPU process (1.2 s for a 2048² image here, issue #30).
    const most = device.maxAnisotropy;
    this.texture = device.resources.track(gl.createTexture(), 'a texture');
    device.state.bindTexture(0, gl.TEXTURE_2D, this.texture);
    // Uploads only: restored below, so nothing else sees them.
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.NONE);
    if (isKTX2Image(source.image)) {
      // Transcoded for this device, with the file's own mip levels.
      this.bytes = uploadKTX2(gl, source.image, source.colorSpace).bytes;
    } else {
      const internal = source.colorSpace === 'srgb' ? gl.SRGB8_ALPHA8 : gl.RGBA8;
      gl.texImage2D(gl.TEXTURE_2D, 0, internal, gl.RGBA, gl.UNSIGNED_BYTE, source.image as TexImageSource);
      gl.generateMipmap(gl.TEXTURE_2D);
      this.bytes = Math.round((source.width * source.height * 4 * 4) / 3);
    }
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.BROWSER_DEFAULT_WEBGL);
    device.resources.dataBytes += this.bytes;
    device.stats.textureBytes += this.bytes;
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wrapMode(gl, source.wrapU));
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wrapMode(gl, source.wrapV));
    if (most > 0) gl.texParameterf(gl.TEXTURE_2D, TEXTURE_MAX_ANISOTROPY_EXT, Math.min(MAX_ANISOTROPY, most));
  }

  /** Deletes the texture; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.device.state.forget(this.texture);
    this.device.gl.deleteTexture(this.texture);
    this.device.resources.release();
    this.device.resources.dataBytes -= this.bytes;
    this.device.stats.textureBytes -= this.bytes;
  }
}

function wrapMode(gl: WebGL2RenderingContext, wrap: TextureWrap): number {
  return wrap === 'clamp' ? gl.CLAMP_TO_EDGE : wrap === 'mirror' ? gl.MIRRORED_REPEAT : gl.REPEAT;
}
