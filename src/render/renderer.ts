import { mat4, vec3, vec4, type ReadonlyMat4 } from 'gl-matrix';
import { keepsAll } from '../math/plane.js';
import { EnvironmentMaps } from '../gl/environment-maps.js';
import { GLDevice, type FrameStats } from '../gl/gl-device.js';
import { DEFAULT_SHADOW_MAP_SIZE } from '../gl/shadow-target.js';
import { TargetHold } from '../gl/target-hold.js';
import { createViewTarget, viewTargetKey, type ViewTarget, type ViewTargetKey } from '../gl/view-target.js';
import type { EnvironmentImage } from '../loaders/load-environment.js';
import { fitDepthRange, ViewContent } from '../math/depth-range.js';
import { frustumPlanes } from '../math/frustum.js';
import { LitProgram } from '../programs/lit-program.js';
import { defaultLighting } from '../scene/lighting.js';
import type { Scene } from '../scene/scene.js';
import { examineChild, setUpChild } from './child-level.js';
import { DirectionalLight } from './directional-light.js';
import { DrawQueue } from './draw-queue.js';
import { FrameContext } from './frame-context.js';
import { GlossyPass } from './glossy-pass.js';
import { GpuUses } from './gpu-uses.js';
import type { Mirror } from './mirror.js';
import { OrbitCamera } from './orbit-camera.js';
import {
  CLEAR_PASS,
  DEPTH_RESET_PASS,
  MASK_PASS,
  OPAQUE_PASS,
  OPAQUE_UNMASKED_PASS,
  SURFACE_PASS,
  SURFACE_UNMASKED_PASS,
} from './pass-states.js';
import { ReflectionLevel } from './reflection-level.js';
import { MAX_RECURSION, type RendererSettings } from './renderer-settings.js';
import { ShadowPass } from './shadow-pass.js';

export { MASKING_MODES, MAX_RECURSION, type MaskingMode, type RendererSettings } from './renderer-settings.js';

const Y_AXIS = vec3.fromValues(0, 1, 0);
const bounds = vec4.create();
const depthRange = new Float64Array(2);

/**
 * Draws a scene with planar mirrors into the default framebuffer of one WebGL2 context:
 * the shadow pass, the main pass, and per visible mirror the stencil mask, the depth reset,
 * the reflected scene (recursively) and the blended surface (TECHNIQUE.md, stages 1-4).
 */
export class Renderer {
  readonly camera = new OrbitCamera();
  readonly light = new DirectionalLight();
  readonly settings: RendererSettings = {
    masking: 'stencil',
    recursion: 1,
    shadows: true,
    shadowMapSize: DEFAULT_SHADOW_MAP_SIZE,
    clearColor: [0, 0, 0, 0],
    sky: false,
    lighting: defaultLighting(),
    scissor: true,
    samples: 0,
  };
  width = 1;
  height = 1;

  /** The mirrors drawn, in order; a mirror left out of a new list frees its surface on the GPU. */
  mirrors: readonly Mirror[] = [];

