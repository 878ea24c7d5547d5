import { LitElement, html, nothing, type PropertyDeclarations, type PropertyValues } from 'lit';
import type { FrameStats } from '../gl/gl-device.js';
import type { GLTFModel } from '../loaders/gltf/gltf-model.js';
import type { Mirror, MirrorOptions } from '../render/mirror.js';
import { Scene } from '../scene/scene.js';
import { attributeProperties, defineAttributeAccessors } from './attribute-element.js';
import { PLANAR_MIRROR_ATTRIBUTE_SPECS } from './attribute-table.js';
import { checkDrawFrames } from './draw-frames.js';
import { ElementCore } from './element-core.js';
import { PLANAR_MIRROR_STYLES } from './element-styles.js';
import type { PlanarMirrorElementEventMap } from './events.js';
import type { PlanarMirrorProperties } from './generated/planar-mirror-properties.js';
import { registerMirrorHost } from './mirror-hosts.js';
import { reportError } from './report-error.js';
import { LateErrors } from './typed-events.js';
import { defineViewerAPI, type PlanarMirrorViewerAPI } from './viewer-api.js';
import { UNSUPPORTED_NAMES, UnsupportedAttributes } from './unsupported-attributes.js';
import { defineAnimationAPI, type PlanarMirrorAnimationAPI } from './animation-api.js';

/**
 * `<planar-mirror>`: a 3D scene with real-time planar mirrors (stencil-masked, obliquely
 * clipped, shadow-mapped). Its own attributes describe its first mirror; more mirrors are
 * `<mirror-surface>` children. Every attribute is a property too (attribute-table.ts has them
 * all, and is what applies them); the element's parts are lit controllers composed in
 * element-core.ts.
 *
 * @element planar-mirror
 * @slot - Fallback content, shown when WebGL2 is unavailable.
 * @slot poster - Shown until the first frame is drawn (instead of the `poster` image).
 * @slot hotspot-* - Hotspots: elements placed over `data-position` on the model each frame, with `data-visible` while the point is in view.
 * @slot interaction-prompt - Shown over the scene, with `camera-controls`, until the user first moves the camera (`interaction-prompt`).
 * @csspart interaction-prompt - The interaction prompt's box.
 * @fires {Event} load - When the first frame is on screen, and again when the first frame with a new `src` model is.
 * @fires {CustomEvent<PlanarMirrorProgressDetail>} progress - How much of the `src` model has loaded.
 * @fires {CustomEvent<PlanarMirrorErrorDetail>} error - A bad attribute value, no WebGL2, a lost context, a model or image that did not load.
 * @fires {Event} context-restored - The WebGL context came back after a loss; the scene is drawn again.
 * @fires {CustomEvent<PlanarMirrorCameraChangeDetail>} camera-change - After the camera moved: the user (at once), auto-rotate or an attribute (with the frame); `detail.source` says which.
 * @fires {CustomEvent<PlanarMirrorModelVisibilityDetail>} model-visibility - A drawn frame first shows the `src` model, or no longer does.
 * @fires {CustomEvent<PlanarMirrorEnvironmentChangeDetail>} environment-change - After the first frame lit by a new `environment-image` (or by the studio again) is drawn.
 * @fires {Event} play - The `src` model's animation started playing (`play()`, `autoplay`).
 * @fires {Event} pause - `pause()` stopped it.
 * @fires {CustomEvent<PlanarMirrorLoopDetail>} loop - The animation began a repetition anew.
 * @fires {Event} finished - The last of `play({ repetitions })`'s repetitions ended.
 * @csspart canvas - The canvas the scene is drawn in.
 * @csspart poster - The poster's box, over the canvas until the first frame.
 * @cssprop [--planar-mirror-focus-ring=2px solid #4c9ffe] - The focus ring with camera-controls.
 * @cssprop [--min-hotspot-opacity=0.25] - A hotspot's opacity while its point is hidden (model-viewer's).
 */
export class PlanarMirrorElement extends LitElement {
  static override styles = PLANAR_MIRROR_STYLES;
  static override properties: PropertyDeclarations = attributeProperties(PLANAR_MIRROR_ATTRIBUTE_SPECS);

  /** The table's attributes, and model-viewer's that are not supported (each warns once when set). */
  static override get observedAttributes(): string[] {
    return [...super.observedAttributes, ...UNSUPPORTED_NAMES];
  }

  static {
    // The animation API (animation-api.ts) is the player's; the class keeps its other members.
    defineAnimationAPI(this.prototype, (element) => (element as PlanarMirrorElement).core.animation);
    defineViewerAPI(this.prototype, (element) => (element as PlanarMirrorElement).core);
  }

  /** The objects drawn: add and remove your own {@link SceneObject}s. */
  readonly scene = new Scene();
  private readonly core = new ElementCore(this);
  /** Read by the accessors defineAttributeAccessors made (hence not a #private field). */
  private readonly elementAttributes = this.core.attributes;
  private readonly lateErrors = new LateErrors(this);
  private readonly unsupported = new UnsupportedAttributes('planar-mirror');

  constructor() {
    super();
    // The renderer frees what a removed object used; the element only draws again.
    this.scene.subscribe(() => this.requestRender());
    registerMirrorHost(this, this.core.mirrors);
  }

