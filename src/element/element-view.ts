import type { ReactiveController, ReactiveControllerHost } from 'lit';
import { PlanarMirrorError } from '../errors.js';
import type { FrameStats } from '../gl/gl-device.js';
import { GpuFence } from '../gl/gpu-fence.js';
import { SharedContext, type SharedContextUser } from '../gl/shared-context.js';
import { WebGLUnavailableError } from '../gl/webgl-unavailable-error.js';
import { Renderer } from '../render/renderer.js';
import type { Scene } from '../scene/scene.js';
import type { FrameGuard } from './frame-guard.js';
import { frameScheduler } from './frame-scheduler.js';
import { messageOf } from '../errors.js';
import { reportError } from './report-error.js';

const CONTEXT_LOST_MESSAGE = 'the WebGL context was lost; waiting for it to be restored';

/** What the view tells its element. */
export interface ElementViewEvents {
  /** A renderer was made (first start, a restored context): environment maps are to be given again. */
  renewed(): void;
  /** The context came back and the renderer is rebuilt: draw again. */
  restored(): void;
  /** WebGL2 is missing: the element shows its fallback. */
  failed(): void;
  /** The context was lost: stop asking for frames. */
  lost(): void;
  /** The element began or stopped showing the shared canvas: a frame, in this animation frame. */
  redraw(): void;
  /** Another element drew into the shared canvas this one shows: draw again now, before the page is painted. */
  overwritten(): void;
}

/**
 * The element's share of the page's one WebGL context: its renderer on the shared context, how
 * its frames reach the screen (drawn straight into the shared canvas while the element shows
 * it, copied into the element's own canvas otherwise) and the context's loss and restoration.
 * No GL call of the element's is made anywhere else.
 */
export class ElementView implements SharedContextUser, ReactiveController {
  /** Views drawing with the shared context now (PlanarMirrorElement.debug()). */
  static live = 0;
  renderer: Renderer | null = null;
  /** WebGL2 is missing: the element shows its slot. */
  unavailable = false;
  readonly stats: FrameStats = { drawCalls: 0, triangles: 0, reflectionPasses: 0, mirrorsCulled: 0, objectsCulled: 0, partsCulled: 0, gatheredDraws: 0, shadowPasses: 0, textureBytes: 0 };
  private canvas: HTMLCanvasElement | null = null;
  /** The element's canvas shows frames drawn on the page's shared WebGL context. */
  private output: CanvasRenderingContext2D | null = null;
  private shared: SharedContext | null = null;
  /** A frame is being drawn (a scene object's draw() may remove the element meanwhile). */
  private drawing = false;
  /** The element is in the viewport (its frame loop's observer says). */
  onScreen = true;
  /** The shared canvas while it is in this element's box, over its own canvas: frames are drawn straight into it. */
  private shown: HTMLCanvasElement | null = null;
  /** Marks the GPU commands of an unseen frame (first-frame-gate.ts). */
  private fence: GpuFence | null = null;

  constructor(
    private readonly host: ReactiveControllerHost & HTMLElement,
    private readonly scene: Scene,
    private readonly events: ElementViewEvents,
  ) {
    host.addController(this);
  }

  /** The element left the page: every GPU resource it held goes (it may be connected again). */
  hostDisconnected(): void {
    this.stop();
  }

  /** The element rendered its canvas. */
  attach(canvas: HTMLCanvasElement | null): void {
    this.canvas = canvas;
  }

  /** Whether there is a canvas and no context yet (a start would make one). */
  get startable(): boolean {
    return this.canvas !== null && this.shared === null && !this.unavailable;
  }

