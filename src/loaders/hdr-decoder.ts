import { PlanarMirrorError } from '../errors.js';

/** A decoded image: `width * height` linear RGB triples, rows top to bottom. */
export interface FloatImage {
  readonly width: number;
  readonly height: number;
  readonly data: Float32Array;
}

/** The largest image {@link decodeHdr} accepts, checked before anything is allocated. */
export interface HdrLimits {
  readonly maxWidth: number;
  readonly maxHeight: number;
}

const MAX_HEADER_BYTES = 64 * 1024;

/** Whether `bytes` start as a Radiance file does (`#?`, as in `#?RADIANCE` or `#?RGBE`). */
export function isHdr(bytes: Uint8Array): boolean {
  return bytes.length >= 2 && bytes[0] === 0x23 && bytes[1] === 0x3f;
}

/**
 * Decodes a Radiance .hdr (RGBE) file: header `#?RADIANCE` or `#?RGBE`, `FORMAT=32-bit_rle_rgbe`,
 * resolution `-Y h +X w` (rows top to bottom, the usual orientation; others are refused), each
 * scanline flat (4 bytes a pixel) or new-style run-length encoded (Greg Ward's `2 2 w` marker, then
 * each channel as runs: a count above 128 repeats one byte count - 128 times, else count literal
 * bytes). A pixel (r, g, b, e) is (r, g, b) * 2^(e - 136), black when e is 0 (as three.js's
 * RGBELoader). Old-style run-length scanlines (`1 1 1 n`) are not read.
 *
 * @throws PlanarMirrorError naming the problem: a missing header, another format, an unsupported
 *   orientation, a size over `limits`, a truncated or malformed scanline
 */
export function decodeHdr(bytes: Uint8Array, limits: HdrLimits): FloatImage {
  let position = 0;
  const readLine = (): string => {
    const start = position;
    while (position < bytes.length && bytes[position] !== 0x0a) {
      if (position - start > MAX_HEADER_BYTES) throw new PlanarMirrorError('.hdr: a header line is longer than 64 KB');
      position++;
    }
    if (position >= bytes.length) throw new PlanarMirrorError('.hdr: the file ends inside its header (no resolution line)');
    const line = String.fromCharCode(...bytes.subarray(start, Math.min(position, start + 256)));
    position++;
    return line.trimEnd();
  };
  const magic = isHdr(bytes) ? readLine() : '';
  if (magic !== '#?RADIANCE' && magic !== '#?RGBE') {
    throw new PlanarMirrorError(`.hdr: the file does not start with #?RADIANCE or #?RGBE`);
  }
  for (let line = readLine(); line !== ''; line = readLine()) {
    if (line.startsWith('FORMAT=') && line !== 'FORMAT=32-bit_rle_rgbe') {
      throw new PlanarMirrorError(`.hdr: ${line} is not supported (only FORMAT=32-bit_rle_rgbe)`);
    }
  }
  const resolution = readLine();
  const match = /^-Y (\d+) \+X (\d+)$/.exec(resolution);
  if (!match) {
    throw new PlanarMirrorError(`.hdr: the resolution line "${resolution.slice(0, 40)}" is not "-Y height +X width"`);
  }
  const height = Number(match[1]);
  const width = Number(match[2]);
  if (width < 1 || height < 1 || width > limits.maxWidth || height > limits.maxHeight) {
    throw new PlanarMirrorError(
      `.hdr: ${width} x ${height} is outside 1 x 1 to ${limits.maxWidth} x ${limits.maxHeight} pixels`);
  }
  const data = new Float32Array(width * height * 3);
  const row = new Uint8Array(width * 4);
  for (let y = 0; y < height; y++) {
    position = readScanline(bytes, position, row, width, y);
    for (let x = 0; x < width; x++) {
      const e = row[x * 4 + 3];
      const scale = e === 0 ? 0 : 2 ** (e - 136);
      const out = (y * width + x) * 3;
      data[out] = row[x * 4] * scale;
      data[out + 1] = row[x * 4 + 1] * scale;
      data[out + 2] = row[x * 4 + 2] * scale;
    }
  }
  return { width, height, data };
}

/** Reads scanline `y` into `row` (r, g, b, e per pixel); returns the position after it. */
function readScanline(bytes: Uint8Array, start: number, row: Uint8Array, width: number, y: number): number {
  const truncated = () => new PlanarMirrorError(`.hdr: the file ends in scanline ${y}`);
  const encoded = width >= 8 && width < 0x8000 && bytes[start] === 2 && bytes[start + 1] === 2 && (bytes[start + 2] & 0x80) === 0;
  if (!encoded) {
    if (start + width * 4 > bytes.length) throw truncated();
    row.set(bytes.subarray(start, start + width * 4));
    return start + width * 4;
  }
  if (start + 4 > bytes.length) throw truncated();
  const declared = (bytes[start + 2] << 8) | bytes[start + 3];
  if (declared !== width) {
    throw new PlanarMirrorError(`.hdr: scanline ${y} says it is ${declared} pixels wide, not ${width}`);
  }
  let position = start + 4;
  for (let channel = 0; channel < 4; channel++) {
    let x = 0;
    while (x < width) {
      if (position >= bytes.length) throw truncated();
      let count = bytes[position++];
      const run = count > 128;
      if (run) count -= 128;
      if (count === 0 || x + count > width) {
        throw new PlanarMirrorError(`.hdr: scanline ${y} has a bad run length (${count} at pixel ${x} of ${width})`);
      }
      if (position + (run ? 1 : count) > bytes.length) throw truncated();
      for (let i = 0; i < count; i++) row[(x + i) * 4 + channel] = bytes[run ? position : position + i];
      position += run ? 1 : count;
      x += count;
    }
  }
  return position;
}