  override attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (this.unsupported.changed(name, value)) return;
    if (!this.elementAttributes.changed(name, value)) super.attributeChangedCallback(name, old, value);
  }

  override addEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | AddEventListenerOptions): void {
    super.addEventListener(type, listener, options);
    this.lateErrors.added(type, listener);
  }

  override removeEventListener(type: string, listener: EventListenerOrEventListenerObject, options?: boolean | EventListenerOptions): void {
    super.removeEventListener(type, listener, options);
    this.lateErrors.removed(type, listener);
  }

  override dispatchEvent(event: Event): boolean {
    this.lateErrors.dispatching(event);
    return super.dispatchEvent(event);
  }

  /** The loaded `src` model (change its parts' materials, then `requestRender()`), or null while there is none or the first still loads. */
  get model(): GLTFModel | null {
    return this.core.stage.model;
  }

  /** Every mirror drawn: the element's own first (unless plane="none"), then the `<mirror-surface>` children and script-added ones. */
  get mirrors(): readonly Mirror[] {
    return this.core.mirrors.list;
  }

  /** The last frame's costs: draw calls, reflection passes, culled mirrors and objects. */
  get stats(): Readonly<FrameStats> | null {
    return this.core.view.renderer ? { ...this.core.view.stats } : null;
  }

  /**
   * Adds a mirror from script; returns the handle to change it (`handle.set({ ... })`) and to
   * pass to `removeMirror`. The options are typed values (numbers, vectors, words).
   *
   * @throws PlanarMirrorError naming the option and the value, when one is invalid (nothing is added)
   */
  addMirror(options: MirrorOptions = {}): Mirror {
    return this.core.mirrors.add(options);
  }

  /**
   * Removes a mirror that `addMirror` added. The element's own mirror (its attributes)
   * and a `<mirror-surface>` child's (remove the child) are not script's to remove: asking
   * warns and fires `error` (type 'scene'), and the mirror stays. An unknown handle is ignored.
   */
  removeMirror(mirror: Mirror): void {
    const refused = this.core.mirrors.remove(mirror);
    if (refused) reportError(this, { type: 'scene', message: refused });
  }

  /**
   * Draws `count` frames now, the clock advancing `step` seconds before each (unless paused):
   * for offline rendering, soak tests and benchmarks, without waiting for animation frames.
   *
   * @throws PlanarMirrorError, before drawing anything, when `count` is not a whole number from
   *   0 to `MAX_DRAW_FRAMES` or `step` is not a finite number ≥ 0 (see draw-frames.ts)
   */
  drawFrames(count: number, step = 1 / 60): void {
    const loop = this.core.loop;
    checkDrawFrames(count, step, loop.time);
    for (let i = 0; i < count; i++) {
      if (!loop.paused) loop.time += step;
      this.core.drawFrame(step, true);
    }
  }

  /** Draws a frame now and returns it as a data URL (for screenshots and tests). */
  toDataURL(type = 'image/png'): string {
    this.core.drawFrame(0, true);
    return this.core.view.toDataURL(type);
  }

  /** Asks for a frame (after changing scene objects from script). */
  requestRender(): void {
    this.core.requestFrame();
  }

  /** Hides the poster (with reveal="manual" it stays until this is called). */
  dismissPoster(): void {
    this.core.gate.dismiss();
  }

  protected override render(): unknown {
    const { view, gate, controls, description, prompt, hotspots } = this.core;
    const failed = view.unavailable;
    const poster = gate.posterShown && !failed;
    return html`<div class="frame" ?hidden=${failed}><canvas part="canvas" role="img" aria-label=${description.alt} aria-describedby=${controls.enabled ? 'instructions' : nothing}></canvas>${hotspots.template()}</div>
      <div class="poster" part="poster" ?hidden=${!poster}>
        <slot name="poster">${gate.poster ? html`<img src=${gate.poster} alt="" />` : nothing}</slot>
      </div>
      ${prompt.template()}
      <div class="fallback" ?hidden=${!failed}><slot></slot></div>
      <div id="instructions" hidden>${controls.instructions}</div>
      <div class="announcer" role="status" aria-live="polite">${controls.announcement}</div>`;
  }

  protected override firstUpdated(changed: PropertyValues): void {
    super.firstUpdated(changed);
    this.core.view.attach(this.renderRoot.querySelector('canvas'));
    this.core.start();
  }
}

defineAttributeAccessors(PlanarMirrorElement.prototype, PLANAR_MIRROR_ATTRIBUTE_SPECS);

/** The typed properties of every attribute (accessors made from the table), the animation and viewer APIs, and typed events. */
export interface PlanarMirrorElement extends PlanarMirrorProperties, PlanarMirrorAnimationAPI, PlanarMirrorViewerAPI {
  addEventListener<K extends keyof PlanarMirrorElementEventMap>(type: K, listener: (this: PlanarMirrorElement, event: PlanarMirrorElementEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof PlanarMirrorElementEventMap>(type: K, listener: (this: PlanarMirrorElement, event: PlanarMirrorElementEventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;
}

declare global {
  interface HTMLElementTagNameMap {
    'planar-mirror': PlanarMirrorElement;
  }
}
