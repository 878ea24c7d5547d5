import { mat4, vec3, vec4, type ReadonlyMat4 } from 'gl-matrix';
import { keepsAll } from '../math/plane.js';
import { EnvironmentMaps } from '../gl/environment-maps.js';
import { GLDevice, type FrameStats } from '../gl/gl-device.js';
import type { RenderState } from '../gl/render-state.js';
import { createShadowTarget, DEFAULT_SHADOW_MAP_SIZE, shadowMapKey, type ShadowMapKey, type ShadowTarget } from '../gl/shadow-target.js';
import { TargetHold } from '../gl/target-hold.js';
import { createViewTarget, viewTargetKey, type ViewTarget, type ViewTargetKey } from '../gl/view-target.js';
import type { EnvironmentImage } from '../loaders/load-environment.js';
import { fitDepthRange, ViewContent } from '../math/depth-range.js';
import { frustumPlanes, sphereInFrustum } from '../math/frustum.js';
import { DepthProgram } from '../programs/depth-program.js';
import { LitProgram } from '../programs/lit-program.js';
import { PanelProgram } from '../programs/panel-program.js';
import { SkyProgram } from '../programs/sky-program.js';
import { surfaceShaderApplies } from '../programs/surface-lighting.js';
import { SurfaceProgram } from '../programs/surface-program.js';
import { defaultLighting } from '../scene/lighting.js';
import { MeshObject } from '../scene/mesh-object.js';
import type { Scene } from '../scene/scene.js';
import type { SceneObject } from '../scene/scene-object.js';
import { examineChild, setUpChild } from './child-level.js';
import { DirectionalLight } from './directional-light.js';
import { FrameContext } from './frame-context.js';
import { GlossyPass } from './glossy-pass.js';
import { GpuUses } from './gpu-uses.js';
import type { Mirror } from './mirror.js';
import { OrbitCamera } from './orbit-camera.js';
import {
  BLENDED_PASS,
  BLENDED_UNMASKED_PASS,
  CLEAR_PASS,
  DEPTH_RESET_PASS,
  MASK_PASS,
  OPAQUE_PASS,
  OPAQUE_UNMASKED_PASS,
  PANEL_PASS,
  SHADOW_PASS,
  SKY_PASS,
  SURFACE_PASS,
  SURFACE_UNMASKED_PASS,
} from './pass-states.js';
import { ReflectionLevel } from './reflection-level.js';
import { MAX_RECURSION, type RendererSettings } from './renderer-settings.js';
import { ShadowCache } from './shadow-cache.js';

export { MASKING_MODES, MAX_RECURSION, type MaskingMode, type RendererSettings } from './renderer-settings.js';

