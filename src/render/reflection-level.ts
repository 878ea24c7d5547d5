import { mat4, vec3, vec4 } from 'gl-matrix';
import { createFrustumPlanes } from '../math/frustum.js';
import type { Mirror } from './mirror.js';

/**
 * Scratch state for one recursion level, allocated once: the renderer keeps one per possible
 * level so the frame loop allocates nothing however deep the mirrors go.
 */
export class ReflectionLevel {
  /** World to rendered space: the product of the reflections down to this level. */
  readonly reflection = mat4.create();
  readonly projection = mat4.create();
  readonly viewProjection = mat4.create();
  /** Rendered-space discard plane ((0, 0, 0, 1) keeps everything). */
  readonly discardPlane = vec4.fromValues(0, 0, 0, 1);
  readonly frustum = createFrustumPlanes();
  /** The scissor rectangle of this level, in drawing-buffer pixels. */
  readonly rect = new Int32Array(4);
  /** The corners of the mirror being examined, moved into this level's rendered space. */
  readonly corners = new Float32Array(12);
  /** A mirror's plane moved into this level's rendered space. */
  readonly plane = vec4.create();
  readonly lightDirection = vec3.create();
  readonly up = vec3.create();
  /** The mirror this level is seen through (null at level 0); it is not drawn inside itself. */
  mirror: Mirror | null = null;
}
