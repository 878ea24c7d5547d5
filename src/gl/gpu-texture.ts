import type { KTX2Image } from '../loaders/ktx2/ktx2-image.js';
import type { Texture, TextureImage, TextureWrap } from '../scene/texture.js';
import { extensionCode } from '../extension-code.js';
import type { GLDevice } from './gl-device.js';
import type { GpuResource } from './gpu-cache.js';
import { STRIPED_TEXELS, TextureStrips } from './texture-strips.js';

/** EXT_texture_filter_anisotropic's enum (the same in every implementation). */
const TEXTURE_MAX_ANISOTROPY_EXT = 0x84fe;

/**
 * A {@link Texture} on the GPU: mipmapped, trilinear, anisotropic (its `anisotropy`, 8 by default) where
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
  /** A large image still going up a strip a frame (null: all of it is up). */
  private strips: TextureStrips | null = null;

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
      // Transcoded for this device, with the file's own mip levels (ktx2-upload.ts, installed
      // with the glTF pipeline that made the image: extension-code.ts).
      this.bytes = extensionCode.uploadKTX2!(gl, source.image, source.colorSpace);
    } else {
      const internal = source.colorSpace === 'srgb' ? gl.SRGB8_ALPHA8 : gl.RGBA8;
      if (device.warm.limited && source.width * source.height > STRIPED_TEXELS) {
        // Before the first frame: level 0 made empty, its rows sent a strip a frame (texture-strips.ts).
        gl.texImage2D(gl.TEXTURE_2D, 0, internal, source.width, source.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
        this.strips = new TextureStrips(device, this.texture, source.image as TexImageSource, source.width, source.height);
        device.warm.stream(this.strips);
      } else {
        gl.texImage2D(gl.TEXTURE_2D, 0, internal, gl.RGBA, gl.UNSIGNED_BYTE, source.image as TexImageSource);
        gl.generateMipmap(gl.TEXTURE_2D);
      }
      this.bytes = Math.round((source.width * source.height * 4 * 4) / 3);
    }
    gl.pixelStorei(gl.UNPACK_COLORSPACE_CONVERSION_WEBGL, gl.BROWSER_DEFAULT_WEBGL);
    device.resources.dataBytes += this.bytes;
    device.stats.textureBytes += this.bytes;
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, wrapMode(gl, source.wrapU));
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, wrapMode(gl, source.wrapV));
    if (most > 0 && source.anisotropy > 1) gl.texParameterf(gl.TEXTURE_2D, TEXTURE_MAX_ANISOTROPY_EXT, Math.min(source.anisotropy, most));
  }

  /**
   * Whether every texel is up, so that it may be drawn with. In a frame that waits for no full
   * upload a striped image is not (its strips go up one a frame, warm-budget.ts); any other
   * frame sends what is left at once.
   */
  ready(): boolean {
    const strips = this.strips;
    if (strips === null) return true;
    if (!strips.done) {
      if (this.device.warm.limited) return false;
      strips.finish();
    }
    this.device.warm.forgetStream(strips);
    this.strips = null;
    return true;
  }

  /** Deletes the texture; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    if (this.strips) this.device.warm.forgetStream(this.strips);
    this.strips = null;
    this.device.state.forget(this.texture);
    this.device.gl.deleteTexture(this.texture);
    this.device.resources.release();
    this.device.resources.dataBytes -= this.bytes;
    this.device.stats.textureBytes -= this.bytes;
  }
}

/** Whether a texture's image is a KTX2 (Basis) one, without importing its class into the entry. */
function isKTX2Image(image: TextureImage): image is KTX2Image {
  return typeof (image as Partial<KTX2Image>).transcode === 'function';
}

function wrapMode(gl: WebGL2RenderingContext, wrap: TextureWrap): number {
  return wrap === 'clamp' ? gl.CLAMP_TO_EDGE : wrap === 'mirror' ? gl.MIRRORED_REPEAT : gl.REPEAT;
}
