import { describe, expect, it } from 'vitest';
import { compareImages, differenceImage, ssimMap, type RGBAImage } from '../fidelity/image-compare';

/** A width x height image whose pixel (x, y) is `pixel(x, y)` (RGBA). */
function image(width: number, height: number, pixel: (x: number, y: number) => number[]): RGBAImage {
  const data: number[] = [];
  for (let y = 0; y < height; y++) for (let x = 0; x < width; x++) data.push(...pixel(x, y));
  return { width, height, data };
}

/** A fixed pseudo-random sequence (a linear congruential generator): the same noise every run. */
function noise(seed: number): () => number {
  let state = seed;
  return () => (state = (state * 1664525 + 1013904223) % 4294967296) / 4294967296;
}

const C1 = (0.01 * 255) ** 2;

describe('compareImages', () => {
  const random = noise(7);
  const textured = image(40, 30, (x, y) => [(x * 37 + y * 11) % 256, (x * 5 + y * 23) % 256, Math.floor(random() * 256), 255]);

  it('an image against itself: no difference, SSIM 1, the same silhouette', () => {
    expect(compareImages(textured, textured)).toEqual({ covered: 1200, overlap: 1, meanAbsoluteDifference: 0, ssim: 1 });
  });

  it('two flat greys: the difference of their levels, and SSIM\'s luminance term alone (no variance)', () => {
    const a = image(20, 20, () => [100, 100, 100, 255]);
    const b = image(20, 20, () => [110, 110, 110, 255]);
    const result = compareImages(a, b);
    expect(result.meanAbsoluteDifference).toBeCloseTo(10, 10);
    expect(result.ssim).toBeCloseTo((2 * 100 * 110 + C1) / (100 * 100 + 110 * 110 + C1), 6);
  });

  it('only the covered pixels count; one covered by one image only is compared with black', () => {
    const a = image(10, 10, (x) => (x < 5 ? [200, 200, 200, 255] : [0, 0, 0, 0]));
    const b = image(10, 10, (x) => (x < 4 ? [200, 200, 200, 255] : [0, 0, 0, 0]));
    const result = compareImages(a, b);
    expect(result.covered).toBe(50);
    expect(result.overlap).toBeCloseTo(40 / 50, 12);
    expect(result.meanAbsoluteDifference).toBeCloseTo((10 * 200) / 50, 10);
  });

  it('is symmetric; noise lowers SSIM more than the same mean shift does', () => {
    const shifted = image(40, 30, (x, y) => { const i = 4 * (y * 40 + x); return [textured.data[i] + 10, textured.data[i + 1] + 10, textured.data[i + 2] + 10, 255]; });
    const jitter = noise(3);
    const noisy = image(40, 30, (x, y) => { const i = 4 * (y * 40 + x); const n = (jitter() - 0.5) * 60; return [textured.data[i] + n, textured.data[i + 1] + n, textured.data[i + 2] + n, 255]; });
    expect(compareImages(textured, noisy).ssim).toBeCloseTo(compareImages(noisy, textured).ssim, 12);
    expect(compareImages(textured, noisy).ssim).toBeLessThan(compareImages(textured, shifted).ssim);
    expect(compareImages(textured, shifted).ssim).toBeGreaterThan(0.95);
  });

  it('refuses images of different sizes', () => {
    expect(() => compareImages(image(2, 2, () => [0, 0, 0, 255]), image(3, 2, () => [0, 0, 0, 255]))).toThrow('differ in size');
  });
});

describe('ssimMap', () => {
  it('a constant image against itself is 1 everywhere, the cut windows at the edges included', () => {
    const a = new Float64Array(15 * 9).fill(77);
    for (const value of ssimMap(a, a, 15, 9)) expect(value).toBeCloseTo(1, 12);
  });

  it('an image against its negative: structure opposed, SSIM below 0 where it varies', () => {
    const a = Float64Array.from({ length: 400 }, (_, i) => (i % 2 === 0 ? 40 : 200));
    const b = a.map((v) => 240 - v);
    const map = ssimMap(a, b, 20, 20);
    expect(map[10 * 20 + 10]).toBeLessThan(0);
  });
});

describe('differenceImage', () => {
  it('is |a - b| times the gain, opaque', () => {
    const out = differenceImage(image(1, 1, () => [100, 50, 0, 255]), image(1, 1, () => [90, 60, 0, 255]), 4);
    expect(Array.from(out)).toEqual([40, 40, 0, 255]);
  });
});