const Y_AXIS = vec3.fromValues(0, 1, 0);
const bounds = vec4.create();
const center = vec3.create();
const identity = mat4.create();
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
  private readonly depthProgram: DepthProgram;
  private readonly panels: PanelProgram;
  private readonly surfaces: SurfaceProgram;
  private readonly environmentMaps: EnvironmentMaps;
  private environmentImage: EnvironmentImage | null = null;
  /** The image this renderer last gave the maps (null: the studio, or none given yet). */
  private appliedEnvironment: EnvironmentImage | null = null;
  /** The shadow map of {@link RendererSettings.shadowMapSize}, kept while shadows are off. */
  private readonly shadowTarget: TargetHold<ShadowMapKey, ShadowTarget>;
  /** The multisampled target of {@link RendererSettings.samples}, none at 0. */
  private readonly view: TargetHold<ViewTargetKey, ViewTarget>;
  private readonly shadowCache = new ShadowCache();
  /** Blurs glossy mirrors' reflections (roughness > 0); idle, and free, without one. */
  private readonly gloss: GlossyPass;
  private readonly uses: GpuUses;
  private readonly context: FrameContext;
  private readonly levels: ReflectionLevel[] = [];
  private readonly viewContent = new ViewContent();
  private readonly unsubscribe: () => void;
  /** The see-through objects of the level being drawn, and their squared distances to the eye (reused). */
  private readonly blended: SceneObject[] = [];
  private blendedDistance: Float64Array = new Float64Array(16);
  private blendedRadius: Float64Array = new Float64Array(16);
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
    this.depthProgram = device.cache.shared(DepthProgram);
    this.panels = device.cache.shared(PanelProgram);
    this.surfaces = device.cache.shared(SurfaceProgram);
    this.environmentMaps = device.cache.shared(EnvironmentMaps);
    this.uses = new GpuUses(device);
    this.gloss = new GlossyPass(device);
    this.context = new FrameContext(device, this.uses);
    this.shadowTarget = new TargetHold(device.cache, createShadowTarget);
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
    if (shadows) this.renderShadowMap();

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
    const shadowTarget = this.shadowTarget.target;
    context.shadowMap = shadows && shadowTarget ? shadowTarget.texture : null;
    context.shadowMatrix = this.light.shadowMatrix;
    vec3.copy(context.cameraPosition, this.camera.position);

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
    this.shadowTarget.release();
    this.gloss.dispose();
    this.view.release();
    if (this.ownsDevice) this.device.dispose();
  }

  private renderShadowMap(): void {
    const size = this.settings.shadowMapSize;
    // One map per size per device: renderers draw in turn, so each can reuse it. The map of
    // the old size goes when no renderer uses it.
    const target = this.shadowTarget.take(shadowMapKey(size));
    this.lit.setShadowMapSize(size);
    // A paused scene seen from a moving camera keeps last frame's map: same light, same casters.
    if (!this.shadowCache.record(this.light.viewProjection, this.scene.objects) && target.drawnBy === this) return;
    target.drawnBy = this;
    this.device.stats.shadowPasses++;
    const state = this.device.state;
    state.bindFramebuffer(target.framebuffer);
    state.setViewport(0, 0, size, size);
    state.disableScissor();
    state.setFrontFaceClockwise(false);
    state.apply(SHADOW_PASS);
    state.clearDepth();
    const context = this.context;
    context.beginPass('shadow', 0, this.light.viewProjection, identity);
    const objects = this.scene.objects;
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i];
      if (object.visible && object.castsShadow) this.drawObject(object);
    }
  }

  /**
   * Draws one object in the current pass. An object other than a MeshObject may use raw GL: it
   * gets no vertex array bound (so its buffer bindings cannot land in one of ours), and the
   * state cache forgets what it knew afterwards (DrawContext's rules).
   */
  private drawObject(object: SceneObject): void {
    const context = this.context;
    const foreign = !(object instanceof MeshObject);
    this.uses.hold(object);
    context.object = object;
    if (foreign) this.device.state.bindVertexArray(null);
    try {
      object.draw(context);
    } finally {
      context.object = null;
      if (foreign) this.device.state.reset();
    }
  }

  /** Draws the scene at recursion `depth` and, through each visible mirror, the next level. */
  private renderLevel(depth: number): void {
    const level = this.levels[depth];
    const child = this.levels[depth + 1];
    const stats = this.device.stats;
    this.beginLevel(depth);
    this.drawObjects(depth, OPAQUE_PASS);
    if (this.settings.sky) this.drawSky(depth);
    const mirrors = this.mirrors;
    for (let i = 0; i < mirrors.length; i++) {
      const mirror = mirrors[i];
      if (mirror === level.mirror) continue;
      const visibility = examineChild(child, level, mirror, this.camera, this.width, this.height);
      if (visibility !== 'front') stats.mirrorsCulled++;
      if (visibility === 'culled') continue;
      if (visibility === 'back' || depth >= this.settings.recursion) {
        this.setScissor(level.rect);
        if (visibility === 'front' && keepsAll(level.discardPlane)) this.drawLimitPanel(depth, mirror);
        else this.drawPanel(depth, mirror);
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
      this.drawQuadDepthOnly(depth, mirror, MASK_PASS, depth);
      this.drawQuadDepthOnly(depth, mirror, DEPTH_RESET_PASS, depth + 1);
      stats.reflectionPasses++;
      this.renderLevel(depth + 1);
      // A rough mirror: its reflection blurred inside its pixels, before the surface covers it.
      if (mirror.roughness > 0) this.gloss.draw(child, mirror, this.camera, this.width, this.height, depth + 1);
      // Step 5: blend the surface over the reflection and give the pixels back to this level.
      this.beginLevel(depth);
      this.setScissor(child.rect);
      this.drawSurface(mirror, SURFACE_PASS, depth + 1);
    }
  }

  /** The environment behind what level `depth` drew, inside its mirror (background="environment"). */
  private drawSky(depth: number): void {
    const level = this.levels[depth];
    this.device.state.apply(SKY_PASS, depth);
    this.device.cache.shared(SkyProgram).draw(level.viewProjection, level.reflection, this.context.cameraPosition, this.settings.lighting);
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
      this.drawObjects(1, OPAQUE_UNMASKED_PASS);
    }
    this.device.state.disableScissor();
    this.device.state.apply(CLEAR_PASS);
    this.device.state.clearDepth();
    this.beginLevel(0);
    this.drawObjects(0, OPAQUE_UNMASKED_PASS);
    for (let i = 0; i < mirrors.length; i++) this.drawSurface(mirrors[i], SURFACE_UNMASKED_PASS, 0);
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

  /** Draws every visible object that survives frustum culling at level `depth`. */
  private drawObjects(depth: number, pass: RenderState): void {
    const level = this.levels[depth];
    const objects = this.scene.objects;
    const stats = this.device.stats;
    const eye = this.context.cameraPosition;
    this.blended.length = 0;
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i];
      if (!object.visible) continue;
      let pixelRadius = Infinity;
      if (object.getBoundingSphere(bounds)) {
        vec3.set(center, bounds[0], bounds[1], bounds[2]);
        vec3.transformMat4(center, center, level.reflection);
        if (!sphereInFrustum(level.frustum, center, bounds[3])) {
          stats.objectsCulled++;
          continue;
        }
        pixelRadius = this.projectedRadius(level.viewProjection, center, bounds[3]);
      }
      if (object instanceof MeshObject && object.material.alphaMode === 'blend') {
        // Drawn after the opaque ones; unbounded ones (none are MeshObjects) never get here.
        this.queueBlended(object, vec3.squaredDistance(center, eye), pixelRadius);
        continue;
      }
      this.context.pixelRadius = pixelRadius;
      // Objects may bind programs; the pass's fixed-function state is re-applied per object.
      this.device.state.apply(pass, depth);
      this.drawObject(object);
    }
    const blendedPass = pass === OPAQUE_PASS ? BLENDED_PASS : BLENDED_UNMASKED_PASS;
    sortFarthestFirst(this.blended, this.blendedDistance, this.blendedRadius);
    for (let i = 0; i < this.blended.length; i++) {
      this.context.pixelRadius = this.blendedRadius[i];
      this.device.state.apply(blendedPass, depth);
      this.drawObject(this.blended[i]);
    }
    this.blended.length = 0;
  }

  /** Adds a see-through object to this level's list (storage grows, then is reused). */
  private queueBlended(object: SceneObject, distance: number, pixelRadius: number): void {
    const n = this.blended.length;
    if (n >= this.blendedDistance.length) {
      this.blendedDistance = grown(this.blendedDistance);
      this.blendedRadius = grown(this.blendedRadius);
    }
    this.blended.push(object);
    this.blendedDistance[n] = distance;
    this.blendedRadius[n] = pixelRadius;
  }

  /**
   * The on-screen radius in pixels of a rendered-space sphere (Infinity when the eye is within
   * a radius of it). Uses clip w, which the oblique near plane leaves alone, and the distance
   * to the sphere's near side, so it errs large.
   */
  private projectedRadius(viewProjection: ReadonlyMat4, c: vec3, radius: number): number {
    const m = viewProjection;
    const w = m[3] * c[0] + m[7] * c[1] + m[11] * c[2] + m[15];
    if (!(w > radius)) return Infinity;
    return (radius * Math.abs(this.camera.projection[5]) * this.height) / (2 * (w - radius));
  }

  /**
   * The mirror's quad, flat, at level `depth` (stencil tagging; depth and colour reset), cut
   * at the level's discard plane as every other draw of the level is.
   */
  private drawQuadDepthOnly(depth: number, mirror: Mirror, pass: RenderState, stencilRef: number): void {
    const level = this.levels[depth];
    const program = this.depthProgram;
    this.device.state.apply(pass, stencilRef);
    program.bind(level.viewProjection, level.discardPlane);
    program.setModel(level.reflection);
    program.setColor(this.settings.clearColor);
    this.uses.quad(mirror).draw();
  }

  /**
   * The mirror's lit surface, blended with `opacity` (its material's, or 1 for a panel), at
   * the context's current level: by the surface program, which shades it as the lit one does
   * for less, where it applies (no discard plane, a lit material), else by the lit program.
   */
  private drawSurface(mirror: Mirror, pass: RenderState, stencilRef: number, opacity = mirror.material.opacity): void {
    const context = this.context;
    const material = mirror.material;
    this.device.state.apply(pass, stencilRef);
    if (surfaceShaderApplies(material, context.clipPlane)) {
      const shadowTarget = this.shadowTarget.target;
      const mapSize = shadowTarget ? shadowTarget.size : this.settings.shadowMapSize;
      this.surfaces.draw(this.uses.quad(mirror), context, mirror.plane, material, opacity, material.fresnel, this.settings.lighting, mapSize);
      return;
    }
    this.lit.bindPass(context);
    this.lit.setDraw(identity, material, material.fresnel ? 'fresnel' : 'film', null, false, opacity);
    this.uses.quad(mirror).draw();
  }

  /**
   * A mirror past the recursion limit, inside a reflection: a cheap lit panel (PanelProgram).
   * Only where the pass has no discard plane, which that program does not honour; elsewhere
   * {@link drawPanel} stands in.
   */
  private drawLimitPanel(depth: number, mirror: Mirror): void {
    const level = this.levels[depth];
    const context = this.context;
    this.device.state.apply(PANEL_PASS, depth);
    // The next level's plane is the mirror's in this level's rendered space (examineChild), its
    // normal towards the eye since the mirror was seen from the front.
    this.panels.draw(this.uses.quad(mirror), level, this.levels[depth + 1].plane, mirror.material.color, this.settings.lighting, context.shadowMatrix, context.shadowMap);
  }

  /**
   * A mirror drawn as an opaque lit panel with the full lit shader (its surface at opacity 1):
   * seen from behind, or past the recursion limit in a pass with a discard plane.
   */
  private drawPanel(depth: number, mirror: Mirror): void {
    this.drawSurface(mirror, PANEL_PASS, depth, 1);
  }
}

/** Twice the length, the values kept. */
function grown(values: Float64Array): Float64Array {
  const out = new Float64Array(values.length * 2);
  out.set(values);
  return out;
}

/**
 * Sorts `objects` by `distance`, largest first, carrying `radius` along: an insertion sort, in
 * place (no allocation; the lists are short, and nearly sorted from frame to frame).
 */
function sortFarthestFirst(objects: SceneObject[], distance: Float64Array, radius: Float64Array): void {
  for (let i = 1; i < objects.length; i++) {
    const object = objects[i];
    const d = distance[i];
    const r = radius[i];
    let j = i - 1;
    while (j >= 0 && distance[j] < d) {
      objects[j + 1] = objects[j];
      distance[j + 1] = distance[j];
      radius[j + 1] = radius[j];
      j--;
    }
    objects[j + 1] = object;
    distance[j + 1] = d;
    radius[j + 1] = r;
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
