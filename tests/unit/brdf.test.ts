import { describe, expect, it } from 'vitest';
import {
  alphaFromRoughness,
  distributionGGX,
  environmentBRDFTable,
  fresnelSchlick,
  hammersley,
  importanceSampleGGX,
  integrateEnvironmentBRDF,
  linearToSRGB,
  MIN_ALPHA,
  prefilterSourceLod,
  sampleVisibleNormalGGX,
  srgbToLinear,
  toneMapPBRNeutral,
  visibilitySmithGGX,
} from '../../src/math/brdf';

/** 2π ∫ f(θ) sin θ dθ over the hemisphere, midpoint rule. */
function hemisphere(f: (cosTheta: number) => number, steps = 20000): number {
  let sum = 0;
  for (let i = 0; i < steps; i++) {
    const theta = ((i + 0.5) / steps) * (Math.PI / 2);
    sum += f(Math.cos(theta)) * Math.sin(theta);
  }
  return 2 * Math.PI * sum * (Math.PI / 2 / steps);
}

describe('GGX distribution', () => {
  it.each([0.05, 0.2, 0.5, 1])('D(h)(n·h) integrates to 1 over the hemisphere (α = %s)', (alpha) => {
    expect(hemisphere((c) => distributionGGX(c, alpha) * c)).toBeCloseTo(1, 3);
  });

  it('is widest for α = 1 (uniform: 1/π) and peaks at n·h = 1 as 1/(π α²)', () => {
    expect(distributionGGX(0.3, 1)).toBeCloseTo(1 / Math.PI, 12);
    expect(distributionGGX(1, 0.1)).toBeCloseTo(1 / (Math.PI * 0.01), 9);
  });

  it('alpha is roughness squared, never below MIN_ALPHA', () => {
    expect(alphaFromRoughness(0.5)).toBe(0.25);
    expect(alphaFromRoughness(0)).toBe(MIN_ALPHA);
  });
});

describe('Smith visibility (height-correlated)', () => {
  it('is 1/4 when light and eye are on the normal, for any roughness', () => {
    for (const alpha of [0.01, 0.3, 1]) expect(visibilitySmithGGX(1, 1, alpha)).toBeCloseTo(0.25, 12);
  });

  it('is symmetric in l and v and falls towards grazing angles', () => {
    expect(visibilitySmithGGX(0.3, 0.8, 0.4)).toBeCloseTo(visibilitySmithGGX(0.8, 0.3, 0.4), 12);
    // G ≤ 1, so V·4(n·l)(n·v) ≤ 1; rougher surfaces shadow more.
    const g = (nl: number, nv: number, a: number) => 4 * nl * nv * visibilitySmithGGX(nl, nv, a);
    expect(g(0.2, 0.9, 0.8)).toBeLessThan(g(0.2, 0.9, 0.2));
    expect(g(0.2, 0.9, 0.2)).toBeLessThanOrEqual(1);
    expect(visibilitySmithGGX(0, 0, 0.5)).toBe(0);
  });
});

describe('Schlick Fresnel', () => {
  it('is f0 head-on and 1 at grazing, monotonic between', () => {
    expect(fresnelSchlick(0.04, 1)).toBeCloseTo(0.04, 12);
    expect(fresnelSchlick(0.04, 0)).toBe(1);
    expect(fresnelSchlick(0.04, 0.5)).toBeCloseTo(0.04 + 0.96 / 32, 12);
  });
});

describe('environment BRDF', () => {
  it('is Schlick Fresnel itself on a smooth surface: a = 1 − (1 − n·v)⁵, b = (1 − n·v)⁵', () => {
    const out = [0, 0];
    for (const nDotV of [0.1, 0.5, 0.9]) {
      integrateEnvironmentBRDF(out, 0, 0, nDotV, 64);
      const fc = Math.pow(1 - nDotV, 5);
      expect(out[0]).toBeCloseTo(1 - fc, 2);
      expect(out[1]).toBeCloseTo(fc, 2);
    }
  });

  it('loses energy as roughness grows (a + b ≤ 1, less when rough)', () => {
    const smooth = [0, 0];
    const rough = [0, 0];
    integrateEnvironmentBRDF(smooth, 0, 0.2, 0.8, 512);
    integrateEnvironmentBRDF(rough, 0, 1, 0.8, 512);
    expect(smooth[0] + smooth[1]).toBeLessThanOrEqual(1.0001);
    expect(rough[0] + rough[1]).toBeLessThan(smooth[0] + smooth[1] - 0.3);
  });

  it('tabulates n·v along x at texel centres and roughness along y from 0 to 1', () => {
    const table = environmentBRDFTable(4, 64);
    expect(table.length).toBe(32);
    const direct = [0, 0];
    integrateEnvironmentBRDF(direct, 0, 2 / 3, 1.5 / 4, 64);
    const index = 2 * (2 * 4 + 1);
    expect([table[index], table[index + 1]]).toEqual([Math.fround(direct[0]), Math.fround(direct[1])]);
  });
});