  private readonly device: GLDevice;
  /** The list whose removed mirrors' quads were last let go of. */
  private heldMirrors: readonly Mirror[] = [];
  private readonly lit: LitProgram;
  private readonly environmentMaps: EnvironmentMaps;
  private environmentImage: EnvironmentImage | null = null;
  /** The image this renderer last gave the maps (null: the studio, or none given yet). */
  private appliedEnvironment: EnvironmentImage | null = null;
  /** The multisampled target of {@link RendererSettings.samples}, none at 0. */
  private readonly view: TargetHold<ViewTargetKey, ViewTarget>;
  /** Blurs glossy mirrors' reflections (roughness > 0); idle, and free, without one. */
  private readonly gloss: GlossyPass;
  private readonly uses: GpuUses;
  private readonly context: FrameContext;
  private readonly queue: DrawQueue;
  private readonly shadow: ShadowPass;
  private readonly levels: ReflectionLevel[] = [];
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
    this.gloss = new GlossyPass(device);
    this.context = new FrameContext(device, this.uses);
    this.queue = new DrawQueue(device, this.uses, this.context, scene, this.settings, this.camera);
    this.shadow = new ShadowPass(device, this.context, this.queue);
    this.view = new TargetHold(device.cache, createViewTarget);
    // What an object that leaves the scene held on the GPU goes with it.
    this.unsubscribe = scene.subscribe((removed) => {
      if (removed) this.uses.releaseObject(removed);
    });
    // Levels 0..MAX_RECURSION are drawn; one more receives the examination of the mirrors seen
    // at the deepest level (drawn there as panels).
    for (let i = 0; i <= MAX_RECURSION + 1; i++) this.levels.push(new ReflectionLevel());
  }

  /** The last frame's costs. */
  get stats(): Readonly<FrameStats> {
    return this.device.stats;
  }

  /**
   * The image-based light: an equirectangular image (linear RGB, as `loadEnvironmentImage`
   * decodes one), or null (the default) for the built-in studio. A new value is prefiltered
   * into the context's environment maps by the next {@link Renderer.render}. The maps are one
   * per context: renderers that share a context share them, and the last to give them a new
   * image wins.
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
    const gl = device.gl;
    device.resetStats();
    this.camera.update(this.width / this.height);
    // An ellipse's segments follow its size on screen (one count per frame, for every pass).
    const pixelsPerUnit = (this.camera.projection[5] * this.height) / 2;
    for (let i = 0; i < this.mirrors.length; i++) this.mirrors[i].updateDetail(this.camera.position, pixelsPerUnit);
    this.fitDepthRange();
    this.light.update();
    this.lit.setLighting(this.settings.lighting);
    if (this.appliedEnvironment !== this.environmentImage) {
      this.appliedEnvironment = this.environmentImage;
      this.environmentMaps.setImage(this.environmentImage);
    }

    const shadows = this.settings.shadows;
    if (shadows) this.shadow.draw(this.settings.shadowMapSize, this.light, this.scene.objects);

    const view = this.viewTarget();
    state.viewFramebuffer = view ? view.framebuffer : null;
    state.bindView();
    state.setViewport(0, 0, this.width, this.height);
    state.disableScissor();
    state.apply(CLEAR_PASS);
    const c = this.settings.clearColor;
    state.clearAll(c[0], c[1], c[2], c[3]);

    const context = this.context;
    context.shadows = shadows;
    const shadowTarget = this.shadow.target;
    context.shadowMap = shadows && shadowTarget ? shadowTarget.texture : null;
    context.shadowMatrix = this.light.shadowMatrix;
    vec3.copy(context.cameraPosition, this.camera.position);
    this.queue.beginFrame(this.height, shadowTarget ? shadowTarget.size : this.settings.shadowMapSize);

    const root = this.levels[0];
    mat4.identity(root.reflection);
    mat4.copy(root.projection, this.camera.projection);
    mat4.multiply(root.viewProjection, this.camera.projection, this.camera.view);
    vec4.set(root.keptPlane, 0, 0, 0, 1);
    vec4.set(root.discardPlane, 0, 0, 0, 1);
    frustumPlanes(root.frustum, root.viewProjection);
    root.rect[0] = 0;
    root.rect[1] = 0;
    root.rect[2] = this.width;
    root.rect[3] = this.height;
    root.mirror = null;

    if (this.settings.masking === 'stencil') this.renderLevel(0);
    else this.renderUnmasked();
    state.disableScissor();
    state.setFrontFaceClockwise(false);
    if (view) {
      // The resolve: the frame's corner of the view target into the canvas's.
      state.blitFramebuffer(view.framebuffer, null, 0, 0, this.width, this.height, gl.COLOR_BUFFER_BIT);
      state.viewFramebuffer = null;
    }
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
      if (object.getBoundingSphere(bounds)) content.addSphere(bounds);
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
    this.gloss.dispose();
    this.view.release();
    if (this.ownsDevice) this.device.dispose();
  }

  /** Draws the scene at recursion `depth` and, through each visible mirror, the next level. */
  private renderLevel(depth: number): void {
    const level = this.levels[depth];
    const child = this.levels[depth + 1];
    const stats = this.device.stats;
    this.beginLevel(depth);
    this.queue.drawObjects(level, depth, OPAQUE_PASS);
    if (this.settings.sky) this.queue.drawSky(level, depth);
    const mirrors = this.mirrors;
    for (let i = 0; i < mirrors.length; i++) {
      const mirror = mirrors[i];
      if (mirror === level.mirror) continue;
      const visibility = examineChild(child, level, mirror, this.camera, this.width, this.height);
      if (visibility !== 'front') stats.mirrorsCulled++;
      if (visibility === 'culled') continue;
      if (visibility === 'back' || depth >= this.settings.recursion) {
        this.setScissor(level.rect);
        // The child's plane is the mirror's in this level's rendered space (examineChild), its
        // normal towards the eye since the mirror was seen from the front.
        if (visibility === 'front' && keepsAll(level.discardPlane)) this.queue.drawLimitPanel(level, depth, mirror, child.plane);
        else this.queue.drawPanel(mirror, depth);
        continue;
      }
      if (!this.settings.scissor) child.rect.set(this.levels[0].rect);
      if (!setUpChild(child, level, mirror, this.camera, this.width, this.height)) {
        stats.mirrorsCulled++;
        continue;
      }
      // Every pass of this mirror is scissored to its screen rectangle.
      this.setScissor(child.rect);
      // Step 2: tag the mirror's visible pixels; step 3: reset their depth to far.
      this.queue.drawQuadDepthOnly(level, mirror, MASK_PASS, depth);
      this.queue.drawQuadDepthOnly(level, mirror, DEPTH_RESET_PASS, depth + 1);
      stats.reflectionPasses++;
      this.renderLevel(depth + 1);
      // A rough mirror: its reflection blurred inside its pixels, before the surface covers it.
      if (mirror.roughness > 0) this.gloss.draw(child, mirror, this.camera, this.width, this.height, depth + 1);
      // Step 5: blend the surface over the reflection and give the pixels back to this level.
      this.beginLevel(depth);
      this.setScissor(child.rect);
      this.queue.drawSurface(mirror, SURFACE_PASS, depth + 1);
    }
  }

  /** Without the stencil mask (the method's stage 2): reflections first, wherever they project. */
  private renderUnmasked(): void {
    const mirrors = this.mirrors;
    const root = this.levels[0];
    const child = this.levels[1];
    for (let i = 0; i < mirrors.length; i++) {
      const mirror = mirrors[i];
      if (examineChild(child, root, mirror, this.camera, this.width, this.height) !== 'front') continue;
      // Unmasked, the reflection lands wherever it projects (the artefact this mode shows).
      child.rect.set(root.rect);
      if (!setUpChild(child, root, mirror, this.camera, this.width, this.height)) continue;
      this.device.stats.reflectionPasses++;
      this.beginLevel(1);
      this.queue.drawObjects(child, 1, OPAQUE_UNMASKED_PASS);
    }
    this.device.state.disableScissor();
    this.device.state.apply(CLEAR_PASS);
    this.device.state.clearDepth();
    this.beginLevel(0);
    this.queue.drawObjects(root, 0, OPAQUE_UNMASKED_PASS);
    for (let i = 0; i < mirrors.length; i++) this.queue.drawSurface(mirrors[i], SURFACE_UNMASKED_PASS, 0);
  }

  /** Points the draw context at level `depth` and sets its winding and scissor. */
  private beginLevel(depth: number): void {
    const level = this.levels[depth];
    const context = this.context;
    transformDirection(level.lightDirection, this.light.direction, level.reflection);
    transformDirection(level.up, Y_AXIS, level.reflection);
    context.beginPass('color', depth, level.viewProjection, level.reflection);
    context.clipPlane = level.discardPlane;
    vec3.copy(context.lightDirection, level.lightDirection);
    vec3.copy(context.up, level.up);
    // Each reflection flips the winding: an odd number of them makes front faces clockwise.
    this.device.state.setFrontFaceClockwise((depth & 1) === 1);
    this.setScissor(level.rect);
  }

  /** Scissors to `rect`, or to the whole view when {@link RendererSettings.scissor} is off. */
  private setScissor(rect: Int32Array): void {
    const r = this.settings.scissor ? rect : this.levels[0].rect;
    this.device.state.setScissor(r[0], r[1], r[2], r[3]);
  }
}

/** `out = linear part of m applied to v` (a direction: no translation). */
function transformDirection(out: vec3, v: vec3, m: ReadonlyMat4): vec3 {
  const x = v[0];
  const y = v[1];
  const z = v[2];
  out[0] = m[0] * x + m[4] * y + m[8] * z;
  out[1] = m[1] * x + m[5] * y + m[9] * z;
  out[2] = m[2] * x + m[6] * y + m[10] * z;
  return out;
}
