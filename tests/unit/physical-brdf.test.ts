import { describe, expect, it } from 'vitest';
import { toneMapPBRNeutral } from '../../src/math/brdf';
import {
  charlieDistribution,
  charlieVisibility,
  clearcoatFresnel,
  clearcoatLayer,
  dielectricSpecularF0,
  f0FromIor,
  sheenAlbedo,
  sheenAlbedoTable,
  untoneMapPBRNeutral,
  volumeTransmittance,
} from '../../src/math/physical-brdf';
import { expectNear } from './helpers/near';

// The glTF material extensions' terms (src/math/physical-brdf.ts, the same as the lit shader's
// chunks) against values worked out from the specifications' formulas.

describe('KHR_materials_ior and KHR_materials_specular: the dielectric F0', () => {
  it('is ((ior - 1) / (ior + 1))²: 0.04 at glTF\'s default 1.5, 0 at 1, 0.0200 for water', () => {
    expectNear(f0FromIor(1.5), 0.04, 1e-12);
    expect(f0FromIor(1)).toBe(0);
    expectNear(f0FromIor(1.33), (0.33 / 2.33) ** 2, 1e-12);
    expectNear(f0FromIor(2.42), 0.1724, 1e-4); // diamond
  });

  it('is min(F0(ior) · specularColor, 1) · specular per channel', () => {
    expectNear(dielectricSpecularF0([0, 0, 0], 1.5, 0.5, [2, 1, 0.5]), [0.04, 0.02, 0.01], 1e-12);
    // A colour factor can exceed 1 (the specification allows it); the product is clamped at 1 first.
    expectNear(dielectricSpecularF0([0, 0, 0], 1.5, 0.8, [100, 1, 0]), [0.8, 0.032, 0], 1e-12);
    // The defaults give the core material's 0.04.
    expectNear(dielectricSpecularF0([0, 0, 0], 1.5, 1, [1, 1, 1]), [0.04, 0.04, 0.04], 1e-12);
  });
});

describe('KHR_materials_clearcoat: fresnel_coat', () => {
  it('the coat covers the base by its Fresnel: 0.04 head-on, 1 at grazing', () => {
    expectNear(clearcoatFresnel(1), 0.04, 1e-12);
    expectNear(clearcoatFresnel(0), 1, 1e-12);
    expectNear(clearcoatFresnel(0.5), 0.04 + 0.96 * 0.5 ** 5, 1e-12);
  });

  it('takes from the base what the coat reflects: base (1 - clearcoat Fc) + clearcoat coat', () => {
    // Head-on, a full coat keeps 96% of the base and adds its own light.
    expectNear(clearcoatLayer(1, 0, 1, clearcoatFresnel(1)), 0.96, 1e-12);
    expectNear(clearcoatLayer(0.5, 2, 1, 0.04), 0.5 * 0.96 + 2, 1e-12);
    // Half a coat, at grazing: half the base, half the coat.
    expectNear(clearcoatLayer(1, 3, 0.5, 1), 0.5 + 1.5, 1e-12);
    // No coat: the base as it was.
    expect(clearcoatLayer(0.7, 5, 0, 1)).toBe(0.7);
  });
});

