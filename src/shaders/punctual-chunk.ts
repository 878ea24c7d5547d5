// KHR_lights_punctual in the lit and surface shaders: compiled only into the variants of a
// frame that has punctual lights (inserted before main with the PUNCTUAL_LIGHTS define by
// programs/punctual-uniforms.ts, in the glTF pipeline's lazy chunk), so a scene without them
// pays nothing, in shading or in the entry's bytes. The lights come in world space; `uReflection` (the pass's product of reflections,
// also a vertex uniform) carries them into rendered space, so a reflected pass is lit by the
// mirrored lights as it is by the mirrored sun. No shadows: only the sun casts the shadow map.
// Attenuation as the extension recommends: (1 − (d/range)⁴)₊ / d² (1/d² without a range), and
// the spot's smooth cone (cd · scale + offset)₊², with scale and offset from the cone angles.

const PUNCTUAL_CHUNK = /* glsl */ `
// MAX_PUNCTUAL_LIGHTS is defined by the program with PUNCTUAL_LIGHTS (scene/punctual-lights.ts).
// The lit shader declares it already where it reads an object-space normal map.
#ifndef OBJECT_NORMALS
uniform mat4 uReflection;
#endif
uniform int uPunctualCount;
uniform vec4 uPunctualPosition[MAX_PUNCTUAL_LIGHTS];  // world xyz, w: 0 directional, 1 point, 2 spot
uniform vec4 uPunctualDirection[MAX_PUNCTUAL_LIGHTS]; // where it shines (world, unit), w: range (0: none)
uniform vec4 uPunctualColor[MAX_PUNCTUAL_LIGHTS];     // colour x intensity
uniform vec2 uPunctualCone[MAX_PUNCTUAL_LIGHTS];      // spot: scale, offset; others (0, 1)

// Light i's radiance arriving at rendered point p, and the unit direction l towards it.
vec3 punctualRadiance(int i, vec3 p, out vec3 l) {
  vec4 position = uPunctualPosition[i];
  vec4 direction = uPunctualDirection[i];
  vec3 shines = mat3(uReflection) * direction.xyz;
  if (position.w < 0.5) {
    l = -shines;
    return uPunctualColor[i].rgb;
  }
  vec3 toLight = (uReflection * vec4(position.xyz, 1.0)).xyz - p;
  float d2 = max(dot(toLight, toLight), 1e-8);
  l = toLight * inversesqrt(d2);
  float attenuation = 1.0 / d2;
  if (direction.w > 0.0) {
    float q = d2 / (direction.w * direction.w);
    attenuation *= clamp(1.0 - q * q, 0.0, 1.0);
  }
  float cone = clamp(dot(shines, -l) * uPunctualCone[i].x + uPunctualCone[i].y, 0.0, 1.0);
  return uPunctualColor[i].rgb * (attenuation * cone * cone);
}
`;

/**
 * The lit shader's sum over the punctual lights: Lambert and GGX as for the sun (glTF's
 * BRDF, with the same multiple-scattering compensation), unshadowed. After BRDF_CHUNK.
 */
export const PUNCTUAL_LIT_CHUNK = /* glsl */ `
${PUNCTUAL_CHUNK}
vec3 punctualLights(vec3 p, vec3 n, vec3 v, float nDotV, vec3 f0, vec3 diffuseColor, float alpha, vec2 brdf, float specularOn) {
  vec3 sum = vec3(0.0);
  vec3 compensation = 1.0 + f0 * (1.0 / max(brdf.x + brdf.y, 1e-3) - 1.0);
  for (int i = 0; i < MAX_PUNCTUAL_LIGHTS; i++) {
    if (i >= uPunctualCount) break;
    vec3 l;
    vec3 radiance = punctualRadiance(i, p, l);
    float nDotL = dot(n, l);
    if (nDotL <= 0.0) continue;
    vec3 h = normalize(l + v);
    float nDotH = max(dot(n, h), 0.0);
    float vDotH = max(dot(v, h), 0.0);
    vec3 specular = fresnelSchlick(f0, vDotH) * specularOn * compensation * (distributionGGX(nDotH, alpha) * visibilitySmithGGX(nDotL, nDotV, alpha));
    vec3 diffuse = (1.0 - fresnelSchlick(vec3(0.04), vDotH) * specularOn) * diffuseColor / PI;
    sum += (diffuse + specular) * radiance * nDotL;
  }
  return sum;
}
`;

/**
 * The surface and panel shaders': a mirror's film, or a panel past the recursion limit, is
 * diffuse only, lit on the side the eye sees (`n`).
 */
export const PUNCTUAL_SURFACE_CHUNK = /* glsl */ `
${PUNCTUAL_CHUNK}
uniform vec3 uDiffuseColor; // the vertex shader's (the film's or panel's diffuse colour)
vec3 punctualDiffuse(vec3 p, vec3 n) {
  vec3 sum = vec3(0.0);
  for (int i = 0; i < MAX_PUNCTUAL_LIGHTS; i++) {
    if (i >= uPunctualCount) break;
    vec3 l;
    vec3 radiance = punctualRadiance(i, p, l);
    sum += radiance * max(dot(n, l), 0.0);
  }
  return sum / 3.14159265359;
}
`;
