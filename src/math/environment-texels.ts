/** The largest finite half float: what an RGBA16F texel holds. */
export const HALF_FLOAT_MAX = 65504;
/** The brightest texel uploaded: below {@link HALF_FLOAT_MAX}, so rounding to half never reaches infinity. */
export const BRIGHTEST_TEXEL = 60000;

/** An equirectangular panorama as the GPU gets it (see {@link environmentTexels}). */
export interface EnvironmentTexels {
  readonly width: number;
  readonly height: number;
  /** `width * height` RGBA texels (alpha 1), rows top first, each scaled by {@link scale}. */
  readonly data: Float32Array;
  /** What every texel was multiplied by to fit a half float: 1, or less for a brighter image. */
  readonly scale: number;
}

/**
 * A panorama (`width * height` linear RGB triples, rows top first) made ready for a half-float
 * texture: averaged down by a whole factor to at most `maxWidth` pixels across (a box filter, so
 * a sun a pixel wide keeps its energy, spread over the bigger pixel, where point sampling would
 * miss it or catch it whole), then, when its brightest texel is over {@link BRIGHTEST_TEXEL},
 * scaled down until it is not (or until it is under `brightestTexel`), every texel alike: a half float cannot hold a sun of 1e5 (it
 * becomes infinity and washes out everything it lights), and a clamp would lose its energy. The
 * caller multiplies the light read back by 1 / `scale`. Non-finite and negative values become 0.
 * Allocates the result (once per image, not per frame).
 */
export function environmentTexels(width: number, height: number, rgb: Float32Array, maxWidth: number, brightestTexel = BRIGHTEST_TEXEL): EnvironmentTexels {
  const factor = Math.max(1, Math.ceil(width / maxWidth));
  const outWidth = Math.ceil(width / factor);
  const outHeight = Math.ceil(height / factor);
  const data = new Float32Array(outWidth * outHeight * 4);
  let brightest = 0;
  for (let oy = 0; oy < outHeight; oy++) {
    const y1 = Math.min((oy + 1) * factor, height);
    for (let ox = 0; ox < outWidth; ox++) {
      const x1 = Math.min((ox + 1) * factor, width);
      let r = 0;
      let g = 0;
      let b = 0;
      for (let y = oy * factor; y < y1; y++) {
        for (let x = ox * factor; x < x1; x++) {
          const i = (y * width + x) * 3;
          r += finite(rgb[i]);
          g += finite(rgb[i + 1]);
          b += finite(rgb[i + 2]);
        }
      }
      // A block cut by the image's edge averages the pixels it has.
      const count = (y1 - oy * factor) * (x1 - ox * factor);
      const o = (oy * outWidth + ox) * 4;
      data[o] = r / count;
      data[o + 1] = g / count;
      data[o + 2] = b / count;
      data[o + 3] = 1;
      brightest = Math.max(brightest, data[o], data[o + 1], data[o + 2]);
    }
  }
  const scale = brightest > brightestTexel ? brightestTexel / brightest : 1;
  if (scale < 1) {
    for (let i = 0; i < data.length; i += 4) {
      data[i] *= scale;
      data[i + 1] *= scale;
      data[i + 2] *= scale;
    }
  }
  return { width: outWidth, height: outHeight, data, scale };
}

function finite(value: number): number {
  return value > 0 && value < Infinity ? value : 0;
}
