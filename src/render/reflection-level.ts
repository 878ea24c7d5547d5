import { mat4, vec3, vec4 } from 'gl-matrix';
import { createFrustumPlanes } from '../math/frustum.js';
import type { Mirror } from './mirror.js';

/**
 * Scratch state for one recursion level, allocated once: the renderer keeps one per possible
 * level so the frame loop allocates nothing however deep the mirrors go. Level k + 1 is set up
 * from level k by `examineChild` and `setUpChild` (child-level.ts).
 */
export class ReflectionLevel {
  /** World to rendered space: the product of the reflections down to this level. */
  readonly reflection = mat4.create();
  readonly projection = mat4.create();
  readonly viewProjection = mat4.create();
  /**
   * The rendered-space half-space this level keeps (`plane · p > 0`): behind the mirror it is
   * seen through, whether the projection or the shader cuts the rest; (0, 0, 0, 1), keeping
   * everything, at level 0 and for clipping="none".
   */
  readonly keptPlane = vec4.fromValues(0, 0, 0, 1);
  /** The plane the shaders discard at: {@link keptPlane} where the shader clips, else (0, 0, 0, 1). */
  readonly discardPlane = vec4.fromValues(0, 0, 0, 1);
  readonly frustum = createFrustumPlanes();
  /** The scissor rectangle of this level, in drawing-buffer pixels. */
  readonly rect = new Int32Array(4);
  /** The corners of the mirror being examined for this level, in the parent's rendered space. */
  readonly corners = new Float32Array(12);
  /**
   * The plane of the mirror being examined for this level, in the parent's rendered space
   * (which is also this level's: a mirror's reflection fixes its plane).
   */
  readonly plane = vec4.create();
  readonly lightDirection = vec3.create();
  readonly up = vec3.create();
  /** The mirror this level is seen through (null at level 0); it is not drawn inside itself. */
  mirror: Mirror | null = null;
}
