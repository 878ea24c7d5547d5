import { LitElement, html, nothing, type PropertyDeclarations, type PropertyValues } from 'lit';
import type { FrameStats } from '../gl/gl-device.js';
import type { GLTFModel } from '../gltf/gltf-model.js';
import type { Mirror, MirrorOptions } from '../render/mirror.js';
import type { Renderer } from '../render/renderer.js';
import { Scene } from '../scene/scene.js';
import { attributeProperties, defineAttributeAccessors, ElementAttributes, type AttributeBinding } from './attribute-element.js';
import { PLANAR_MIRROR_ATTRIBUTE_SPECS } from './attribute-table.js';
import { CameraControlsController } from './camera-controls-controller.js';
import { CameraRig } from './camera-rig.js';
import { checkDrawFrames } from './draw-frames.js';
import { PLANAR_MIRROR_STYLES } from './element-styles.js';
import { debugInfo, ElementView, type PlanarMirrorDebugInfo } from './element-view.js';
import { EnvironmentAttribute } from './environment-attribute.js';
import type { PlanarMirrorElementEventMap } from './events.js';
import { FrameGuard } from './frame-guard.js';
import { FrameLoop } from './frame-loop.js';
import { LoadingGate } from './loading-gate.js';
import { copyLook, defaultLook, lookBindings } from './look-attributes.js';
import { MirrorList } from './mirror-list.js';
import type { PlanarMirrorProperties } from './planar-mirror-properties.js';
import { RenderOptions } from './render-options.js';
import { messageOf } from '../errors.js';
import { reportError } from './report-error.js';
import { SceneStage } from './scene-stage.js';
import { LateErrors } from './typed-events.js';
import { Viewport } from './viewport.js';

export type { ScenePreset } from './scene-stage.js';
export type { PlanarMirrorDebugInfo } from './element-view.js';

/**
 * `<planar-mirror>`: a 3D scene with real-time planar mirrors (stencil-masked, obliquely
 * clipped, shadow-mapped). Its own attributes describe its first mirror; more mirrors are
 * `<mirror-surface>` children. Every attribute is a property too (attribute-table.ts has them
 * all); the element is the composition of its parts: the mirror list, the stage (preset or
 * model), the camera rig and its controls, the frame loop, the viewport and the loading gate.
 *
 * @element planar-mirror
 * @slot - Fallback content, shown when WebGL2 is unavailable.
 * @slot poster - Shown until the first frame is drawn (instead of the `poster` image).
 * @fires {Event} load - When the first frame is on screen, and again when the first frame with a new `src` model is.
 * @fires {CustomEvent<PlanarMirrorProgressDetail>} progress - How much of the `src` model has loaded.
 * @fires {CustomEvent<PlanarMirrorErrorDetail>} error - A bad attribute value, no WebGL2, a lost context, a model or image that did not load.
 * @fires {Event} context-restored - The WebGL context came back after a loss; the scene is drawn again.
 * @fires {CustomEvent<PlanarMirrorCameraChangeDetail>} camera-change - After the user moved the camera with the controls.
 * @csspart canvas - The canvas the scene is drawn in.
 * @csspart poster - The poster's box, over the canvas until the first frame.
 * @cssprop [--planar-mirror-focus-ring=2px solid #4c9ffe] - The focus ring with camera-controls.
 */
export class PlanarMirrorElement extends LitElement {
  static override styles = PLANAR_MIRROR_STYLES;
  static override properties: PropertyDeclarations = {
    ...attributeProperties(PLANAR_MIRROR_ATTRIBUTE_SPECS),
    // The old `shadows="off"` switch, observed only to say what replaced it.
    legacyShadows: { attribute: 'shadows', noAccessor: true },
  };

  /** The objects drawn: add and remove your own {@link SceneObject}s. */
  readonly scene = new Scene();

