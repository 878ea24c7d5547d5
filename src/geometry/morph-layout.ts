import type { MorphTarget } from './mesh-data.js';

// How a mesh's morph target deltas lie in the texture the vertex stage reads them from
// (gl/gpu-morph-targets.ts): shared with the loader, which keeps only the targets that fit.

/** Texels a row of the morph texture holds (WebGL2 guarantees 2048 a side; see MORPH_TEXTURE_ROWS). */
export const MORPH_TEXTURE_WIDTH = 4096;
/** Rows at most: 4096 x 2048 texels fit every WebGL2 device (its MAX_TEXTURE_SIZE is at least 2048). */
export const MORPH_TEXTURE_ROWS = 2048;

/** How many texels a mesh's targets take: one per target, vertex and delta attribute (position, normal, tangent). */
export function morphTexels(targets: readonly MorphTarget[], vertexCount: number): number {
  return targets.length * vertexCount * morphAttributes(targets);
}

/** 1: position deltas; 2: and normals; 3: and tangents (the loader gives every target the same). */
export function morphAttributes(targets: readonly MorphTarget[]): 1 | 2 | 3 {
  const first = targets[0];
  if (first?.normals === undefined) return 1;
  return first.tangents === undefined ? 2 : 3;
}
