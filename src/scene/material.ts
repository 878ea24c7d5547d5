import type { ReadonlyVec3 } from 'gl-matrix';
import type { Texture } from './texture.js';

/**
 * How a material's alpha (opacity times the map's alpha) is used, as glTF's alphaMode: 'opaque'
 * ignores it; 'mask' cuts the surface away where it is below the cutoff (leaves, lace, a stencil
 * font), in every reflection too; 'blend' draws the object see-through, after the opaque ones,
 * back to front, in every pass.
 */
export type AlphaMode = 'opaque' | 'mask' | 'blend';
export const ALPHA_MODES: readonly AlphaMode[] = ['opaque', 'mask', 'blend'];

/**
 * How a lit mesh looks ({@link DrawContext.drawMesh}): glTF's metallic-roughness model, lit by
 * the sun (with shadows) and the environment. A {@link MeshObject}'s `material` is one; a custom
 * object may pass its own.
 */
export interface MeshMaterial {
  /** Base colour, linear RGB 0..1 (MeshObject converts the sRGB colours it is given). */
  readonly color: ReadonlyVec3;
  /** 0 (invisible) .. 1 (opaque); below 1 the mesh is blended over what is behind it. */
  readonly opacity: number;
  /** 0 a dielectric (plastic, paint, wood), 1 a metal (tinted reflections, no diffuse). */
  readonly metalness: number;
  /** 0 a polished surface (sharp reflections) .. 1 fully rough (matte). */
  readonly roughness: number;
  /** Light the surface gives off, linear RGB (0, 0, 0 for none). */
  readonly emissive: ReadonlyVec3;
  /**
   * The base colour texture (sRGB), multiplying `color` and `opacity`; applied where the mesh
   * has texture coordinates. Absent or null: none.
   */
  readonly map?: Texture | null;
  /** Default 'opaque'. */
  readonly alphaMode?: AlphaMode;
  /** 'mask' keeps the surface where its alpha is at least this (0..1, default 0.5). */
  readonly alphaCutoff?: number;
}
