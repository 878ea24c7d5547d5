import type { GLDevice } from './gl-device.js';
import type { GpuResource } from './gpu-cache.js';

/** The texture unit the lit shader's transmission reads the copy from (after the material maps' 4 to 17). */
export const SCENE_COPY_UNIT = 18;

/**
 * What a transmissive material sees through itself (KHR_materials_transmission): a mip-mapped
 * copy of the drawing buffer as it stands after a pass's opaque draws, made once per pass that
 * has transmissive draws (one per device: passes take turns with it, each capturing before
 * its draws). Inside a reflection the buffer holds that reflection's scene in the mirror's
 * pixels, so glass seen in a mirror refracts the reflected scene, as glass would.
 *
 * A copy (not a second render of the scene, as three.js does) costs one blit and one mip
 * chain per pass: RGBA8, as displayed (the shader decodes it to linear light).
 */
export class SceneCopy implements GpuResource {
  texture: WebGLTexture;
  private readonly framebuffer: WebGLFramebuffer;
  private width = 0;
  private height = 0;

  constructor(private readonly device: GLDevice) {
    const gl = device.gl;
    this.framebuffer = device.resources.track(gl.createFramebuffer(), 'the transmission framebuffer');
    this.texture = this.allocate(1, 1);
  }

  /**
   * Copies `width` x `height` pixels of `source` (the frame's view: a multisampled target, which
   * the blit resolves, or the canvas) at their own place, inside the current scissor, and
   * rebuilds the mips; the view framebuffer is bound again after.
   */
  capture(source: WebGLFramebuffer | null, width: number, height: number): void {
    const gl = this.device.gl;
    const state = this.device.state;
    if (width !== this.width || height !== this.height) {
      state.forget(this.texture);
      gl.deleteTexture(this.texture);
      this.device.resources.release();
      this.texture = this.allocate(width, height);
    }
    state.blitFramebuffer(source, this.framebuffer, 0, 0, width, height, gl.COLOR_BUFFER_BIT);
    state.bindTextureForUpload(gl.TEXTURE_2D, this.texture, SCENE_COPY_UNIT);
    gl.generateMipmap(gl.TEXTURE_2D);
    state.bindView();
  }

  /** A texture of `width` x `height` with its full mip chain, attached to the framebuffer. */
  private allocate(width: number, height: number): WebGLTexture {
    const gl = this.device.gl;
    const state = this.device.state;
    const texture = this.device.resources.track(gl.createTexture(), 'the transmission copy');
    state.bindTexture(SCENE_COPY_UNIT, gl.TEXTURE_2D, texture);
    const levels = Math.floor(Math.log2(Math.max(width, height))) + 1;
    gl.texStorage2D(gl.TEXTURE_2D, levels, gl.RGBA8, width, height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR_MIPMAP_LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    state.bindFramebuffer(this.framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
    state.bindView();
    this.width = width;
    this.height = height;
    return texture;
  }

  /** Deletes the texture and framebuffer; safe to call twice. */
  dispose(): void {
    if (this.width < 0) return;
    this.width = -1;
    const gl = this.device.gl;
    const state = this.device.state;
    state.forget(this.framebuffer);
    gl.deleteFramebuffer(this.framebuffer);
    state.forget(this.texture);
    gl.deleteTexture(this.texture);
    this.device.resources.release();
    this.device.resources.release();
  }
}
