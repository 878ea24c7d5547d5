import { PlanarMirrorError } from '../errors.js';
import { parseInteger } from '../text/attribute-parsers.js';
import { quoteText } from '../text/quote-text.js';

/** The `antialias` attribute: `auto`, or samples per pixel (0 is off). */
export type Antialias = 'auto' | number;

/** The most samples the attribute takes (WebGL2 devices have 4 to 16; more is clamped to the device's). */
export const MAX_ANTIALIAS_SAMPLES = 16;

/** What `auto` means on a GPU: 4 samples, which a GPU resolves for almost nothing. */
export const AUTO_SAMPLES = 4;

/**
 * Reads `antialias`: `auto` (also the absent attribute), `off`, or a whole number of samples
 * from 0 to {@link MAX_ANTIALIAS_SAMPLES}.
 *
 * @throws PlanarMirrorError naming the attribute and the value
 */
export function parseAntialias(text: string | null): Antialias {
  if (text === null) return 'auto';
  const word = text.trim().toLowerCase();
  if (word === 'auto') return 'auto';
  if (word === 'off') return 0;
  if (!/^\d+$/.test(word)) {
    throw new PlanarMirrorError(`antialias ${quoteText(text)} must be auto, off or a number of samples (2, 4, 8)`);
  }
  return parseInteger(word, 'antialias', 0, MAX_ANTIALIAS_SAMPLES);
}

/**
 * The samples a frame is drawn with: `auto` is {@link AUTO_SAMPLES} on a GPU and none on a
 * software rasterizer, where each sample is shaded, stored and resolved on the CPU (there 4x
 * cost the element's frame about half as much again: docs/BENCHMARKS.md). A count is clamped
 * to the device's maximum; under 2 is off.
 */
export function samplesFor(antialias: Antialias, softwareRasterizer: boolean, maxSamples: number): number {
  const wanted = antialias === 'auto' ? (softwareRasterizer ? 0 : AUTO_SAMPLES) : antialias;
  const samples = Math.min(wanted, maxSamples);
  return samples < 2 ? 0 : samples;
}
