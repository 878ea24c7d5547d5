import { vec3 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import { srgbToLinear } from '../math/brdf.js';
import { quoteText } from './quote-text.js';
import { describeValue } from './value-text.js';

/** A colour as the API takes it: any CSS colour, or [r, g, b] in 0..1 (sRGB). */
export type ColorValue = string | readonly number[];

/** The one colour syntax of planar-mirror: CSS colours, read as CSS reads them. */
const SYNTAX = 'a CSS colour (#rgb, #rrggbb, rgb(…), hsl(…), oklch(…), a name such as white)';

let probe: CanvasRenderingContext2D | null = null;

/**
 * Any CSS colour (`#f4f1ea`, `rgb(0 0 0 / 50%)`, `oklch(…)`, `white`, `transparent`) as sRGB red,
 * green, blue and alpha in 0..1. Hex colours (#rgb, #rgba, #rrggbb, #rrggbbaa) are read here;
 * every other syntax by the browser (CSS.supports, then a 1 x 1 canvas paints it), so what the
 * page may write is read exactly as its CSS is. Outside a browser (Node), only hex colours and
 * `transparent` can be read, and others are refused saying so.
 *
 * @throws PlanarMirrorError naming `name` when the text is not a CSS colour
 */
export function parseCSSColor(text: string, name: string): [number, number, number, number] {
  const value = text.trim();
  const hex = hexColor(value);
  if (hex) return hex;
  if (value.toLowerCase() === 'transparent') return [0, 0, 0, 0];
  const browser = typeof CSS !== 'undefined' && typeof document !== 'undefined';
  // currentcolor depends on the element's style; a colour here must be one of its own.
  if (value === '' || value.toLowerCase() === 'currentcolor' || !browser || !CSS.supports('color', value)) {
    throw new PlanarMirrorError(`${name} ${quoteText(text)} is not ${SYNTAX}${browser ? '' : ' (outside a browser only hex colours are read)'}`);
  }
  probe ??= document.createElement('canvas').getContext('2d', { willReadFrequently: true });
  if (!probe) throw new PlanarMirrorError(`${name}: no 2D canvas to read the colour with`);
  probe.canvas.width = probe.canvas.height = 1;
  probe.clearRect(0, 0, 1, 1);
  probe.fillStyle = value;
  probe.fillRect(0, 0, 1, 1);
  const [r, g, b, a] = probe.getImageData(0, 0, 1, 1).data;
  // getImageData un-premultiplies; a transparent colour has no colour left to read.
  return a === 0 ? [0, 0, 0, 0] : [r / 255, g / 255, b / 255, a / 255];
}

/**
 * A colour value (a CSS colour, or [r, g, b] in 0..1, sRGB) as linear RGB, what the shaders work
 * in; a CSS colour's alpha is not a surface colour's business and is ignored.
 *
 * @param out receives it; a new vec3 when omitted
 * @throws PlanarMirrorError naming `name` for anything else
 */
export function parseColor(value: ColorValue, name = 'color', out: vec3 = vec3.create()): vec3 {
  let rgb: readonly number[];
  if (typeof value === 'string') {
    rgb = parseCSSColor(value, name);
  } else if (Array.isArray(value) && value.length === 3 && value.every((v) => typeof v === 'number' && Number.isFinite(v) && v >= 0 && v <= 1)) {
    rgb = value;
  } else {
    throw new PlanarMirrorError(`${name} must be ${SYNTAX} or [r, g, b] from 0 to 1, got ${describeValue(value)}`);
  }
  out[0] = srgbToLinear(rgb[0]);
  out[1] = srgbToLinear(rgb[1]);
  out[2] = srgbToLinear(rgb[2]);
  return out;
}

/** `#rgb`, `#rgba`, `#rrggbb` or `#rrggbbaa` as sRGB and alpha in 0..1; null when not hex. */
function hexColor(value: string): [number, number, number, number] | null {
  if (value.charCodeAt(0) !== 0x23) return null;
  const digits = value.slice(1);
  if (![3, 4, 6, 8].includes(digits.length)) return null;
  const nibbles: number[] = [];
  for (let i = 0; i < digits.length; i++) {
    const v = parseInt(digits[i], 16);
    if (Number.isNaN(v)) return null;
    nibbles.push(v);
  }
  const short = digits.length <= 4;
  const channel = (k: number) => (short ? nibbles[k] * 17 : nibbles[2 * k] * 16 + nibbles[2 * k + 1]) / 255;
  const hasAlpha = digits.length === 4 || digits.length === 8;
  return [channel(0), channel(1), channel(2), hasAlpha ? channel(3) : 1];
}
