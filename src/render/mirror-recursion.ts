import { mat4, vec3, vec4, type ReadonlyMat4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { frustumPlanes } from '../math/frustum.js';
import { keepsAll } from '../math/plane.js';
import { examineChild, setUpChild } from './child-level.js';
import type { DirectionalLight } from './directional-light.js';
import type { DrawQueue } from './draw-queue.js';
import type { FrameContext } from './frame-context.js';
import type { GlossyPass } from './glossy-pass.js';
import type { Mirror } from './mirror.js';
import type { OrbitCamera } from './orbit-camera.js';
import { CLEAR_PASS, DEPTH_RESET_PASS, MASK_PASS, OPAQUE_PASS, OPAQUE_UNMASKED_PASS, SURFACE_PASS, SURFACE_UNMASKED_PASS } from './pass-states.js';
import { passProfile, type ProfiledPass } from './pass-profile.js';
import { ReflectionLevel } from './reflection-level.js';
import { MAX_RECURSION, type RendererSettings } from './renderer-settings.js';

const Y_AXIS = vec3.fromValues(0, 1, 0);

/**
 * The frame's colour passes: the scene from the camera and, through each visible mirror, the
 * scene it reflects, recursively (TECHNIQUE.md, stages 3-4 and "mirrors seeing mirrors"): per
 * mirror the stencil mask, the depth reset, the next level, the gloss blur of a rough mirror
 * and the blended surface that gives the pixels back. With masking "none", the method's
 * stage 2 instead: one bounce, wherever it projects. Each level's matrices, planes and scissor
 * live in a {@link ReflectionLevel} allocated once; the drawing is the {@link DrawQueue}'s.
 */
export class MirrorRecursion {
  private readonly levels: ReflectionLevel[] = [];
  /** The frame's mirrors and view size, set by {@link draw}. */
  private mirrors: readonly Mirror[] = [];
  private width = 1;
  private height = 1;

  constructor(
    private readonly device: GLDevice,
    private readonly context: FrameContext,
    private readonly queue: DrawQueue,
    private readonly gloss: GlossyPass,
    private readonly settings: RendererSettings,
    private readonly camera: OrbitCamera,
    private readonly light: DirectionalLight,
  ) {
    // Levels 0..MAX_RECURSION are drawn; one more receives the examination of the mirrors seen
    // at the deepest level (drawn there as panels).
    for (let i = 0; i <= MAX_RECURSION + 1; i++) this.levels.push(new ReflectionLevel());
  }

  /**
   * Draws the frame into the bound view (cleared, the context pointed at the frame's camera,
   * light and shadow map): level 0 from the camera, then the mirrors in `mirrors` order.
   */
  draw(mirrors: readonly Mirror[], width: number, height: number): void {
    this.mirrors = mirrors;
    this.width = width;
    this.height = height;
    const camera = this.camera;
    const root = this.levels[0];
    mat4.identity(root.reflection);
    mat4.copy(root.projection, camera.projection);
    mat4.multiply(root.viewProjection, camera.projection, camera.view);
    vec4.set(root.keptPlane, 0, 0, 0, 1);
    vec4.set(root.discardPlane, 0, 0, 0, 1);
    frustumPlanes(root.frustum, root.viewProjection);
    root.rect[0] = 0;
    root.rect[1] = 0;
    root.rect[2] = width;
    root.rect[3] = height;
    root.mirror = null;
    if (this.settings.masking === 'stencil') this.renderLevel(0);
    else this.renderUnmasked();
  }

  /** Draws the scene at recursion `depth` and, through each visible mirror, the next level. */
  private renderLevel(depth: number): void {
    const level = this.levels[depth];
    const child = this.levels[depth + 1];
    const queue = this.queue;
    const stats = this.device.stats;
    this.beginLevel(depth);
    this.lap(depth === 0 ? 'main' : 'reflection', level.rect);
    queue.drawObjects(level, depth, OPAQUE_PASS);
    if (this.settings.sky) {
      this.lap('sky', level.rect);
      queue.drawSky(level, depth);
    }
    const mirrors = this.mirrors;
    for (let i = 0; i < mirrors.length; i++) {
      const mirror = mirrors[i];
      if (mirror === level.mirror) continue;
      const visibility = examineChild(child, level, mirror, this.camera, this.width, this.height);
      if (visibility !== 'front') stats.mirrorsCulled++;
      if (visibility === 'culled') continue;
      if (visibility === 'back' || depth >= this.settings.recursion) {
        this.setScissor(level.rect);
        this.lap('panel', level.rect);
        // The child's plane is the mirror's in this level's rendered space (examineChild), its
        // normal towards the eye since the mirror was seen from the front.
        if (visibility === 'front' && keepsAll(level.discardPlane)) queue.drawLimitPanel(level, depth, mirror, child.plane);
        else queue.drawPanel(mirror, depth);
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
      this.lap('mask', child.rect);
      queue.drawQuadDepthOnly(level, mirror, MASK_PASS, depth);
      this.lap('reset', child.rect);
      queue.drawQuadDepthOnly(level, mirror, DEPTH_RESET_PASS, depth + 1);
      stats.reflectionPasses++;
      this.renderLevel(depth + 1);
      // A rough mirror: its reflection blurred inside its pixels, before the surface covers it.
      if (mirror.roughness > 0) {
        this.lap('gloss', child.rect);
        this.gloss.draw(child, mirror, this.camera, this.width, this.height, depth + 1);
      }
      // Step 5: blend the surface over the reflection and give the pixels back to this level.
      this.beginLevel(depth);
      this.setScissor(child.rect);
      this.lap('surface', child.rect);
      queue.drawSurface(mirror, SURFACE_PASS, depth + 1);
    }
    // Glass and other transmissive draws last, over a copy of everything the level drew.
    if (queue.hasTransmissive(depth)) {
      this.beginLevel(depth);
      queue.drawTransmissive(depth, OPAQUE_PASS);
    }
  }

  /** Without the stencil mask (the method's stage 2): reflections first, wherever they project. */
  private renderUnmasked(): void {
    const state = this.device.state;
    const queue = this.queue;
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
      queue.drawObjects(child, 1, OPAQUE_UNMASKED_PASS);
      queue.drawTransmissive(1, OPAQUE_UNMASKED_PASS);
    }
    state.disableScissor();
    state.apply(CLEAR_PASS);
    state.clearDepth();
    this.beginLevel(0);
    queue.drawObjects(root, 0, OPAQUE_UNMASKED_PASS);
    for (let i = 0; i < mirrors.length; i++) queue.drawSurface(mirrors[i], SURFACE_UNMASKED_PASS, 0);
    if (queue.hasTransmissive(0)) {
      this.beginLevel(0);
      queue.drawTransmissive(0, OPAQUE_UNMASKED_PASS);
    }
  }

  /** Tells the profile (when on) that a pass of `kind` starts over `rect`. */
  private lap(kind: ProfiledPass, rect: Int32Array): void {
    passProfile.lap(this.device.gl, kind, rect[2] * rect[3]);
  }

  /** Points the draw context at level `depth` and sets its winding and scissor. */
  private beginLevel(depth: number): void {
    const level = this.levels[depth];
    const context = this.context;
    transformDirection(level.lightDirection, this.light.direction, level.reflection);
    transformDirection(level.up, Y_AXIS, level.reflection);
    context.beginPass('color', depth, level.viewProjection, level.reflection, level.frustum);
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
