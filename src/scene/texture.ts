import { PlanarMirrorError } from '../errors.js';
import type { KTX2Image } from '../loaders/ktx2/ktx2-image.js';
import { quoteText } from '../text/quote-text.js';

/** How texture coordinates outside 0..1 read the image. */
export type TextureWrap = 'repeat' | 'clamp' | 'mirror';
/** 'srgb' for colour (base colour, emissive): decoded to linear light when sampled; 'linear' for data. */
export type TextureColorSpace = 'srgb' | 'linear';

/** An image a texture can be made from (a {@link KTX2Image}: a glTF's KHR_texture_basisu texture, transcoded per device). */
export type TextureImage = ImageBitmap | HTMLImageElement | HTMLCanvasElement | OffscreenCanvas | ImageData | KTX2Image;

export interface TextureOptions {
  /** Both axes, or [u, v] (glTF's wrapS, wrapT). Default 'repeat'. */
  wrap?: TextureWrap | readonly [TextureWrap, TextureWrap];
  /** Default 'srgb' (a colour image). */
  colorSpace?: TextureColorSpace;
  /** Which texture coordinates of the mesh it reads: 0 (`uvs`) or 1 (`uvs1`). Default 0. */
  uvSet?: 0 | 1;
  /**
   * Moves, turns and scales the coordinates before the lookup, as KHR_texture_transform:
   * uv' = offset + rotate(rotation) (repeat * uv). Default none.
   */
  offset?: readonly [number, number];
  /** Radians, counter-clockwise in uv space. Default 0. */
  rotation?: number;
  /** How many times the image repeats along u and v. Default [1, 1]. */
  repeat?: readonly [number, number];
  /**
   * The most samples anisotropic filtering takes (sharper at grazing angles, dearer: on a
   * software rasterizer 8 cost a tenth of a textured model's frame), 1 for none; the device's
   * limit caps it. Default 8.
   */
  anisotropy?: number;
}


/** The largest width or height accepted (every WebGL2 device samples 4096²). */
export const MAX_TEXTURE_SIZE = 4096;
/** Anisotropic filtering's samples unless a texture says otherwise. */
const DEFAULT_ANISOTROPY = 8;
const WRAPS: readonly TextureWrap[] = ['repeat', 'clamp', 'mirror'];
const COLOR_SPACES: readonly TextureColorSpace[] = ['srgb', 'linear'];

/**
 * An image for a material (`map` on the built-in shapes: the base colour). A texture is data:
 * the GPU copy is made on first use on each context, shared by every object and element that
 * draws it, freed when none does, and made again after a context loss.
 */
export class Texture {
  /** How u reads outside 0..1. */
  readonly wrapU: TextureWrap;
  /** How v reads outside 0..1. */
  readonly wrapV: TextureWrap;
  readonly colorSpace: TextureColorSpace;
  /** The mesh coordinates it reads: 0 `uvs`, 1 `uvs1`. */
  readonly uvSet: 0 | 1;
  /**
   * The coordinate transform (column-major 3x3, KHR_texture_transform's offset · rotation ·
   * scale), or null for none.
   */
  readonly uvTransform: Float32Array | null;
  readonly width: number;
  readonly height: number;
  /** The most anisotropic filtering samples (1: none; the device's limit caps it). */
  readonly anisotropy: number;

