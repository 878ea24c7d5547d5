import { createWebGL2Context } from './context.js';
import { GLDevice } from './gl-device.js';
import { GpuMesh } from './gpu-mesh.js';
import { ShadowTarget } from './shadow-target.js';

/** What an element does when the shared context goes away and comes back. */
export interface SharedContextUser {
  /** The context is lost: stop drawing and forget every GPU object (they are gone). */
  contextLost(): void;
  /** A new context is ready on {@link SharedContext.device}: rebuild and draw again. */
  contextRestored(): void;
}

let instance: SharedContext | null = null;
let failure: Error | null = null;

/**
 * The one WebGL2 context every `<planar-mirror>` on the page draws with, as model-viewer does:
 * browsers keep only a few live contexts (Chromium 16), so each element renders its frame here
 * in turn and copies it into its own canvas. The canvas is never in the document. Programs,
 * meshes and shadow maps are shared through {@link device}'s cache.
 */
export class SharedContext {
  /** The device of the current context (a new one after each restore: fresh state and counters). */
  device: GLDevice;
  private readonly users = new Set<SharedContextUser>();

  private constructor(readonly canvas: HTMLCanvasElement) {
    this.device = GLDevice.create(createWebGL2Context(canvas));
    canvas.addEventListener('webglcontextlost', this.onLost);
    canvas.addEventListener('webglcontextrestored', this.onRestored);
  }

  /**
   * The page's shared context, created on first use. Throws {@link WebGLUnavailableError}
   * without WebGL2 (and again for every later caller: the answer does not change).
   */
  static acquire(): SharedContext {
    if (instance) return instance;
    if (failure) throw failure;
    try {
      instance = new SharedContext(document.createElement('canvas'));
    } catch (error) {
      failure = error instanceof Error ? error : new Error(String(error));
      throw failure;
    }
    return instance;
  }

  /** The shared context if one was made (diagnostics), without making one. */
  static peek(): SharedContext | null {
    return instance;
  }

  /** Meshes on the GPU now (diagnostics). */
  get meshCount(): number {
    return this.device.cache.countOf(GpuMesh);
  }

  /** Programs and shadow maps on the GPU now (diagnostics). */
  get sharedObjectCount(): number {
    return this.device.cache.sharedCount + this.device.cache.countOf(ShadowTarget);
  }

  get lost(): boolean {
    return this.device.gl.isContextLost();
  }

  add(user: SharedContextUser): void {
    this.users.add(user);
  }

  /**
   * Forgets `user`. After the last one the drawing buffer shrinks to 1 x 1 (the next frame
   * grows it again). The shadow maps went with the renderers that used them (the device's
   * cache counts their users); programs stay: they are small, and a reconnect (an element
   * moved in the page) would otherwise compile them again.
   */
  remove(user: SharedContextUser): void {
    this.users.delete(user);
    if (this.users.size > 0) return;
    this.canvas.width = 1;
    this.canvas.height = 1;
  }

  /**
   * Grows the drawing buffer to at least `width` x `height` (never shrinks it: a resize clears
   * and reallocates, and elements of different sizes take turns). Frames are drawn in its
   * bottom-left corner, GL's viewport origin.
   */
  reserve(width: number, height: number): void {
    const canvas = this.canvas;
    if (canvas.width < width) canvas.width = width;
    if (canvas.height < height) canvas.height = height;
  }

  private readonly onLost = (event: Event): void => {
    // Without preventDefault the browser never restores the context.
    event.preventDefault();
    for (const user of this.users) user.contextLost();
  };

  private readonly onRestored = (): void => {
    this.device = GLDevice.create(this.device.gl);
    for (const user of this.users) user.contextRestored();
  };
}
