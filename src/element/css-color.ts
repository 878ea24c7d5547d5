import { PlanarMirrorError } from '../errors.js';
import { quoteText } from '../text/quote-text.js';

let probe: CanvasRenderingContext2D | null = null;

/**
 * Any CSS colour (`#f4f1ea`, `rgb(0 0 0 / 50%)`, `oklch(…)`, `white`) as sRGB red, green, blue
 * and alpha in 0..1: the browser parses it (CSS.supports) and a 1 x 1 canvas paints it, so
 * every syntax the page may use is read exactly as CSS reads it.
 *
 * @throws PlanarMirrorError naming the attribute when the text is not a CSS colour
 */
export function parseCSSColor(text: string, attribute: string): [number, number, number, number] {
  const value = text.trim();
  // currentcolor depends on the element's style; a background must be a colour of its own.
  if (value === '' || /^currentcolor$/i.test(value) || !CSS.supports('color', value)) {
    throw new PlanarMirrorError(`${attribute} ${quoteText(text)} is not a CSS colour${attribute === 'background' ? ', "transparent" or "environment"' : ''}`);
  }
  probe ??= document.createElement('canvas').getContext('2d', { willReadFrequently: true });
  if (!probe) throw new PlanarMirrorError(`${attribute}: no 2D canvas to read the colour with`);
  probe.canvas.width = probe.canvas.height = 1;
  probe.clearRect(0, 0, 1, 1);
  probe.fillStyle = value;
  probe.fillRect(0, 0, 1, 1);
  const [r, g, b, a] = probe.getImageData(0, 0, 1, 1).data;
  // getImageData un-premultiplies; a transparent colour has no colour left to read.
  return a === 0 ? [0, 0, 0, 0] : [r / 255, g / 255, b / 255, a / 255];
}
