import type { vec4 } from 'gl-matrix';
import type { DrawContext } from './draw-context.js';

/**
 * Anything the renderer can draw, in every pass: the shadow pass, the main view, and the
 * reflected views at any depth. Implement it to put your own geometry or shader in a mirror.
 *
 * The renderer calls {@link SceneObject.draw} once per pass in which the object is visible; the
 * context carries the matrices and the lighting of that pass. Reflected passes already flip the
 * winding and set the oblique projection, so an object that uses `context.viewProjection` and
 * `context.reflection` (or just `context.drawMesh`) is reflected and clipped correctly without
 * knowing it.
 */
export interface SceneObject {
  /** Hidden objects are skipped in every pass. */
  visible: boolean;
  /**
   * Whether the object is drawn into the shadow map. The renderer keeps the map while the built-in
   * objects and the light stay put; a custom object that casts shadows makes it draw every frame.
   */
  castsShadow: boolean;
  /**
   * Writes the world-space bounding sphere (x, y, z, radius) for frustum culling.
   * Return false when the object has no bounds (it is then never culled).
   */
  getBoundingSphere(out: vec4): boolean;
  /**
   * A number that changes whenever what the object draws may have changed (it moved, was posed,
   * its geometry or visibility changed). An object that has it lets the renderer keep last
   * frame's shadow map while the number and the light stay the same; a custom object without it
   * makes the map draw every frame (the renderer cannot see into its draw).
   */
  drawVersion?(): number;
  /** Draws the object for one pass. */
  draw(context: DrawContext): void;
  /** Advances an animation to `time` seconds; return true when anything changed. */
  update?(time: number): boolean;
  /**
   * Frees what the object made itself with `gl` (programs, buffers). Called once when no
   * element on that context draws the object any more: it left every scene it was in, its
   * elements went, or the context was lost (then the objects are gone already; drop them).
   * It may be drawn on `gl` again later: make things again on the next draw. Meshes drawn with
   * {@link DrawContext.drawMesh} are freed for you.
   */
  releaseGPU?(gl: WebGL2RenderingContext): void;
}
