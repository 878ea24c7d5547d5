import type { ReactiveControllerHost } from 'lit';
import type { PlanarMirrorCameraChangeDetail, PlanarMirrorModelVisibilityDetail } from './events.js';
import type { GLTFModel } from '../loaders/gltf/gltf-model.js';
import type { Scene } from '../scene/scene.js';
import type { WarmWait } from '../gl/warm-budget.js';
import { reportError } from './report-error.js';
import { AnimationPlayer } from './animation-player.js';
import { ElementAttributes } from './attribute-element.js';
import { PLANAR_MIRROR_ATTRIBUTE_SPECS } from './attribute-table.js';
import { CameraControlsController } from './camera-controls-controller.js';
import { CameraRig } from './camera-rig.js';
import { ElementDescription } from './element-description.js';
import type { ElementParts } from './element-parts.js';
import { ElementView, type ElementViewEvents } from './element-view.js';
import { EnvironmentSource } from './environment-source.js';
import { FirstFrameGate } from './first-frame-gate.js';
import { FrameGuard } from './frame-guard.js';
import { FrameLoop, type FrameLoopClient } from './frame-loop.js';
import { Hotspots } from './hotspots.js';
import { InteractionPrompt } from './interaction-prompt.js';
import { LoadingGate } from './loading-gate.js';
import { MirrorList } from './mirror-list.js';
import { ModelVariants } from './model-variants.js';
import { RenderOptions } from './render-options.js';
import { SceneLook } from './scene-look.js';
import { SceneStage } from './scene-stage.js';
import { Viewport } from './viewport.js';

/** camera-change's details for the changes the element announces (the controls announce the user's). */
const CHANGE_DETAILS = Object.freeze({
  none: Object.freeze({ source: 'none' as const }),
  automatic: Object.freeze({ source: 'automatic' as const }),
});

/** The element as its parts see it: a lit host with a scene, that draws on request. */
export interface CoreHost extends ReactiveControllerHost, HTMLElement {
  readonly scene: Scene;
  readonly renderRoot: ParentNode;
  requestRender(): void;
}

/**
 * `<planar-mirror>`'s parts, composed: the controllers (each registered with the element, so
 * lit tells it when the element connects and disconnects: nothing is forwarded by hand), the
 * plain data the attribute table writes, and the frame that brings them together. The element
 * class holds one of these and keeps only its public API.
 */
export class ElementCore implements ElementParts, FrameLoopClient, ElementViewEvents {
  readonly mirrors: MirrorList;
  readonly options: RenderOptions;
  readonly look = new SceneLook();
  readonly rig = new CameraRig();
  readonly viewport: Viewport;
  readonly gate: LoadingGate;
  readonly stage: SceneStage;
  readonly environment: EnvironmentSource;
  readonly skybox: EnvironmentSource;
  readonly view: ElementView;
  readonly loop: FrameLoop;
  readonly animation: AnimationPlayer;
  readonly controls: CameraControlsController;
  readonly prompt: InteractionPrompt;
  readonly hotspots: Hotspots;
  readonly description: ElementDescription;
  readonly variants: ModelVariants;
  readonly attributes: ElementAttributes<ElementParts>;
  private readonly guard: FrameGuard;
  /** Until the first frame is shown: drawn unseen first, the GPU waited for without blocking. */
  private readonly firstFrame = new FirstFrameGate();
  /** The first frame (of the model, with `src`) was drawn and announced. */
  private loaded = false;
  /** The last frame drawn showed the `src` model (model-visibility). */
  private modelVisible = false;

  constructor(readonly host: CoreHost) {
    this.mirrors = new MirrorList(host, () => this.stage.apply());
    this.options = new RenderOptions(host);
    this.viewport = new Viewport(host);
    this.gate = new LoadingGate(host, () => this.start());
    const mayLoad = () => this.gate.mayStart;
    this.stage = new SceneStage(host, this.mirrors, this.rig, () => this.viewport.aspect(2), mayLoad, (model) => this.modelShown(model));
    this.environment = new EnvironmentSource(host, mayLoad);
    this.skybox = new EnvironmentSource(host, mayLoad, 'skybox-image');
    this.loop = new FrameLoop(host, this);
    this.animation = new AnimationPlayer(host, this.loop);
    this.view = new ElementView(host, host.scene, this);
    this.controls = new CameraControlsController(host, this.rig);
    this.prompt = new InteractionPrompt(host, () => this.controls.enabled);
    this.hotspots = new Hotspots(host);
    this.description = new ElementDescription(host);
    this.variants = new ModelVariants(host);
    this.guard = new FrameGuard(host);
    this.attributes = new ElementAttributes<ElementParts>(host, PLANAR_MIRROR_ATTRIBUTE_SPECS, this, () => host.requestRender());
    this.attributes.applyDefaults();
  }

  /** Joins the page's WebGL context (once the element has its canvas and may start: a lazy one once near the viewport). */
  start(): void {
    if (!this.host.isConnected || !this.view.startable || !this.gate.mayStart) return;
    this.stage.source.connected();
    this.environment.connected();
    this.skybox.connected();
    if (!this.view.start()) return;
    this.host.requestRender();
  }

  /** A frame is asked for from outside the loop (a change): the first frame's gate hears of it. */
  requestFrame(): void {
    this.firstFrame.invalidate();
    this.loop.request();
  }

