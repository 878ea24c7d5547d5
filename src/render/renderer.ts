import { vec3, vec4 } from 'gl-matrix';
import type { EnvironmentCube } from '../gl/environment-cube.js';
import { EnvironmentMaps } from '../gl/environment-maps.js';
import { GLDevice, type FrameStats } from '../gl/gl-device.js';
import { TargetHold } from '../gl/target-hold.js';
import { createViewTarget, viewTargetKey, type ViewTarget, type ViewTargetKey } from '../gl/view-target.js';
import type { EnvironmentImage } from '../loaders/load-environment.js';
import { fitDepthRange, ViewContent } from '../math/depth-range.js';
import { LitProgram } from '../programs/lit-program.js';
import type { Scene } from '../scene/scene.js';
import { casterSphere } from './caster-bounds.js';
import { DirectionalLight } from './directional-light.js';
import { DrawQueue } from './draw-queue.js';
import { PunctualLightSet } from '../scene/punctual-lights.js';
import { FrameContext } from './frame-context.js';
import { GlossyPass } from './glossy-pass.js';
import { GpuUses } from './gpu-uses.js';
import type { Mirror } from './mirror.js';
import { MirrorRecursion } from './mirror-recursion.js';
import { OrbitCamera } from './orbit-camera.js';
import { CLEAR_PASS } from './pass-states.js';
import { defaultRendererSettings, type RendererSettings } from './renderer-settings.js';
import { passProfile } from './pass-profile.js';
import { ShadowPass } from './shadow-pass.js';

export { MASKING_MODES, MAX_RECURSION, type MaskingMode, type RendererSettings } from './renderer-settings.js';

const bounds = vec4.create();
const casters = vec4.create();
const depthRange = new Float64Array(2);

/**
 * Draws a scene with planar mirrors into the default framebuffer of one WebGL2 context:
 * the shadow pass, the main pass, and per visible mirror the stencil mask, the depth reset,
 * the reflected scene (recursively) and the blended surface (TECHNIQUE.md, stages 1-4).
 * The composition of its parts: the shadow pass, the mirrors' recursion, the draw queue that
 * both draw with, and the view target the frame goes into when it is multisampled.
 */
export class Renderer {
  readonly camera = new OrbitCamera();
  readonly light = new DirectionalLight();
  readonly settings: RendererSettings = defaultRendererSettings();
  width = 1;
  height = 1;

  /** The mirrors drawn, in order; a mirror left out of a new list frees its surface on the GPU. */
  mirrors: readonly Mirror[] = [];

  /**
   * Punctual lights (KHR_lights_punctual) shading every pass besides the sun, in world space,
   * at most MAX_PUNCTUAL_LIGHTS (8); unshadowed. A `<planar-mirror>` fills it from its model.
   */
  readonly punctualLights = new PunctualLightSet();

  private readonly device: GLDevice;
  /** The list whose removed mirrors' quads were last let go of. */
  private heldMirrors: readonly Mirror[] = [];
  private readonly lit: LitProgram;
  private readonly environmentMaps: EnvironmentMaps;
  private environmentImage: EnvironmentImage | null = null;
  /** The cube of the image this renderer holds (null: none yet), and that image (null: the studio). */
  private environmentCube: EnvironmentCube | null = null;
  private appliedEnvironment: EnvironmentImage | null = null;
  /** skybox-image's image and its cube (null: the sky shows the light's). */
  private skyboxImage: EnvironmentImage | null = null;
  private skyCube: EnvironmentCube | null = null;
  private appliedSkybox: EnvironmentImage | null = null;
  private readonly uses: GpuUses;
  private readonly context: FrameContext;
  private readonly queue: DrawQueue;
  private readonly shadow: ShadowPass;
  /** Blurs glossy mirrors' reflections (roughness > 0); idle, and free, without one. */
  private readonly gloss: GlossyPass;
  private readonly recursion: MirrorRecursion;
  /** The multisampled target of {@link RendererSettings.samples}, none at 0. */
  private readonly view: TargetHold<ViewTargetKey, ViewTarget>;
  private readonly viewContent = new ViewContent();
  private readonly unsubscribe: () => void;
  private disposed = false;

  /** Whether this renderer made its context's device (and so frees everything on it). */
  private readonly ownsDevice: boolean;

