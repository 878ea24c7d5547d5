import { describe, expect, it } from 'vitest';
import { BRIGHTEST_TEXEL, environmentTexels, HALF_FLOAT_MAX } from '../../src/math/environment-texels';

/** A width x height panorama of one colour, with `sun` at pixel (x, y). */
function panorama(width: number, height: number, value: number, sun?: [number, number, number]): Float32Array {
  const data = new Float32Array(width * height * 3).fill(value);
  if (sun) data.fill(sun[2], (sun[1] * width + sun[0]) * 3, (sun[1] * width + sun[0]) * 3 + 3);
  return data;
}

const energy = (data: Float32Array, stride: number, pixelArea: number) => {
  let sum = 0;
  for (let i = 0; i < data.length; i += stride) sum += data[i];
  return sum * pixelArea;
};

describe('environmentTexels', () => {
  it('a small image passes as it is, as RGBA, scale 1', () => {
    const t = environmentTexels(4, 2, panorama(4, 2, 0.5), 1024);
    expect([t.width, t.height, t.scale]).toEqual([4, 2, 1]);
    expect(Array.from(t.data.subarray(0, 8))).toEqual([0.5, 0.5, 0.5, 1, 0.5, 0.5, 0.5, 1]);
  });

  it('a wide image is averaged down by a whole factor: a one-pixel sun keeps its energy', () => {
    const rgb = panorama(4096, 2048, 0.25, [1001, 703, 50000]);
    const t = environmentTexels(4096, 2048, rgb, 1024);
    expect([t.width, t.height, t.scale]).toEqual([1024, 512, 1]);
    // Energy (sum times pixel area) is kept exactly; the sun is one texel of 50000 / 16 over the sky.
    expect(energy(t.data, 4, 16)).toBeCloseTo(energy(rgb, 3, 1), -1);
    expect(t.data[(175 * 1024 + 250) * 4]).toBeCloseTo(0.25 + (50000 - 0.25) / 16, 3);
  });

  it('a width that is no multiple of the factor: the last block averages the pixels it has', () => {
    const rgb = panorama(5, 2, 1);
    rgb[4 * 3] = 3; // the fifth pixel of the first row
    const t = environmentTexels(5, 2, rgb, 2);
    expect([t.width, t.height]).toEqual([2, 1]);
    expect(t.data[0]).toBe(1);
    // Columns 3 and 4 of both rows.
    expect(t.data[4]).toBeCloseTo((1 + 3 + 1 + 1) / 4, 12);
  });

  it('a sun brighter than a half float: every texel scaled alike so the brightest is BRIGHTEST_TEXEL', () => {
    const rgb = panorama(64, 32, 2, [10, 5, 1e6]);
    const t = environmentTexels(64, 32, rgb, 1024);
    expect(t.scale).toBeCloseTo(BRIGHTEST_TEXEL / 1e6, 12);
    expect(t.data[(5 * 64 + 10) * 4]).toBeCloseTo(BRIGHTEST_TEXEL, 0);
    expect(BRIGHTEST_TEXEL).toBeLessThan(HALF_FLOAT_MAX);
    // The light read back times 1 / scale is the file's.
    expect(t.data[0] / t.scale).toBeCloseTo(2, 5);
    // With no limit (8-bit cubes clamp anyway) nothing is scaled.
    expect(environmentTexels(64, 32, rgb, 1024, Infinity).scale).toBe(1);
  });

  it('non-finite and negative values become 0', () => {
    const rgb = new Float32Array([Infinity, NaN, -1, 0.5, 0.5, 0.5]);
    const t = environmentTexels(2, 1, rgb, 1024);
    expect(Array.from(t.data)).toEqual([0, 0, 0, 1, 0.5, 0.5, 0.5, 1]);
  });
});
