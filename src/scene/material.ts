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
 * the sun (with shadows) and the environment. A `MeshObject`'s `material` is one; a custom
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
  /**
   * Metalness and roughness (linear data, glTF's layout: B = metalness, G = roughness),
   * multiplying `metalness` and `roughness`.
   */
  readonly metalnessRoughnessMap?: Texture | null;
  /** A tangent-space normal map (linear data); uses the mesh's tangents, else derives them. */
  readonly normalMap?: Texture | null;
  /** Scales the normal map's x and y (glTF's normalTexture.scale). Default 1. */
  readonly normalScale?: number;
  /** Ambient occlusion in R (linear data), darkening the environment's light only. */
  readonly occlusionMap?: Texture | null;
  /** 0 (no occlusion) .. 1 (the map's full value). Default 1. */
  readonly occlusionStrength?: number;
  /** The emissive texture (sRGB), multiplying `emissive`. */
  readonly emissiveMap?: Texture | null;
  /** Multiplies the emitted light (KHR_materials_emissive_strength), 0 or more. Default 1. */
  readonly emissiveIntensity?: number;
  /** Draws both sides of each triangle (glTF's doubleSided); else back faces are culled. Default false. */
  readonly doubleSided?: boolean;
  /** Shows the base colour as it is, without light or shadow (KHR_materials_unlit). Default false. */
  readonly unlit?: boolean;
  /** Default 'opaque'. */
  readonly alphaMode?: AlphaMode;
  /** 'mask' keeps the surface where its alpha is at least this (0..1, default 0.5). */
  readonly alphaCutoff?: number;
}

/** The material's texture fields, in the order of the lit shader's map slots (its uMaps bits). */
export const MATERIAL_MAPS = ['map', 'metalnessRoughnessMap', 'normalMap', 'occlusionMap', 'emissiveMap'] as const;
/** The slot of the normal map in {@link MATERIAL_MAPS}. */
export const NORMAL_MAP_SLOT = 2;