  /**
   * Renders `scene` on `gl`. Renderers on one context share its programs, meshes and shadow
   * maps (every `<planar-mirror>` on a page draws on one context this way).
   */
  constructor(
    gl: WebGL2RenderingContext,
    readonly scene: Scene,
  ) {
    const existing = GLDevice.of(gl);
    this.ownsDevice = existing === undefined;
    const device = existing ?? GLDevice.create(gl);
    this.device = device;
    this.lit = device.cache.shared(LitProgram);
    this.environmentMaps = device.cache.shared(EnvironmentMaps);
    this.uses = new GpuUses(device);
    this.context = new FrameContext(device, this.uses);
    this.queue = new DrawQueue(device, this.uses, this.context, scene, this.settings, this.camera);
    this.shadow = new ShadowPass(device, this.context, this.queue);
    this.gloss = new GlossyPass(device);
    this.recursion = new MirrorRecursion(device, this.context, this.queue, this.gloss, this.settings, this.camera, this.light);
    this.view = new TargetHold(device.cache, createViewTarget);
    // What an object that leaves the scene held on the GPU goes with it.
    this.unsubscribe = scene.subscribe((removed) => {
      if (removed) this.uses.releaseObject(removed);
    });
  }

  /** The last frame's costs. */
  get stats(): Readonly<FrameStats> {
    return this.device.stats;
  }

  /**
   * The image-based light: an equirectangular image (linear RGB, as `loadEnvironmentImage`
   * decodes one), or null (the default) for the built-in studio. A new value is prefiltered
   * by the next {@link Renderer.render} into a cube of the context's GPU cache, keyed by the
   * image: renderers given the same image object share its cube (prefiltered once), each
   * renderer's own image lights only its scene.
   *
   * @throws PlanarMirrorError when the image is larger than the GPU's largest texture (the
   *   value, and the light, before it stay)
   */
  get environment(): EnvironmentImage | null {
    return this.environmentImage;
  }

  set environment(image: EnvironmentImage | null) {
    if (image === this.environmentImage) return;
    this.environmentMaps.check(image);
    this.environmentImage = image;
  }

  /**
   * The sky's own image (the element's skybox-image): the background shows it instead of the
   * light's, in the view and in every mirror; null (the default) shows the light's.
   *
   * @throws PlanarMirrorError when the image is larger than the GPU's largest texture
   */
  get skybox(): EnvironmentImage | null {
    return this.skyboxImage;
  }

  set skybox(image: EnvironmentImage | null) {
    if (image === this.skyboxImage) return;
    this.environmentMaps.check(image);
    this.skyboxImage = image;
  }

  setSize(width: number, height: number): void {
    this.width = Math.max(1, Math.floor(width));
    this.height = Math.max(1, Math.floor(height));
  }

  /** Draws one frame. */
  render(): void {
    if (this.disposed) return;
    if (this.heldMirrors !== this.mirrors) {
      this.uses.keepQuadsOf(this.mirrors);
      this.heldMirrors = this.mirrors;
    }
    const device = this.device;
    const state = device.state;
    const settings = this.settings;
    device.resetStats();
    this.camera.update(this.width / this.height);
    // An ellipse's segments follow its size on screen (one count per frame, for every pass).
    const pixelsPerUnit = (this.camera.projection[5] * this.height) / 2;
    for (let i = 0; i < this.mirrors.length; i++) this.mirrors[i].updateDetail(this.camera.position, pixelsPerUnit);
    // Every object's sphere once: the depth fit, the shadow frustum and every pass read them.
    const frameBounds = this.queue.bounds;
    frameBounds.update(this.scene.objects, bounds);
    this.fitDepthRange();
    this.light.update(casterSphere(casters, this.scene.objects, frameBounds) ?? undefined);
    if (this.environmentCube === null || this.appliedEnvironment !== this.environmentImage) this.takeEnvironment();
    // The programs are the context's: this renderer's light is the one they bind while it draws.
    if (this.appliedSkybox !== this.skyboxImage) this.takeSkybox();
    this.environmentMaps.select(this.environmentCube!, this.skyCube);
    // After the image: its radiance scale is part of the light's intensity.
    this.lit.setLighting(settings.lighting);
    this.lit.setPunctualLights(this.punctualLights);
    this.queue.setPunctualLights(this.punctualLights);

    const shadows = settings.shadows;
    this.context.culling = settings.culling;
    this.context.levelOfDetail = settings.levelOfDetail;
    this.context.beginFrame(this.scene.objects, settings.instancing);
    if (shadows) this.shadow.draw(settings.shadowMapSize, this.light, this.scene.objects);

    const view = this.viewTarget();
    state.viewFramebuffer = view ? view.framebuffer : null;
    state.bindView();
    state.setViewport(0, 0, this.width, this.height);
    state.disableScissor();
    state.apply(CLEAR_PASS);
    passProfile.lap(device.gl, 'clear', this.width * this.height);
    const c = settings.clearColor;
    state.clearAll(c[0], c[1], c[2], c[3]);

    const context = this.context;
    const shadowTarget = this.shadow.target;
    context.shadows = shadows;
    context.shadowMap = shadows && shadowTarget ? shadowTarget.texture : null;
    context.shadowMatrix = this.light.shadowMatrix;
    vec3.copy(context.cameraPosition, this.camera.position);
    this.queue.beginFrame(this.height, shadowTarget ? shadowTarget.size : settings.shadowMapSize, this.width);
    this.recursion.draw(this.mirrors, this.width, this.height);

    state.disableScissor();
    state.setFrontFaceClockwise(false);
    if (view) {
      // The resolve: the frame's corner of the view target into the canvas's.
      passProfile.lap(device.gl, 'resolve', this.width * this.height);
      state.blitFramebuffer(view.framebuffer, null, 0, 0, this.width, this.height, device.gl.COLOR_BUFFER_BIT);
      state.viewFramebuffer = null;
    }
    passProfile.lap(device.gl, null);
  }

