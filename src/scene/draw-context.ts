import type { ReadonlyMat4, ReadonlyVec3, ReadonlyVec4 } from 'gl-matrix';
import type { MeshData } from '../geometry/mesh-data.js';
import type { MeshMaterial } from './material.js';
import type { MeshDeformation } from './mesh-deformation.js';
import type { MeshInstances } from './mesh-instances.js';
import type { SceneObject } from './scene-object.js';

/** Which kind of pass is drawing: the light's depth pass, or a colour pass (main or reflected). */
export type PassKind = 'shadow' | 'color';

/**
 * What the renderer hands a {@link SceneObject} for each pass: the pass's matrices and light,
 * {@link DrawContext.drawMesh} for lit triangles, and the raw `gl` for objects with a shader of
 * their own.
 *
 * The pass has set the render state (framebuffer, viewport, scissor, depth, stencil, blending,
 * culling and winding). With `gl` an object may bind programs, vertex arrays, buffers and
 * textures and set uniforms as it likes; it must leave that fixed-function state as it found
 * it. After the draw of an object other than a `MeshObject`, the renderer forgets the GL
 * bindings it had cached, so nothing an object binds confuses it.
 */
export interface DrawContext {
  /** The WebGL2 context of this pass (shared by every element on the page). */
  readonly gl: WebGL2RenderingContext;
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
  /** The shadow map (a depth texture with compare mode on), or null when shadows are off. */
  readonly shadowMap: WebGLTexture | null;
  readonly shadows: boolean;
  /**
   * In the shadow pass, how many shadow-map texels a world unit spans (0 in colour passes): an
   * object may cast a simpler mesh where that moves its outline in the map by under half a
   * texel, as a glTF model's parts cast their levels of detail. The map's depth offset (two
   * texels' worth of each triangle's slope) and the receivers' bias cover a surface that far
   * from the one drawn in colour, so it does not shadow itself.
   */
  readonly shadowTexelsPerUnit: number;
  /**
   * The radius, in drawing-buffer pixels, of the object's bounding sphere as this colour pass
   * projects it (Infinity in the shadow pass, when the sphere is unknown, or when the camera is
   * inside it). An object may draw less detail when it is small: the built-in teapot switches
   * to a coarse mesh below `COARSE_BELOW_PIXEL_RADIUS`.
   */
  readonly pixelRadius: number;
  /**
   * Whether objects may draw simplified geometry where it changes their image by less than half
   * a pixel (the renderer's `levelOfDetail` setting, true by default; a `MeshObject` does, where
   * its own `levelOfDetail` is true too).
   */
  readonly levelOfDetail: boolean;
  /**
   * The radius in drawing-buffer pixels of a world-space sphere as this colour pass projects it
   * ({@link DrawContext.pixelRadius} for a part of an object: a glTF model's primitives choose
   * their levels of detail by it). Infinity in the shadow pass, and when the eye is within a
   * radius of the sphere.
   */
  sphereRadiusInPixels(center: ReadonlyVec3, radius: number): number;
  /**
   * Whether a world-space sphere can show in this pass: it touches the pass's frustum (the
   * view's; a reflection's, narrowed to its mirror's screen rectangle and cut by its plane; or
   * the light's in the shadow pass). An object made of parts may skip those that cannot: the
   * image is the same. A false answer is counted in `stats.partsCulled`; always true while the
   * renderer's `culling` setting is off.
   */
  sphereVisible(center: ReadonlyVec3, radius: number): boolean;
  /**
   * Whether a world-space sphere lies wholly inside this pass's frustum (always true while the
   * renderer's `culling` setting is off): every part of an object inside it is in view, so the
   * parts need no test of their own. Counts nothing.
   */
  sphereInside(center: ReadonlyVec3, radius: number): boolean;
  /**
   * Draws `mesh` with the built-in lit shader (colour passes: lit, shadowed, clipped as the
   * pass says) or into the shadow map (shadow pass), `model` placing it in the world. The mesh
   * is uploaded on first use and shared with every object and element that draws the same
   * MeshData; it is freed when no object in any scene uses it any more (the object left its
   * scene, or the element went).
   *
   * @param deformation for a skinned or morphed mesh (its `joints` and `weights`, its
   *   `morphTargets`): the pose to draw it in, its joint matrices taking the mesh's vertices to
   *   the space `model` takes on from. The same vertex path serves every pass (views,
   *   reflections, the shadow map). Left out (or null), the mesh is drawn as its arrays stand.
   * @param instances copies of the mesh, drawn in one call: each copy's matrix places it in the
   *   space `model` takes on from. Cull them as a group (their bounds under `model`).
   */
  drawMesh(mesh: MeshData, model: ReadonlyMat4, material: MeshMaterial, deformation?: MeshDeformation | null, instances?: MeshInstances): void;
  /**
   * {@link DrawContext.drawMesh} for part of a rigid mesh: only `rangeCount` runs of its index array, run k
   * being `counts[k]` indices from byte `offsets[k]` (the first index times the index array's
   * `BYTES_PER_ELEMENT`, as WebGL's `drawElements` takes it). One call where the context has
   * `WEBGL_multi_draw`, one a run elsewhere. For a merged mesh whose parts are culled one by
   * one (a `StaticBatch`): the mesh stays one upload, and a pass draws what it can see.
   */
  drawMeshRanges(mesh: MeshData, model: ReadonlyMat4, material: MeshMaterial, counts: Int32Array, offsets: Int32Array, rangeCount: number): void;
}
