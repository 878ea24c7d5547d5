import { PlanarMirrorError } from '../errors.js';
import { READABLE_IMAGE_FORMATS, readImageHeader, type ImageHeader } from './image-size.js';

/**
 * The header of an image about to be decoded, checked against the largest size accepted: every
 * path that hands bytes to the browser's decoder (glTF textures, `loadTexture`,
 * `environment-image`) asks this first, so an image that claims more pixels is refused from a
 * few bytes, before the decoder allocates them.
 *
 * @param where names the image in the message ("glTF \"a.glb\": image 2", "environment image …")
 * @param header the header as read (a glTF's KTX2 image: ktx2/ktx2-header.ts)
 * @throws PlanarMirrorError naming `where`: a format whose size cannot be read, or a size over the limit
 */
export function checkImageHeader(bytes: Uint8Array, where: string, maxWidth: number, maxHeight: number, header = readImageHeader(bytes)): ImageHeader {
  if (header === null) {
    throw new PlanarMirrorError(`${where} (${bytes.byteLength} bytes) is not a ${READABLE_IMAGE_FORMATS} image whose size can be read from its header`);
  }
  if (!(header.width > 0 && header.height > 0)) throw new PlanarMirrorError(`${where}: its header says ${header.width} x ${header.height}, an image without pixels`);
  if (header.width > maxWidth || header.height > maxHeight) {
    throw new PlanarMirrorError(`${where} is ${header.width} x ${header.height} (its ${header.format.toUpperCase()} header): at most ${maxWidth} x ${maxHeight} is accepted, so it is not decoded`);
  }
  return header;
}