describe('KHR_materials_sheen: the Charlie distribution, its visibility and albedo', () => {
  /** ∫ D(h) (n·h) dω over the hemisphere, midpoint rule in cos θ (D does not depend on φ). */
  const projectedArea = (alpha: number): number => {
    const steps = 20000;
    let sum = 0;
    for (let i = 0; i < steps; i++) {
      const c = (i + 0.5) / steps;
      sum += charlieDistribution(c, alpha) * c;
    }
    return (sum * 2 * Math.PI) / steps;
  };

  it('D = (2 + 1/α) sin^(1/α)θ / 2π is a normalised microfacet distribution', () => {
    for (const alpha of [0.1, 0.25, 0.5, 1]) expectNear(projectedArea(alpha), 1, 2e-3);
    // Its peak is at grazing half vectors (the fibres' tips), none at the normal.
    expectNear(charlieDistribution(0, 0.25), 6 / (2 * Math.PI), 1e-12);
    expect(charlieDistribution(1, 0.25)).toBe(0);
  });

  it('the visibility is symmetric in l and v and positive', () => {
    for (const [l, v] of [[0.2, 0.7], [0.9, 0.1], [0.5, 0.5]]) {
      expectNear(charlieVisibility(l, v, 0.3), charlieVisibility(v, l, 0.3), 1e-12);
      expect(charlieVisibility(l, v, 0.3)).toBeGreaterThan(0);
    }
  });

  it("the directional albedo converges (32 steps within 1% of 256) and grows towards grazing", () => {
    for (const roughness of [0.25, 0.5, 1]) {
      for (const nDotV of [0.1, 0.5, 0.9]) {
        const fine = sheenAlbedo(nDotV, roughness, 256);
        expect(Math.abs(sheenAlbedo(nDotV, roughness, 32) - fine), `r ${roughness}, n·v ${nDotV}`).toBeLessThan(0.01 * fine + 1e-4);
      }
      expect(sheenAlbedo(0.1, roughness, 32)).toBeGreaterThan(sheenAlbedo(0.9, roughness, 32));
    }
  });

  it('agrees with a Monte Carlo estimate of ∫ D V (n·l) dl (fixed seed, uniform directions)', () => {
    let seed = 12345;
    const random = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
    const nDotV = 0.4;
    const alpha = 0.5 * 0.5;
    const vx = Math.sqrt(1 - nDotV * nDotV);
    let sum = 0;
    const n = 200000;
    for (let i = 0; i < n; i++) {
      const cosL = random();
      const phi = 2 * Math.PI * random();
      const sinL = Math.sqrt(1 - cosL * cosL);
      const h = [vx + sinL * Math.cos(phi), sinL * Math.sin(phi), nDotV + cosL];
      const nDotH = h[2] / Math.hypot(h[0], h[1], h[2]);
      sum += charlieDistribution(nDotH, alpha) * charlieVisibility(cosL, nDotV, alpha) * cosL;
    }
    // Uniform over the hemisphere: pdf 1 / 2π.
    expectNear(sheenAlbedo(nDotV, 0.5, 64), (sum / n) * 2 * Math.PI, 0.01);
  });

  it("the table holds the albedo in the BRDF table's layout (n·v at texel centres, roughness 0 to 1 inclusive)", () => {
    const size = 4;
    const table = sheenAlbedoTable(size, 8);
    expect(table.length).toBe(16);
    expect(table[1 * size + 2]).toBe(Math.fround(sheenAlbedo(2.5 / 4, 1 / 3, 8)));
    expect(table[3 * size + 0]).toBe(Math.fround(sheenAlbedo(0.5 / 4, 1, 8)));
  });
});

describe('KHR_materials_volume: Beer-Lambert attenuation', () => {
  it('white light has attenuationColor after attenuationDistance, its square after twice as far', () => {
    expectNear(volumeTransmittance(0.5, 0.2, 0.2), 0.5, 1e-12);
    expectNear(volumeTransmittance(0.5, 0.2, 0.4), 0.25, 1e-12);
    expect(volumeTransmittance(0.3, 2, 0)).toBe(1);
  });

  it('is exp(-σ d) with σ = -ln(attenuationColor) / attenuationDistance; an infinite distance absorbs nothing', () => {
    const sigma = -Math.log(0.8) / 1.5;
    expectNear(volumeTransmittance(0.8, 1.5, 0.7), Math.exp(-sigma * 0.7), 1e-12);
    expect(volumeTransmittance(0.1, Infinity, 10)).toBe(1);
  });
});

describe("the transmission's decoding of its copy (PBR Neutral undone)", () => {
  const out = [0, 0, 0];
  it('is exact below the shoulder, toe included', () => {
    for (const c of [[0.01, 0.02, 0.03], [0.05, 0.3, 0.6], [0.2, 0.2, 0.2], [0.5, 0.1, 0.7]]) {
      const shown = toneMapPBRNeutral([0, 0, 0], c[0], c[1], c[2]);
      expectNear(untoneMapPBRNeutral(out, shown[0], shown[1], shown[2]), c, 1e-9);
    }
  });

  it('brings a bright grey (no desaturation to undo) back within 0.1%', () => {
    for (const g of [1, 2, 5]) {
      const shown = toneMapPBRNeutral([0, 0, 0], g, g, g);
      expectNear(untoneMapPBRNeutral(out, shown[0], shown[1], shown[2]), [g, g, g], g * 1e-3);
    }
  });
});