  /** Joins the shared context and makes the renderer; false when that failed (reported). */
  start(): boolean {
    if (!this.canvas) return false;
    try {
      const shared = SharedContext.acquire();
      this.output ??= this.canvas.getContext('2d');
      if (!this.output) throw new PlanarMirrorError('the canvas has no 2D context to show frames in');
      this.shared = shared;
      shared.add(this);
      ElementView.live++;
      if (shared.lost) {
        // Lost before this element came: it is told now, and drawn if the context comes back.
        reportError(this.host, { type: 'context-lost', message: CONTEXT_LOST_MESSAGE });
      } else {
        this.renderer = new Renderer(shared.device.gl, this.scene);
        this.events.renewed();
      }
    } catch (error) {
      this.unavailable = error instanceof WebGLUnavailableError;
      reportError(this.host, { type: this.unavailable ? 'webgl-unavailable' : 'render', message: messageOf(error) });
      if (this.unavailable) this.events.failed();
      return false;
    }
    return true;
  }

  /** The frame's size (SharedContextUser): the element's canvas's drawing buffer. */
  get frameWidth(): number {
    return this.canvas?.width ?? 0;
  }

  get frameHeight(): number {
    return this.canvas?.height ?? 0;
  }

  /** Whether this element may show the shared canvas itself (SharedContextUser). */
  get presentable(): boolean {
    return this.onScreen && this.renderer !== null && this.canvas !== null && this.canvas.isConnected;
  }

  /**
   * Shows the shared canvas over the element's own (presenting), or takes it away; the element
   * then draws (SharedContextUser). The own canvas stays where it is, with its role, label and
   * size, cleared: the page, assistive technology and tests see the same box either way.
   */
  presentationChanged(presenting: boolean): void {
    const canvas = this.canvas;
    if (presenting && this.shared && canvas) {
      const frame = this.shared.canvas;
      frame.className = 'presented';
      // Styled as the element's canvas is (::part(canvas)): the two are one box.
      frame.setAttribute('part', 'canvas');
      frame.setAttribute('aria-hidden', 'true');
      canvas.after(frame);
      this.shown = frame;
      this.output?.clearRect(0, 0, canvas.width, canvas.height);
    } else if (!presenting && this.shown) {
      // Still here unless another element took it meanwhile; shown to the next as drawn.
      this.shown.style.visibility = '';
      if (this.shown.parentNode === canvas?.parentNode) this.shown.remove();
      this.shown = null;
    }
    this.events.redraw();
  }

  /** Another element drew into the canvas this one shows (SharedContextUser). */
  frameOverwritten(): void {
    this.events.overwritten();
  }

  /** The element came into the viewport or left it: the next animation frame chooses who shows the shared canvas. */
  setOnScreen(onScreen: boolean): void {
    this.onScreen = onScreen;
    frameScheduler.wake();
  }

  /**
   * Shows the unseen frame drawn last, as it is (its commands have run: the browser's read of the
   * canvas waits for nothing); false when it cannot be shown so (the frames are copied, or
   * another element drew over it), and the frame is to be drawn again. An unshown canvas keeps
   * its drawing buffer: it is cleared only once it has been shown.
   */
  reveal(): boolean {
    if (!this.shown || this.shared?.drawnBy !== this) return false;
    this.shown.style.visibility = '';
    return true;
  }

  /** Marks the GPU commands issued so far (after an unseen frame): {@link gpuBusy} until they have run. */
  markGpu(): void {
    if (!this.shared) return;
    (this.fence ??= new GpuFence(this.shared.device.gl)).insert();
  }

  /** Whether the GPU has yet to run what {@link markGpu} marked (never waits). */
  get gpuBusy(): boolean {
    return this.fence !== null && !this.fence.done;
  }

  /** Frees every GPU resource of the element (it may be connected again). */
  private stop(): void {
    this.fence?.dispose();
    this.fence = null;
    // The shared context stays (other elements, a reconnect); what this element made on it
    // goes, at once or, when a draw() removed the element mid-frame, as that frame ends.
    if (this.renderer) {
      if (!this.drawing) this.renderer.dispose();
      this.renderer = null;
    }
    if (this.shared) {
      if (!this.drawing) this.shared.remove(this);
      this.shared = null;
      ElementView.live--;
      // Another element may show the canvas now.
      frameScheduler.wake();
    }
  }

  /** The shared context, while the element may draw on it (not lost). */
  get context(): SharedContext | null {
    return this.shared && !this.shared.lost && this.renderer && this.canvas && this.output ? this.shared : null;
  }

