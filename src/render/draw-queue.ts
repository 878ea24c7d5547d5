import { mat4, vec3, vec4, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { SceneCopy } from '../gl/scene-copy.js';
import type { RenderState } from '../gl/render-state.js';
import { sphereInFrustum } from '../math/frustum.js';
import { pixelScale, projectedRadius } from '../math/projected-radius.js';
import { DepthProgram } from '../programs/depth-program.js';
import { LitProgram } from '../programs/lit-program.js';
import { PanelProgram } from '../programs/panel-program.js';
import { SkyProgram } from '../programs/sky-program.js';
import { surfaceShaderApplies } from '../programs/surface-lighting.js';
import { SurfaceProgram } from '../programs/surface-program.js';
import type { PunctualLightSet } from '../scene/punctual-lights.js';
import { MeshObject } from '../scene/mesh-object.js';
import type { Scene } from '../scene/scene.js';
import type { SceneObject } from '../scene/scene-object.js';
import { BlendedList } from './blended-list.js';
import { FrameBounds } from './frame-bounds.js';
import type { FrameContext } from './frame-context.js';
import type { GpuUses } from './gpu-uses.js';
import type { Mirror } from './mirror.js';
import { BLENDED_PASS, BLENDED_UNMASKED_PASS, OPAQUE_PASS, PANEL_PASS, SKY_PASS } from './pass-states.js';
import type { ReflectionLevel } from './reflection-level.js';
import type { RendererSettings } from './renderer-settings.js';

const bounds = vec4.create();
const center = vec3.create();
const identity = mat4.create();

/** What the queue needs of the camera (an OrbitCamera after its update). */
export interface QueueCamera {
  readonly projection: ReadonlyMat4;
}

/**
 * What one recursion level draws, and how: the scene's visible objects that survive frustum
 * culling, the opaque ones in scene order, then the see-through ones far to near; the mirror
 * quads of the stencil passes; a mirror's blended surface; and the panel a mirror becomes
 * when seen from behind or past the recursion limit. Every draw goes through the renderer's
 * one {@link FrameContext}, pointed at the level by the recursion; nothing is allocated per
 * frame. The shadow pass draws its casters with {@link drawObject} too.
 */
export class DrawQueue {
  private readonly lit: LitProgram;
  private readonly depthProgram: DepthProgram;
  private readonly panels: PanelProgram;
  private readonly surfaces: SurfaceProgram;
  private readonly blended = new BlendedList();
  /** Each object's world sphere this frame (the renderer updates it first; the shadow pass reads it too). */
  readonly bounds = new FrameBounds();
  /** The view's height in pixels (for on-screen radii), set by {@link beginFrame}. */
  private height = 1;
  /** The view's width in pixels (the transmission's copy), set by {@link beginFrame}. */
  private width = 1;
  /** The size of the shadow map the surfaces are shadowed with, set by {@link beginFrame}. */
  private shadowMapSize = 1;

  constructor(
    private readonly device: GLDevice,
    private readonly uses: GpuUses,
    private readonly context: FrameContext,
    private readonly scene: Scene,
    private readonly settings: RendererSettings,
    private readonly camera: QueueCamera,
  ) {
    this.lit = device.cache.shared(LitProgram);
    this.depthProgram = device.cache.shared(DepthProgram);
    this.panels = device.cache.shared(PanelProgram);
    this.surfaces = device.cache.shared(SurfaceProgram);
  }

  /** The frame's punctual lights, for the mirrors' surfaces and limit panels (the lit program takes them from the renderer). */
  setPunctualLights(lights: PunctualLightSet): void {
    this.surfaces.setPunctualLights(lights);
    this.panels.setPunctualLights(lights);
  }

  /** The frame's view height in pixels, the size of the shadow map its surfaces sample, and the view's width. */
  beginFrame(height: number, shadowMapSize: number, width = 1): void {
    this.height = height;
    this.width = width;
    this.context.pixelScale = pixelScale(this.camera.projection[5], height);
    this.shadowMapSize = shadowMapSize;
  }

  /**
   * Draws one object in the current pass. An object other than a MeshObject may use raw GL: it
   * gets no vertex array bound (so its buffer bindings cannot land in one of ours), and the
   * state cache forgets what it knew afterwards (DrawContext's rules); what was gathered before
   * it is drawn first (a MeshObject's draw flushes it too). Plain MeshObjects are gathered
   * instead ({@link gatherOrDraw}).
   */
  drawObject(object: SceneObject): void {
    const context = this.context;
    const foreign = !(object instanceof MeshObject);
    this.uses.hold(object);
    if (foreign) {
      context.drawGathered();
      this.device.state.bindVertexArray(null);
    }
    context.object = object;
    try {
      object.draw(context);
    } finally {
      context.object = null;
      if (foreign) this.device.state.reset();
    }
  }

  /**
   * Gathers the draw of `object`, the scene's `slot`-th, with the equal ones of the pass when
   * the frame's copy table admits it (a plain MeshObject, RendererSettings.instancing: call
   * {@link drawGathered} after the pass's objects), else draws it now in `pass`.
   */
  gatherOrDraw(slot: number, object: SceneObject, pixelRadius: number, pass: RenderState, depth: number): void {
    // The common case first: a plain MeshObject's draw is gathered here, not asked of it.
    if (object instanceof MeshObject && this.context.gatherObject(slot, object, pixelRadius)) return;
    this.context.pixelRadius = pixelRadius;
    // Objects may bind programs; the pass's fixed-function state is re-applied per object.
    this.device.state.apply(pass, depth);
    this.drawObject(object);
  }

  /** Draws what {@link drawObject} gathered, in `pass` (at stencil reference `depth`). */
  drawGathered(pass: RenderState, depth: number): void {
    this.device.state.apply(pass, depth);
    this.context.drawGathered();
  }

  /**
   * Draws every visible object that survives frustum culling at `level` (recursion `depth`):
   * the opaque ones in `pass`, then the see-through ones far to near in its blended twin.
   */
  drawObjects(level: ReflectionLevel, depth: number, pass: RenderState): void {
    const objects = this.scene.objects;
    const stats = this.device.stats;
    const eye = this.context.cameraPosition;
    const blended = this.blended;
    blended.clear();
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i];
      if (!object.visible) continue;
      let pixelRadius = Infinity;
      if (this.bounds.sphere(i, object, bounds)) {
        vec3.set(center, bounds[0], bounds[1], bounds[2]);
        vec3.transformMat4(center, center, level.reflection);
        if (this.settings.culling && !sphereInFrustum(level.frustum, center, bounds[3])) {
          stats.objectsCulled++;
          continue;
        }
        pixelRadius = projectedRadius(level.viewProjection, center, bounds[3], this.context.pixelScale);
      }
      if (object instanceof MeshObject && object.material.alphaMode === 'blend') {
        // Drawn after the opaque ones; unbounded ones (none are MeshObjects) never get here.
        blended.add(object, vec3.squaredDistance(center, eye), pixelRadius);
        continue;
      }
      this.gatherOrDraw(i, object, pixelRadius, pass, depth);
    }
    this.drawGathered(pass, depth);
    const blendedPass = pass === OPAQUE_PASS ? BLENDED_PASS : BLENDED_UNMASKED_PASS;
    blended.sortFarthestFirst();
    for (let i = 0; i < blended.length; i++) {
      this.context.pixelRadius = blended.pixelRadius(i);
      this.device.state.apply(blendedPass, depth);
      this.drawObject(blended.object(i));
    }
    blended.clear();
  }

  /** Whether recursion `depth` held back transmissive draws (then {@link drawTransmissive} them). */
  hasTransmissive(depth: number): boolean {
    return this.context.transmissive[depth].length > 0;
  }

  /**
   * The transmissive draws that recursion `depth` held back (FrameContext), after everything
   * else of its level: the drawing buffer is copied as it stands (the level's opaque objects,
   * sky and mirrors, inside the level's scissor), then each is drawn in `pass` over it, reading
   * the copy. The context must be pointed at the level.
   */
  drawTransmissive(depth: number, pass: RenderState): void {
    const context = this.context;
    const list = context.transmissive[depth];
    if (list.length === 0) return;
    const state = this.device.state;
    this.device.cache.shared(SceneCopy).capture(state.viewFramebuffer, this.width, this.height);
    context.deferring = false;
    try {
      for (let i = 0; i < list.length; i++) {
        const object = list.object(i);
        state.apply(pass, depth);
        context.object = object;
        context.pixelRadius = list.pixelRadius(i);
        context.drawMesh(list.mesh(i), list.model(i), list.material(i), list.deformation(i), list.instances(i));
      }
    } finally {
      context.object = null;
      context.deferring = true;
      list.clear();
    }
  }

  /** The environment behind what `level` drew, inside its mirror (background="environment"). */
  drawSky(level: ReflectionLevel, depth: number): void {
    this.device.state.apply(SKY_PASS, depth);
    this.device.cache.shared(SkyProgram).draw(level.viewProjection, level.reflection, this.context.cameraPosition, this.settings.lighting, this.settings.groundProjection);
  }

  /**
   * The mirror's quad, flat, at `level` (stencil tagging; depth and colour reset), cut at the
   * level's discard plane as every other draw of the level is.
   */
  drawQuadDepthOnly(level: ReflectionLevel, mirror: Mirror, pass: RenderState, stencilRef: number): void {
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
  drawSurface(mirror: Mirror, pass: RenderState, stencilRef: number, opacity = mirror.material.opacity): void {
    const context = this.context;
    const material = mirror.material;
    this.device.state.apply(pass, stencilRef);
    if (surfaceShaderApplies(material, context.clipPlane)) {
      this.surfaces.draw(this.uses.quad(mirror), context, mirror.plane, material, opacity, material.fresnel, this.settings.lighting, this.shadowMapSize);
      return;
    }
    if (!this.lit.bindPass(context)) return;
    this.lit.setDraw(identity, material, material.fresnel ? 'fresnel' : 'film', null, false, opacity);
    this.uses.quad(mirror).draw();
  }

  /**
   * A mirror drawn as an opaque lit panel with the full lit shader (its surface at opacity 1):
   * seen from behind, or past the recursion limit in a pass with a discard plane.
   */
  drawPanel(mirror: Mirror, depth: number): void {
    this.drawSurface(mirror, PANEL_PASS, depth, 1);
  }

  /**
   * A mirror past the recursion limit, inside a reflection: a cheap lit panel (PanelProgram).
   * Only where the pass has no discard plane, which that program does not honour; elsewhere
   * {@link drawPanel} stands in.
   *
   * @param normal the mirror's normal in `level`'s rendered space, towards the eye (a plane's
   *   a, b, c, d will do: only its normal is used)
   */
  drawLimitPanel(level: ReflectionLevel, depth: number, mirror: Mirror, normal: ReadonlyVec3): void {
    const context = this.context;
    this.device.state.apply(PANEL_PASS, depth);
    this.panels.draw(this.uses.quad(mirror), level, normal, mirror.material.color, this.settings.lighting, context.shadowMatrix, context.shadowMap);
  }
}