describe('PBR Neutral tone mapping', () => {
  it('passes mid colours through, less the 0.04 toe offset', () => {
    const out = toneMapPBRNeutral([0, 0, 0], 0.5, 0.3, 0.2);
    expect(out[0]).toBeCloseTo(0.46, 12);
    expect(out[1]).toBeCloseTo(0.26, 12);
    expect(out[2]).toBeCloseTo(0.16, 12);
  });

  it('compresses bright colours below 1 and keeps their order', () => {
    const out = toneMapPBRNeutral([0, 0, 0], 50, 20, 5);
    expect(Math.max(...out)).toBeLessThanOrEqual(1);
    expect(out[0]).toBeGreaterThan(out[1]);
    expect(out[1]).toBeGreaterThan(out[2]);
    const white = toneMapPBRNeutral([0, 0, 0], 1e6, 1e6, 1e6);
    expect(white[0]).toBeCloseTo(1, 4);
  });

  it('is continuous at the start of compression and at the toe', () => {
    const below = toneMapPBRNeutral([0, 0, 0], 0.7999, 0.5, 0.5);
    const above = toneMapPBRNeutral([0, 0, 0], 0.8001, 0.5, 0.5);
    expect(Math.abs(above[0] - below[0])).toBeLessThan(1e-3);
    const toe = (x: number) => toneMapPBRNeutral([0, 0, 0], x, 0.5, 0.5)[0];
    expect(Math.abs(toe(0.0799) - toe(0.0801))).toBeLessThan(1e-3);
    expect(toneMapPBRNeutral([1, 1, 1], 0, 0, 0)).toEqual([0, 0, 0]);
  });
});

describe('sRGB transfer', () => {
  it('has the standard values and round-trips', () => {
    expect(linearToSRGB(0.5)).toBeCloseTo(0.7354, 4);
    expect(linearToSRGB(1)).toBeCloseTo(1, 12);
    expect(srgbToLinear(0.5)).toBeCloseTo(0.2140, 4);
    for (let i = 0; i <= 20; i++) expect(srgbToLinear(linearToSRGB(i / 20))).toBeCloseTo(i / 20, 10);
    expect(linearToSRGB(0.0031308)).toBeCloseTo(0.04045, 4);
  });
});

describe('prefilter sampling', () => {
  it('Hammersley points are (i/n, bit-reversed i)', () => {
    expect(hammersley([0, 0], 1, 4)).toEqual([0.25, 0.5]);
    expect(hammersley([0, 0], 2, 4)).toEqual([0.5, 0.25]);
    expect(hammersley([0, 0], 3, 4)).toEqual([0.75, 0.75]);
  });

  it('GGX samples are unit half vectors about +Z with the GGX median angle', () => {
    const h = [0, 0, 0];
    for (const alpha of [0.01, 0.5, 1]) {
      importanceSampleGGX(h, 0.3, 0.5, alpha);
      expect(Math.hypot(h[0], h[1], h[2])).toBeCloseTo(1, 12);
      // v = 0.5 is the median: cos²θ = 1 / (1 + α²).
      expect(h[2] * h[2]).toBeCloseTo(1 / (1 + alpha * alpha), 12);
    }
    importanceSampleGGX(h, 0.7, 0.99, MIN_ALPHA);
    expect(h[2]).toBeGreaterThan(0.99);
  });

  it('reads coarser source mips for rougher lobes and fewer samples', () => {
    const lod = (alpha: number, count: number) => prefilterSourceLod(Math.cos(0.3), alpha, count, 128);
    expect(lod(0.8, 32)).toBeGreaterThan(lod(0.3, 32));
    expect(lod(0.5, 16)).toBeGreaterThan(lod(0.5, 64));
    expect(prefilterSourceLod(1, MIN_ALPHA, 32, 128)).toBe(0);
  });
});

describe('visible-normal sampling (Heitz 2018)', () => {
  it('gives unit half vectors in the upper hemisphere, facing the view', () => {
    const h = [0, 0, 0];
    const point = [0, 0];
    for (const [nDotV, alpha] of [[1, 0.3], [0.2, 1], [0.6, 0.05]]) {
      const vx = Math.sqrt(1 - nDotV * nDotV);
      for (let i = 0; i < 64; i++) {
        hammersley(point, i, 64);
        sampleVisibleNormalGGX(h, vx, nDotV, point[0], point[1], alpha);
        expect(Math.hypot(h[0], h[1], h[2])).toBeCloseTo(1, 12);
        expect(h[2]).toBeGreaterThanOrEqual(0);
        expect(vx * h[0] + nDotV * h[2]).toBeGreaterThan(-1e-9);
      }
    }
  });

  it('seen head-on, its density is D(h)(n·h): the same median angle as importanceSampleGGX', () => {
    // For v = n, G1 = 1 and v·h = n·h: the visible normals are GGX's normals.
    const alpha = 0.4;
    const cosines: number[] = [];
    const h = [0, 0, 0];
    const point = [0, 0];
    for (let i = 0; i < 1024; i++) {
      hammersley(point, i, 1024);
      sampleVisibleNormalGGX(h, 0, 1, point[0], point[1], alpha);
      cosines.push(h[2]);
    }
    cosines.sort((a, b) => a - b);
    // GGX's median half vector has cos²θ = 1 / (1 + α²) (importanceSampleGGX at v = 0.5).
    expect(cosines[512]).toBeCloseTo(Math.sqrt(1 / (1 + alpha * alpha)), 2);
  });
});