  /** Sizes the canvas and the renderer's view to the drawing buffer (the frame loop: no allocation). */
  resize(width: number, height: number): void {
    const canvas = this.canvas!;
    if (canvas.width !== width) canvas.width = width;
    if (canvas.height !== height) canvas.height = height;
    // Shown in the element's box, the shared canvas is exactly its size; copied from, it holds
    // every element's frame in turn.
    if (this.shown) this.shared!.fit(width, height);
    else this.shared!.reserve(width, height);
    this.renderer!.setSize(width, height);
  }

  /**
   * Advances the scene to `time` and draws the frame, each step guarded (a scene object that
   * throws is reported); true when a frame was drawn and copied into the canvas. `seen` false:
   * drawn but not shown (the shared canvas hidden while this element presents it, nothing
   * copied), for the GPU's set-up before the first frame (first-frame-gate.ts).
   */
  render(guard: FrameGuard, time: number, seen = true): boolean {
    const renderer = this.renderer!;
    const shared = this.shared!;
    guard.update(this.scene, time);
    // An update() may have removed the element: stop() freed the renderer, draw nothing on it.
    if (this.renderer !== renderer) return false;
    this.drawing = true;
    const drawn = guard.render(renderer);
    this.drawing = false;
    if (this.renderer !== renderer) {
      // A draw() removed the element; stop() left the frame's GPU objects to be freed here.
      renderer.dispose();
      if (this.shared !== shared) shared.remove(this);
      return false;
    }
    if (!drawn) return false;
    Object.assign(this.stats, renderer.stats); // numbers only: nothing allocated
    shared.drew(this);
    if (this.shown) {
      const visibility = seen ? '' : 'hidden';
      if (this.shown.style.visibility !== visibility) this.shown.style.visibility = visibility;
      return true;
    }
    // A copy reads the frame back, waiting for the GPU: an unseen frame is not copied.
    if (!seen) return true;
    const canvas = this.canvas!;
    const output = this.output!;
    // The frame lies in the shared canvas's bottom-left corner (GL's origin); 'copy' replaces
    // the previous frame, alpha included.
    output.globalCompositeOperation = 'copy';
    output.drawImage(shared.canvas, 0, shared.canvas.height - canvas.height, canvas.width, canvas.height, 0, 0, canvas.width, canvas.height);
    return true;
  }

  /** The frame shown as a data URL (drawn just before: the shared canvas still holds it when presented). */
  toDataURL(type: string): string {
    if (this.shown) return this.shown.toDataURL(type);
    return this.canvas?.toDataURL(type) ?? '';
  }

  /** The frame shown as an image file (drawn just before, as for {@link toDataURL}). */
  toBlob(type: string, quality: number | undefined): Promise<Blob> {
    const canvas = this.shown ?? this.canvas;
    return new Promise((resolve, reject) => {
      if (!canvas || !this.renderer) {
        reject(new PlanarMirrorError('toBlob: there is no frame to encode (the element has not started, or WebGL2 is unavailable)'));
        return;
      }
      canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new PlanarMirrorError(`toBlob: the browser did not encode the frame as ${type}`))), type, quality);
    });
  }

  /**
   * The shared context was lost (called by {@link SharedContext}); the last frame stays shown.
   * GPU objects are gone with the context; the renderer forgets them (deleting on a lost
   * context does nothing) and a new one is made on restore.
   */
  contextLost(): void {
    this.fence = null;
    this.events.lost();
    this.renderer?.dispose();
    this.renderer = null;
    reportError(this.host, { type: 'context-lost', message: CONTEXT_LOST_MESSAGE });
  }

  /** The shared context is back with a new device (called by {@link SharedContext}). */
  contextRestored(): void {
    if (!this.shared || this.renderer) return;
    try {
      this.renderer = new Renderer(this.shared.device.gl, this.scene);
      this.events.renewed();
    } catch (error) {
      reportError(this.host, { type: 'render', message: messageOf(error) });
      return;
    }
    this.host.dispatchEvent(new Event('context-restored'));
    this.events.restored();
  }
}