  /**
   * @throws PlanarMirrorError when the image has no pixels or is larger than
   *   `MAX_TEXTURE_SIZE`, or an option is not one of its values
   */
  constructor(
    readonly image: TextureImage,
    options: TextureOptions = {},
  ) {
    const wrap = options.wrap ?? 'repeat';
    const [wrapU, wrapV] = (Array.isArray(wrap) && wrap.length === 2 ? wrap : [wrap, wrap]) as readonly [TextureWrap, TextureWrap];
    for (const w of [wrapU, wrapV]) {
      if (!WRAPS.includes(w)) throw new PlanarMirrorError(`texture wrap ${quoteText(String(w))} is not one of ${WRAPS.map((x) => `"${x}"`).join(', ')}`);
    }
    const colorSpace = options.colorSpace ?? 'srgb';
    if (!COLOR_SPACES.includes(colorSpace)) {
      throw new PlanarMirrorError(`texture colorSpace ${quoteText(String(colorSpace))} is not "srgb" or "linear"`);
    }
    const uvSet = options.uvSet ?? 0;
    if (uvSet !== 0 && uvSet !== 1) throw new PlanarMirrorError(`texture uvSet must be 0 or 1, got ${quoteText(String(uvSet))}`);
    const anisotropy = options.anisotropy ?? DEFAULT_ANISOTROPY;
    if (typeof anisotropy !== 'number' || !(anisotropy >= 1 && anisotropy <= 16)) {
      throw new PlanarMirrorError(`texture anisotropy must be a number from 1 to 16, got ${quoteText(String(anisotropy))}`);
    }
    const { width, height } = imageSize(image);
    if (!(width > 0 && height > 0)) throw new PlanarMirrorError('a texture image must have pixels (it is 0 x 0, or not loaded yet)');
    if (width > MAX_TEXTURE_SIZE || height > MAX_TEXTURE_SIZE) {
      throw new PlanarMirrorError(`a texture image is ${width} x ${height}: at most ${MAX_TEXTURE_SIZE} x ${MAX_TEXTURE_SIZE} is accepted`);
    }
    this.wrapU = wrapU;
    this.wrapV = wrapV;
    this.colorSpace = colorSpace;
    this.uvSet = uvSet;
    this.uvTransform = uvTransformOf(options);
    this.width = width;
    this.height = height;
    this.anisotropy = anisotropy;
  }
}

/**
 * KHR_texture_transform's matrix, translation · rotation · scale, column-major; null when the
 * options ask for none. The rotation turns the coordinates counter-clockwise as the extension's
 * example reads (its offset [0, 1], rotation pi/2, scale 0.5 lands in the lower-left quadrant):
 * u' = cos u + sin v, v' = -sin u + cos v.
 *
 * @throws PlanarMirrorError naming the option when a value is not a finite number (or a pair)
 */
export function uvTransformOf(options: Pick<TextureOptions, 'offset' | 'rotation' | 'repeat'>): Float32Array | null {
  const { offset, rotation, repeat } = options;
  if (offset === undefined && rotation === undefined && repeat === undefined) return null;
  const [ox, oy] = finitePair('offset', offset ?? [0, 0]);
  const [sx, sy] = finitePair('repeat', repeat ?? [1, 1]);
  const r = rotation ?? 0;
  if (typeof r !== 'number' || !Number.isFinite(r)) throw new PlanarMirrorError(`texture rotation must be a finite number of radians, got ${quoteText(String(r))}`);
  const c = Math.cos(r);
  const s = Math.sin(r);
  return new Float32Array([c * sx, -s * sx, 0, s * sy, c * sy, 0, ox, oy, 1]);
}

function finitePair(name: string, value: unknown): [number, number] {
  const pair = value as readonly unknown[];
  if (!Array.isArray(pair) || pair.length !== 2 || !pair.every((v) => typeof v === 'number' && Number.isFinite(v))) {
    throw new PlanarMirrorError(`texture ${name} must be two finite numbers [u, v], got ${quoteText(JSON.stringify(value) ?? String(value))}`);
  }
  return [pair[0] as number, pair[1] as number];
}

function imageSize(image: TextureImage): { width: number; height: number } {
  if (typeof HTMLImageElement !== 'undefined' && image instanceof HTMLImageElement) return { width: image.naturalWidth, height: image.naturalHeight };
  if (!image || typeof image !== 'object' || typeof (image as { width?: unknown }).width !== 'number') {
    throw new PlanarMirrorError('a texture takes an ImageBitmap, an <img>, a canvas or ImageData');
  }
  return { width: image.width, height: image.height };
}
