import type { ReadonlyVec3 } from 'gl-matrix';

/**
 * How a lit mesh looks ({@link DrawContext.drawMesh}): Blinn-Phong under the scene's light rig,
 * with shadows. A {@link MeshObject}'s `material` is one; a custom object may pass its own.
 */
export interface MeshMaterial {
  /** Diffuse colour, linear RGB 0..1 (MeshObject converts the sRGB colours it is given). */
  readonly color: ReadonlyVec3;
  /** 0 (invisible) .. 1 (opaque); below 1 the mesh is blended over what is behind it. */
  readonly opacity: number;
  /** Specular colour, linear RGB 0..1. */
  readonly specular: ReadonlyVec3;
  /** Blinn-Phong exponent: higher is a smaller, sharper highlight. */
  readonly shininess: number;
}
