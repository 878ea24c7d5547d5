// KHR_materials_clearcoat (the lit shader's CLEARCOAT variant): a GGX layer of IOR 1.5 (F0 0.04)
// over the base, with its own roughness and normal (the geometry's unless it has a normal map of
// its own). The base below loses what the coat reflects: fresnel_coat, base (1 - clearcoat Fc)
// + clearcoat coat, Fc the coat's Schlick Fresnel at n.v (src/math/physical-brdf.ts). Needs
// hasMap, mapUv, surfaceNormal, bentNormal, the BRDF and environment chunks and the sun's
// uniforms (map slots 5, 6, 7).

export const CLEARCOAT_CHUNK = /* glsl */ `
uniform float uClearcoat;
uniform float uClearcoatRoughness;
uniform float uClearcoatNormalScale;
uniform sampler2D uClearcoatMap;          // R: the strength
uniform sampler2D uClearcoatRoughnessMap; // G: the roughness
uniform sampler2D uClearcoatNormalMap;    // tangent space

// The coat's strength, perceptual roughness (not yet widened) and normal at this fragment.
void clearcoatInputs(out float factor, out float roughness, out vec3 normal) {
  factor = uClearcoat;
  roughness = uClearcoatRoughness;
  if (hasMap(5)) factor *= texture(uClearcoatMap, mapUv(5)).r;
  if (hasMap(6)) roughness *= texture(uClearcoatRoughnessMap, mapUv(6)).g;
  normal = surfaceNormal();
  if (hasMap(7)) {
    vec3 m = texture(uClearcoatNormalMap, mapUv(7)).xyz * 2.0 - 1.0;
    m.xy *= uClearcoatNormalScale;
    normal = bentNormal(normal, m);
  }
}

// The coat's specular reflection of the sun (before radiance and shadow): F D V n.l, F0 0.04.
float clearcoatSun(vec3 n, vec3 v, vec3 l, float alpha) {
  float nDotL = dot(n, l);
  if (nDotL <= 0.0) return 0.0;
  vec3 h = normalize(l + v);
  float nDotV = clamp(abs(dot(n, v)), 1e-4, 1.0);
  float f = fresnelSchlick(vec3(0.04), max(dot(v, h), 0.0)).x;
  return f * distributionGGX(max(dot(n, h), 0.0), alpha) * visibilitySmithGGX(nDotL, nDotV, alpha) * nDotL;
}

// The base's light under the coat, and the coat's own reflection of the sun (shadowed by
// shadow, times sunOn) and of the environment (times environmentOn: occlusion, and 0 on a
// mirror's film). curvature widens the coat's lobe as the base's (specular anti-aliasing).
vec3 clearcoatOver(vec3 base, vec3 v, float curvature, float shadow, float environmentOn, float sunOn) {
  float factor, roughness;
  vec3 n;
  clearcoatInputs(factor, roughness, n);
  roughness = min(max(clamp(roughness, 0.0, 1.0), 0.045) + curvature, 1.0);
  float alpha = max(roughness * roughness, MIN_ALPHA);
  float nDotV = clamp(abs(dot(n, v)), 1e-4, 1.0);
  float fresnel = fresnelSchlick(vec3(0.04), nDotV).x;
  float rows = float(textureSize(uBRDFTable, 0).y);
  vec2 brdf = texture(uBRDFTable, vec2(nDotV, (roughness * (rows - 1.0) + 0.5) / rows)).rg;
  vec3 coat = clearcoatSun(n, v, uLightDirection, alpha) * (shadow * sunOn) * uSunRadiance
    + environmentRadiance(reflect(-v, n), roughness) * (0.04 * brdf.x + brdf.y) * environmentOn;
  return base * (1.0 - factor * fresnel) + factor * coat;
}
`;
