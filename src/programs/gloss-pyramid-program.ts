import type { GLDevice } from '../gl/gl-device.js';
import { Program } from '../gl/program.js';
import { gaussianPairs, GLOSS_KERNEL_PAIRS, glossStepSigma } from '../math/glossy-blur.js';
import { GLOSS_BLUR_FRAGMENT, GLOSS_CUT_FRAGMENT, GLOSS_TAPS, GLOSS_VERTEX } from '../shaders/gloss-shaders.js';

/** Texture units of the gloss passes: past the lit program's (0..8), so theirs stay bound. */
export const GLOSS_COLOR_UNIT = 12;
export const GLOSS_WEIGHT_UNIT = 13;
export const GLOSS_DEPTH_UNIT = 14;

/** One step's kernel: the first from the sharp copy (σ = 2 texels), the others √3 (glossStepSigma). */
interface Kernel {
  readonly offsets: Float32Array;
  readonly weights: Float32Array;
}

function kernel(level: number): Kernel {
  const offsets = new Float32Array(GLOSS_TAPS);
  const weights = new Float32Array(GLOSS_TAPS);
  gaussianPairs(offsets, weights, glossStepSigma(level), GLOSS_KERNEL_PAIRS);
  return { offsets, weights };
}

/**
 * Makes a glossy mirror's Gaussian pyramid, one per device: `cut` clears the copy outside the
 * mirror, `step` is one separable half of a level (GLOSS_BLUR_FRAGMENT). The render state, the
 * framebuffer and the viewport are the caller's.
 */
export class GlossPyramidProgram {
  private readonly cutProgram: Program;
  private readonly blur: Program;
  private readonly firstKernel = kernel(1);
  private readonly laterKernel = kernel(2);
  private lastKernel: Kernel | null = null;

  constructor(private readonly device: GLDevice) {
    this.cutProgram = new Program(device, 'gloss cut', GLOSS_VERTEX, GLOSS_CUT_FRAGMENT);
    const p = (this.blur = new Program(device, 'gloss blur', GLOSS_VERTEX, GLOSS_BLUR_FRAGMENT));
    p.use();
    device.gl.uniform1i(p.uniform('uColor'), GLOSS_COLOR_UNIT);
    device.gl.uniform1i(p.uniform('uWeight'), GLOSS_WEIGHT_UNIT);
  }

  /** Colour and weight 0 wherever the render state lets the triangle draw. */
  cut(): void {
    this.cutProgram.use();
    this.draw();
  }

  /**
   * One half of the step that makes pyramid level `level`: the source's colour and weight at
   * `lod` (sizes in texels), filtered along x (`horizontal`) or y, output at half the source's
   * resolution along that axis. `low` / `high` bound the source's valid texels.
   */
  step(
    level: number,
    color: WebGLTexture,
    weight: WebGLTexture,
    lod: number,
    sourceWidth: number,
    sourceHeight: number,
    horizontal: boolean,
    lowX: number,
    lowY: number,
    highX: number,
    highY: number,
  ): void {
    const gl = this.device.gl;
    const state = this.device.state;
    const p = this.blur;
    p.use();
    const k = level <= 1 ? this.firstKernel : this.laterKernel;
    if (k !== this.lastKernel) {
      gl.uniform1fv(p.uniform('uOffsets'), k.offsets);
      gl.uniform1fv(p.uniform('uWeights'), k.weights);
      this.lastKernel = k;
    }
    gl.uniform1f(p.uniform('uLod'), lod);
    gl.uniform2f(p.uniform('uSourceSize'), sourceWidth, sourceHeight);
    gl.uniform2f(p.uniform('uScale'), horizontal ? 2 : 1, horizontal ? 1 : 2);
    gl.uniform2f(p.uniform('uDirection'), horizontal ? 1 : 0, horizontal ? 0 : 1);
    gl.uniform2f(p.uniform('uLow'), lowX, lowY);
    gl.uniform2f(p.uniform('uHigh'), highX, highY);
    state.bindTexture(GLOSS_COLOR_UNIT, gl.TEXTURE_2D, color);
    state.bindTexture(GLOSS_WEIGHT_UNIT, gl.TEXTURE_2D, weight);
    this.draw();
  }

  private draw(): void {
    this.device.state.bindVertexArray(null);
    this.device.gl.drawArrays(this.device.gl.TRIANGLES, 0, 3);
  }

  /** Deletes the programs; safe to call twice. */
  dispose(): void {
    this.cutProgram.dispose();
    this.blur.dispose();
  }
}
