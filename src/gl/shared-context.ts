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
  /** Whether the user's element is in the viewport, and has a renderer to draw with: it may show the canvas itself. */
  readonly presentable: boolean;
  /**
   * The user now shows the shared canvas in its own box (true), or no longer does (false): put
   * the canvas in (or leave it to the next), and draw a frame in this animation frame.
   */
  presentationChanged(presenting: boolean): void;
  /** Another user drew into the canvas this user shows: draw again before the page is painted. */
  frameOverwritten(): void;
  /** The size of the user's frame in pixels (its canvas's drawing buffer). */
  readonly frameWidth: number;
  readonly frameHeight: number;
}

let instance: SharedContext | null = null;
let failure: Error | null = null;

/**
 * The one WebGL2 context every `<planar-mirror>` on the page draws with, as model-viewer does:
 * browsers keep only a few live contexts (Chromium 16), so elements render here in turn.
 * - With one element on screen (the common page) that element shows this canvas itself, in its
 *   shadow root, and draws straight into it: no copy ({@link presenter}).
 * - Otherwise each element copies its frame from the canvas's bottom-left corner into its own
 *   2D canvas, and this canvas is in no document.
 *
 * The context has no multisampling of its own: each renderer picks its samples (the element's
 * `antialias`) and resolves into the canvas. Programs, meshes and shadow maps are shared
 * through {@link device}'s cache.
 */
export class SharedContext {
  /** The device of the current context (a new one after each restore: fresh state and counters). */
  device: GLDevice;
  /** The user that shows the canvas in its own box, or null (frames are copied). */
  presenter: SharedContextUser | null = null;
  /** The user whose frame the drawing buffer holds (the last to draw). */
  drawnBy: SharedContextUser | null = null;
  private readonly users = new Set<SharedContextUser>();
  private overwriteQueued = false;

  private constructor(readonly canvas: HTMLCanvasElement) {
    this.device = GLDevice.create(createWebGL2Context(canvas, { antialias: false }));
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
    if (this.drawnBy === user) this.drawnBy = null;
    if (this.presenter === user) {
      this.presenter = null;
      user.presentationChanged(false);
    }
    if (this.users.size > 0) return;
    this.canvas.width = 1;
    this.canvas.height = 1;
  }

  /**
   * Picks the presenter: the one user that may show the canvas, if exactly one may (called at
   * the start of each animation frame). The users concerned by a change are told, and draw.
   */
  choosePresenter(): void {
    // While lost, the presenter keeps the canvas until the context is back.
    if (this.lost) return;
    let chosen: SharedContextUser | null = null;
    let count = 0;
    for (const user of this.users) {
      if (!user.presentable) continue;
      chosen = user;
      if (++count > 1) break;
    }
    if (count !== 1) chosen = null;
    if (chosen === null) this.fitToCopies();
    const previous = this.presenter;
    if (chosen === previous) return;
    this.presenter = chosen;
    previous?.presentationChanged(false);
    chosen?.presentationChanged(true);
  }

  /**
   * While frames are copied, shrinks the drawing buffer to the largest frame on screen: a copy
   * reads back the whole buffer whatever its rectangle (bench/COPY-METHODS.md: a 320 x 240 frame
   * copied from a 1280 x 720 buffer cost 10 to 26 times as much), so a large element that left
   * the screen, or was the presenter, must not make every small one pay for its size.
   */
  private fitToCopies(): void {
    let width = 0;
    let height = 0;
    for (const user of this.users) {
      if (!user.presentable) continue;
      width = Math.max(width, user.frameWidth);
      height = Math.max(height, user.frameHeight);
    }
    const canvas = this.canvas;
    if (width === 0 || height === 0 || (canvas.width <= width && canvas.height <= height)) return;
    canvas.width = Math.min(canvas.width, width);
    canvas.height = Math.min(canvas.height, height);
  }

  /**
   * `user` drew a frame into the drawing buffer. When that was not the presenter's, the
   * presenter's canvas now holds another element's frame: it draws its own again before the
   * page is painted (a microtask: after the script or animation-frame callback that drew, once
   * however many frames were drawn meanwhile).
   */
  drew(user: SharedContextUser): void {
    this.drawnBy = user;
    const presenter = this.presenter;
    if (presenter === null || presenter === user || this.overwriteQueued) return;
    this.overwriteQueued = true;
    queueMicrotask(this.redrawPresenter);
  }

  private readonly redrawPresenter = (): void => {
    this.overwriteQueued = false;
    if (this.presenter && this.drawnBy !== this.presenter) this.presenter.frameOverwritten();
  };

  /**
   * Sizes the drawing buffer to exactly `width` x `height`: the presenter's, whose box shows
   * all of it.
   */
  fit(width: number, height: number): void {
    const canvas = this.canvas;
    if (canvas.width !== width) canvas.width = width;
    if (canvas.height !== height) canvas.height = height;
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
    // The last frames stay shown: the presenter keeps the canvas (a lost canvas shows nothing
    // new), and chooses again once the context is back.
    for (const user of this.users) user.contextLost();
  };

  private readonly onRestored = (): void => {
    this.device = GLDevice.create(this.device.gl);
    for (const user of this.users) user.contextRestored();
  };
}
