import type { ReadonlyVec3, vec3 } from 'gl-matrix';
import type { LightingSettings } from '../scene/lighting.js';

/**
 * The light on a flat panel, in the lit shader's model (LIT_FRAGMENT): `ambient` is
 * colour × hemisphere light, `direct` colour × directional light × N·L. On a plane both are
 * constant, so a panel's shader only adds the shadow (`ambient + direct × shadow`) and its
 * tone curve; specular, small on a mirror's surface, is left out. Keep in step with the shader.
 *
 * @param outAmbient receives the linear ambient term
 * @param outDirect receives the linear direct term (0 when the panel is turned from the light)
 * @param color the surface's linear RGB colour
 * @param normal unit normal in rendered space, towards the viewer
 * @param lightDirection unit direction towards the light, rendered space
 * @param up rendered-space up, for the hemisphere light
 */
export function panelLighting(
  outAmbient: vec3,
  outDirect: vec3,
  color: ReadonlyVec3,
  normal: ReadonlyVec3,
  lightDirection: ReadonlyVec3,
  up: ReadonlyVec3,
  lighting: LightingSettings,
): void {
  const diffuse = Math.max(dot(normal, lightDirection), 0) * lighting.directionalIntensity;
  const skyWeight = 0.5 + 0.5 * dot(normal, up);
  const h = lighting.hemisphereIntensity;
  for (let i = 0; i < 3; i++) {
    const hemisphere = h * (lighting.ground[i] + (lighting.sky[i] - lighting.ground[i]) * skyWeight);
    outAmbient[i] = color[i] * hemisphere;
    outDirect[i] = color[i] * diffuse;
  }
}

function dot(a: ReadonlyVec3, b: ReadonlyVec3): number {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
