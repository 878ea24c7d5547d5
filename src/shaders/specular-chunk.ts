// KHR_materials_ior and KHR_materials_specular (the lit shader's SPECULAR variant): the
// dielectric F0 from the index of refraction, tinted and weighted as the specification says,
// dielectric_f0 = min(F0(ior) specularColor, 1) specular, dielectric_f90 = specular. The shader
// takes them as f0 = min(F0(ior) specularColor, 1) and a weight (specular) on every dielectric
// Fresnel term. Needs hasMap and mapUv (map slots 10 and 11). src/math/physical-brdf.ts has the
// same formulas for the tests.

export const SPECULAR_CHUNK = /* glsl */ `
uniform float uIor;
uniform float uSpecular;
uniform vec3 uSpecularColor;   // linear rgb
#ifndef NO_SPECULAR_MAPS
uniform sampler2D uSpecularMap;       // A: the strength
uniform sampler2D uSpecularColorMap;  // sRGB rgb: the tint
#endif

void dielectricSpecular(out vec3 f0, out float weight) {
  float r = (uIor - 1.0) / (uIor + 1.0);
  vec3 tint = uSpecularColor;
  weight = uSpecular;
#ifndef NO_SPECULAR_MAPS
  if (hasMap(10)) weight *= texture(uSpecularMap, mapUv(10)).a;
  if (hasMap(11)) tint *= texture(uSpecularColorMap, mapUv(11)).rgb;
#endif
  f0 = min(vec3(r * r) * tint, vec3(1.0));
}
`;
