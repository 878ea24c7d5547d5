// The material of a lit draw's pixel: the draw's uniforms, or, in the COPIES variants (gathered
// draws, render/copy-groups.ts), each copy's own colour, metalness and roughness, which its
// matrix's fourth row carries (render/copy-material.ts) and the vertex shader hands on flat.

/** Vertex side: `passCopyMaterial()` hands the copy's fourth row on (nothing without COPIES). */
export const COPY_MATERIAL_OUT_CHUNK = /* glsl */ `
void passCopyMaterial() {
#ifdef COPIES
  vCopyMaterial = vec4(instanceMatrix[0][3], instanceMatrix[1][3], instanceMatrix[2][3], instanceMatrix[3][3]);
#endif
}
`;

/** Fragment side: the base colour before maps (alpha the opacity), and metalness and roughness with their map. */
export const COPY_MATERIAL_CHUNK = /* glsl */ `
vec4 materialColor() {
#ifdef COPIES
  return vec4(vCopyMaterial.rgb, uColor.a);
#else
  return uColor;
#endif
}
vec2 materialMetalRoughness() {
#ifdef COPIES
  // 12 bits each in one float, exact below 2^24 (copy-material.ts's packMetalRough).
  float metalSteps = floor(vCopyMaterial.a / 4096.0);
  vec2 metalRoughness = vec2(metalSteps / 4095.0, (vCopyMaterial.a - metalSteps * 4096.0) / 4095.0);
#else
  vec2 metalRoughness = vec2(uMetalness, uRoughness);
#endif
  // glTF's layout: B = metalness, G = roughness.
  if (hasMap(1)) metalRoughness *= texture(uMetalnessRoughnessMap, mapUv(1)).bg;
  return metalRoughness;
}
`;
