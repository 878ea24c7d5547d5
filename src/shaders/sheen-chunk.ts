// KHR_materials_sheen (the lit shader's SHEEN variant): the Charlie distribution and
// visibility (Estevez and Kulla 2017, with the specification's fit of the masking term) for
// the sun; the sheen's directional albedo E(n.v, roughness), from the B channel of the BRDF
// table, for the environment's light (times the irradiance: the lobe is broad) and for the
// albedo scaling of the base, 1 - max(sheenColor) E (src/math/physical-brdf.ts). Needs hasMap,
// mapUv, PI and uBRDFTable (map slots 8 and 9).

export const SHEEN_CHUNK = /* glsl */ `
uniform vec3 uSheenColor;      // linear rgb
uniform float uSheenRoughness;
uniform sampler2D uSheenColorMap;      // sRGB rgb
uniform sampler2D uSheenRoughnessMap;  // A


float charlieDistribution(float nDotH, float alpha) {
  float inverse = 1.0 / alpha;
  float sin2 = max(1.0 - nDotH * nDotH, 0.0);
  return (2.0 + inverse) * pow(sin2, inverse * 0.5) / (2.0 * PI);
}

float charlieL(float x, float alpha) {
  float t = (1.0 - alpha) * (1.0 - alpha);
  float a = mix(21.5473, 25.3245, t);
  float b = mix(3.82987, 3.32435, t);
  float c = mix(0.19823, 0.16801, t);
  float d = mix(-1.97760, -1.27393, t);
  float e = mix(-4.32054, -4.85967, t);
  return a / (1.0 + b * pow(x, c)) + d * x + e;
}

float charlieLambda(float cosTheta, float alpha) {
  return cosTheta < 0.5 ? exp(charlieL(cosTheta, alpha)) : exp(2.0 * charlieL(0.5, alpha) - charlieL(1.0 - cosTheta, alpha));
}

// The sheen's reflection of the sun (white, before radiance and shadow): D V n.l.
float sheenSun(float nDotH, float nDotL, float nDotV, float alpha) {
  float visibility = 1.0 / ((1.0 + charlieLambda(nDotV, alpha) + charlieLambda(nDotL, alpha)) * 4.0 * nDotV * nDotL);
  return charlieDistribution(nDotH, alpha) * visibility * nDotL;
}

// The white sheen's directional albedo (the table's rows are roughness 0 to 1, as for the split sum).
float sheenAlbedo(float nDotV, float roughness) {
  float rows = float(textureSize(uBRDFTable, 0).y);
  return texture(uBRDFTable, vec2(nDotV, (roughness * (rows - 1.0) + 0.5) / rows)).b;
}

// The sheen's colour and roughness here, and scaling = 1 - max(color) E(n.v): what of the
// base's light the sheen leaves it.
void sheenInputs(float nDotV, out vec3 color, out float roughness, out float scaling) {
  color = uSheenColor;
  roughness = uSheenRoughness;
  if (hasMap(8)) color *= texture(uSheenColorMap, mapUv(8)).rgb;
  if (hasMap(9)) roughness *= texture(uSheenRoughnessMap, mapUv(9)).a;
  roughness = max(roughness, 0.07);
  scaling = 1.0 - max(color.r, max(color.g, color.b)) * sheenAlbedo(nDotV, roughness);
}
`;