  private readonly mirrorList = new MirrorList(this, () => this.requestRender(), () => this.stage.apply());
  private readonly look = defaultLook();
  private readonly options = new RenderOptions(this);
  private readonly rig = new CameraRig();
  private readonly viewport = new Viewport(this, () => this.requestRender());
  private readonly gate = new LoadingGate(this, () => this.start(), () => this.requestUpdate());
  private readonly stage = new SceneStage(this, this.mirrorList, this.rig, () => this.viewport.aspect(2), () => this.gate.mayStart);
  private readonly view = new ElementView(this, this.scene, {
    renewed: () => this.environmentLight.renew(),
    restored: () => this.requestRender(),
    failed: () => this.requestUpdate(),
    lost: () => this.loop.cancel(),
    redraw: () => this.requestRender(),
    overwritten: () => this.drawFrame(0),
  });
  private readonly loop = new FrameLoop(
    this,
    () => this.isConnected && this.renderer !== null,
    (seconds) => this.drawFrame(seconds),
    (onScreen) => this.view.setOnScreen(onScreen),
    // Off screen, only the first frame (of a model too), which `load` announces.
    () => !this.loaded,
  );
  private readonly controls = new CameraControlsController(this, this.rig, () => this.requestRender());
  private readonly environmentLight = new EnvironmentAttribute(this, () => this.requestRender(), () => this.gate.mayStart);
  private readonly bindings: ReadonlyMap<string, AttributeBinding> = new Map<string, AttributeBinding>([
    ...this.mirrorList.bindings,
    ...this.options.bindings,
    ...lookBindings(this.look),
    ...this.loop.bindings,
    ...this.rig.bindings,
    ...this.controls.bindings,
    ...this.stage.bindings,
    ...this.gate.bindings,
    ['environment-image', { read: () => this.environmentLight.url, apply: (text) => this.environmentLight.set(text) }],
    ['alt', { read: () => this.altText, apply: (text) => this.setAlt(text) }],
  ]);
  private altText = 'A 3D scene with a mirror';
  /** Read by the accessors defineAttributeAccessors made (hence not a #private field). */
  private readonly elementAttributes = new ElementAttributes(this, PLANAR_MIRROR_ATTRIBUTE_SPECS, this.bindings, () => this.requestRender());
  private readonly lateErrors = new LateErrors(this);

  private readonly guard = new FrameGuard(this);
  private loaded = false;

  constructor() {
    super();
    // The renderer frees what a removed object used; the element only draws again.
    this.scene.subscribe(() => this.requestRender());
  }

