import { messageOf, PlanarMirrorError } from '../errors.js';
import { decodeHdr, isHdr } from './hdr-decoder.js';
import { quoteURL } from '../text/url-text.js';
import { checkImageHeader } from './image-limits.js';
import { READABLE_IMAGE_FORMATS, readImageHeader } from './image-size.js';
import { fetchResponse } from './fetch-response.js';
import { readAllWithLimit } from './read-with-limit.js';

/**
 * An equirectangular environment: what `loadEnvironmentImage` decodes and `Renderer.environment`
 * takes. Its own interface, not the decoder's FloatImage (the same shape), so that the public
 * API names no decoder type.
 */
export interface EnvironmentImage {
  /** Pixels across: 360° about +Y, the centre column towards +X and +Z a quarter to its right (three.js's orientation). */
  readonly width: number;
  /** Pixels down: +Y (the zenith) at the top row to -Y at the bottom. */
  readonly height: number;
  /** `width * height` linear RGB triples, row by row, top first. */
  readonly data: Float32Array;
}

/** The widest environment image accepted: 4096 pixels (a 2:1 panorama 4096 x 2048). */
export const MAX_ENVIRONMENT_WIDTH = 4096;
/** The tallest environment image accepted: 2048 pixels. */
export const MAX_ENVIRONMENT_HEIGHT = 2048;
/** The default byte limit: an uncompressed 4096 x 2048 RGBE file (32 MB) and some. */
export const DEFAULT_ENVIRONMENT_MAX_BYTES = 40 * 1024 * 1024;

const LIMITS = { maxWidth: MAX_ENVIRONMENT_WIDTH, maxHeight: MAX_ENVIRONMENT_HEIGHT };

/** How {@link loadEnvironmentImage} loads. */
export interface LoadEnvironmentOptions {
  /** Cancels the load: the promise rejects with `signal.reason`. */
  readonly signal?: AbortSignal | undefined;
  /** Most bytes read (default {@link DEFAULT_ENVIRONMENT_MAX_BYTES}). */
  readonly maxBytes?: number | undefined;
}

/**
 * Fetches an equirectangular image and decodes it to linear floats: a Radiance .hdr (told by its
 * `.hdr` extension or its `#?` header) as it is, a PNG or JPEG (anything the browser decodes)
 * from sRGB. Images wider than {@link MAX_ENVIRONMENT_WIDTH} or taller than
 * {@link MAX_ENVIRONMENT_HEIGHT} are refused.
 *
 * @throws PlanarMirrorError naming the reason (HTTP status, size, decoding); `signal.reason` on abort
 */
export async function loadEnvironmentImage(url: string, options: LoadEnvironmentOptions = {}): Promise<EnvironmentImage> {
  const { signal, maxBytes = DEFAULT_ENVIRONMENT_MAX_BYTES } = options;
  signal?.throwIfAborted();
  try {
    return await load(url, maxBytes, signal);
  } catch (error) {
    signal?.throwIfAborted();
    throw new PlanarMirrorError(`environment image ${quoteURL(url)}: ${messageOf(error)}`);
  }
}

async function load(url: string, maxBytes: number, signal: AbortSignal | undefined): Promise<EnvironmentImage> {
  const response = await fetchResponse(url, { signal, maxBytes, kind: 'an image' });
  const bytes = await readAllWithLimit(response.body, { maxBytes, signal });
  if (isHdr(bytes) || hasHdrExtension(url)) return decodeHdr(bytes, LIMITS);
  return decodeBitmap(bytes, signal);
}

/** Whether the URL's path ends in `.hdr` (no regular expression over what may be a long data: URI). */
function hasHdrExtension(url: string): boolean {
  const path = new URL(url, location.href).pathname;
  return path.slice(-4).toLowerCase() === '.hdr';
}

/** sRGB byte -> linear, once for the 256 values. */
let srgbTable: Float32Array | null = null;

function linearFromSRGB(): Float32Array {
  if (srgbTable) return srgbTable;
  srgbTable = new Float32Array(256);
  for (let i = 0; i < 256; i++) {
    const c = i / 255;
    srgbTable[i] = c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
  }
  return srgbTable;
}

/** A PNG or JPEG through the browser's decoder, its sRGB bytes made linear. */
async function decodeBitmap(bytes: Uint8Array<ArrayBuffer>, signal: AbortSignal | undefined): Promise<EnvironmentImage> {
  if (readImageHeader(bytes) === null) {
    throw new PlanarMirrorError(`it is neither a Radiance .hdr nor a ${READABLE_IMAGE_FORMATS} image (${bytes.byteLength} bytes)`);
  }
  // Refused from its header: a 1 MB file that claims 16384 x 16384 is never decoded.
  checkImageHeader(bytes, 'the image', MAX_ENVIRONMENT_WIDTH, MAX_ENVIRONMENT_HEIGHT);
  let bitmap: ImageBitmap;
  try {
    bitmap = await createImageBitmap(new Blob([bytes]), { premultiplyAlpha: 'none' });
  } catch (error) {
    throw new PlanarMirrorError(`it is neither a Radiance .hdr nor an image the browser decodes (${messageOf(error)})`);
  }
  try {
    signal?.throwIfAborted();
    const { width, height } = bitmap;
    // The header told the truth or the decoder would have failed; checked again all the same.
    if (width > MAX_ENVIRONMENT_WIDTH || height > MAX_ENVIRONMENT_HEIGHT) {
      throw new PlanarMirrorError(`the image is ${width} x ${height}, over the ${MAX_ENVIRONMENT_WIDTH} x ${MAX_ENVIRONMENT_HEIGHT} limit`);
    }
    const context = new OffscreenCanvas(width, height).getContext('2d');
    if (!context) throw new PlanarMirrorError('no 2D canvas to read the image with');
    context.drawImage(bitmap, 0, 0);
    const pixels = context.getImageData(0, 0, width, height).data;
    const table = linearFromSRGB();
    const data = new Float32Array(width * height * 3);
    for (let i = 0, o = 0; i < pixels.length; i += 4, o += 3) {
      data[o] = table[pixels[i]];
      data[o + 1] = table[pixels[i + 1]];
      data[o + 2] = table[pixels[i + 2]];
    }
    return { width, height, data };
  } finally {
    bitmap.close();
  }
}
