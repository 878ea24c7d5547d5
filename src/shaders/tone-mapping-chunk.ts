import { ACES_INPUT, ACES_OUTPUT, AGX_INSET, AGX_MAX_EV, AGX_MIN_EV, AGX_OUTSET } from '../tone-curves.js';

// The tone-mapping curves of math/tone-mapping.ts in GLSL (the same constants, tone-curves.ts,
// written into the source), chosen by `uToneMapping` (TONE_MAPPING_INDEX): one uniform branch per
// fragment, the same for the whole draw.

/** A row-major 3 x 3 matrix as a GLSL mat3 constructor (column-major). */
function mat3(m: readonly number[]): string {
  const f = (v: number) => (Number.isInteger(v) ? v.toFixed(1) : String(v));
  return `mat3(${[m[0], m[3], m[6], m[1], m[4], m[7], m[2], m[5], m[8]].map(f).join(', ')})`;
}

export const TONE_MAPPING_CHUNK = /* glsl */ `
uniform int uToneMapping;

// Khronos PBR Neutral: colours below 0.76 pass (less a small toe), brighter ones roll off to white.
vec3 toneMapPBRNeutral(vec3 color) {
  const float startCompression = 0.8 - 0.04;
  const float desaturation = 0.15;
  float x = min(color.r, min(color.g, color.b));
  float offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  color -= offset;
  float peak = max(color.r, max(color.g, color.b));
  if (peak < startCompression) return color;
  const float d = 1.0 - startCompression;
  float newPeak = 1.0 - d * d / (peak + d - startCompression);
  color *= newPeak / peak;
  float g = 1.0 - 1.0 / (desaturation * (peak - newPeak) + 1.0);
  return mix(color, vec3(newPeak), g);
}

vec3 toneMapACES(vec3 color) {
  vec3 v = ${mat3(ACES_INPUT)} * (color / 0.6);
  v = (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.432951) + 0.238081);
  return clamp(${mat3(ACES_OUTPUT)} * v, 0.0, 1.0);
}

vec3 toneMapAgX(vec3 color) {
  vec3 ev = clamp(log2(max(${mat3(AGX_INSET)} * color, vec3(1e-10))), ${AGX_MIN_EV}, ${AGX_MAX_EV});
  vec3 x = (ev - ${AGX_MIN_EV}) / (${AGX_MAX_EV} - ${AGX_MIN_EV});
  vec3 x2 = x * x;
  vec3 x4 = x2 * x2;
  vec3 encoded = 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 + 0.1191 * x - 0.00232;
  return clamp(pow(max(${mat3(AGX_OUTSET)} * encoded, vec3(0.0)), vec3(2.2)), 0.0, 1.0);
}

// A program compiled with TONE_MAPPING_FIXED (the lit program's variants) has one curve; the
// others choose by uToneMapping (each branch costs every pixel on a software rasterizer).
vec3 toneMap(vec3 color) {
#ifdef TONE_MAPPING_FIXED
#if TONE_MAPPING_FIXED == 1
  return toneMapACES(color);
#elif TONE_MAPPING_FIXED == 2
  return toneMapAgX(color);
#elif TONE_MAPPING_FIXED == 3
  return clamp(color, 0.0, 1.0);
#else
  return toneMapPBRNeutral(color);
#endif
#else
  if (uToneMapping == 1) return toneMapACES(color);
  if (uToneMapping == 2) return toneMapAgX(color);
  if (uToneMapping == 3) return clamp(color, 0.0, 1.0);
  return toneMapPBRNeutral(color);
#endif
}
`;
