import { describe, expect, it } from 'vitest';
import {
  gaussianPairs,
  glossBlurRadius,
  glossConeTangent,
  glossLevel,
  glossLevelCount,
  glossStepSigma,
  GLOSS_KERNEL_PAIRS,
  GLOSS_MAX_LEVELS,
} from '../../src/math/glossy-blur';
import { expectNear } from './helpers/near';

// The glossy mirror's blur model: the cone of rough reflections, its footprint on screen
// (sharp at contact, widening with the distance from the mirror) and the pyramid's kernels.

describe('glossConeTangent: the cone of reflected rays widens with roughness', () => {
  it('is 0 for a perfect mirror (and for NaN or negative input)', () => {
    expect(glossConeTangent(0)).toBe(0);
    expect(glossConeTangent(-1)).toBe(0);
    expect(glossConeTangent(Number.NaN)).toBe(0);
  });
  it('matches θ = acos(0.244^(1/(n+1))), n = 2/α² − 2, α = r², at 0.5 and 1', () => {
    // r = 0.5: α = 0.25, n = 30, cos θ = 0.244^(1/31)
    const cos = 0.244 ** (1 / 31);
    expectNear(glossConeTangent(0.5), Math.tan(Math.acos(cos)), 1e-9);
    expectNear(glossConeTangent(0.5), 0.3087, 1e-3);
    // r = 1: n = 0, cos θ = 0.244
    expectNear(glossConeTangent(1), Math.tan(Math.acos(0.244)), 1e-9);
  });
  it('rises strictly from 0 to 1', () => {
    let last = 0;
    for (let r = 0.05; r <= 1.0001; r += 0.05) {
      const t = glossConeTangent(r);
      expect(t).toBeGreaterThan(last);
      last = t;
    }
  });
});

describe('glossBlurRadius: r = tan θ · f · h / (h + e) / cos φ', () => {
  const tan = glossConeTangent(0.5);
  it('is 0 at contact (h = 0): sharp where an object touches the mirror', () => {
    expect(glossBlurRadius(tan, 0, 3, 1, 100)).toBe(0);
  });
  it('grows with the distance from the mirror, towards tan θ · f / cos φ', () => {
    const near = glossBlurRadius(tan, 0.5, 3, 1, 100);
    const mid = glossBlurRadius(tan, 2, 3, 1, 100);
    const far = glossBlurRadius(tan, 1e6, 3, 1, 100);
    expect(near).toBeLessThan(mid);
    expect(mid).toBeLessThan(far);
    expectNear(mid, (tan * 100 * 2) / 5, 1e-9);
    expectNear(glossBlurRadius(tan, Infinity, 3, 1, 100), tan * 100, 1e-9);
    expectNear(glossBlurRadius(tan, Infinity, 3, 0.5, 100), tan * 200, 1e-9);
  });
  it('is smaller when the eye is farther from the mirror (the blur is seen from farther)', () => {
    expect(glossBlurRadius(tan, 1, 8, 1, 100)).toBeLessThan(glossBlurRadius(tan, 1, 2, 1, 100));
  });
  it('agrees with the geometry of a ray: footprint s·tan θ seen from the path length L', () => {
    // Eye at height e = 3 above the floor, looking down the -z axis at 45° (φ = 0 on axis);
    // a point at h = 1 below it, on the reflected ray. L = (e + h)·√2, s = h·√2.
    const e = 3;
    const h = 1;
    const L = (e + h) * Math.SQRT2;
    const s = h * Math.SQRT2;
    const f = 240;
    expectNear(glossBlurRadius(tan, h, e, 1, f), ((s * tan) / L) * f, 1e-9);
  });
});

describe('glossLevel and glossLevelCount: the pyramid level whose blur is σ', () => {
  it('is σ/2 up to σ = 2, log2 σ beyond, capped at the levels made', () => {
    expect(glossLevel(0, 6)).toBe(0);
    expect(glossLevel(1, 6)).toBe(0.5);
    expect(glossLevel(2, 6)).toBe(1);
    expect(glossLevel(8, 6)).toBe(3);
    expect(glossLevel(1000, 6)).toBe(6);
    expect(glossLevel(1000, 2)).toBe(2);
    expect(glossLevel(-1, 6)).toBe(0);
  });
  it('is continuous at σ = 2', () => {
    expectNear(glossLevel(2 - 1e-9, 6), glossLevel(2 + 1e-9, 6), 1e-6);
  });
  it('needs ceil(level) levels, 1 to GLOSS_MAX_LEVELS', () => {
    expect(glossLevelCount(0)).toBe(1);
    expect(glossLevelCount(2)).toBe(1);
    expect(glossLevelCount(2.1)).toBe(2);
    expect(glossLevelCount(16)).toBe(4);
    expect(glossLevelCount(1e9)).toBe(GLOSS_MAX_LEVELS);
  });
  it('each step adds the blur that makes level k hold σ = 2^k pixels', () => {
    let variance = 0;
    for (let k = 1; k <= GLOSS_MAX_LEVELS; k++) {
      // glossStepSigma is in texels of level k − 1, each 2^(k−1) pixels wide.
      variance += (glossStepSigma(k) * 2 ** (k - 1)) ** 2;
      expectNear(Math.sqrt(variance), 2 ** k, 1e-9);
    }
  });
});

describe('gaussianPairs: a truncated Gaussian folded into bilinear taps', () => {
  for (const sigma of [2, Math.sqrt(3), 1]) {
    it(`σ = ${sigma.toFixed(3)}: weights sum to 1 over both sides, variance of the truncated kernel`, () => {
      const p = GLOSS_KERNEL_PAIRS;
      const offsets = new Float32Array(p + 1);
      const weights = new Float32Array(p + 1);
      const out = gaussianPairs(offsets, weights, sigma, p);
      expect(out).toBe(weights);
      let sum = weights[0];
      let variance = 0;
      for (let i = 1; i <= p; i++) {
        sum += 2 * weights[i];
        expect(offsets[i]).toBeGreaterThan(2 * i - 1);
        expect(offsets[i]).toBeLessThan(2 * i);
      }
      expectNear(sum, 1, 1e-6);
      expect(offsets[0]).toBe(0);
      // Expanding each pair back into its two texels gives the discrete kernel's variance.
      let total = 0;
      const texel = (i: number) => Math.exp((-i * i) / (2 * sigma * sigma));
      for (let i = -2 * p; i <= 2 * p; i++) total += texel(i);
      for (let i = -2 * p; i <= 2 * p; i++) variance += (i * i * texel(i)) / total;
      let folded = 0;
      for (let i = 1; i <= p; i++) {
        const a = texel(2 * i - 1) / total;
        const b = texel(2 * i) / total;
        folded += 2 * ((2 * i - 1) ** 2 * a + (2 * i) ** 2 * b);
      }
      expectNear(folded, variance, 1e-6);
      // Truncation at 3σ (σ = 2) keeps nearly all of it.
      if (sigma === 2) expect(variance).toBeGreaterThan(0.95 * sigma * sigma);
    });
  }
});
