// The terms of glTF's material extensions (the Khronos specifications of KHR_materials_ior,
// _specular, _clearcoat, _sheen and _volume), in the shape the lit shader's physical chunks
// compute them (src/shaders/*-chunk.ts), so that the unit tests can check the formulas.

import { fresnelSchlick } from './brdf.js';

/** The F0 of a dielectric of index of refraction `ior` in air (KHR_materials_ior): ((ior − 1) / (ior + 1))². */
export function f0FromIor(ior: number): number {
  const r = (ior - 1) / (ior + 1);
  return r * r;
}

/**
 * The dielectric F0 of KHR_materials_specular: min(F0(ior) · specularColor, 1) · specular, per
 * channel; its F90 is `specular` (the weight the shader's Fresnel terms take). Writes `out`.
 */
export function dielectricSpecularF0(out: number[] | Float64Array, ior: number, specular: number, specularColor: ArrayLike<number>): number[] | Float64Array {
  const f0 = f0FromIor(ior);
  for (let i = 0; i < 3; i++) out[i] = Math.min(f0 * specularColor[i], 1) * specular;
  return out;
}

/** The coat's Fresnel at the view (IOR 1.5, F0 0.04), the weight with which it covers the base. */
export function clearcoatFresnel(nDotV: number): number {
  return fresnelSchlick(0.04, nDotV);
}

/**
 * KHR_materials_clearcoat's layering, fresnel_coat: the base loses what the coat reflects,
 * `base (1 − clearcoat · Fc) + clearcoat · coat`, with Fc the coat's Fresnel and `coat` its
 * specular light (its own Fresnel included).
 */
export function clearcoatLayer(base: number, coat: number, clearcoat: number, coatFresnel: number): number {
  return base * (1 - clearcoat * coatFresnel) + clearcoat * coat;
}

/** Sheen roughness below this is drawn at this (the Charlie lobe's 1 / α exponent grows without bound). */
export const MIN_SHEEN_ROUGHNESS = 0.07;

/**
 * The Charlie distribution of KHR_materials_sheen (Estevez and Kulla 2017):
 * D(h) = (2 + 1 / α) sin(θh)^(1 / α) / (2π), α = sheenRoughness².
 */
export function charlieDistribution(nDotH: number, alpha: number): number {
  const inverse = 1 / alpha;
  const sin2 = Math.max(1 - nDotH * nDotH, 0);
  return ((2 + inverse) * Math.pow(sin2, inverse * 0.5)) / (2 * Math.PI);
}

/** The fitted exponent l(x) of the Charlie masking term (KHR_materials_sheen's table of a..e). */
function charlieL(x: number, alpha: number): number {
  const t = (1 - alpha) * (1 - alpha);
  const a = 21.5473 + (25.3245 - 21.5473) * t;
  const b = 3.82987 + (3.32435 - 3.82987) * t;
  const c = 0.19823 + (0.16801 - 0.19823) * t;
  const d = -1.9776 + (-1.27393 + 1.9776) * t;
  const e = -4.32054 + (-4.85967 + 4.32054) * t;
  return a / (1 + b * Math.pow(x, c)) + d * x + e;
}

/** Λ(cos θ) of the Charlie masking: exp(l(cos θ)) below 0.5, exp(2 l(0.5) − l(1 − cos θ)) above. */
function charlieLambda(cosTheta: number, alpha: number): number {
  return cosTheta < 0.5 ? Math.exp(charlieL(cosTheta, alpha)) : Math.exp(2 * charlieL(0.5, alpha) - charlieL(1 - cosTheta, alpha));
}

/** KHR_materials_sheen's visibility V = 1 / ((1 + Λ(n·v) + Λ(n·l)) 4 (n·v)(n·l)). */
export function charlieVisibility(nDotL: number, nDotV: number, alpha: number): number {
  return 1 / ((1 + charlieLambda(nDotV, alpha) + charlieLambda(nDotL, alpha)) * 4 * nDotV * nDotL);
}

/**
 * The sheen BRDF's directional albedo E(n·v) = ∫ D V (n·l) dl over the hemisphere (white sheen),
 * by the midpoint rule in (cos θl, φl) on a `steps` x 2·`steps` grid: the specification's
 * albedo scaling of the base is 1 − max(sheenColor) E. The sheen is smooth in both angles, so
 * 32 steps are within 0.5% of 256.
 */
export function sheenAlbedo(nDotV: number, sheenRoughness: number, steps: number): number {
  const r = Math.max(sheenRoughness, MIN_SHEEN_ROUGHNESS);
  const alpha = r * r;
  const vx = Math.sqrt(Math.max(0, 1 - nDotV * nDotV));
  let sum = 0;
  for (let i = 0; i < steps; i++) {
    const cosL = (i + 0.5) / steps;
    const sinL = Math.sqrt(1 - cosL * cosL);
    for (let j = 0; j < 2 * steps; j++) {
      const phi = ((j + 0.5) / (2 * steps)) * 2 * Math.PI;
      // h = normalize(v + l) with v = (vx, 0, nDotV), l = (sinL cos φ, sinL sin φ, cosL).
      const hx = vx + sinL * Math.cos(phi);
      const hy = sinL * Math.sin(phi);
      const hz = nDotV + cosL;
      const nDotH = hz / Math.hypot(hx, hy, hz);
      sum += charlieDistribution(nDotH, alpha) * charlieVisibility(cosL, nDotV, alpha) * cosL;
    }
  }
  // dω = d(cos θ) dφ: the cell is (1 / steps) (2π / 2 steps).
  return (sum * Math.PI) / (steps * steps);
}

/**
 * Beer-Lambert attenuation of KHR_materials_volume: after `distance` in the volume white light
 * has attenuationColor^(distance / attenuationDistance), i.e. exp(−σ d) with
 * σ = −ln(attenuationColor) / attenuationDistance; an infinite distance absorbs nothing.
 */
export function volumeTransmittance(attenuationColor: number, attenuationDistance: number, distance: number): number {
  if (!Number.isFinite(attenuationDistance)) return 1;
  return Math.pow(attenuationColor, distance / attenuationDistance);
}

/**
 * The white sheen's directional albedo in the BRDF table's layout (environmentBRDFTable): n·v
 * along x at texel centres, sheen roughness along y from 0 to 1 inclusive; `steps` as for
 * {@link sheenAlbedo}.
 */
export function sheenAlbedoTable(size: number, steps: number): Float32Array {
  const table = new Float32Array(size * size);
  for (let y = 0; y < size; y++) {
    for (let x = 0; x < size; x++) table[y * size + x] = sheenAlbedo((x + 0.5) / size, y / (size - 1), steps);
  }
  return table;
}

/**
 * Undoes {@link toneMapPBRNeutral} as the transmission's decoding of its copy does
 * (transmission-chunk.ts): the shoulder's peak compression (not its desaturation, so exact only
 * below the shoulder, 0.76), then the toe's offset. Writes linear RGB into `out`.
 */
export function untoneMapPBRNeutral(out: Float64Array | number[], r: number, g: number, b: number): Float64Array | number[] {
  const startCompression = 0.8 - 0.04;
  const d = 1 - startCompression;
  const peak = Math.max(r, g, b);
  if (peak >= startCompression) {
    const original = (d * d) / (1 - Math.min(peak, 0.999)) - d + startCompression;
    r *= original / peak;
    g *= original / peak;
    b *= original / peak;
  }
  const m = Math.min(r, g, b);
  const offset = m < 0.04 ? Math.sqrt(m / 6.25) - m : 0.04;
  out[0] = r + offset;
  out[1] = g + offset;
  out[2] = b + offset;
  return out;
}
