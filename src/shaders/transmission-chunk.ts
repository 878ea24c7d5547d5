// KHR_materials_transmission with KHR_materials_volume (the lit shader's TRANSMISSION variant):
// the light behind the surface, read from a copy of the pass's drawing buffer made after its
// opaque draws (src/gl/scene-copy.ts), where the refracted ray leaves the volume: the ray
// refract(-v, n, 1 / ior) runs `thickness` (the mesh's units, so times the model's scale) through
// it, and is absorbed on the way by Beer-Lambert, attenuationColor^(distance / attenuationDistance).
// Rough transmission reads the copy's mips, at log2(width) roughness clamp(2 ior - 2, 0, 1)
// (the Khronos sample viewer's scaling of the lobe by the IOR). thickness 0 is a thin wall: no
// shift, no absorption. The copy holds what the canvas shows (exposed, tone mapped, sRGB), so it
// is decoded back to linear light first: the sRGB curve and PBR Neutral's toe exactly, its
// shoulder's compression without the desaturation (src/math/physical-brdf.ts has the same
// steps). Where the copy is see-through (a transparent background), the page is behind it, which
// the shader cannot see: half of it is taken as white light (tinted by the glass), half shows
// through by the surface's alpha (untinted: a canvas's alpha is one number), as three.js does.
// Needs hasMap, mapUv, vRendered and uExposure (map slots 12 and 13).

export const TRANSMISSION_CHUNK = /* glsl */ `
uniform float uTransmission;
uniform float uThickness;
uniform float uAttenuationDistance; // 0: infinite (no absorption)
uniform vec3 uAttenuationColor;
uniform vec3 uModelScale;           // the model matrix's scale per axis (thickness is in mesh units)
uniform sampler2D uTransmissionMap; // R
uniform sampler2D uThicknessMap;    // G
uniform sampler2D uSceneCopy;       // the pass's opaque scene, as displayed, with mips
uniform mat4 uViewProjection;

float transmissionFactor() {
  return hasMap(12) ? uTransmission * texture(uTransmissionMap, mapUv(12)).r : uTransmission;
}

vec3 srgbToLinear(vec3 c) {
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

// toneMapPBRNeutral's inverse: the shoulder's peak first, then the toe's offset.
vec3 untoneMapPBRNeutral(vec3 c) {
  const float startCompression = 0.8 - 0.04;
  const float d = 1.0 - startCompression;
  float peak = max(c.r, max(c.g, c.b));
  if (peak >= startCompression) {
    float original = d * d / (1.0 - min(peak, 0.999)) - d + startCompression;
    c *= original / peak;
  }
  float m = min(c.r, min(c.g, c.b));
  float offset = m < 0.04 ? sqrt(m / 6.25) - m : 0.04;
  return c + offset;
}

// The linear light behind the surface along the refracted view ray, absorbed by the volume;
// pageBehind: how much of the page behind a see-through canvas it lets through (the copy's
// missing coverage, times the mean absorption).
vec3 transmittedLight(vec3 n, vec3 v, float roughness, float ior, out float pageBehind) {
  float thickness = uThickness;
  if (hasMap(13)) thickness *= texture(uThicknessMap, mapUv(13)).g;
  vec3 ray = normalize(refract(-v, n, 1.0 / ior)) * thickness * uModelScale;
  vec4 clip = uViewProjection * vec4(vRendered + ray, 1.0);
  vec2 uv = clip.xy / clip.w * 0.5 + 0.5;
  float lod = log2(float(textureSize(uSceneCopy, 0).x)) * roughness * clamp(ior * 2.0 - 2.0, 0.0, 1.0);
  vec4 behind = textureLod(uSceneCopy, uv, lod);
  // What the canvas does not cover is taken as half white, half the page itself (three.js's
  // guess for a see-through canvas: it clears its copy to white at alpha 0.5).
  float uncovered = 1.0 - behind.a;
  vec3 light = untoneMapPBRNeutral(srgbToLinear(behind.rgb)) / uExposure + 0.5 * uncovered;
  vec3 absorbed = uAttenuationDistance > 0.0 ? pow(uAttenuationColor, vec3(length(ray) / uAttenuationDistance)) : vec3(1.0);
  pageBehind = 0.5 * uncovered * dot(absorbed, vec3(1.0 / 3.0));
  return light * absorbed;
}

// The light that passes (passed: the share, per channel), and the page behind a see-through
// canvas through the surface's opacity.
vec3 transmitted(vec3 n, vec3 v, float roughness, vec3 passed, inout float opacity) {
  float pageBehind;
  vec3 light = passed * transmittedLight(n, v, roughness, uIor, pageBehind);
  opacity -= dot(passed, vec3(1.0 / 3.0)) * pageBehind;
  return light;
}
`;
