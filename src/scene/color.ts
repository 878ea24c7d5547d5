import { vec3 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import { srgbToLinear } from '../math/brdf.js';

/**
 * Parses a CSS hex colour (#rgb or #rrggbb) or an [r, g, b] triple of 0..1 sRGB values into
 * linear RGB, which is what the lit shader works in.
 */
export function parseColor(value: string | readonly number[], out: vec3 = vec3.create()): vec3 {
  let r: number;
  let g: number;
  let b: number;
  if (typeof value === 'string') {
    const match = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(value.trim());
    if (!match) throw new PlanarMirrorError(`colour ${JSON.stringify(value)} must be #rgb or #rrggbb`);
    const hex = match[1].length === 3 ? match[1].replace(/./g, '$&$&') : match[1];
    r = parseInt(hex.slice(0, 2), 16) / 255;
    g = parseInt(hex.slice(2, 4), 16) / 255;
    b = parseInt(hex.slice(4, 6), 16) / 255;
  } else {
    if (value.length !== 3 || !value.every((v) => Number.isFinite(v) && v >= 0 && v <= 1)) {
      throw new PlanarMirrorError(`colour ${JSON.stringify(value)} must be three numbers from 0 to 1`);
    }
    [r, g, b] = value;
  }
  out[0] = srgbToLinear(r);
  out[1] = srgbToLinear(g);
  out[2] = srgbToLinear(b);
  return out;
}

