import type { ReadonlyMat4, ReadonlyVec3, ReadonlyVec4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import type { Program } from '../gl/program.js';
import type { LitProgram } from './lit-program.js';
// For the TSDoc link only.
import type { COARSE_BELOW_PIXEL_RADIUS } from './mesh-object.js';

/** Which kind of pass is drawing: the light's depth pass, or a colour pass (main or reflected). */
export type PassKind = 'shadow' | 'color';

/**
 * What the renderer hands a {@link SceneObject} for each pass. The render state (depth, stencil,
 * blending, winding, scissor) is already applied; objects only bind programs, set uniforms and
 * draw. An object that must change GL state does it through `device.state`, never `gl` directly,
 * so the state cache stays true.
 */
export interface DrawContext {
  readonly device: GLDevice;
  readonly pass: PassKind;
  /** 0 for the main view, k for the scene seen through k mirrors. */
  readonly depth: number;
  /** Clip from rendered space: the light's for shadows, the camera's (oblique when clipping) otherwise. */
  readonly viewProjection: ReadonlyMat4;
  /** World to rendered space: the product of the reflections of this pass (identity in the main view). */
  readonly reflection: ReadonlyMat4;
  /**
   * Rendered-space plane; a colour pass drops fragments with a negative distance to it. Set in
   * `discard` mode, and in `oblique` mode where the oblique near plane would resolve depth worse
   * than the standard projection (the mirror plane passes within about the near distance of the
   * eye). An object with a shader of its own must discard `dot(clipPlane, vec4(p, 1)) < 0`
   * itself to stay out of those reflections; (0, 0, 0, 1) keeps everything.
   */
  readonly clipPlane: ReadonlyVec4;
  readonly cameraPosition: ReadonlyVec3;
  /** Unit vector towards the light, in rendered space (reflected with the scene). */
  readonly lightDirection: ReadonlyVec3;
  /** World up in rendered space, for the hemisphere light. */
  readonly up: ReadonlyVec3;
  /** World (unreflected) position to shadow-map coordinates. */
  readonly shadowMatrix: ReadonlyMat4;
  readonly shadowMap: WebGLTexture | null;
  readonly shadows: boolean;
  /** The shared lit program the built-in objects use. */
  readonly lit: LitProgram;
  /** The shared position-only program, for shadow passes. */
  readonly depthProgram: Program;
  /** Increases with every pass, so programs upload per-pass uniforms once per pass. */
  readonly passSerial: number;
  /**
   * The radius, in drawing-buffer pixels, of the object's bounding sphere as this colour pass
   * projects it (Infinity in the shadow pass, when the sphere is unknown, or when the camera is
   * inside it). An object may draw less detail when it is small: the built-in teapot switches
   * to a coarse mesh below {@link COARSE_BELOW_PIXEL_RADIUS}.
   */
  readonly pixelRadius: number;
}
