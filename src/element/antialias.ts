import { PlanarMirrorError } from '../errors.js';
import { checkNumber } from '../text/typed-checks.js';
import { parseInteger } from '../text/attribute-parsers.js';
import { quoteText } from '../text/quote-text.js';
import type { ValueType } from './attribute-types.js';

/** The `antialias` attribute: `auto`, or samples per pixel (0 is off). */
export type Antialias = 'auto' | number;

/** The most samples the attribute takes (WebGL2 devices have 4 to 16; more is clamped to the device's). */
export const MAX_ANTIALIAS_SAMPLES = 16;

/** What `auto` means on a GPU: 4 samples, which a GPU resolves for almost nothing. */
export const AUTO_SAMPLES = 4;

/**
 * `antialias`: `auto`, `off`, or a whole number of samples from 0 to {@link MAX_ANTIALIAS_SAMPLES}
 * (text, or a number from script); it reads `auto`, `off` or the count as text.
 */
export const antialiasType: ValueType<Antialias> = {
  kind: 'text',
  input: 'string | number',
  parse(text, name) {
    const word = text.trim().toLowerCase();
    if (word === 'auto') return 'auto';
    if (word === 'off') return 0;
    if (!/^\d+$/.test(word)) throw new PlanarMirrorError(`${name} ${quoteText(text)} must be auto, off or a number of samples (2, 4, 8)`);
    return parseInteger(word, name, 0, MAX_ANTIALIAS_SAMPLES);
  },
  accept: (value, name) => (typeof value === 'string' ? antialiasType.parse(value, name) : checkNumber(value, name, 0, MAX_ANTIALIAS_SAMPLES, true)),
  format: (value) => (value === 0 ? 'off' : String(value)),
};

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
