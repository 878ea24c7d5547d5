import { PlanarMirrorError } from '../../errors.js';
import { clipText } from '../../text/quote-text.js';
import type { DrawLimits } from './gltf-totals.js';
import type { HierarchyLimits } from './gltf-hierarchy.js';

/** Everything one glTF load may take, over the whole model (loadGLTF's options of the same names). */
export interface ModelLimits extends DrawLimits, HierarchyLimits {
  readonly maxBytes: number;
  readonly maxTexturePixels: number;
}

/**
 * The defaults: what a page can draw at an interactive rate and hold without trouble, each
 * raised by its option. A 64 MiB file; 4 million vertices and 8 million triangles drawn (every
 * instance counted); 50,000 nodes nested at most 1,000 deep; 10,000 draw parts (a draw call
 * each, in every pass); 64 Mi texture pixels (four 4096 x 4096 images, 341 MiB on the GPU with
 * their mipmaps).
 */
export const DEFAULT_MODEL_LIMITS: ModelLimits = Object.freeze({
  maxBytes: 64 * 1024 * 1024,
  maxVertices: 4_000_000,
  maxTriangles: 8_000_000,
  maxNodes: 50_000,
  maxNodeDepth: 1_000,
  maxDrawParts: 10_000,
  maxTexturePixels: 64 * 1024 * 1024,
});

/**
 * The limits a load runs under: each option given, else its default.
 *
 * @throws PlanarMirrorError naming the option when it is not a whole number of 1 or more
 */
export function modelLimits(options: Partial<Record<keyof ModelLimits, number | undefined>>): ModelLimits {
  const limits: Record<keyof ModelLimits, number> = { ...DEFAULT_MODEL_LIMITS };
  for (const key of Object.keys(limits) as (keyof ModelLimits)[]) {
    const value = options[key];
    if (value === undefined) continue;
    if (!Number.isInteger(value) || value < 1) {
      throw new PlanarMirrorError(`loadGLTF: options.${key} must be a whole number of 1 or more, got ${clipText(JSON.stringify(value) ?? String(value))}`);
    }
    limits[key] = value;
  }
  return limits;
}