  /** Holds the cube of the image given (made on first use), then lets go of the one before. */
  private takeEnvironment(): void {
    const image = this.environmentImage;
    const cube = this.environmentMaps.acquire(image);
    if (this.environmentCube) this.environmentMaps.release(this.appliedEnvironment, this.environmentCube);
    this.environmentCube = cube;
    this.appliedEnvironment = image;
  }

  /** Holds the sky's cube (null: none), then lets go of the one before. */
  private takeSkybox(): void {
    const image = this.skyboxImage;
    const cube = image ? this.environmentMaps.acquire(image) : null;
    if (this.skyCube) this.environmentMaps.release(this.appliedSkybox, this.skyCube);
    this.skyCube = cube;
    this.appliedSkybox = image;
  }

  /**
   * The multisampled target this frame draws into, at least the view's size, or null to draw
   * into the canvas ({@link RendererSettings.samples} 0). Held in the device's cache: renderers
   * of one sample count share it; a count no longer used goes with its last renderer.
   */
  private viewTarget(): ViewTarget | null {
    const samples = Math.min(Math.max(0, Math.floor(this.settings.samples)), this.device.maxSamples);
    const view = this.view.take(samples > 0 ? viewTargetKey(samples) : null);
    view?.reserve(this.width, this.height);
    return view;
  }

  /** Fits the camera's near and far planes to the objects, the mirrors and their images. */
  private fitDepthRange(): void {
    const content = this.viewContent;
    content.clear();
    const objects = this.scene.objects;
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i];
      if (!object.visible) continue;
      if (this.queue.bounds.sphere(i, object, bounds)) content.addSphere(bounds);
      else content.unbounded = true;
    }
    const mirrors = this.mirrors;
    for (let i = 0; i < mirrors.length; i++) content.addMirror(mirrors[i].corners, mirrors[i].plane);
    const camera = this.camera;
    const bounces = this.settings.masking === 'stencil' ? this.settings.recursion : 1;
    fitDepthRange(depthRange, content, camera.position, camera.forward, camera.cornerCos(), bounces);
    camera.setDepthRange(depthRange[0], depthRange[1]);
  }

  /**
   * Lets go of every GPU resource this renderer held (what no other renderer holds is freed)
   * and stops drawing. A renderer that made its context's device frees the device's programs
   * too. Safe to call twice.
   */
  dispose(): void {
    if (this.disposed) return;
    this.disposed = true;
    this.unsubscribe();
    this.uses.releaseAll();
    this.shadow.dispose();
    this.context.dispose();
    this.gloss.dispose();
    this.view.release();
    if (this.environmentCube) this.environmentMaps.release(this.appliedEnvironment, this.environmentCube);
    this.environmentCube = null;
    if (this.skyCube) this.environmentMaps.release(this.appliedSkybox, this.skyCube);
    this.skyCube = null;
    if (this.ownsDevice) this.device.dispose();
  }
}
