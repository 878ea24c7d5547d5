import { ACES_INPUT, ACES_OUTPUT, AGX_INSET, AGX_MAX_EV, AGX_MIN_EV, AGX_OUTSET, type ToneMapping } from '../tone-curves.js';
import { toneMapPBRNeutral } from './brdf.js';

// The tone-mapping curves, in TypeScript, for the tests and as the reference the shaders
// (shaders/tone-mapping-chunk.ts) follow line for line: scene-referred linear RGB (after the
// exposure) to display-referred linear RGB in 0..1, before the sRGB encoding.
// - neutral: Khronos PBR Neutral (the glTF sample viewer's and model-viewer's default): colours
//   below 0.76 pass (less a small toe), brighter ones roll off to white with some desaturation.
// - aces: Stephen Hill's fit of ACES's RRT and ODT (BakingLab), with three.js's 1 / 0.6 exposure
//   pre-scale, as three.js's ACESFilmicToneMapping and model-viewer's `aces`.
// - agx: Troy Sobotka's AgX base look with Benjamin Wrensch's polynomial sigmoid and his matrices
//   in sRGB primaries: three.js's AgXToneMapping (model-viewer's `agx`) has the same encoding and
//   sigmoid, with Filament's matrices and a Rec. 2020 round trip, so saturated colours differ a little.
// - linear: clamped at 1 (no curve), for comparisons and flat-shaded art.

export { TONE_MAPPINGS, TONE_MAPPING_INDEX, type ToneMapping } from '../tone-curves.js';

type RGB = [number, number, number];

const clamp01 = (v: number): number => Math.min(1, Math.max(0, v));

/** out = M · c for a row-major 3 x 3 matrix (the GLSL's mat3 literals are their transposes, column-major). */
function multiply(m: readonly number[], c: Readonly<RGB>): RGB {
  return [m[0] * c[0] + m[1] * c[1] + m[2] * c[2], m[3] * c[0] + m[4] * c[1] + m[5] * c[2], m[6] * c[0] + m[7] * c[1] + m[8] * c[2]];
}

/** Khronos PBR Neutral (math/brdf.ts has it, for the BRDF's tests too). */
export function toneMapNeutral(color: Readonly<RGB>): RGB {
  return toneMapPBRNeutral([0, 0, 0], color[0], color[1], color[2]) as RGB;
}


/** ACES filmic (Hill's fit, three.js's pre-scale). */
export function toneMapACES(color: Readonly<RGB>): RGB {
  const c = multiply(ACES_INPUT, [color[0] / 0.6, color[1] / 0.6, color[2] / 0.6]);
  const fitted = c.map((v) => (v * (v + 0.0245786) - 0.000090537) / (v * (0.983729 * v + 0.432951) + 0.238081)) as RGB;
  return multiply(ACES_OUTPUT, fitted).map(clamp01) as RGB;
}


/** AgX's sigmoid, a sixth-order polynomial on the log encoding in 0..1. */
export function agxContrast(x: number): number {
  const x2 = x * x;
  const x4 = x2 * x2;
  return 15.5 * x4 * x2 - 40.14 * x4 * x + 31.96 * x4 - 6.868 * x2 * x + 0.4298 * x2 + 0.1191 * x - 0.00232;
}

/** AgX (base look). */
export function toneMapAgX(color: Readonly<RGB>): RGB {
  const inset = multiply(AGX_INSET, color).map((v) => {
    const ev = Math.min(AGX_MAX_EV, Math.max(AGX_MIN_EV, Math.log2(Math.max(v, 1e-10))));
    return agxContrast((ev - AGX_MIN_EV) / (AGX_MAX_EV - AGX_MIN_EV));
  }) as RGB;
  // The sigmoid's output is display-encoded (a 2.2 power): back to linear for the sRGB encoding.
  return multiply(AGX_OUTSET, inset).map((v) => clamp01(Math.pow(Math.max(v, 0), 2.2))) as RGB;
}

/** No curve: clamped. */
export function toneMapLinear(color: Readonly<RGB>): RGB {
  return color.map(clamp01) as RGB;
}

/** The curve `mapping` of `color` (linear, exposed). */
export function toneMap(mapping: ToneMapping, color: Readonly<RGB>): RGB {
  switch (mapping) {
    case 'aces':
      return toneMapACES(color);
    case 'agx':
      return toneMapAgX(color);
    case 'linear':
      return toneMapLinear(color);
    default:
      return toneMapNeutral(color);
  }
}
