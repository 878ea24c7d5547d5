import type { GLDevice } from './gl-device.js';
// For the TSDoc link only.
import type { GpuCache } from './gpu-cache.js';

/** The shadow map's width and height in texels unless `shadow-map-size` says otherwise. */
export const DEFAULT_SHADOW_MAP_SIZE = 1024;

/** What a shadow map is made from: its size. One key object per size, so the GPU cache can count its users. */
export interface ShadowMapKey {
  readonly size: number;
}

const shadowMapKeys = new Map<number, ShadowMapKey>();

/** The key of the shadow map of `size` texels (the same object for the same size). */
export function shadowMapKey(size: number): ShadowMapKey {
  let key = shadowMapKeys.get(size);
  if (key === undefined) {
    key = Object.freeze({ size });
    shadowMapKeys.set(size, key);
  }
  return key;
}

/** Makes the shadow map of `key` (for {@link GpuCache.acquire}). */
export function createShadowTarget(device: GLDevice, key: ShadowMapKey): ShadowTarget {
  return new ShadowTarget(device, key.size);
}

/**
 * The shadow map: a square depth texture behind a framebuffer with no colour attachment.
 * Compare mode is on, so shaders sample it through sampler2DShadow and get hardware 2x2 PCF
 * per tap (the lit shader adds a 3x3 kernel of taps on top).
 */
export class ShadowTarget {
  readonly texture: WebGLTexture;
  readonly framebuffer: WebGLFramebuffer;
  /**
   * Who drew the map last. Renderers on one context share a map of each size, so one may keep
   * its map from the last frame only if nobody drew into it since.
   */
  drawnBy: object | null = null;
  private disposed = false;

  constructor(
    private readonly device: GLDevice,
    readonly size: number,
  ) {
    const gl = device.gl;
    this.texture = device.resources.track(gl.createTexture(), 'the shadow map');
    device.state.bindTexture(0, gl.TEXTURE_2D, this.texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.DEPTH_COMPONENT24, size, size);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_MODE, gl.COMPARE_REF_TO_TEXTURE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_COMPARE_FUNC, gl.LEQUAL);
    this.framebuffer = device.resources.track(gl.createFramebuffer(), 'the shadow framebuffer');
    device.state.bindFramebuffer(this.framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.TEXTURE_2D, this.texture, 0);
    device.state.bindFramebuffer(null);
  }

  /** Deletes the texture and the framebuffer; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const gl = this.device.gl;
    this.device.state.forget(this.framebuffer);
    this.device.state.forget(this.texture);
    gl.deleteFramebuffer(this.framebuffer);
    gl.deleteTexture(this.texture);
    this.device.resources.release();
    this.device.resources.release();
  }
}
