// How the fidelity harness compares two renders of one scene (the element's and a reference
// renderer's): on the pixels that either covers (alpha above 0, both drawn over a transparent
// background), the mean absolute difference of their colours and their structural similarity.
// SSIM is Wang, Bovik, Sheikh and Simoncelli's (IEEE TIP 13(4), 2004): luma, an 11 x 11 Gaussian
// window of σ 1.5, K1 = 0.01, K2 = 0.03, L = 255, as their reference code and scikit-image's
// `gaussian_weights=True` compute it; at the image's edges the window is cut and renormalised.
// Pure (no DOM, no GL), unit-tested in tests/unit/image-compare.test.ts.

/** An RGBA image as a 2D canvas's getImageData gives it: unpremultiplied, rows top first. */
export interface RGBAImage {
  readonly width: number;
  readonly height: number;
  readonly data: ArrayLike<number>;
}

export interface Comparison {
  /** Pixels covered by either image. */
  readonly covered: number;
  /** Covered by both over covered by either (1: the same silhouette). */
  readonly overlap: number;
  /** Mean over the covered pixels and the three channels of |a − b|, 0..255 (each over black). */
  readonly meanAbsoluteDifference: number;
  /** Mean SSIM of the luma over the covered pixels (1: the same structure). */
  readonly ssim: number;
}

/** A pixel counts as covered when its alpha is above this (of 255). */
const COVERED_ALPHA = 8;
const RADIUS = 5;
const SIGMA = 1.5;
const C1 = (0.01 * 255) ** 2;
const C2 = (0.03 * 255) ** 2;

/** The image drawn over black, as luma (Rec. 601) and as RGB. */
function overBlack(image: RGBAImage): { luma: Float64Array; rgb: Float64Array } {
  const count = image.width * image.height;
  const luma = new Float64Array(count);
  const rgb = new Float64Array(count * 3);
  for (let i = 0; i < count; i++) {
    const alpha = image.data[4 * i + 3] / 255;
    for (let c = 0; c < 3; c++) rgb[3 * i + c] = image.data[4 * i + c] * alpha;
    luma[i] = 0.299 * rgb[3 * i] + 0.587 * rgb[3 * i + 1] + 0.114 * rgb[3 * i + 2];
  }
  return { luma, rgb };
}

/** `values` blurred by the separable Gaussian window, each pixel's weights summing to 1 (cut at the edges). */
function gaussianBlur(values: Float64Array, width: number, height: number): Float64Array {
  const kernel: number[] = [];
  for (let k = -RADIUS; k <= RADIUS; k++) kernel.push(Math.exp(-(k * k) / (2 * SIGMA * SIGMA)));
  const pass = (input: Float64Array, horizontal: boolean): Float64Array => {
    const output = new Float64Array(input.length);
    for (let y = 0; y < height; y++) {
      for (let x = 0; x < width; x++) {
        let sum = 0;
        let weight = 0;
        for (let k = -RADIUS; k <= RADIUS; k++) {
          const sx = horizontal ? x + k : x;
          const sy = horizontal ? y : y + k;
          if (sx < 0 || sx >= width || sy < 0 || sy >= height) continue;
          const w = kernel[k + RADIUS];
          sum += w * input[sy * width + sx];
          weight += w;
        }
        output[y * width + x] = sum / weight;
      }
    }
    return output;
  };
  return pass(pass(values, true), false);
}

/** The SSIM map of two luma images: one value per pixel, from the window about it. */
export function ssimMap(a: Float64Array, b: Float64Array, width: number, height: number): Float64Array {
  const product = (x: Float64Array, y: Float64Array) => x.map((v, i) => v * y[i]);
  const muA = gaussianBlur(a, width, height);
  const muB = gaussianBlur(b, width, height);
  const aa = gaussianBlur(product(a, a), width, height);
  const bb = gaussianBlur(product(b, b), width, height);
  const ab = gaussianBlur(product(a, b), width, height);
  const map = new Float64Array(a.length);
  for (let i = 0; i < a.length; i++) {
    const varianceA = aa[i] - muA[i] * muA[i];
    const varianceB = bb[i] - muB[i] * muB[i];
    const covariance = ab[i] - muA[i] * muB[i];
    map[i] = ((2 * muA[i] * muB[i] + C1) * (2 * covariance + C2)) / ((muA[i] ** 2 + muB[i] ** 2 + C1) * (varianceA + varianceB + C2));
  }
  return map;
}

/** Compares two renders of the same size (see {@link Comparison}). */
export function compareImages(a: RGBAImage, b: RGBAImage): Comparison {
  if (a.width !== b.width || a.height !== b.height) throw new Error(`the images differ in size: ${a.width} x ${a.height} and ${b.width} x ${b.height}`);
  const { width, height } = a;
  const overA = overBlack(a);
  const overB = overBlack(b);
  const map = ssimMap(overA.luma, overB.luma, width, height);
  let covered = 0;
  let both = 0;
  let difference = 0;
  let ssim = 0;
  for (let i = 0; i < width * height; i++) {
    const inA = a.data[4 * i + 3] > COVERED_ALPHA;
    const inB = b.data[4 * i + 3] > COVERED_ALPHA;
    if (!inA && !inB) continue;
    covered++;
    if (inA && inB) both++;
    for (let c = 0; c < 3; c++) difference += Math.abs(overA.rgb[3 * i + c] - overB.rgb[3 * i + c]) / 3;
    ssim += map[i];
  }
  if (covered === 0) return { covered, overlap: 1, meanAbsoluteDifference: 0, ssim: 1 };
  return { covered, overlap: both / covered, meanAbsoluteDifference: difference / covered, ssim: ssim / covered };
}

/** |a − b| per channel, times `gain`, over black, opaque: a picture of where two renders differ. */
export function differenceImage(a: RGBAImage, b: RGBAImage, gain: number): Uint8ClampedArray {
  const overA = overBlack(a).rgb;
  const overB = overBlack(b).rgb;
  const out = new Uint8ClampedArray(a.width * a.height * 4);
  for (let i = 0; i < a.width * a.height; i++) {
    for (let c = 0; c < 3; c++) out[4 * i + c] = Math.abs(overA[3 * i + c] - overB[3 * i + c]) * gain;
    out[4 * i + 3] = 255;
  }
  return out;
}
