import { PlanarMirrorError } from '../errors.js';
import { GLOSS_MAX_LEVELS } from '../math/glossy-blur.js';
import type { GLDevice } from './gl-device.js';
// For the TSDoc link only.
import type { GpuCache } from './gpu-cache.js';

/** What a gloss target is made from: its size. One key object per size, so the GPU cache can count its users. */
export interface GlossTargetKey {
  readonly width: number;
  readonly height: number;
}

const keys = new Map<number, GlossTargetKey>();

/** Sizes are rounded up to a multiple of this, so that every pyramid level halves exactly. */
const GRAIN = 2 ** GLOSS_MAX_LEVELS;

/**
 * The key of the gloss target for a view of `width` x `height` pixels (the same object for
 * views that round to the same size).
 */
export function glossTargetKey(width: number, height: number): GlossTargetKey {
  const w = Math.ceil(Math.max(width, 1) / GRAIN) * GRAIN;
  const h = Math.ceil(Math.max(height, 1) / GRAIN) * GRAIN;
  const id = w * 65536 + h;
  let key = keys.get(id);
  if (key === undefined) {
    key = Object.freeze({ width: w, height: h });
    keys.set(id, key);
  }
  return key;
}

/** Makes the gloss target of `key` (for {@link GpuCache.acquire}). */
export function createGlossTarget(device: GLDevice, key: GlossTargetKey): GlossTarget {
  return new GlossTarget(device, key.width, key.height);
}

/**
 * Where glossy mirrors are blurred, one per view size on a device (mirrors and renderers take
 * turns with it): the view's pixels are copied here at their own place (a multisample resolve
 * needs equal rectangles), and a Gaussian pyramid is made of them.
 * - `color` (RGBA8) and `weight` (R8) are mip-mapped: level 0 is the copy (colour outside the
 *   mirror cleared to 0, weight its mask), level k the same blurred with σ = 2^k pixels, colour
 *   premultiplied by the weight (normalised convolution: what is outside the mirror does not
 *   bleed in).
 * - `tempColor` / `tempWeight` hold each step's horizontal pass: half the width, the full height.
 * - `depthStencil` is the copy's depth (the composite reads it for the blur radius) and stencil
 *   (which tells the mirror's pixels from the rest of its rectangle).
 */
export class GlossTarget {
  readonly color: WebGLTexture;
  readonly weight: WebGLTexture;
  readonly tempColor: WebGLTexture;
  readonly tempWeight: WebGLTexture;
  readonly depthStencil: WebGLTexture;
  /**
   * Level 0 of colour, and the depth-stencil copy: where the view is blitted (a resolve writes
   * every draw buffer, and they must all have the read buffer's format: so no weight here).
   */
  readonly copyFramebuffer: WebGLFramebuffer;
  /** Level 0 of colour and weight, with the copy's stencil: where the cut draws. */
  readonly cutFramebuffer: WebGLFramebuffer;
  /** The horizontal passes' target. */
  readonly tempFramebuffer: WebGLFramebuffer;
  /** levelFramebuffers[k] draws into level k of colour and weight (index 0 unused: the copy's). */
  readonly levelFramebuffers: WebGLFramebuffer[] = [];
  private readonly textures: WebGLTexture[] = [];
  private readonly framebuffers: WebGLFramebuffer[] = [];
  private disposed = false;

  constructor(
    private readonly device: GLDevice,
    readonly width: number,
    readonly height: number,
  ) {
    const gl = device.gl;
    const levels = GLOSS_MAX_LEVELS + 1;
    this.color = this.texture(gl.RGBA8, width, height, levels, gl.LINEAR_MIPMAP_NEAREST, gl.LINEAR);
    this.weight = this.texture(gl.R8, width, height, levels, gl.LINEAR_MIPMAP_NEAREST, gl.LINEAR);
    this.tempColor = this.texture(gl.RGBA8, width / 2, height, 1, gl.LINEAR, gl.LINEAR);
    this.tempWeight = this.texture(gl.R8, width / 2, height, 1, gl.LINEAR, gl.LINEAR);
    // Depth textures filter only with NEAREST (without compare mode); the composite fetches texels.
    this.depthStencil = this.texture(gl.DEPTH24_STENCIL8, width, height, 1, gl.NEAREST, gl.NEAREST);
    this.copyFramebuffer = this.framebuffer(this.color, null, 0, this.depthStencil);
    this.cutFramebuffer = this.framebuffer(this.color, this.weight, 0, this.depthStencil);
    this.tempFramebuffer = this.framebuffer(this.tempColor, this.tempWeight, 0, null);
    this.levelFramebuffers.push(this.cutFramebuffer);
    for (let level = 1; level < levels; level++) this.levelFramebuffers.push(this.framebuffer(this.color, this.weight, level, null));
    device.state.bindFramebuffer(null);
  }

  private texture(format: number, width: number, height: number, levels: number, minFilter: number, magFilter: number): WebGLTexture {
    const gl = this.device.gl;
    const texture = this.device.resources.track(gl.createTexture(), 'a gloss texture');
    this.textures.push(texture);
    this.device.state.bindTexture(0, gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, levels, format, width, height);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, minFilter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, magFilter);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, levels - 1);
    return texture;
  }

  /** A framebuffer drawing colour into attachment 0 and weight (if any) into 1, at `level`. */
  private framebuffer(color: WebGLTexture, weight: WebGLTexture | null, level: number, depthStencil: WebGLTexture | null): WebGLFramebuffer {
    const gl = this.device.gl;
    const framebuffer = this.device.resources.track(gl.createFramebuffer(), 'a gloss framebuffer');
    this.device.state.bindFramebuffer(framebuffer);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, color, level);
    if (weight) gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT1, gl.TEXTURE_2D, weight, level);
    if (depthStencil) gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.TEXTURE_2D, depthStencil, 0);
    gl.drawBuffers(weight ? COLOR_AND_WEIGHT : COLOR_ONLY);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE && !gl.isContextLost()) {
      throw new PlanarMirrorError(`the gloss framebuffer (level ${level}) is incomplete (status 0x${status.toString(16)})`);
    }
    this.framebuffers.push(framebuffer);
    return framebuffer;
  }

  /** Deletes the textures and framebuffers; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const gl = this.device.gl;
    const state = this.device.state;
    for (const framebuffer of this.framebuffers) {
      state.forget(framebuffer);
      gl.deleteFramebuffer(framebuffer);
      this.device.resources.release();
    }
    for (const texture of this.textures) {
      state.forget(texture);
      gl.deleteTexture(texture);
      this.device.resources.release();
    }
  }
}

/** Gloss framebuffers write colour to attachment 0 and weight to attachment 1 (COLOR_ATTACHMENT0, 1). */
const COLOR_AND_WEIGHT: readonly number[] = [0x8ce0, 0x8ce1];
const COLOR_ONLY: readonly number[] = [0x8ce0];
