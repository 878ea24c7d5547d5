import type { ImageHeader } from '../image-size.js';

/**
 * A KTX 2.0 file's size from its header: «KTX 20»\r\n\x1A\n, vkFormat, typeSize, then
 * pixelWidth and pixelHeight (little-endian); null for anything else. Beside
 * `readImageHeader`, not in it: only glTF textures (KHR_texture_basisu) are KTX2, and this stays
 * in the glTF chunk.
 */
export function readKTX2Header(bytes: Uint8Array): ImageHeader | null {
  if (bytes.byteLength < 28) return null;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0) !== 0xab4b5458 || view.getUint32(4) !== 0x203230bb) return null;
  return { format: 'ktx2', width: view.getUint32(20, true), height: view.getUint32(24, true) };
}
