import { mat4, vec3, vec4, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { createGlossTarget, glossTargetKey, type GlossTarget, type GlossTargetKey } from '../gl/gloss-target.js';
import { TargetHold } from '../gl/target-hold.js';
import { glossConeTangent, glossLevelCount, GLOSS_SIGMA_PER_RADIUS } from '../math/glossy-blur.js';
import { GlossCompositeProgram, type GlossView } from '../programs/gloss-composite-program.js';
import { GlossPyramidProgram } from '../programs/gloss-pyramid-program.js';
import type { Mirror } from './mirror.js';
import { GLOSS_BLUR_PASS, GLOSS_COMPOSITE_PASS, GLOSS_CUT_PASS } from './pass-states.js';
import type { ReflectionLevel } from './reflection-level.js';

/** What the pass needs of the camera (an OrbitCamera after its update). */
export interface GlossCamera {
  readonly position: ReadonlyVec3;
  readonly forward: ReadonlyVec3;
  readonly projection: ReadonlyMat4;
  cornerCos(): number;
}

/** The composite's view of the reflected level, filled in per mirror (allocated once). */
interface GlossScratch extends GlossView {
  readonly renderedFromClip: mat4;
  readonly plane: vec4;
  readonly eye: vec3;
  readonly forward: vec3;
}

/** Weight 1 everywhere before the cut: the mirror's pixels are all of it. */
const ONES = new Float32Array([1, 1, 1, 1]);

/**
 * Blurs a glossy mirror's reflection inside its pixels, after its reflected level is drawn and
 * before its surface is blended (the stencil still tags exactly its pixels):
 * 1. its scissor rectangle is blitted (resolved) into the gloss target: colour, depth, stencil;
 * 2. the copy's pixels outside the mirror get colour and weight 0 (stencil test);
 * 3. a Gaussian pyramid, level k blurred by σ = 2^k pixels at 1 / 2^k of the size, each level
 *    one horizontal and one vertical pass (separable: 2 × 7 bilinear taps);
 * 4. a composite over the mirror's pixels (same stencil test) picks per pixel the blur of its
 *    reflected point's distance from the mirror (glossy-blur.ts).
 * One target per view size on the device, shared by every mirror and renderer (they take
 * turns); nothing is allocated per frame. A roughness 0 mirror never comes here.
 */
export class GlossyPass {
  /** The device's gloss target for the view's size, acquired once per size (as shadow maps are). */
  private readonly target: TargetHold<GlossTargetKey, GlossTarget>;
  private pyramid: GlossPyramidProgram | null = null;
  private composite: GlossCompositeProgram | null = null;
  private readonly view: GlossScratch = { renderedFromClip: mat4.create(), plane: vec4.create(), eye: vec3.create(), forward: vec3.create() };

  constructor(private readonly device: GLDevice) {
    this.target = new TargetHold(device.cache, createGlossTarget);
  }

  /**
   * Blurs `mirror`'s reflection, drawn at `child` (set up by setUpChild), whose pixels hold
   * stencil `stencilRef`, in a view of `width` x `height` pixels. Leaves the default
   * framebuffer bound, the viewport the view's, the scissor on the child's rectangle.
   */
  draw(child: ReflectionLevel, mirror: Mirror, camera: GlossCamera, width: number, height: number, stencilRef: number): void {
    const device = this.device;
    const state = device.state;
    const gl = device.gl;
    const target = this.target.take(glossTargetKey(width, height));
    // The programs are compiled on the first glossy mirror: scenes without one never pay.
    const pyramid = (this.pyramid ??= device.cache.shared(GlossPyramidProgram));
    const composite = (this.composite ??= device.cache.shared(GlossCompositeProgram));
    const sigmaScale = glossConeTangent(mirror.roughness) * ((camera.projection[5] * height) / 2) * GLOSS_SIGMA_PER_RADIUS;
    // The widest blur is at the view's corners (1 / cos φ); fewer levels when it is small.
    const levels = glossLevelCount(sigmaScale / camera.cornerCos());
    const rect = child.rect;
    const x = rect[0];
    const y = rect[1];
    const x1 = x + rect[2];
    const y1 = y + rect[3];

    // 1, 2: the copy, and what is outside the mirror cut from it.
    state.disableScissor();
    state.blitFramebuffer(state.viewFramebuffer, target.copyFramebuffer, x, y, rect[2], rect[3], gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT | gl.STENCIL_BUFFER_BIT);
    state.bindFramebuffer(target.cutFramebuffer);
    state.setViewport(x, y, rect[2], rect[3]);
    state.setScissor(x, y, rect[2], rect[3]);
    state.apply(GLOSS_BLUR_PASS);
    state.clearColorBuffer(1, ONES);
    state.apply(GLOSS_CUT_PASS, stencilRef);
    pyramid.cut();
    state.disableScissor();

    // 3: the pyramid. Level k's valid texels are the rectangle's, rounded outwards.
    state.apply(GLOSS_BLUR_PASS);
    for (let k = 1; k <= levels; k++) {
      const from = 2 ** (k - 1);
      const to = 2 ** k;
      const sx = Math.floor(x / from);
      const sy = Math.floor(y / from);
      const sx1 = Math.ceil(x1 / from);
      const sy1 = Math.ceil(y1 / from);
      const dx = Math.floor(x / to);
      const dy = Math.floor(y / to);
      const dx1 = Math.ceil(x1 / to);
      const dy1 = Math.ceil(y1 / to);
      state.bindFramebuffer(target.tempFramebuffer);
      state.setViewport(dx, sy, dx1 - dx, sy1 - sy);
      pyramid.step(k, target.color, target.weight, k - 1, target.width / from, target.height / from, true, sx, sy, sx1, sy1);
      state.bindFramebuffer(target.levelFramebuffers[k]);
      state.setViewport(dx, dy, dx1 - dx, dy1 - dy);
      pyramid.step(k, target.tempColor, target.tempWeight, 0, target.width / 2, target.height, false, dx, sy, dx1, sy1);
    }

    // 4: back over the mirror's pixels.
    state.bindView();
    state.setViewport(0, 0, width, height);
    state.setScissor(x, y, rect[2], rect[3]);
    state.apply(GLOSS_COMPOSITE_PASS, stencilRef);
    const view = this.view;
    mat4.invert(view.renderedFromClip, child.viewProjection);
    vec4.copy(view.plane, child.plane);
    vec3.copy(view.eye, camera.position);
    vec3.copy(view.forward, camera.forward);
    composite.draw(target, view, width, height, rect, sigmaScale, levels);
  }

  /** Lets go of the target (freed when no other renderer holds it); safe to call twice. */
  dispose(): void {
    this.target.release();
  }
}
