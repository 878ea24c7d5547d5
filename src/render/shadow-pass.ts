import { mat4, vec3, vec4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { createShadowTarget, shadowMapKey, type ShadowMapKey, type ShadowTarget } from '../gl/shadow-target.js';
import { TargetHold } from '../gl/target-hold.js';
import { createFrustumPlanes, frustumPlanes, sphereInFrustum } from '../math/frustum.js';
import { texelsPerUnit } from '../math/map-texels.js';
import { LitProgram } from '../programs/lit-program.js';
import type { SceneObject } from '../scene/scene-object.js';
import type { DirectionalLight } from './directional-light.js';
import type { DrawQueue } from './draw-queue.js';
import type { FrameContext } from './frame-context.js';
import { passProfile } from './pass-profile.js';
import { SHADOW_PASS } from './pass-states.js';
import { ShadowCache } from './shadow-cache.js';

const identity = mat4.create();
const bounds = vec4.create();
const center = vec3.create();

/**
 * The light's depth pass into the shadow map (TECHNIQUE.md, the scene it starts from). One map
 * per size per device, held through the GPU cache: renderers draw in turn, so each can reuse
 * it, and the map of an old size goes when no renderer uses it. A paused scene seen from a
 * moving camera keeps last frame's map (same light, same casters: {@link ShadowCache}), unless
 * another renderer drew into it since.
 */
export class ShadowPass {
  private readonly hold: TargetHold<ShadowMapKey, ShadowTarget>;
  private readonly casters = new ShadowCache();
  private readonly lit: LitProgram;
  /** The light's frustum (world space): a caster wholly outside it leaves nothing in the map. */
  private readonly frustum = createFrustumPlanes();

  constructor(
    private readonly device: GLDevice,
    private readonly context: FrameContext,
    private readonly queue: DrawQueue,
  ) {
    this.hold = new TargetHold(device.cache, createShadowTarget);
    this.lit = device.cache.shared(LitProgram);
  }

  /** The map last drawn or kept (null before the first shadowed frame): it stays held while shadows are off. */
  get target(): ShadowTarget | null {
    return this.hold.target;
  }

  /** Draws the map of `size` texels from `light` over the casters among `objects`, unless last frame's still holds. */
  draw(size: number, light: DirectionalLight, objects: readonly SceneObject[]): void {
    const target = this.hold.take(shadowMapKey(size));
    this.lit.setShadowMapSize(size);
    if (!this.casters.record(light.viewProjection, objects) && target.drawnBy === this) return;
    target.drawnBy = this;
    this.device.stats.shadowPasses++;
    passProfile.lap(this.device.gl, 'shadow', size * size);
    const state = this.device.state;
    state.bindFramebuffer(target.framebuffer);
    state.setViewport(0, 0, size, size);
    state.disableScissor();
    state.setFrontFaceClockwise(false);
    state.apply(SHADOW_PASS);
    state.clearDepth();
    const frustum = frustumPlanes(this.frustum, light.viewProjection);
    this.context.beginPass('shadow', 0, light.viewProjection, identity, frustum);
    this.context.shadowTexelsPerUnit = texelsPerUnit(light.viewProjection, size);
    const culling = this.context.culling;
    const stats = this.device.stats;
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i];
      if (!object.visible || !object.castsShadow) continue;
      if (culling && this.queue.bounds.sphere(i, object, bounds)) {
        vec3.set(center, bounds[0], bounds[1], bounds[2]);
        if (!sphereInFrustum(frustum, center, bounds[3])) {
          stats.objectsCulled++;
          continue;
        }
      }
      this.queue.gatherOrDraw(i, object, Infinity, SHADOW_PASS, 0);
    }
    this.queue.drawGathered(SHADOW_PASS, 0);
  }

  /** Lets go of the map (freed when no other renderer holds it); safe to call twice. */
  dispose(): void {
    this.hold.release();
  }
}
