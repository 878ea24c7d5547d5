import { describe, expect, it } from 'vitest';
import { TONE_MAPPINGS, toneMap, toneMapACES, toneMapAgX, toneMapLinear, toneMapNeutral } from '../../src/math/tone-mapping';

// The four tone-mapping curves (tone-mapping="neutral" | "aces" | "agx" | "linear"), each checked
// at the points that define it; the shaders are written from the same constants.

const grey = (v: number): [number, number, number] => [v, v, v];

describe('tone mapping curves', () => {
  it('neutral: below 0.76 colours pass (less the toe), brighter ones approach white', () => {
    expect(toneMapNeutral([0.5, 0.3, 0.2])).toEqual([0.46, 0.26, 0.16].map((v) => expect.closeTo(v, 12)));
    expect(toneMapNeutral(grey(0))[0]).toBe(0);
    expect(toneMapNeutral(grey(100))[0]).toBeGreaterThan(0.99);
    expect(toneMapNeutral(grey(100))[0]).toBeLessThan(1);
  });

  // For a grey both matrices of each curve reduce to their row sums (1 within 1e-4): the curve is
  // then its scalar fit, written out here on its own. A matrix transposed by mistake (whose columns
  // do not sum to 1) would move greys off it.
  it('aces: greys follow Hill\'s scalar fit of the RRT and ODT at x / 0.6, saturating at 1', () => {
    const hill = (x: number) => (x * (x + 0.0245786) - 0.000090537) / (x * (0.983729 * x + 0.432951) + 0.238081);
    for (const v of [0.01, 0.18, 1, 4]) expect(toneMapACES(grey(v))[0], String(v)).toBeCloseTo(hill(v / 0.6), 3);
    expect(toneMapACES(grey(0.18))[0]).toBeCloseTo(0.2131, 4);
    expect(toneMapACES(grey(0))[0]).toBeCloseTo(0, 3);
    expect(toneMapACES(grey(1e4))[0]).toBe(1);
    // Colour: a saturated red keeps its hue (red stays the largest channel).
    const [r, g, b] = toneMapACES([4, 0.1, 0.1]);
    expect(r).toBeGreaterThan(g);
    expect(r).toBeGreaterThan(b);
  });

  it('agx: greys follow the log2 encoding over -12.47..4.03 EV, the sixth-order sigmoid and a 2.2 power', () => {
    const sigmoid = (x: number) => 15.5 * x ** 6 - 40.14 * x ** 5 + 31.96 * x ** 4 - 6.868 * x ** 3 + 0.4298 * x ** 2 + 0.1191 * x - 0.00232;
    const agx = (v: number) => Math.min(1, Math.max(0, sigmoid(Math.min(1, Math.max(0, (Math.log2(v) + 12.47393) / 16.5))))) ** 2.2;
    for (const v of [0.01, 0.18, 1, 16]) expect(toneMapAgX(grey(v))[0], String(v)).toBeCloseTo(agx(v), 3);
    expect(toneMapAgX(grey(1e4))[0]).toBeGreaterThan(0.97);
    expect(toneMapAgX(grey(0))[0]).toBeLessThan(1e-3);
  });

  it('linear: clamped, nothing else', () => {
    expect(toneMapLinear([0.25, 2, -1])).toEqual([0.25, 1, 0]);
  });

  it('every curve rises with the light and stays within 0..1', () => {
    for (const mapping of TONE_MAPPINGS) {
      let last = -1;
      for (let ev = -8; ev <= 8; ev += 0.25) {
        const [r] = toneMap(mapping, grey(2 ** ev));
        expect(r, `${mapping} at 2^${ev}`).toBeGreaterThanOrEqual(last - 1e-12);
        expect(r).toBeLessThanOrEqual(1);
        expect(r).toBeGreaterThanOrEqual(0);
        last = r;
      }
    }
  });
});
