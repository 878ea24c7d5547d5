import { canShadeWithBakedNormals, withBakedNormals } from '../../scene/baked-normals.js';
import { bakedNormals, meshAtDetail } from '../../scene/detail-library.js';
import type { DrawContext } from '../../scene/draw-context.js';
import type { ModelPart } from './model-part.js';

/**
 * Draws a rigid part at the level for its own image, `pixelRadius` pixels in radius (the shadow
 * pass's is Infinity: the full part); `radius` is its mesh's bounding radius. A level chosen by
 * positions alone (detail-library.ts, for a mesh whose normals were baked) shades with the full
 * mesh's normals: its material's normal map is the bake.
 */
export function drawPartLevel(context: DrawContext, part: ModelPart, pixelRadius: number, radius: number): void {
  const bakes = canShadeWithBakedNormals(part.material);
  const mesh = meshAtDetail(part.mesh, pixelRadius, radius, bakes);
  const normals = mesh !== part.mesh && bakes ? bakedNormals(part.mesh) : null;
  context.drawMesh(mesh, part.world, normals === null ? part.material : withBakedNormals(part.material, normals));
}
