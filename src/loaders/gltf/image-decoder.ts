import { PlanarMirrorError } from '../../errors.js';
import { checkImageHeader } from '../image-limits.js';
import { MAX_TEXTURE_SIZE, type TextureImage } from '../../scene/texture.js';

/**
 * Turns an image's bytes into something a {@link Texture} takes. Injectable (loadGLTF's
 * `decodeImage`), so the conversion runs in Node with a stand-in.
 */
export type ImageDecoder = (bytes: Uint8Array, mimeType: string, where: string) => Promise<TextureImage>;

/**
 * The browser's decoder, unpremultiplied and without colour conversion (the shader decodes sRGB
 * itself). An image larger than `MAX_TEXTURE_SIZE`, or one whose size its header does not
 * tell, is refused from its header, before the browser spends memory on its pixels.
 */
export const decodeImageInBrowser: ImageDecoder = async (bytes, mimeType, where) => {
  checkImageHeader(bytes, where, MAX_TEXTURE_SIZE, MAX_TEXTURE_SIZE);
  try {
    return await createImageBitmap(new Blob([bytes as BlobPart], { type: mimeType }), {
      premultiplyAlpha: 'none',
      colorSpaceConversion: 'none',
    });
  } catch {
    throw new PlanarMirrorError(`${where} (${mimeType || 'no type'}, ${bytes.byteLength} bytes) is not an image this browser can decode`);
  }
};
