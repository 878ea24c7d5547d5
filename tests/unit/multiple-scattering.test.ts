import { describe, expect, it } from 'vitest';
import {
  alphaFromRoughness, distributionGGX, environmentBRDFTable, fresnelSchlick, hammersley, importanceSampleGGX, visibilitySmithGGX,
} from '../../src/math/brdf';
import { averageFresnel, environmentSpecular, specularEnergyCompensation } from '../../src/math/multiple-scattering';
import { BRDF_TABLE_SAMPLES, BRDF_TABLE_SIZE } from '../../src/gl/environment-maps';

// The white furnace test (#31): a white metal under a uniform white light reflects all of it,
// at every roughness, within 3%. The split sum's (a, b) are read from the table the GPU gets,
// bilinearly at (n·v, roughness) as the lit shader's texture() reads it (clamped at the edges).

const TABLE = environmentBRDFTable(BRDF_TABLE_SIZE, BRDF_TABLE_SAMPLES);

/** The table at (n·v, roughness), bilinear between texel centres, clamped: what the shader reads (rows are roughness 0 to 1). */
function lookUp(nDotV: number, roughness: number): [number, number] {
  const n = BRDF_TABLE_SIZE;
  const fx = Math.min(Math.max(nDotV * n - 0.5, 0), n - 1);
  const fy = roughness * (n - 1);
  const x0 = Math.floor(fx);
  const y0 = Math.floor(fy);
  const x1 = Math.min(x0 + 1, n - 1);
  const y1 = Math.min(y0 + 1, n - 1);
  const tx = fx - x0;
  const ty = fy - y0;
  const at = (x: number, y: number, c: number) => TABLE[2 * (y * n + x) + c];
  const channel = (c: number) =>
    (at(x0, y0, c) * (1 - tx) + at(x1, y0, c) * tx) * (1 - ty) + (at(x0, y1, c) * (1 - tx) + at(x1, y1, c) * tx) * ty;
  return [channel(0), channel(1)];
}

const ROUGHNESS = [0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1];
const VIEWS = [0.2, 0.4, 0.6, 0.8, 0.95];

/**
 * ∫ f_spec(l, v) (n·l) dl for f0 = 1 (F = 1: D·V), independent of the table: a midpoint rule over
 * the hemisphere of l for rough lobes, 16384 GGX half vectors (importance sampled) for sharp ones.
 */
function whiteMetalAlbedo(roughness: number, nDotV: number): number {
  const alpha = alphaFromRoughness(roughness);
  const vx = Math.sqrt(1 - nDotV * nDotV);
  if (roughness < 0.3) {
    const samples = 16384;
    const point = [0, 0];
    const h = [0, 0, 0];
    let sum = 0;
    for (let i = 0; i < samples; i++) {
      hammersley(point, i, samples);
      importanceSampleGGX(h, point[0], point[1], alpha);
      const vDotH = vx * h[0] + nDotV * h[2];
      const nDotL = 2 * vDotH * h[2] - nDotV;
      if (nDotL <= 0 || vDotH <= 0) continue;
      sum += (4 * visibilitySmithGGX(nDotL, nDotV, alpha) * nDotL * vDotH) / h[2];
    }
    return sum / samples;
  }
  const steps = 400;
  let sum = 0;
  for (let i = 0; i < steps; i++) {
    const theta = ((i + 0.5) / steps) * (Math.PI / 2);
    const nDotL = Math.cos(theta);
    const sinL = Math.sin(theta);
    for (let j = 0; j < steps; j++) {
      const phi = ((j + 0.5) / steps) * 2 * Math.PI;
      const lx = sinL * Math.cos(phi);
      const ly = sinL * Math.sin(phi);
      const hx = lx + vx;
      const hz = nDotL + nDotV;
      const length = Math.hypot(hx, ly, hz);
      const f = distributionGGX(hz / length, alpha) * visibilitySmithGGX(nDotL, nDotV, alpha);
      sum += f * nDotL * sinL;
    }
  }
  return sum * (Math.PI / 2 / steps) * ((2 * Math.PI) / steps);
}

describe('the white furnace test', () => {
  it.each(ROUGHNESS)('environment light: a white metal reflects 1 ± 3%% of a uniform white environment (roughness %s)', (roughness) => {
    const out = [0, 0];
    for (const nDotV of VIEWS) {
      const [a, b] = lookUp(nDotV, roughness);
      environmentSpecular(out, 1, a, b);
      // The prefiltered radiance and the irradiance of a uniform environment are both 1.
      expect(Math.abs(out[0] + out[1] - 1), `n·v ${nDotV}: single ${out[0].toFixed(3)} + multiple ${out[1].toFixed(3)}`).toBeLessThan(0.03);
    }
  });

  it.each(ROUGHNESS)('sun: a white metal lit from every direction reflects 1 ± 3%% with the compensation (roughness %s)', (roughness) => {
    for (const nDotV of VIEWS) {
      const single = whiteMetalAlbedo(roughness, nDotV);
      const [a, b] = lookUp(nDotV, roughness);
      const compensated = single * specularEnergyCompensation(1, a, b);
      expect(Math.abs(compensated - 1), `n·v ${nDotV}: single ${single.toFixed(3)}, compensated ${compensated.toFixed(3)}`).toBeLessThan(0.03);
    }
  });

  it('without it the loss is real: single scattering keeps 0.4-0.6 of the light at roughness 1 (the issue saw 0.31-0.45)', () => {
    for (const nDotV of VIEWS) {
      const [a, b] = lookUp(nDotV, 1);
      expect(a + b).toBeGreaterThan(0.3);
      expect(a + b).toBeLessThan(0.65);
    }
    const [a, b] = lookUp(0.9, 0);
    expect(a + b).toBeGreaterThan(0.97);
  });
});

describe('coloured and dark metals', () => {
  it('a coloured metal gains less than a white one, and never more than its own colour allows', () => {
    const out = [0, 0];
    const [a, b] = lookUp(0.7, 1);
    for (const f0 of [0.05, 0.3, 0.6, 0.95]) {
      environmentSpecular(out, f0, a, b);
      const total = out[0] + out[1];
      expect(total).toBeGreaterThan(out[0]);
      // Each bounce keeps at most Favg of what hits it: the sum stays below the white metal's 1.
      expect(total).toBeLessThan(1);
      expect(out[1] / out[0]).toBeLessThan((1 - (a + b)) / (a + b) + 1e-9);
    }
  });

  it('the sun\'s factor is 1 for f0 = 0 and 1 / Ess for f0 = 1; Favg is f0 + (1 - f0) / 21', () => {
    expect(specularEnergyCompensation(0, 0.3, 0.1)).toBe(1);
    expect(specularEnergyCompensation(1, 0.3, 0.1)).toBeCloseTo(2.5, 12);
    expect(averageFresnel(0)).toBeCloseTo(1 / 21, 12);
    expect(averageFresnel(1)).toBe(1);
    // Favg is the cosine-weighted mean of Schlick's Fresnel: 2 ∫ F(μ) μ dμ.
    let mean = 0;
    const steps = 10000;
    for (let i = 0; i < steps; i++) {
      const mu = (i + 0.5) / steps;
      mean += 2 * fresnelSchlick(0.04, mu) * mu;
    }
    expect(mean / steps).toBeCloseTo(averageFresnel(0.04), 6);
  });
});
