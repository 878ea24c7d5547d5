import { PlanarMirrorError } from '../errors.js';
import { MAX_TEXTURE_SIZE, type TextureImage } from '../scene/texture.js';

/**
 * Turns an image's bytes into something a {@link Texture} takes. Injectable (loadGLTF's
 * `decodeImage`), so the conversion runs in Node with a stand-in.
 */
export type ImageDecoder = (bytes: Uint8Array, mimeType: string, where: string) => Promise<TextureImage>;

/** PNG's signature; its IHDR chunk follows at byte 8, width and height at 16 and 20. */
const PNG_SIGNATURE = [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a];

/**
 * The browser's decoder, unpremultiplied and without colour conversion (the shader decodes sRGB
 * itself). A PNG larger than {@link MAX_TEXTURE_SIZE} is refused from its header, before the
 * browser spends memory on its pixels.
 */
export const decodeImageInBrowser: ImageDecoder = async (bytes, mimeType, where) => {
  const size = pngSize(bytes);
  if (size !== null && (size[0] > MAX_TEXTURE_SIZE || size[1] > MAX_TEXTURE_SIZE)) {
    throw new PlanarMirrorError(`${where} is ${size[0]} x ${size[1]}: at most ${MAX_TEXTURE_SIZE} x ${MAX_TEXTURE_SIZE} is accepted`);
  }
  try {
    return await createImageBitmap(new Blob([bytes as BlobPart], { type: mimeType }), {
      premultiplyAlpha: 'none',
      colorSpaceConversion: 'none',
    });
  } catch {
    throw new PlanarMirrorError(`${where} (${mimeType || 'no type'}, ${bytes.byteLength} bytes) is not an image this browser can decode`);
  }
};

/** Width and height from a PNG's header, or null when the bytes are not a PNG. */
export function pngSize(bytes: Uint8Array): [number, number] | null {
  if (bytes.byteLength < 24 || PNG_SIGNATURE.some((b, i) => bytes[i] !== b)) return null;
  const view = new DataView(bytes.buffer, bytes.byteOffset, 24);
  return [view.getUint32(16), view.getUint32(20)];
}
