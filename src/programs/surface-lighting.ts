import type { ReadonlyVec3, ReadonlyVec4, vec3 } from 'gl-matrix';
import { keepsAll } from '../math/plane.js';
import type { LightingSettings } from '../scene/lighting.js';
import type { MeshMaterial } from '../scene/material.js';
import { panelLighting } from './panel-lighting.js';

/**
 * Whether a mirror's surface can be drawn by the surface shader (SURFACE_FRAGMENT) in a pass
 * with `clipPlane` (rendered space; (0, 0, 0, 1): none): not where the pass has a discard plane,
 * which that shader does not honour, and not for an unlit material, which the lit shader shows
 * without any light. Elsewhere the two agree, so the choice changes cost, not pixels.
 */
export function surfaceShaderApplies(material: MeshMaterial, clipPlane: ReadonlyVec4): boolean {
  return material.unlit !== true && keepsAll(clipPlane);
}

/**
 * The terms of a mirror's surface that are constant across its plane, in the lit shader's model
 * for a mirror surface (LIT_FRAGMENT with uMirrorSurface = 1: no specular, the film's diffuse
 * colour `color × (1 − metalness)`): the sun's Lambert term, and that diffuse colour for the
 * environment's light. Keep in step with the lit shader. Returns whether the plane faces the
 * sun (n·l > 0), the only case in which the lit shader takes its shadow taps.
 *
 * @param outDirect receives the linear direct term (0 when the plane is turned from the sun)
 * @param outDiffuse receives the linear diffuse colour
 * @param normal unit normal in rendered space, on the viewer's side
 * @param lightDirection unit direction towards the sun, rendered space
 */
export function surfaceLighting(
  outDirect: vec3,
  outDiffuse: vec3,
  material: MeshMaterial,
  normal: ReadonlyVec3,
  lightDirection: ReadonlyVec3,
  lighting: LightingSettings,
): boolean {
  const keep = 1 - material.metalness;
  for (let i = 0; i < 3; i++) outDiffuse[i] = material.color[i] * keep;
  panelLighting(outDirect, outDiffuse, normal, lightDirection, lighting);
  return normal[0] * lightDirection[0] + normal[1] * lightDirection[1] + normal[2] * lightDirection[2] > 0;
}
