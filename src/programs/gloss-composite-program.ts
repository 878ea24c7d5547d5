import type { ReadonlyMat4, ReadonlyVec3, ReadonlyVec4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import type { GlossTarget } from '../gl/gloss-target.js';
import { Program } from '../gl/program.js';
import { GLOSS_COMPOSITE_FRAGMENT, GLOSS_VERTEX } from '../shaders/gloss-shaders.js';
import { GLOSS_COLOR_UNIT, GLOSS_DEPTH_UNIT, GLOSS_WEIGHT_UNIT } from './gloss-pyramid-program.js';

/** What the composite needs of the reflected level it blurs. */
export interface GlossView {
  /** Inverse of the reflected level's view-projection. */
  readonly renderedFromClip: ReadonlyMat4;
  /** The mirror's plane in rendered space, normal towards the eye. */
  readonly plane: ReadonlyVec4;
  readonly eye: ReadonlyVec3;
  readonly forward: ReadonlyVec3;
}

/**
 * Draws a glossy mirror's blurred reflection back over its pixels (GLOSS_COMPOSITE_FRAGMENT),
 * one per device; the render state (the stencil of the mirror's level) is the caller's.
 */
export class GlossCompositeProgram {
  private readonly program: Program;

  constructor(private readonly device: GLDevice) {
    const p = (this.program = new Program(device, 'gloss composite', GLOSS_VERTEX, GLOSS_COMPOSITE_FRAGMENT));
    const gl = device.gl;
    p.use();
    gl.uniform1i(p.uniform('uColor'), GLOSS_COLOR_UNIT);
    gl.uniform1i(p.uniform('uWeight'), GLOSS_WEIGHT_UNIT);
    gl.uniform1i(p.uniform('uDepth'), GLOSS_DEPTH_UNIT);
  }

  /**
   * @param sigmaScale tan θ · f · GLOSS_SIGMA_PER_RADIUS: σ in pixels where the blur is widest
   * @param levels the highest pyramid level made
   */
  draw(target: GlossTarget, view: GlossView, viewportWidth: number, viewportHeight: number, rect: Int32Array, sigmaScale: number, levels: number): void {
    const gl = this.device.gl;
    const state = this.device.state;
    const p = this.program;
    const plane = view.plane;
    const eye = view.eye;
    p.use();
    gl.uniform2f(p.uniform('uSize'), target.width, target.height);
    gl.uniform2f(p.uniform('uViewport'), viewportWidth, viewportHeight);
    gl.uniform2f(p.uniform('uLow'), rect[0], rect[1]);
    gl.uniform2f(p.uniform('uHigh'), rect[0] + rect[2], rect[1] + rect[3]);
    gl.uniformMatrix4fv(p.uniform('uRenderedFromClip'), false, view.renderedFromClip);
    gl.uniform4fv(p.uniform('uPlane'), plane);
    gl.uniform3fv(p.uniform('uEye'), eye);
    gl.uniform3fv(p.uniform('uForward'), view.forward);
    gl.uniform1f(p.uniform('uEyeHeight'), Math.max(plane[0] * eye[0] + plane[1] * eye[1] + plane[2] * eye[2] + plane[3], 1e-6));
    gl.uniform1f(p.uniform('uSigmaScale'), sigmaScale);
    gl.uniform1f(p.uniform('uLevels'), levels);
    state.bindTexture(GLOSS_COLOR_UNIT, gl.TEXTURE_2D, target.color);
    state.bindTexture(GLOSS_WEIGHT_UNIT, gl.TEXTURE_2D, target.weight);
    state.bindTexture(GLOSS_DEPTH_UNIT, gl.TEXTURE_2D, target.depthStencil);
    state.bindVertexArray(null);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  }

  /** Deletes the program; safe to call twice. */
  dispose(): void {
    this.program.dispose();
  }
}
