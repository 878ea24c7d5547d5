import { TONE_MAPPING_CHUNK } from './tone-mapping-chunk.js';
// GLSL shared by the lit, surface and panel shaders: the glTF metallic-roughness BRDF (appendix B of the
// glTF 2.0 specification; the same terms as src/math/brdf.ts and src/math/multiple-scattering.ts,
// which the unit tests check), the
// image-based light's lookups and the output transform (exposure, Khronos PBR Neutral, sRGB).

export const BRDF_CHUNK = /* glsl */ `
const float PI = 3.14159265359;
const float MIN_ALPHA = 0.002;

// GGX normal distribution.
float distributionGGX(float nDotH, float alpha) {
  float a2 = alpha * alpha;
  float f = nDotH * nDotH * (a2 - 1.0) + 1.0;
  return a2 / (PI * f * f);
}

// Height-correlated Smith visibility, G / (4 n.l n.v).
float visibilitySmithGGX(float nDotL, float nDotV, float alpha) {
  float a2 = alpha * alpha;
  float ggxV = nDotL * sqrt(nDotV * nDotV * (1.0 - a2) + a2);
  float ggxL = nDotV * sqrt(nDotL * nDotL * (1.0 - a2) + a2);
  float sum = ggxV + ggxL;
  return sum > 0.0 ? 0.5 / sum : 0.0;
}

vec3 fresnelSchlick(vec3 f0, float vDotH) {
  float m = clamp(1.0 - vDotH, 0.0, 1.0);
  float m2 = m * m;
  return f0 + (1.0 - f0) * (m2 * m2 * m);
}

// The environment's specular light with multiple scattering (Fdez-Agüera 2019, as three.js's
// computeMultiscattering; src/math/multiple-scattering.ts): single times the prefiltered
// radiance, multiple times the irradiance. brdf is the split sum's (scale, bias) of f0.
void multipleScattering(vec2 brdf, vec3 f0, out vec3 single, out vec3 multiple) {
  single = f0 * brdf.x + brdf.y;
  float ems = 1.0 - (brdf.x + brdf.y);
  vec3 favg = f0 + (1.0 - f0) * 0.047619; // 1 / 21
  multiple = single * favg / (1.0 - ems * favg) * ems;
}
`;

export const OUTPUT_CHUNK = /* glsl */ `
uniform float uExposure;

${TONE_MAPPING_CHUNK}
vec3 linearToSRGB(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

// Linear scene colour to what the canvas holds: exposed, tone mapped, sRGB encoded.
vec3 outputColor(vec3 linear) {
  return linearToSRGB(toneMap(linear * uExposure));
}
`;

export const ENVIRONMENT_CHUNK = /* glsl */ `
// The prefiltered environment: mip level k holds the GGX lobe of roughness 1 - sqrt(1 - k / maxLod),
// so roughness r is read at maxLod r (2 - r) (three.js's and Filament's mapping).
uniform samplerCube uEnvironment;
uniform float uEnvironmentMaxLod;
uniform float uEnvironmentIntensity;
// World from rendered space: the transposed linear part of the reflection product (orthogonal),
// so a reflected pass looks the environment up where the mirror sends the ray.
uniform mat3 uEnvironmentFrame;

vec3 environmentRadiance(vec3 renderedDirection, float roughness) {
  vec3 d = uEnvironmentFrame * renderedDirection;
  return textureLod(uEnvironment, d, uEnvironmentMaxLod * roughness * (2.0 - roughness)).rgb * uEnvironmentIntensity;
}

// Diffuse light from the environment: its roughest level, a cosine-like average of the sphere
// (as three.js reads its PMREM for irradiance).
vec3 environmentIrradiance(vec3 renderedNormal) {
  return environmentRadiance(renderedNormal, 1.0);
}
`;

// The lit shader's shadow lookup, shared with the mirror-surface shader so that a surface shows
// the same soft shadow edge whichever draws it. Needs vShadow (the world position in the light's
// clip space) and the uniforms uShadows, uShadowTexel and uShadowMap (sampler2DShadow).
export const SHADOW_PCF_CHUNK = /* glsl */ `
float shadowFactor() {
  if (uShadows < 0.5) return 1.0;
  vec3 coord = vShadow.xyz / vShadow.w;
  if (coord.x < 0.0 || coord.x > 1.0 || coord.y < 0.0 || coord.y > 1.0 || coord.z > 1.0) return 1.0;
  // A 3x3 box of hardware-filtered comparisons (a soft, stable PCF edge) in four taps: per axis
  // the nine taps weigh texel columns base-1 .. base+2 by (1 - f, 1, 1, f), which two bilinear
  // taps reproduce, (1 - f, 1) at base - 1 + 1 / (2 - f) and (1, f) at base + 1 + f / (1 + f).
  vec2 texel = coord.xy / uShadowTexel - 0.5;
  vec2 base = floor(texel);
  vec2 f = texel - base;
  vec2 w0 = 2.0 - f;
  vec2 w1 = 1.0 + f;
  vec2 p0 = (base - 0.5 + 1.0 / w0) * uShadowTexel;
  vec2 p1 = (base + 1.5 + f / w1) * uShadowTexel;
  float z = coord.z - 0.0015;
  float sum = w0.x * w0.y * texture(uShadowMap, vec3(p0.x, p0.y, z))
    + w1.x * w0.y * texture(uShadowMap, vec3(p1.x, p0.y, z))
    + w0.x * w1.y * texture(uShadowMap, vec3(p0.x, p1.y, z))
    + w1.x * w1.y * texture(uShadowMap, vec3(p1.x, p1.y, z));
  return sum / 9.0;
}
`;
