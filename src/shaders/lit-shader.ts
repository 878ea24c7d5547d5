// The one lit program every built-in object uses, in every colour pass: main, reflected at any
// depth, and the mirrors' own surfaces. Positions go model -> world (unreflected: the shadow
// lookup uses it) -> rendered (after the product of reflections: lighting and discard clipping
// use it, since the pass's discard plane is the mirror's plane in rendered space) -> clip.

import { BRDF_CHUNK, ENVIRONMENT_CHUNK, OUTPUT_CHUNK, SHADOW_PCF_CHUNK } from './pbr-chunks.js';
import { DEFORM_CHUNK } from './deform-chunk.js';
import { PHYSICAL_CHUNKS } from './physical-chunks.js';
import { INSTANCE_CHUNK, INSTANCE_NORMAL_CHUNK } from './instance-chunk.js';
import { LIT_VARYINGS_IN, LIT_VARYINGS_OUT } from './lit-varyings-chunk.js';
import { COPY_MATERIAL_CHUNK, COPY_MATERIAL_OUT_CHUNK } from './copy-material-chunk.js';
import { withDefines } from './shader-defines.js';
import { NORMAL_CHUNK } from './normal-chunk.js';

export const LIT_VERTEX = /* glsl */ `#version 300 es
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec2 uv;
layout(location = 3) in vec4 color;
layout(location = 4) in vec4 tangent; // xyz, w = handedness (glTF's TANGENT)
layout(location = 5) in vec2 uv1;

uniform mat4 uModel;
uniform mat3 uNormalMatrix;
uniform mat4 uReflection;
uniform mat4 uViewProjection;
uniform mat4 uShadowMatrix;

${LIT_VARYINGS_OUT}
${DEFORM_CHUNK}
${INSTANCE_CHUNK}
${INSTANCE_NORMAL_CHUNK}
${COPY_MATERIAL_OUT_CHUNK}
void main() {
  loadCopy();
#ifndef BARE
  vUv = uv;
#endif
#if !defined(BARE) && !defined(LEAN)
  vUv1 = uv1;
  vColor = color;
#endif
  vec3 meshPosition = position;
  vec3 meshNormal = normal;
  vec3 meshTangent = tangent.xyz;
#ifdef DEFORM
  deform(meshPosition, meshNormal, meshTangent);
#endif
  // Tangent and bitangent are directions on the surface: they move with the model matrix (not
  // the normal matrix) and with the reflections, which also carries any mirroring's handedness.
#if !defined(BARE) && !defined(LEAN)
  mat3 renderedFromModel = mat3(uReflection) * modelLinear();
  vTangent = renderedFromModel * meshTangent;
  vBitangent = renderedFromModel * (cross(meshNormal, meshTangent) * tangent.w);
#endif
  vec4 world = modelPoint(meshPosition);
  vec4 rendered = uReflection * world;
  vRendered = rendered.xyz;
  // A reflection is orthogonal, so its linear part is its own inverse transpose.
  vNormal = mat3(uReflection) * modelNormal(meshNormal);
  // Shadows are looked up at the unreflected position, in the original light's map.
  vShadow = uShadowMatrix * world;
  gl_Position = uViewProjection * rendered;
  passCopyMaterial();
}
`;

