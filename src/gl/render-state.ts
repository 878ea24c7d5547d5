import { GL_ALWAYS, GL_KEEP, GL_LESS, GL_ONE_MINUS_SRC_ALPHA, GL_SRC_ALPHA } from './gl-constants.js';

/**
 * Everything a pass needs from fixed-function GL, as frozen data (regl's "commands", OGL's
 * per-program state). {@link GLState.apply} turns it into the minimum number of GL calls.
 * The stencil reference and the winding are per draw, so they are set separately.
 */
export interface RenderState {
  readonly depthTest: boolean;
  readonly depthFunc: number;
  readonly depthWrite: boolean;
  /** Forces every fragment's depth to the far value (Kilgard's per-mirror depth reset). */
  readonly depthAtFar: boolean;
  readonly colorWrite: boolean;
  readonly cullBackFaces: boolean;
  readonly blend: boolean;
  readonly blendSrc: number;
  readonly blendDst: number;
  readonly stencilTest: boolean;
  readonly stencilFunc: number;
  readonly stencilFail: number;
  readonly stencilDepthFail: number;
  readonly stencilPass: number;
  /** Slope-scaled depth offset, for the shadow map's depth pass (keeps acne away). */
  readonly polygonOffset: boolean;
}

const DEFAULT_STATE: RenderState = {
  depthTest: true,
  depthFunc: GL_LESS,
  depthWrite: true,
  depthAtFar: false,
  colorWrite: true,
  cullBackFaces: true,
  blend: false,
  blendSrc: GL_SRC_ALPHA,
  blendDst: GL_ONE_MINUS_SRC_ALPHA,
  stencilTest: false,
  stencilFunc: GL_ALWAYS,
  stencilFail: GL_KEEP,
  stencilDepthFail: GL_KEEP,
  stencilPass: GL_KEEP,
  polygonOffset: false,
};

/** Declares a render state: the defaults (opaque, depth-tested, back faces culled) plus changes. */
export function renderState(changes: Partial<RenderState>): RenderState {
  return Object.freeze({ ...DEFAULT_STATE, ...changes });
}
