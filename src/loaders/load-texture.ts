import { messageOf, PlanarMirrorError } from '../errors.js';
import { MAX_TEXTURE_SIZE, Texture, type TextureImage, type TextureOptions } from '../scene/texture.js';
import { quoteURL } from '../text/url-text.js';
import { fetchResponse } from './fetch-response.js';
import { checkImageHeader } from './image-limits.js';
import { readAllWithLimit } from './read-with-limit.js';

const DEFAULT_MAX_BYTES = 32 * 1024 * 1024;

export interface LoadTextureOptions extends TextureOptions {
  /** Cancels the download and the decoding: the promise rejects with `signal.reason`. */
  signal?: AbortSignal;
  /** Most bytes downloaded (default 32 MiB), counted as they arrive. */
  maxBytes?: number;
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
  const maxBytes = options.maxBytes ?? DEFAULT_MAX_BYTES;
  let response: Response;
  try {
    response = await fetchResponse(url, { signal, maxBytes, kind: 'an image' });
  } catch (error) {
    signal?.throwIfAborted();
    throw new PlanarMirrorError(`loadTexture: ${quoteURL(url)}: ${messageOf(error)}`);
  }
  let bytes: Uint8Array<ArrayBuffer>;
  try {
    bytes = await readAllWithLimit(response.body, { maxBytes, signal });
  } catch (error) {
    if (signal?.aborted) throw signal.reason;
    throw new PlanarMirrorError(`loadTexture: ${quoteURL(url)}: ${messageOf(error)}`);
  }
  // Refused from its header: a 1 MB file that claims 16384 x 16384 is never decoded.
  checkImageHeader(bytes, `loadTexture: ${quoteURL(url)}`, MAX_TEXTURE_SIZE, MAX_TEXTURE_SIZE);
  let image: ImageBitmap;
  try {
    image = await createImageBitmap(new Blob([bytes]), { premultiplyAlpha: 'none', colorSpaceConversion: 'none' });
  } catch {
    signal?.throwIfAborted();
    throw new PlanarMirrorError(`loadTexture: ${quoteURL(url)} is not an image this browser can decode`);
  }
  signal?.throwIfAborted();
  try {
    return new Texture(image, options);
  } catch (error) {
    image.close();
    throw new PlanarMirrorError(`loadTexture: ${quoteURL(url)}: ${messageOf(error)}`);
  }
}