export const LIT_FRAGMENT = /* glsl */ `#version 300 es
precision highp float;
precision highp sampler2DShadow;

${LIT_VARYINGS_IN}

uniform vec4 uColor;          // base colour, linear rgb; alpha = opacity
// The material's textures, bit i of uMaps set when map i is bound: 0 base colour (sRGB, times
// uColor), 1 metalness (B) and roughness (G), 2 normal (tangent space), 3 occlusion (R),
// 4 emissive (sRGB, times uEmissive); 5 to 13 the extensions' (physical-chunks.ts). Bit i of
// uUvSets: map i reads the second uv set.
uniform sampler2D uBaseColorMap;
uniform sampler2D uMetalnessRoughnessMap;
uniform sampler2D uNormalMap;
uniform sampler2D uOcclusionMap;
uniform sampler2D uEmissiveMap;
uniform int uMaps;
uniform int uUvSets;
#ifndef MAP_SLOTS
#define MAP_SLOTS 5
#endif
uniform mat3 uUvTransforms[MAP_SLOTS]; // KHR_texture_transform per map (identity for none)
uniform float uNormalScale;
uniform float uOcclusionStrength;
uniform float uUnlit;         // 1: the base colour as it is (KHR_materials_unlit)
// 1: the mesh has vertex colours (a disabled attribute reads (0, 0, 0, 1), so it is not used then).
uniform float uHasVertexColors;
uniform int uAlphaMode;       // 0 opaque, 1 mask (only in the discard variant), 2 blend
uniform float uAlphaCutoff;
uniform float uMetalness;
uniform float uRoughness;     // perceptual: GGX alpha = roughness²
uniform vec3 uEmissive;       // linear rgb, times the emissive intensity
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
#ifdef OBJECT_NORMALS
// The vertex shader's: an object-space normal map's normal goes to rendered space by them.
uniform mat3 uNormalMatrix;
uniform mat4 uReflection;
#endif
${BRDF_CHUNK}
${ENVIRONMENT_CHUNK}
${OUTPUT_CHUNK}
out vec4 outColor;

${SHADOW_PCF_CHUNK}
bool hasMap(int i) {
#ifdef BARE
  return false;
#else
#ifdef LEAN
  // LEAN draws have no normal map (its tangent frame is not passed on).
  if (i == 2) return false;
#endif
  return ((uMaps >> i) & 1) == 1;
#endif
}

vec2 mapUv(int i) {
#ifdef LEAN
  vec2 uv = vUv;
#else
  vec2 uv = ((uUvSets >> i) & 1) == 1 ? vUv1 : vUv;
#endif
  return (uUvTransforms[i] * vec3(uv, 1.0)).xy;
}

${NORMAL_CHUNK}
${PHYSICAL_CHUNKS}
${COPY_MATERIAL_CHUNK}
void main() {
#ifdef CLIP_DISCARD
  if (dot(uClipPlane, vec4(vRendered, 1.0)) < 0.0) discard;
#endif
  vec4 baseColor = materialColor();
  if (hasMap(0)) baseColor *= texture(uBaseColorMap, mapUv(0));
#if !defined(BARE) && !defined(LEAN)
  if (uHasVertexColors > 0.5) baseColor *= vColor;
#endif
#ifdef CLIP_DISCARD
  if (uAlphaMode == 1 && baseColor.a < uAlphaCutoff) discard;
#endif
  float opacity = uAlphaMode == 2 ? baseColor.a : 1.0;
  if (uUnlit > 0.5) {
    outColor = vec4(outputColor(baseColor.rgb), opacity);
    return;
  }
  vec3 n = shadingNormal();
  vec3 v = normalize(uCameraPosition - vRendered);
  float nDotV = clamp(abs(dot(n, v)), 1e-4, 1.0);
  vec2 metalRoughness = materialMetalRoughness();
  float metalness = metalRoughness.x;
  float roughness = metalRoughness.y;
  // Specular anti-aliasing, as three.js and Filament: where the geometric normal turns within a
  // pixel (a small or curved surface), the lobe widens by as much, so highlights do not sparkle.
#ifdef OBJECT_NORMALS
  // The full mesh's normal turns as the baked one does, not as the level's larger triangles'.
  vec3 geometric = n;
#else
  vec3 geometric = normalize(vNormal);
#endif
  vec3 dxy = max(abs(dFdx(geometric)), abs(dFdy(geometric)));
  float curvature = max(max(dxy.x, dxy.y), dxy.z);
  roughness = min(max(clamp(roughness, 0.0, 1.0), 0.045) + curvature, 1.0);
  float alpha = max(roughness * roughness, MIN_ALPHA);
  vec3 diffuseColor = baseColor.rgb * (1.0 - metalness);
  float specularOn = 1.0 - uMirrorSurface;
  // The dielectric's F0 and the weight of its Fresnel terms (KHR_materials_ior, _specular).
#ifdef SPECULAR
  vec3 dielectricF0;
  float specularWeight;
  dielectricSpecular(dielectricF0, specularWeight);
#else
  const vec3 dielectricF0 = vec3(0.04);
  const float specularWeight = 1.0;
#endif
  // What of the base's diffuse light stays diffuse (the rest is transmitted).
#ifdef TRANSMISSION
  float transmission = transmissionFactor() * (1.0 - metalness);
  float diffuseKept = 1.0 - transmission;
#else
  const float diffuseKept = 1.0;
#endif
  vec3 f0 = mix(dielectricF0, baseColor.rgb, metalness) * specularOn;
  // The split sum's (scale, bias) of f0; rows are roughness 0 to 1 inclusive.
  float tableSize = float(textureSize(uBRDFTable, 0).y);
  vec2 brdf = texture(uBRDFTable, vec2(nDotV, (roughness * (tableSize - 1.0) + 0.5) / tableSize)).rg;

  vec3 color = uEmissive;
  if (hasMap(4)) color *= texture(uEmissiveMap, mapUv(4)).rgb;
  // The sun: Lambert diffuse and GGX specular (glTF appendix B), shadowed.
  float nDotL = dot(n, uLightDirection);
  // 0 where the surface turns from the sun (the coat's sun light too: its normal is the surface's, bent).
  float shadow = 0.0;
#ifdef SHEEN
  vec3 sheenColor;
  float sheenRoughness, sheenScaling;
  sheenInputs(nDotV, sheenColor, sheenRoughness, sheenScaling);
  float sheenAlpha = sheenRoughness * sheenRoughness;
  vec3 sheenLight = vec3(0.0);
#endif
  // Faces turned from the sun get none of it: skip the four shadow taps.
  if (nDotL > 0.0) {
    vec3 h = normalize(uLightDirection + v);
    float nDotH = max(dot(n, h), 0.0);
    float vDotH = max(dot(v, h), 0.0);
#ifdef SPECULAR
    vec3 fresnel = mix(fresnelSchlick(dielectricF0, vDotH) * specularWeight, fresnelSchlick(baseColor.rgb, vDotH), metalness) * specularOn;
#else
    vec3 fresnel = fresnelSchlick(f0, vDotH);
#endif
    // The light single scattering loses, added back (Turquin 2019, as three.js and Filament):
    // 1 + f0 (1 / Ess - 1), Ess = a + b the white metal's single-scattering albedo.
    vec3 compensation = 1.0 + f0 * (1.0 / max(brdf.x + brdf.y, 1e-3) - 1.0);
    // f0 = 0 (a mirror's surface) makes Schlick's term (1 - vh)^5, not 0: weigh it out too.
    vec3 specular = fresnel * specularOn * compensation * (distributionGGX(nDotH, alpha) * visibilitySmithGGX(nDotL, nDotV, alpha));
    // What the dielectric layer reflects does not reach the diffuse one (glTF's fresnel_mix).
    vec3 diffuse = (1.0 - fresnelSchlick(dielectricF0, vDotH) * (specularWeight * specularOn)) * diffuseColor * (diffuseKept / PI);
    shadow = mix(1.0, shadowFactor(), uShadowIntensity);
    color += (diffuse + specular) * uSunRadiance * (nDotL * shadow);
#ifdef SHEEN
    sheenLight = sheenColor * (sheenSun(nDotH, nDotL, nDotV, sheenAlpha) * shadow) * uSunRadiance;
#endif
  }
#ifdef PUNCTUAL_LIGHTS
  // The lights' chunk (punctual-chunk.ts) is inserted before main with this define.
  color += punctualLights(vRendered, n, v, nDotV, f0, diffuseColor, alpha, brdf, specularOn);
#endif
  // The environment: the split sum with multiple scattering for specular (for the dielectric
  // and the metal, mixed by metalness, as three.js), its roughest level (the irradiance) for
  // diffuse; occlusion darkens this light only (glTF: the sun's is shadowed instead).
  float occlusion = hasMap(3) ? 1.0 + uOcclusionStrength * (texture(uOcclusionMap, mapUv(3)).r - 1.0) : 1.0;
  vec3 singleDielectric, multipleDielectric, singleMetal, multipleMetal;
  multipleScattering(brdf, dielectricF0, singleDielectric, multipleDielectric);
  singleDielectric *= specularWeight;
  multipleDielectric *= specularWeight;
  multipleScattering(brdf, baseColor.rgb, singleMetal, multipleMetal);
  vec3 single = mix(singleDielectric, singleMetal, metalness) * specularOn;
  vec3 multiple = mix(multipleDielectric, multipleMetal, metalness) * specularOn;
  vec3 diffuseWeight = diffuseColor * (1.0 - (singleDielectric + multipleDielectric) * specularOn) * diffuseKept;
  // A rough lobe's light comes from nearer the normal than the mirror direction (three.js's
  // bend): it then gathers nothing from behind the surface.
  vec3 r = normalize(mix(reflect(-v, n), n, roughness * roughness * roughness * roughness));
  vec3 ambient = environmentRadiance(r, roughness) * single + environmentIrradiance(n) * (multiple + diffuseWeight);
  color += ambient * occlusion;
#ifdef TRANSMISSION
  // What the dielectric does not reflect passes through, tinted by the base colour (the spec's
  // specular_btdf times base colour), the copy's light refracted and absorbed.
  color += transmitted(n, v, roughness, transmission * (1.0 - singleDielectric - multipleDielectric) * baseColor.rgb, opacity);
#endif
#ifdef SHEEN
  color = color * sheenScaling + sheenLight + sheenColor * sheenAlbedo(nDotV, sheenRoughness) * environmentIrradiance(n) * occlusion;
#endif
#ifdef CLEARCOAT
  color = clearcoatOver(color, v, curvature, shadow, occlusion * specularOn, specularOn);
#endif

  if (uFresnel > 0.5) opacity += (1.0 - opacity) * pow(1.0 - nDotV, 5.0);
  outColor = vec4(outputColor(color), opacity);
}
`;

/**
 * The lit fragment shader for passes with a discard plane (clipping="discard"). Only those use
 * it: a shader that can discard makes the rasterizer test depth and stencil after shading
 * instead of before, so every other pass uses {@link LIT_FRAGMENT}, which never discards.
 */
export const LIT_FRAGMENT_DISCARD = withDefines(LIT_FRAGMENT, 'CLIP_DISCARD');
