import { PlanarMirrorError } from '../errors.js';
import type { GLDevice } from './gl-device.js';
// For the TSDoc link only.
import type { GpuCache } from './gpu-cache.js';

/** What a view target is made from: its sample count. One key object per count, so the GPU cache can count its users. */
export interface ViewTargetKey {
  readonly samples: number;
}

const keys = new Map<number, ViewTargetKey>();

/** The key of the view target with `samples` samples per pixel (the same object for every caller). */
export function viewTargetKey(samples: number): ViewTargetKey {
  let key = keys.get(samples);
  if (key === undefined) {
    key = Object.freeze({ samples });
    keys.set(samples, key);
  }
  return key;
}

/** Makes the view target of `key` (for {@link GpuCache.acquire}). */
export function createViewTarget(device: GLDevice, key: ViewTargetKey): ViewTarget {
  return new ViewTarget(device, key.samples);
}

/**
 * A multisampled colour and depth-stencil framebuffer that a frame is drawn into and then
 * resolved from into the canvas. The shared context has no multisampling of its own, so every
 * renderer on it picks its own sample count (or none), and renderers of one count share this
 * target, drawing in turn in its bottom-left corner as they do in the canvas. It grows to the
 * largest view drawn and never shrinks (a reallocation per element of a different size, every
 * frame, would cost more than the memory).
 */
export class ViewTarget {
  readonly framebuffer: WebGLFramebuffer;
  width = 0;
  height = 0;
  private readonly color: WebGLRenderbuffer;
  private readonly depthStencil: WebGLRenderbuffer;
  private disposed = false;

  constructor(
    private readonly device: GLDevice,
    readonly samples: number,
  ) {
    const gl = device.gl;
    const resources = device.resources;
    this.framebuffer = resources.track(gl.createFramebuffer(), 'the view framebuffer');
    this.color = resources.track(gl.createRenderbuffer(), 'the view colour buffer');
    this.depthStencil = resources.track(gl.createRenderbuffer(), 'the view depth buffer');
  }

  /** Grows the buffers to at least `width` x `height` (the frame loop: nothing happens at a size already held). */
  reserve(width: number, height: number): void {
    if (width <= this.width && height <= this.height) return;
    const gl = this.device.gl;
    this.width = Math.max(width, this.width);
    this.height = Math.max(height, this.height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, this.color);
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, this.samples, gl.RGBA8, this.width, this.height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, this.depthStencil);
    gl.renderbufferStorageMultisample(gl.RENDERBUFFER, this.samples, gl.DEPTH24_STENCIL8, this.width, this.height);
    gl.bindRenderbuffer(gl.RENDERBUFFER, null);
    const state = this.device.state;
    state.bindFramebuffer(this.framebuffer);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.RENDERBUFFER, this.color);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_STENCIL_ATTACHMENT, gl.RENDERBUFFER, this.depthStencil);
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE) {
      throw new PlanarMirrorError(`the ${this.samples}x multisampled view framebuffer is incomplete (status 0x${status.toString(16)})`);
    }
  }

  /** Deletes the buffers and the framebuffer; safe to call twice. */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    const gl = this.device.gl;
    const resources = this.device.resources;
    this.device.state.forget(this.framebuffer);
    gl.deleteFramebuffer(this.framebuffer);
    gl.deleteRenderbuffer(this.color);
    gl.deleteRenderbuffer(this.depthStencil);
    for (let i = 0; i < 3; i++) resources.release();
  }
}
