/** An image's format and pixel size as its header states them, read before any pixel is decoded. */
export interface ImageHeader {
  readonly format: ImageFormat;
  readonly width: number;
  readonly height: number;
}

/** The formats whose headers {@link readImageHeader} reads (and KTX2, ktx2/ktx2-header.ts). */
export type ImageFormat = 'png' | 'jpeg' | 'webp' | 'avif' | 'heif' | 'gif' | 'bmp' | 'ktx2';

/** The formats {@link readImageHeader} reads, for messages. */
export const READABLE_IMAGE_FORMATS = 'PNG, JPEG, WebP, AVIF, GIF or BMP';

/**
 * The size an image's header declares, for PNG, JPEG, WebP, AVIF (and HEIF), GIF and BMP; null
 * when the bytes are none of them or the header is cut short. A decoder allocates what the
 * header says (a 1 MB JPEG that claims 16384 x 16384 costs a gigabyte), so loaders check this
 * first and refuse without decoding. Reads a few dozen bytes, or for JPEG and AVIF walks their
 * segments and boxes (each skipped by its length), so the time is linear in the header at worst.
 */
export function readImageHeader(bytes: Uint8Array): ImageHeader | null {
  if (bytes.byteLength < 12) return null;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0) === 0x89504e47 && view.getUint32(4) === 0x0d0a1a0a) return png(view);
  if (bytes[0] === 0xff && bytes[1] === 0xd8) return jpeg(view);
  if (ascii(view, 0, 4) === 'RIFF' && ascii(view, 8, 4) === 'WEBP') return webp(view);
  if (ascii(view, 4, 4) === 'ftyp') return isobmff(view);
  if (ascii(view, 0, 6) === 'GIF87a' || ascii(view, 0, 6) === 'GIF89a') return sized('gif', view.getUint16(6, true), view.getUint16(8, true));
  if (ascii(view, 0, 2) === 'BM' && bytes.byteLength >= 26) return sized('bmp', Math.abs(view.getInt32(18, true)), Math.abs(view.getInt32(22, true)));
  return null;
}

function sized(format: ImageFormat, width: number, height: number): ImageHeader {
  return { format, width, height };
}

function ascii(view: DataView, offset: number, length: number): string {
  if (offset + length > view.byteLength) return '';
  let text = '';
  for (let i = 0; i < length; i++) text += String.fromCharCode(view.getUint8(offset + i));
  return text;
}

/** PNG: the IHDR chunk comes first, width and height at bytes 16 and 20 (PNG spec 11.2.2). */
function png(view: DataView): ImageHeader | null {
  if (view.byteLength < 24 || ascii(view, 12, 4) !== 'IHDR') return null;
  return sized('png', view.getUint32(16), view.getUint32(20));
}

/**
 * JPEG: segments after SOI, each `FF marker length(2, big-endian) payload`, until a start-of-frame
 * (SOF0-SOF15 but DHT C4, JPG C8 and DAC CC) whose payload holds precision, height and width
 * (ITU T.81 B.2.2). Fill bytes (FF FF) are skipped; a scan before any frame header means no size.
 */
function jpeg(view: DataView): ImageHeader | null {
  let offset = 2;
  while (offset + 4 <= view.byteLength) {
    if (view.getUint8(offset) !== 0xff) return null;
    const marker = view.getUint8(offset + 1);
    if (marker === 0xff) {
      offset++;
      continue;
    }
    // Markers without a length: TEM, RST0-7.
    if (marker === 0x01 || (marker >= 0xd0 && marker <= 0xd7)) {
      offset += 2;
      continue;
    }
    if (marker === 0xd9 || marker === 0xda) return null;
    const length = view.getUint16(offset + 2);
    if (length < 2) return null;
    const isFrame = marker >= 0xc0 && marker <= 0xcf && marker !== 0xc4 && marker !== 0xc8 && marker !== 0xcc;
    if (isFrame) {
      if (offset + 9 > view.byteLength) return null;
      return sized('jpeg', view.getUint16(offset + 7), view.getUint16(offset + 5));
    }
    offset += 2 + length;
  }
  return null;
}

/**
 * WebP: a RIFF container whose first chunk is VP8 (lossy: a key frame's 14-bit sizes at 26),
 * VP8L (lossless: 14-bit sizes minus one, packed after the signature byte at 21) or VP8X
 * (extended: 24-bit canvas sizes minus one at 24), as Google's container specification lays out.
 */
function webp(view: DataView): ImageHeader | null {
  const chunk = ascii(view, 12, 4);
  if (chunk === 'VP8 ' && view.byteLength >= 30) {
    return sized('webp', view.getUint16(26, true) & 0x3fff, view.getUint16(28, true) & 0x3fff);
  }
  if (chunk === 'VP8L' && view.byteLength >= 25) {
    if (view.getUint8(20) !== 0x2f) return null;
    const bits = view.getUint32(21, true);
    return sized('webp', (bits & 0x3fff) + 1, ((bits >>> 14) & 0x3fff) + 1);
  }
  if (chunk === 'VP8X' && view.byteLength >= 30) {
    const width = 1 + (view.getUint8(24) | (view.getUint8(25) << 8) | (view.getUint8(26) << 16));
    const height = 1 + (view.getUint8(27) | (view.getUint8(28) << 8) | (view.getUint8(29) << 16));
    return sized('webp', width, height);
  }
  return null;
}

/** The boxes a HEIF reader enters, level by level, to reach the image sizes (ISO/IEC 23008-12). */
const PATH = ['meta', 'iprp', 'ipco'];

/**
 * AVIF and HEIF (ISO base media file format): the `ftyp` brand says which, and every image
 * spatial extent property (`ispe`: width and height as 32-bit numbers) in `meta/iprp/ipco`
 * gives a size; the largest of them is the one that costs (a grid, its tiles, an alpha plane and
 * a thumbnail each have one). Boxes are walked by their sizes, never read past the bytes, and only
 * down that path: three levels, however the file nests its boxes.
 */
function isobmff(view: DataView): ImageHeader | null {
  const brand = ascii(view, 8, 4);
  if (brand !== 'avif' && brand !== 'avis' && brand !== 'mif1' && brand !== 'heic' && brand !== 'heix') return null;
  let width = 0;
  let height = 0;
  const walk = (start: number, end: number, level: number): void => {
    let offset = start;
    while (offset + 8 <= end) {
      let size = view.getUint32(offset);
      const type = ascii(view, offset + 4, 4);
      let header = 8;
      if (size === 1) {
        if (offset + 16 > end) return;
        // A 64-bit size: the high word must be 0 for any file we can hold.
        if (view.getUint32(offset + 8) !== 0) return;
        size = view.getUint32(offset + 12);
        header = 16;
      } else if (size === 0) {
        size = end - offset;
      }
      if (size < header || offset + size > end) return;
      if (level === PATH.length && type === 'ispe' && size >= header + 12) {
        // A full box: version and flags, then width and height.
        width = Math.max(width, view.getUint32(offset + header + 4));
        height = Math.max(height, view.getUint32(offset + header + 8));
      } else if (type === PATH[level]) {
        // `meta` is a full box: four bytes of version and flags before its children.
        walk(offset + header + (level === 0 ? 4 : 0), offset + size, level + 1);
      }
      offset += size;
    }
  };
  walk(0, view.byteLength, 0);
  return width > 0 && height > 0 ? sized(brand === 'avif' || brand === 'avis' ? 'avif' : 'heif', width, height) : null;
}
