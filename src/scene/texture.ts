import { PlanarMirrorError } from '../errors.js';
import { readWithLimit } from '../loaders/read-with-limit.js';
import { quoteText } from '../text/quote-text.js';

/** How texture coordinates outside 0..1 read the image. */
export type TextureWrap = 'repeat' | 'clamp' | 'mirror';
/** 'srgb' for colour (base colour, emissive): decoded to linear light when sampled; 'linear' for data. */
export type TextureColorSpace = 'srgb' | 'linear';

/** An image a texture can be made from. */
export type TextureImage = ImageBitmap | HTMLImageElement | HTMLCanvasElement | OffscreenCanvas | ImageData;

export interface TextureOptions {
  /** Default 'repeat'. */
  wrap?: TextureWrap;
  /** Default 'srgb' (a colour image). */
  colorSpace?: TextureColorSpace;
}

export interface LoadTextureOptions extends TextureOptions {
  /** Cancels the download and the decoding: the promise rejects with `signal.reason`. */
  signal?: AbortSignal;
  /** Most bytes downloaded (default 32 MiB), counted as they arrive. */
  maxBytes?: number;
}

/** The largest width or height accepted (every WebGL2 device samples 4096²). */
export const MAX_TEXTURE_SIZE = 4096;
const DEFAULT_MAX_BYTES = 32 * 1024 * 1024;
const WRAPS: readonly TextureWrap[] = ['repeat', 'clamp', 'mirror'];
const COLOR_SPACES: readonly TextureColorSpace[] = ['srgb', 'linear'];

/**
 * An image for a material (`map` on the built-in shapes: the base colour). A texture is data:
 * the GPU copy is made on first use on each context, shared by every object and element that
 * draws it, freed when none does, and made again after a context loss.
 */
export class Texture {
  readonly wrap: TextureWrap;
  readonly colorSpace: TextureColorSpace;
  readonly width: number;
  readonly height: number;

  /**
   * @throws PlanarMirrorError when the image has no pixels or is larger than
   *   {@link MAX_TEXTURE_SIZE}, or an option is not one of its values
   */
  constructor(
    readonly image: TextureImage,
    options: TextureOptions = {},
  ) {
    const wrap = options.wrap ?? 'repeat';
    const colorSpace = options.colorSpace ?? 'srgb';
    if (!WRAPS.includes(wrap)) throw new PlanarMirrorError(`texture wrap ${quoteText(String(wrap))} is not one of ${WRAPS.map((w) => `"${w}"`).join(', ')}`);
    if (!COLOR_SPACES.includes(colorSpace)) {
      throw new PlanarMirrorError(`texture colorSpace ${quoteText(String(colorSpace))} is not "srgb" or "linear"`);
    }
    const { width, height } = imageSize(image);
    if (!(width > 0 && height > 0)) throw new PlanarMirrorError('a texture image must have pixels (it is 0 x 0, or not loaded yet)');
    if (width > MAX_TEXTURE_SIZE || height > MAX_TEXTURE_SIZE) {
      throw new PlanarMirrorError(`a texture image is ${width} x ${height}: at most ${MAX_TEXTURE_SIZE} x ${MAX_TEXTURE_SIZE} is accepted`);
    }
    this.wrap = wrap;
    this.colorSpace = colorSpace;
    this.width = width;
    this.height = height;
  }
}

/**
 * A texture from a URL (PNG, JPEG, WebP, AVIF: whatever the browser decodes) or from an image
 * the page already has.
 *
 * @throws (rejects with) PlanarMirrorError naming the URL: an HTTP error, more than `maxBytes`,
 *   an image the browser cannot decode, or one too large (see {@link Texture})
 */
export async function loadTexture(source: string | URL | TextureImage, options: LoadTextureOptions = {}): Promise<Texture> {
  if (!(typeof source === 'string' || source instanceof URL)) {
    if (typeof HTMLImageElement !== 'undefined' && source instanceof HTMLImageElement && !source.complete) await source.decode();
    return new Texture(source, options);
  }
  const url = String(source);
  const { signal } = options;
  let response: Response;
  try {
    response = await fetch(url, { signal });
  } catch (error) {
    if (signal?.aborted) throw signal.reason;
    throw new PlanarMirrorError(`loadTexture: ${quoteText(url)} could not be fetched (${error instanceof Error ? error.message : String(error)})`);
  }
  if (!response.ok || !response.body) throw new PlanarMirrorError(`loadTexture: ${quoteText(url)}: HTTP ${response.status}`);
  const chunks: Uint8Array[] = [];
  try {
    for await (const bytes of readWithLimit(response.body, { maxBytes: options.maxBytes ?? DEFAULT_MAX_BYTES, signal })) chunks.push(bytes);
  } catch (error) {
    if (signal?.aborted) throw signal.reason;
    throw new PlanarMirrorError(`loadTexture: ${quoteText(url)}: ${error instanceof Error ? error.message : String(error)}`);
  }
  let image: ImageBitmap;
  try {
    image = await createImageBitmap(new Blob(chunks as BlobPart[]), { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
  } catch {
    signal?.throwIfAborted();
    throw new PlanarMirrorError(`loadTexture: ${quoteText(url)} is not an image this browser can decode`);
  }
  signal?.throwIfAborted();
  try {
    return new Texture(image, options);
  } catch (error) {
    throw new PlanarMirrorError(`loadTexture: ${quoteText(url)}: ${error instanceof Error ? error.message.replace(/^planar-mirror: /, '') : String(error)}`);
  }
}

function imageSize(image: TextureImage): { width: number; height: number } {
  if (typeof HTMLImageElement !== 'undefined' && image instanceof HTMLImageElement) return { width: image.naturalWidth, height: image.naturalHeight };
  if (!image || typeof image !== 'object' || typeof (image as { width?: unknown }).width !== 'number') {
    throw new PlanarMirrorError('a texture takes an ImageBitmap, an <img>, a canvas or ImageData');
  }
  return { width: image.width, height: image.height };
}
