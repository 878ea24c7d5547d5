import { canShadeWithBakedNormals, withBakedNormals } from '../../scene/baked-normals.js';
import { bakedNormals, meshAtDetail, shadowLevel } from '../../scene/detail-library.js';
import { maxStretch } from '../../geometry/bounding-sphere.js';
import type { DrawContext } from '../../scene/draw-context.js';
import type { ModelPart } from './model-part.js';

/**
 * Draws a rigid part at the level for its own image, `pixelRadius` pixels in radius; `radius`
 * is its mesh's bounding radius. A level chosen by positions alone (detail-library.ts, for a
 * mesh whose normals were baked) shades with the full mesh's normals: its material's normal map
 * is the bake. The shadow pass casts the coarsest level within half a shadow-map texel, whatever
 * its normals (the map keeps depth alone).
 */
export function drawPartLevel(context: DrawContext, part: ModelPart, pixelRadius: number, radius: number): void {
  if (context.pass === 'shadow') {
    // Not a masked part: its cut-out follows the uvs, which a level moves by more than its error.
    const level = part.material.alphaMode === 'mask' ? null : shadowLevel(part.mesh, context.shadowTexelsPerUnit * maxStretch(part.world, 0));
    context.drawMesh(level?.mesh ?? part.mesh, part.world, part.material);
    return;
  }
  const bakes = canShadeWithBakedNormals(part.material);
  const mesh = meshAtDetail(part.mesh, pixelRadius, radius, bakes);
  const normals = mesh !== part.mesh && bakes ? bakedNormals(part.mesh) : null;
  context.drawMesh(mesh, part.world, normals === null ? part.material : withBakedNormals(part.material, normals));
}