  override attributeChangedCallback(name: string, old: string | null, value: string | null): void {
    if (this.elementAttributes.changed(name, value)) return;
    if (name !== 'shadows') return super.attributeChangedCallback(name, old, value);
    try {
      this.options.legacyShadows(value);
    } catch (error) {
      reportError(this, { type: 'attribute', message: messageOf(error), attribute: name, value: value ?? '' });
    }
    this.requestRender();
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

  /** The renderer while the element draws (tests reach it through a cast: the camera, the settings). */
  private get renderer(): Renderer | null {
    return this.view.renderer;
  }

  /** The loaded `src` model (change its parts' materials, then `requestRender()`), or null while there is none or the first still loads. */
  get model(): GLTFModel | null {
    return this.stage.model;
  }

  /** Every mirror drawn: the element's own first (unless plane="none"), then the `<mirror-surface>` children and script-added ones. */
  get mirrors(): readonly Mirror[] {
    return this.mirrorList.list;
  }

  /** The last frame's costs: draw calls, reflection passes, culled mirrors and objects. */
  get stats(): Readonly<FrameStats> | null {
    return this.view.renderer ? { ...this.view.stats } : null;
  }

  /**
   * Diagnostics of the WebGL2 context that every element on the page shares (null before the
   * first element connected, or without WebGL2): tests count GPU objects with it.
   */
  static debug(): PlanarMirrorDebugInfo | null {
    return debugInfo();
  }

  /**
   * Adds a mirror from script; returns the handle to change it (`handle.set({ ... })`) and to
   * pass to {@link removeMirror}. Each option takes its typed value or its attribute's text.
   *
   * @throws PlanarMirrorError naming the option and the value, when one is invalid (nothing is added)
   */
  addMirror(options: MirrorOptions = {}): Mirror {
    return this.mirrorList.add(options);
  }

  /**
   * Removes a mirror that {@link addMirror} added. The element's own mirror (its attributes)
   * and a `<mirror-surface>` child's (remove the child) are not script's to remove: asking
   * warns and fires `error` (type 'scene'), and the mirror stays. An unknown handle is ignored.
   */
  removeMirror(mirror: Mirror): void {
    const refused = this.mirrorList.remove(mirror);
    if (refused) reportError(this, { type: 'scene', message: refused });
  }

  /**
   * Draws `count` frames now, the clock advancing `step` seconds before each (unless paused):
   * for offline rendering, soak tests and benchmarks, without waiting for animation frames.
   *
   * @throws PlanarMirrorError, before drawing anything, when `count` is not a whole number from
   *   0 to {@link MAX_DRAW_FRAMES} or `step` is not a finite number ≥ 0 (see draw-frames.ts)
   */
  drawFrames(count: number, step = 1 / 60): void {
    checkDrawFrames(count, step, this.loop.time);
    for (let i = 0; i < count; i++) {
      if (!this.loop.paused) this.loop.time += step;
      this.drawFrame(step);
    }
  }

  /** Draws a frame now and returns it as a data URL (for screenshots and tests). */
  toDataURL(type = 'image/png'): string {
    this.drawFrame(0);
    return this.view.toDataURL(type);
  }

  /** Asks for a frame (after changing scene objects from script). */
  requestRender(): void {
    this.loop.request();
  }

  /** Hides the poster (with reveal="manual" it stays until this is called). */
  dismissPoster(): void {
    this.gate.dismiss();
  }

  /**
   * Rebuilds the mirror list from the `<mirror-surface>` children; called by a child that joined.
   * @internal
   */
  collectChildMirrors(): void {
    this.mirrorList.collectChildren();
  }

  /**
   * A new `src` model is on the stage: `load` is fired again for its first frame.
   * @internal
   */
  modelShown(): void {
    this.loaded = false;
  }

  // ---- Lifecycle ----

  override connectedCallback(): void {
    super.connectedCallback();
    this.mirrorList.connect();
    this.loop.connect();
    this.gate.connect();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    this.stage.source.abort();
    this.stop();
    this.gate.disconnect();
    this.mirrorList.disconnect();
    this.loop.disconnect();
  }

  protected override render(): unknown {
    const failed = this.view.unavailable;
    const poster = this.gate.posterShown && !failed;
    return html`<div class="frame" ?hidden=${failed}><canvas part="canvas" role="img" aria-label=${this.altText} aria-describedby=${this.controls.enabled ? 'instructions' : nothing}></canvas></div>
      <div class="poster" part="poster" ?hidden=${!poster}>
        <slot name="poster">${this.gate.poster ? html`<img src=${this.gate.poster} alt="" />` : nothing}</slot>
      </div>
      <div class="fallback" ?hidden=${!failed}><slot></slot></div>
      <div id="instructions" hidden>${this.controls.instructions}</div>
      <div class="announcer" role="status" aria-live="polite">${this.controls.announcement}</div>`;
  }

  protected override firstUpdated(changed: PropertyValues): void {
    super.firstUpdated(changed);
    this.view.attach(this.renderRoot.querySelector('canvas'));
    this.start();
  }

  /** Joins the page's WebGL context and starts observing size and visibility (a lazy element once it nears the viewport). */
  private start(): void {
    if (!this.isConnected || !this.view.startable || !this.gate.mayStart) return;
    this.stage.source.connected();
    this.environmentLight.connected();
    if (!this.view.start()) return;
    this.viewport.observe();
    this.loop.observe();
    this.controls.update();
    this.requestRender();
  }

  /** Stops the frame loop and frees every GPU resource (the element may be connected again). */
  private stop(): void {
    this.loop.stop();
    this.viewport.stop();
    this.controls.update();
    this.view.stop();
  }

  /** Brings the renderer up to date and draws one frame, `seconds` after the last; true while the camera still eases. */
  private drawFrame(seconds: number): boolean {
    const shared = this.view.context;
    if (!shared) return false;
    const moving = this.rig.step(seconds, this.loop.reducedMotion);
    // Nothing to show in a zero-size (or display: none) box; the ResizeObserver wakes us.
    if (!this.viewport.measure()) return false;
    this.view.resize(this.viewport.width, this.viewport.height);
    const renderer = this.view.renderer!;
    this.options.applyTo(renderer.settings, shared.device);
    copyLook(renderer, this.look);
    this.environmentLight.apply(renderer);
    this.rig.applyTo(renderer.camera);
    renderer.mirrors = this.mirrorList.list;
    if (!this.view.render(this.guard, this.loop.time)) return moving && this.view.renderer !== null;
    // A model on its way is what the page waits for: its first frame is the one announced.
    if (!this.loaded && !this.stage.source.pending) {
      this.loaded = true;
      this.gate.frameDrawn();
      this.dispatchEvent(new Event('load'));
    }
    return moving;
  }

  private setAlt(text: string | null): void {
    this.altText = text ?? 'A 3D scene with a mirror';
    this.requestUpdate();
  }
}

defineAttributeAccessors(PlanarMirrorElement.prototype, PLANAR_MIRROR_ATTRIBUTE_SPECS);

/** The typed properties of every attribute (accessors made from the table), and typed events. */
export interface PlanarMirrorElement extends PlanarMirrorProperties {
  addEventListener<K extends keyof PlanarMirrorElementEventMap>(type: K, listener: (this: PlanarMirrorElement, event: PlanarMirrorElementEventMap[K]) => unknown, options?: boolean | AddEventListenerOptions): void;
  removeEventListener<K extends keyof PlanarMirrorElementEventMap>(type: K, listener: (this: PlanarMirrorElement, event: PlanarMirrorElementEventMap[K]) => unknown, options?: boolean | EventListenerOptions): void;
}

declare global {
  interface HTMLElementTagNameMap {
    'planar-mirror': PlanarMirrorElement;
  }
}
