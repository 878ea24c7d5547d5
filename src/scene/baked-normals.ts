import type { NormalBake } from '../geometry/normal-bake.js';
import type { MeshMaterial } from './material.js';
import { Texture } from './texture.js';

// The object-space normal maps the renderer bakes for simplified levels (normal-bake.ts), and
// the materials a level draws with: the part's own, with the bake as its normal map. The lit
// program takes a normal map in this set as object-space (lit-variant-program.ts's
// OBJECT_NORMALS); every other normal map is tangent-space, as glTF's are.

const objectSpace = new WeakSet<Texture>();
const levelMaterials = new WeakMap<Texture, WeakMap<MeshMaterial, MeshMaterial>>();

/** The bake as a texture (linear, clamped, read through its uv transform), known as object-space. */
export function bakedNormalTexture(bake: NormalBake): Texture {
  const t = bake.uvTransform;
  const texture = new Texture(new ImageData(bake.pixels as Uint8ClampedArray<ArrayBuffer>, bake.size, bake.size), {
    colorSpace: 'linear',
    wrap: 'clamp',
    repeat: [t[0], t[4]],
    offset: [t[6], t[7]],
    // Anisotropic as any texture: with 1 sample, the knot's grazing bumps blur (3,061 pixels of
    // 120,000 change against the full mesh, tests/browser/baked-normals.spec.ts; 303 with 8).
  });
  objectSpace.add(texture);
  return texture;
}

/** Whether `texture` is an object-space normal map made by {@link bakedNormalTexture}. */
export function isObjectSpaceNormalMap(texture: Texture | null | undefined): boolean {
  return texture != null && objectSpace.has(texture);
}

/**
 * Whether a level drawn with `material` may shade with baked normals: no normal map of its own
 * (its tangent-space detail would need the full mesh's tangent frame), no clear coat (the coat
 * follows the geometry's own normal, the level's), and lit. The other extensions shade with
 * the normal the bake gives.
 */
export function canShadeWithBakedNormals(material: MeshMaterial): boolean {
  return !material.normalMap && !material.unlit && !((material.clearcoat ?? 0) > 0);
}

/** `material` with `normals` (a bake) as its normal map; one object per pair, made once. */
export function withBakedNormals(material: MeshMaterial, normals: Texture): MeshMaterial {
  let byMaterial = levelMaterials.get(normals);
  if (byMaterial === undefined) levelMaterials.set(normals, (byMaterial = new WeakMap()));
  let derived = byMaterial.get(material);
  if (derived === undefined) byMaterial.set(material, (derived = { ...material, normalMap: normals }));
  return derived;
}
