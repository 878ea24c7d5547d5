import type { Document, Primitive } from '@gltf-transform/core';
import type { KHRMaterialsVariants, MappingList } from '@gltf-transform/extensions';
import type { MeshMaterial } from '../../scene/material.js';
import type { MaterialConverter } from './gltf-materials.js';

/** The names of a document's KHR_materials_variants, in file order (an unnamed one is "variant N"). */
export function variantNames(document: Document): string[] {
  const extension = document.getRoot().listExtensionsUsed().find((used) => used.extensionName === 'KHR_materials_variants') as KHRMaterialsVariants | undefined;
  return (extension?.listVariants() ?? []).map((variant, i) => variant.getName() || `variant ${i}`);
}

/**
 * A primitive's material for each variant (index as {@link variantNames}), converted now with
 * its textures, so that switching costs no load: null where the primitive keeps its own
 * material. Null when the primitive has no mappings.
 */
export async function primitiveVariants(
  document: Document,
  primitive: Primitive,
  materials: MaterialConverter,
): Promise<(MeshMaterial | null)[] | null> {
  const mappings = primitive.getExtension<MappingList>('KHR_materials_variants')?.listMappings() ?? [];
  if (mappings.length === 0) return null;
  const extension = document.getRoot().listExtensionsUsed().find((used) => used.extensionName === 'KHR_materials_variants') as KHRMaterialsVariants;
  const variants = extension.listVariants();
  const out: (MeshMaterial | null)[] = variants.map(() => null);
  for (const mapping of mappings) {
    const material = await materials.convert(mapping.getMaterial());
    for (const variant of mapping.listVariants()) {
      const index = variants.indexOf(variant);
      if (index >= 0) out[index] = material;
    }
  }
  return out;
}
