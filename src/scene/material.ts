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
  // The glTF material extensions (physical-material.ts reads them; each absent one costs nothing).
  /** A clear lacquer over the base, 0..1 (KHR_materials_clearcoat's factor). Default 0: none. */
  readonly clearcoat?: number;
  /** The coat's roughness, 0..1. Default 0. */
  readonly clearcoatRoughness?: number;
  /** The coat's strength in R (linear), times `clearcoat`. */
  readonly clearcoatMap?: Texture | null;
  /** The coat's roughness in G (linear), times `clearcoatRoughness`. */
  readonly clearcoatRoughnessMap?: Texture | null;
  /** The coat's own tangent-space normal map; without one the coat follows the geometry, not `normalMap`. */
  readonly clearcoatNormalMap?: Texture | null;
  /** Scales the coat's normal map's x and y. Default 1. */
  readonly clearcoatNormalScale?: number;
  /** The sheen's colour, linear RGB (KHR_materials_sheen; fabrics). Default (0, 0, 0): none. */
  readonly sheenColor?: ReadonlyVec3;
  /** The sheen's roughness, 0..1. Default 0. */
  readonly sheenRoughness?: number;
  /** The sheen colour texture (sRGB RGB), times `sheenColor`. */
  readonly sheenColorMap?: Texture | null;
  /** The sheen roughness in A (linear), times `sheenRoughness`. */
  readonly sheenRoughnessMap?: Texture | null;
  /** Index of refraction, 1 or more (KHR_materials_ior): the dielectric F0 is ((ior - 1) / (ior + 1))². Default 1.5 (F0 0.04). */
  readonly ior?: number;
  /** The dielectric specular's strength, 0..1 (KHR_materials_specular). Default 1. */
  readonly specular?: number;
  /** Tints the dielectric F0, linear RGB (may exceed 1). Default (1, 1, 1). */
  readonly specularColor?: ReadonlyVec3;
  /** The specular strength in A (linear), times `specular`. */
  readonly specularMap?: Texture | null;
  /** The specular colour texture (sRGB RGB), times `specularColor`. */
  readonly specularColorMap?: Texture | null;
  /**
   * How much light passes through the surface, 0..1 (KHR_materials_transmission): glass,
   * water, thin plastic. Drawn after the opaque scene of each pass, refracting a copy of it.
   * Default 0: none.
   */
  readonly transmission?: number;
  /** The transmission in R (linear), times `transmission`. */
  readonly transmissionMap?: Texture | null;
  /** The volume's thickness in the mesh's own units (KHR_materials_volume); 0 a thin wall. Default 0. */
  readonly thickness?: number;
  /** The thickness in G (linear), times `thickness`. */
  readonly thicknessMap?: Texture | null;
  /** The colour white light has after `attenuationDistance` inside the volume, linear RGB. Default (1, 1, 1). */
  readonly attenuationColor?: ReadonlyVec3;
  /** The distance light travels in the volume before it has `attenuationColor`, more than 0. Default Infinity: no absorption. */
  readonly attenuationDistance?: number;
}

/**
 * The material's texture fields, in the order of the lit shader's map slots (its uMaps bits):
 * the five of glTF's core material, then the extensions' (sampled only by the variants that
 * have those extensions).
 */
export const MATERIAL_MAPS = [
  'map', 'metalnessRoughnessMap', 'normalMap', 'occlusionMap', 'emissiveMap',
  'clearcoatMap', 'clearcoatRoughnessMap', 'clearcoatNormalMap',
  'sheenColorMap', 'sheenRoughnessMap',
  'specularMap', 'specularColorMap',
  'transmissionMap', 'thicknessMap',
] as const;
/** The slot of the normal map in {@link MATERIAL_MAPS}. */
export const NORMAL_MAP_SLOT = 2;
/** The slot of the clear coat's normal map in {@link MATERIAL_MAPS}. */
export const CLEARCOAT_NORMAL_MAP_SLOT = 7;
