import type { ReadonlyMat4, ReadonlyVec4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { Program } from '../gl/program.js';
import { keepsAll } from '../math/plane.js';
import { DEPTH_FRAGMENT, DEPTH_FRAGMENT_DISCARD, DEPTH_VERTEX, DEPTH_VERTEX_DISCARD } from '../shaders/depth-shader.js';

/** One compiled variant of the depth program, with its uniform locations. */
class DepthVariant {
  readonly model: WebGLUniformLocation | null;
  readonly viewProjection: WebGLUniformLocation | null;
  readonly color: WebGLUniformLocation | null;
  readonly clipPlane: WebGLUniformLocation | null;

  constructor(readonly program: Program) {
    this.model = program.uniform('uModel');
    this.viewProjection = program.uniform('uViewProjection');
    this.color = program.uniform('uColor');
    this.clipPlane = program.uniform('uClipPlane');
  }
}

/**
 * The position-only program (one per device, from its GPU cache): the shadow map's depth pass
 * and the mirrors' stencil passes (tagging, depth reset). Its discard variant, compiled on
 * first use, serves the stencil passes of a pass with a discard plane; only those use it,
 * since a shader that can discard makes the rasterizer test depth and stencil after shading.
 */
export class DepthProgram {
  private readonly plain: DepthVariant;
  private discarding: DepthVariant | null = null;
  private current: DepthVariant;

  constructor(private readonly device: GLDevice) {
    this.plain = new DepthVariant(new Program(device, 'depth', DEPTH_VERTEX, DEPTH_FRAGMENT));
    this.current = this.plain;
  }

  /**
   * Binds the variant for `clipPlane` (rendered space; (0, 0, 0, 1), the default, discards
   * nothing) and sets the pass's clip-from-rendered matrix.
   */
  bind(viewProjection: ReadonlyMat4, clipPlane?: ReadonlyVec4): void {
    const gl = this.device.gl;
    const discards = clipPlane !== undefined && !keepsAll(clipPlane);
    const v = discards
      ? (this.discarding ??= new DepthVariant(new Program(this.device, 'depth (discard)', DEPTH_VERTEX_DISCARD, DEPTH_FRAGMENT_DISCARD)))
      : this.plain;
    this.current = v;
    v.program.use();
    gl.uniformMatrix4fv(v.viewProjection, false, viewProjection);
    if (discards) gl.uniform4fv(v.clipPlane, clipPlane);
  }

  /** The rendered-from-model matrix of the next draw; call after {@link bind}. */
  setModel(model: ReadonlyMat4): void {
    this.device.gl.uniformMatrix4fv(this.current.model, false, model);
  }

  /** The flat colour written where colour writes are on (the depth reset paints the background). */
  setColor(rgba: readonly [number, number, number, number]): void {
    this.device.gl.uniform4f(this.current.color, rgba[0], rgba[1], rgba[2], rgba[3]);
  }

  /** Deletes both variants; safe to call twice. */
  dispose(): void {
    this.plain.program.dispose();
    this.discarding?.program.dispose();
    this.discarding = null;
  }
}
