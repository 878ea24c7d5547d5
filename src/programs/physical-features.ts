import type { MeshMaterial } from '../scene/material.js';

// The lit program's variant bits of the glTF material extensions (lit-program.ts keeps bits 1,
// 2, 4 and 8 for the discard plane, the deform path, instancing and punctual lights). Each is a #define of the same name in the
// lit shader (src/shaders/physical-chunks.ts).
export const CLEARCOAT = 16;
export const SHEEN = 32;
export const SPECULAR = 64;
export const TRANSMISSION = 128;

/** The names of the feature bits' defines, lowest bit first (bit 16 upwards). */
export const FEATURE_DEFINES: readonly [number, string][] = [
  [CLEARCOAT, 'CLEARCOAT'],
  [SHEEN, 'SHEEN'],
  [SPECULAR, 'SPECULAR'],
  [TRANSMISSION, 'TRANSMISSION'],
];

/**
 * Which of the extensions' shader paths `material` needs: a coat above 0, a sheen colour above
 * black, an IOR or specular other than glTF's defaults (1.5; 1 and white, no maps), a
 * transmission above 0 (which refracts by the IOR, so takes the specular path too). Computed per
 * draw (a handful of comparisons), so that a built-in object's material can change live.
 */
export function physicalFeatures(material: MeshMaterial): number {
  let features = 0;
  if ((material.clearcoat ?? 0) > 0) features |= CLEARCOAT;
  const sheen = material.sheenColor;
  if (sheen !== undefined && (sheen[0] > 0 || sheen[1] > 0 || sheen[2] > 0)) features |= SHEEN;
  const tint = material.specularColor;
  if (
    (material.ior ?? 1.5) !== 1.5 ||
    (material.specular ?? 1) !== 1 ||
    (tint !== undefined && (tint[0] !== 1 || tint[1] !== 1 || tint[2] !== 1)) ||
    material.specularMap || material.specularColorMap
  ) {
    features |= SPECULAR;
  }
  if ((material.transmission ?? 0) > 0) features |= TRANSMISSION | SPECULAR;
  return features;
}