  // ---- FrameLoopClient ----

  canDraw(): boolean {
    return this.host.isConnected && this.view.renderer !== null;
  }

  visibilityChanged(onScreen: boolean): void {
    this.view.setOnScreen(onScreen);
  }

  /** Off screen, only the first frame (of a model too), which `load` announces. */
  owesFrameOffScreen(): boolean {
    return !this.loaded;
  }

  /**
   * Brings the renderer up to date and draws one frame, `seconds` after the last; true while the
   * camera still eases, or while the first frame waits for the GPU. `now`: drawn and shown
   * whatever the first frame's gate says (drawFrames, toDataURL: their callers want it now).
   */
  drawFrame(seconds: number, now = false): boolean {
    const shared = this.view.context;
    if (!shared) return false;
    const moving = this.rig.step(seconds, this.loop.reducedMotion);
    // Nothing to show in a zero-size (or display: none) box; the ResizeObserver wakes us.
    if (!this.viewport.measure()) return false;
    this.view.resize(this.viewport.width, this.viewport.height);
    const renderer = this.view.renderer!;
    this.options.applyTo(renderer.settings, shared.device);
    this.look.copyTo(renderer);
    // skybox-image is a background: the sky shows it whatever background says.
    if (this.skybox.given !== null) renderer.settings.sky = true;
    this.environment.apply(renderer);
    this.skybox.applySky(renderer, this.environment.given === null);
    this.look.copyGroundProjection(renderer, this.mirrors.floorHeight(), this.rig.target, this.rig.framedDistance);
    this.rig.applyTo(renderer.camera);
    renderer.mirrors = this.mirrors.list;
    this.animation.update(this.loop.time);
    this.look.copyModelLights(renderer, this.stage.model);
    const step = now ? 'seen' : this.firstFrame.step(this.stage.source.pending, this.view.gpuBusy);
    // Skipped while the GPU catches up (polled each animation frame) or while the model loads.
    if (step === 'skip') return this.view.gpuBusy || moving;
    // An unseen frame uploads one new texture and waits for no compile; while a large image goes
    // up a strip a frame, the strip is the frame's work (gl/warm-budget.ts, texture-strips.ts).
    const warm = shared.device.warm;
    if (step === 'unseen' && warm.pump()) {
      this.announceWait(warm.waited);
      return true;
    }
    if (step !== 'reveal' || !this.view.reveal()) {
      if (step === 'unseen') warm.limit(1);
      const drawn = this.view.render(this.guard, this.loop.time, step !== 'unseen');
      warm.lift();
      if (!drawn) return moving && this.view.renderer !== null;
      if (step === 'unseen') {
        this.announceWait(warm.waited);
        this.view.markGpu();
        // A frame that left something out is drawn again, unseen, once the GPU has caught up.
        if (!warm.deferred) this.firstFrame.drewUnseen();
        return true;
      }
    }
    this.firstFrame.drewSeen();
    this.environment.frameDrawn();
    this.hotspots.place(renderer.camera, this.viewport.cssWidth, this.viewport.cssHeight, this.stage.model, this.host.scene.objects);
    this.announceCamera();
    this.announceModelVisibility();
    // A model on its way is what the page waits for: its first frame is the one announced.
    if (!this.loaded && !this.stage.source.pending) {
      this.loaded = true;
      this.gate.frameDrawn();
      this.host.dispatchEvent(new Event('load'));
    }
    return moving;
  }

  /** Before the model's `load`: a `progress` naming what its first frame waited for (model-source.ts). */
  private announceWait(waited: WarmWait | null): void {
    if (waited !== null && !this.loaded) this.stage.source.firstFrameWaited(waited);
  }

  /** Fires camera-change for a change the controls did not announce (attributes, framing: `none`; auto-rotate: `automatic`). */
  private announceCamera(): void {
    const source = this.rig.takeChange();
    if (source === null || source === 'user-interaction') return;
    this.host.dispatchEvent(new CustomEvent<PlanarMirrorCameraChangeDetail>('camera-change', { detail: CHANGE_DETAILS[source] }));
  }

  /** Fires model-visibility when a drawn frame first shows the `src` model, or no longer does (model-viewer's event). */
  private announceModelVisibility(): void {
    const visible = this.stage.model !== null && !this.gate.posterShown;
    if (visible === this.modelVisible) return;
    this.modelVisible = visible;
    this.host.dispatchEvent(new CustomEvent<PlanarMirrorModelVisibilityDetail>('model-visibility', { detail: { visible } }));
  }

  /** A new `src` model is on the stage (null: none): `load` waits for its first frame; what it left out is reported. */
  private modelShown(model: GLTFModel | null): void {
    if (model) this.loaded = false;
    this.firstFrame.changed();
    this.animation.setModel(model);
    this.variants.setModel(model);
    for (const problem of model?.problems ?? []) reportError(this.host, { type: 'model', url: this.stage.source.url ?? undefined, message: problem });
  }

  // ---- ElementViewEvents ----

  renewed(): void {
    this.environment.renew();
  }

  restored(): void {
    this.host.requestRender();
  }

  failed(): void {
    this.host.requestUpdate();
  }

  lost(): void {
    this.loop.cancel();
  }

  redraw(): void {
    this.host.requestRender();
  }

  overwritten(): void {
    this.drawFrame(0);
  }
}
