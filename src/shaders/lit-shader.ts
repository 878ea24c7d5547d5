// The one lit program every built-in object uses, in every colour pass: main, reflected at any
// depth, and the mirrors' own surfaces. Positions go model -> world (unreflected: the shadow
// lookup uses it) -> rendered (after the product of reflections: lighting and discard clipping
// use it, since the pass's discard plane is the mirror's plane in rendered space) -> clip.

import { BRDF_CHUNK, ENVIRONMENT_CHUNK, OUTPUT_CHUNK } from './pbr-chunks.js';

export const LIT_VERTEX = /* glsl */ `#version 300 es
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 color;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uReflection;
uniform mat4 uViewProjection;
uniform mat4 uShadowMatrix;

out vec3 vRendered;
out vec3 vNormal;
out vec4 vShadow;
out vec2 vUv;
out vec4 vColor;

void main() {
  vUv = uv;
  vColor = color;
  vec4 world = uModel * vec4(position, 1.0);
  vec4 rendered = uReflection * world;
  vRendered = rendered.xyz;
  // A reflection is orthogonal, so its linear part is its own inverse transpose.
  vNormal = mat3(uReflection) * (uNormalMatrix * normal);
  // Shadows are looked up at the unreflected position, in the original light's map.
  vShadow = uShadowMatrix * world;
  gl_Position = uViewProjection * rendered;
}
`;

export const LIT_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
precision highp sampler2DShadow;

in vec3 vRendered;
in vec3 vNormal;
in vec4 vShadow;
in vec2 vUv;
in vec4 vColor;

uniform vec4 uColor;          // base colour, linear rgb; alpha = opacity
uniform sampler2D uBaseColorMap; // sRGB texture (sampled as linear), times uColor
uniform float uHasBaseColorMap;
// 1: the mesh has vertex colours (a disabled attribute reads (0, 0, 0, 1), so it is not used then).
uniform float uHasVertexColors;
uniform int uAlphaMode;       // 0 opaque, 1 mask (only in the discard variant), 2 blend
uniform float uAlphaCutoff;
uniform float uMetalness;
uniform float uRoughness;     // perceptual: GGX alpha = roughness²
uniform vec3 uEmissive;       // linear rgb
uniform float uFresnel;       // 1: opacity rises towards grazing angles (mirror surfaces)
// 1 for a mirror's surface: a diffuse film (tint, dust) over the reflection, with no specular
// term of its own, since a mirror's specular reflection is its reflection pass.
uniform float uMirrorSurface;
uniform vec3 uCameraPosition; // rendered space
uniform vec3 uLightDirection; // towards the sun, rendered space (reflected with the scene)
uniform vec3 uSunRadiance;    // the sun's colour times its intensity
uniform float uShadowIntensity;
uniform vec4 uClipPlane;      // rendered space; fragments with dot < 0 are discarded
uniform float uShadows;
uniform float uShadowTexel;
uniform sampler2DShadow uShadowMap;
uniform sampler2D uBRDFTable; // the split sum's (scale, bias) of f0 by (n.v, roughness)
${BRDF_CHUNK}
${ENVIRONMENT_CHUNK}
${OUTPUT_CHUNK}
out vec4 outColor;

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

void main() {
#ifdef CLIP_DISCARD
  if (dot(uClipPlane, vec4(vRendered, 1.0)) < 0.0) discard;
#endif
  vec3 n = normalize(vNormal);
  vec3 v = normalize(uCameraPosition - vRendered);
  // Two-sided: a back face seen through an opening is lit from its visible side.
  if (!gl_FrontFacing) n = -n;
  float nDotV = clamp(abs(dot(n, v)), 1e-4, 1.0);
  float roughness = clamp(uRoughness, 0.0, 1.0);
  float alpha = max(roughness * roughness, MIN_ALPHA);
  vec4 baseColor = uColor;
  if (uHasBaseColorMap > 0.5) baseColor *= texture(uBaseColorMap, vUv);
  if (uHasVertexColors > 0.5) baseColor *= vColor;
  vec3 diffuseColor = baseColor.rgb * (1.0 - uMetalness);
  vec3 f0 = mix(vec3(0.04), baseColor.rgb, uMetalness) * (1.0 - uMirrorSurface);

  vec3 color = uEmissive;
  // The sun: Lambert diffuse and GGX specular (glTF appendix B), shadowed.
  float nDotL = dot(n, uLightDirection);
  // Faces turned from the sun get none of it: skip the four shadow taps.
  if (nDotL > 0.0) {
    vec3 h = normalize(uLightDirection + v);
    float nDotH = max(dot(n, h), 0.0);
    float vDotH = max(dot(v, h), 0.0);
    vec3 fresnel = fresnelSchlick(f0, vDotH);
    // f0 = 0 (a mirror's surface) makes Schlick's term (1 - vh)^5, not 0: weigh it out too.
    vec3 specular = fresnel * (1.0 - uMirrorSurface) * (distributionGGX(nDotH, alpha) * visibilitySmithGGX(nDotL, nDotV, alpha));
    vec3 diffuse = (1.0 - fresnel * (1.0 - uMirrorSurface)) * diffuseColor / PI;
    float shadow = mix(1.0, shadowFactor(), uShadowIntensity);
    color += (diffuse + specular) * uSunRadiance * (nDotL * shadow);
  }
  // The environment: the split sum for specular, its roughest level for diffuse.
  vec2 brdf = texture(uBRDFTable, vec2(nDotV, roughness)).rg;
  vec3 specularWeight = (f0 * brdf.x + brdf.y) * (1.0 - uMirrorSurface);
  color += environmentRadiance(reflect(-v, n), roughness) * specularWeight;
  color += environmentIrradiance(n) * diffuseColor * (1.0 - specularWeight);

#ifdef CLIP_DISCARD
  if (uAlphaMode == 1 && baseColor.a < uAlphaCutoff) discard;
#endif
  float opacity = uAlphaMode == 2 ? baseColor.a : 1.0;
  if (uFresnel > 0.5) opacity += (1.0 - opacity) * pow(1.0 - nDotV, 5.0);
  outColor = vec4(outputColor(color), opacity);
}
`;

/**
 * The lit fragment shader for passes with a discard plane (clipping="discard"). Only those use
 * it: a shader that can discard makes the rasterizer test depth and stencil after shading
 * instead of before, so every other pass uses {@link LIT_FRAGMENT}, which never discards.
 */
export const LIT_FRAGMENT_DISCARD = LIT_FRAGMENT.replace('#version 300 es\n', '#version 300 es\n#define CLIP_DISCARD\n');
