import type { ReadonlyVec3, vec3 } from 'gl-matrix';
import type { LightingSettings } from '../scene/lighting.js';

/**
 * The sun's light on a flat, matte panel, in the lit shader's model (LIT_FRAGMENT): Lambert,
 * colour × sun radiance × n·l / π, constant across a plane, so a panel's shader only adds the
 * shadow and the environment's diffuse light; specular, small on a mirror's surface, is left
 * out. Keep in step with the shader.
 *
 * @param outDirect receives the linear direct term (0 when the panel is turned from the sun)
 * @param color the surface's linear RGB diffuse colour
 * @param normal unit normal in rendered space, towards the viewer
 * @param lightDirection unit direction towards the sun, rendered space
 */
export function panelLighting(
  outDirect: vec3,
  color: ReadonlyVec3,
  normal: ReadonlyVec3,
  lightDirection: ReadonlyVec3,
  lighting: LightingSettings,
): void {
  const nDotL = Math.max(normal[0] * lightDirection[0] + normal[1] * lightDirection[1] + normal[2] * lightDirection[2], 0);
  const scale = (nDotL * lighting.sunIntensity) / Math.PI;
  for (let i = 0; i < 3; i++) outDirect[i] = color[i] * lighting.sunColor[i] * scale;
}
