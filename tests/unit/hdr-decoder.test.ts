import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { decodeHdr, isHdr } from '../../src/loaders/hdr-decoder';

// The Radiance decoder against files built here byte by byte: a flat file, a run-length
// encoded one (runs and literals in every channel), and the malformed inputs it must name.

const LIMITS = { maxWidth: 4096, maxHeight: 2048 };
const ascii = (text: string) => Array.from(text, (c) => c.charCodeAt(0));

/** A file: the header lines, a blank line, the resolution line, then `body`. */
function file(body: number[], { width = 2, height = 1, magic = '#?RADIANCE', format = 'FORMAT=32-bit_rle_rgbe', resolution = '' } = {}) {
  const header = `${magic}\n# made by hand\n${format}\nEXPOSURE=1.0\n\n${resolution || `-Y ${height} +X ${width}`}\n`;
  return new Uint8Array([...ascii(header), ...body]);
}

describe('decodeHdr', () => {
  it('reads flat scanlines: (r, g, b) * 2^(e - 136), e = 0 is black, rows top to bottom', () => {
    // Row 0: (128, 64, 32) at e = 129 -> (1, 0.5, 0.25); (255, 0, 0) at e = 0 -> black.
    // Row 1: (128, 128, 128) at e = 136 -> 128; (1, 2, 3) at e = 128 -> 2^-8 * (1, 2, 3).
    const bytes = file([128, 64, 32, 129, 255, 0, 0, 0, 128, 128, 128, 136, 1, 2, 3, 128], { width: 2, height: 2 });
    const image = decodeHdr(bytes, LIMITS);
    expect([image.width, image.height]).toEqual([2, 2]);
    expect(Array.from(image.data)).toEqual([1, 0.5, 0.25, 0, 0, 0, 128, 128, 128, 1 / 256, 2 / 256, 3 / 256]);
  });

  it('takes #?RGBE as the magic line too', () => {
    expect(Array.from(decodeHdr(file([128, 128, 128, 129], { magic: '#?RGBE', width: 1 }), LIMITS).data)).toEqual([1, 1, 1]);
  });

  it('reads new-style run-length scanlines: runs (count > 128) and literals in each channel', () => {
    const width = 8;
    const row = (r: number[], g: number[], b: number[], e: number[]) => [2, 2, 0, width, ...r, ...g, ...b, ...e];
    const bytes = file(
      [
        // Red: one run of 8 x 64. Green: 8 literals. Blue: 3 literals then a run of 5. Exponent: a run of 8 x 129.
        ...row([128 + 8, 64], [8, 0, 16, 32, 48, 64, 80, 96, 112], [3, 1, 2, 3, 128 + 5, 9], [128 + 8, 129]),
        // Second row: every channel a run of 4 then a run of 4.
        ...row([128 + 4, 128, 128 + 4, 0], [128 + 4, 0, 128 + 4, 128], [128 + 4, 0, 128 + 4, 0], [128 + 4, 130, 128 + 4, 0]),
      ],
      { width, height: 2 },
    );
    const image = decodeHdr(bytes, LIMITS);
    const pixel = (x: number, y: number) => Array.from(image.data.subarray((y * width + x) * 3, (y * width + x) * 3 + 3));
    const green = [0, 16, 32, 48, 64, 80, 96, 112];
    const blue = [1, 2, 3, 9, 9, 9, 9, 9];
    for (let x = 0; x < width; x++) expect(pixel(x, 0), `pixel ${x}, 0`).toEqual([0.5, green[x] / 128, blue[x] / 128]);
    for (let x = 0; x < 4; x++) expect(pixel(x, 1), `pixel ${x}, 1`).toEqual([2, 0, 0]);
    // e = 0 on the right half: black whatever the colour bytes say.
    for (let x = 4; x < 8; x++) expect(pixel(x, 1), `pixel ${x}, 1`).toEqual([0, 0, 0]);
  });

  it('names what is wrong with a malformed file', () => {
    const cases: [Uint8Array, RegExp][] = [
      [new Uint8Array(ascii('P6\n2 1\n255\n')), /does not start with #\?RADIANCE or #\?RGBE/],
      [file([], { format: 'FORMAT=32-bit_rle_xyze' }), /FORMAT=32-bit_rle_xyze is not supported/],
      [file([], { resolution: '+Y 1 +X 2' }), /resolution line "\+Y 1 \+X 2" is not "-Y height \+X width"/],
      [new Uint8Array(ascii('#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n')), /ends inside its header/],
      [file([1, 2, 3, 128, 1, 2], { width: 2 }), /ends in scanline 0/],
      [file([], { width: 5000, height: 10 }), /5000 x 10 is outside 1 x 1 to 4096 x 2048 pixels/],
      [file([], { width: 10, height: 3000 }), /10 x 3000 is outside/],
      [file([2, 2, 0, 9], { width: 8 }), /scanline 0 says it is 9 pixels wide, not 8/],
      [file([2, 2, 0, 8, 128 + 9, 1], { width: 8 }), /scanline 0 has a bad run length \(9 at pixel 0 of 8\)/],
      [file([2, 2, 0, 8, 0], { width: 8 }), /bad run length \(0 at pixel 0 of 8\)/],
      [file([2, 2, 0, 8, 128 + 8], { width: 8 }), /ends in scanline 0/],
    ];
    for (const [bytes, message] of cases) {
      expect(() => decodeHdr(bytes, LIMITS), String(message)).toThrow(PlanarMirrorError);
      expect(() => decodeHdr(bytes, LIMITS), String(message)).toThrow(message);
    }
  });

  it('tells a Radiance file by its first bytes', () => {
    expect(isHdr(file([]))).toBe(true);
    expect(isHdr(new Uint8Array([0x89, 0x50, 0x4e, 0x47]))).toBe(false);
    expect(isHdr(new Uint8Array([0x23]))).toBe(false);
  });
});

describe('the bundled sample (public/environments/sunset.hdr, scripts/make-sample-hdr.mjs)', () => {
  it('decodes to 256 x 128: an orange horizon, a blue zenith, a sun over 30 times brighter', () => {
    const bytes = new Uint8Array(readFileSync(new URL('../../public/environments/sunset.hdr', import.meta.url)));
    expect(bytes.length, 'bytes').toBeLessThan(100_000);
    const image = decodeHdr(bytes, LIMITS);
    expect([image.width, image.height]).toEqual([256, 128]);
    const pixel = (x: number, y: number) => Array.from(image.data.subarray((y * 256 + x) * 3, (y * 256 + x) * 3 + 3));
    const [hr, , hb] = pixel(64, 63);
    expect(hr, 'horizon red over blue').toBeGreaterThan(4 * hb);
    const [zr, , zb] = pixel(64, 1);
    expect(zb, 'zenith blue over red').toBeGreaterThan(2 * zr);
    let peak = 0;
    for (let i = 0; i < image.data.length; i += 3) peak = Math.max(peak, image.data[i]);
    expect(peak, 'brightest red').toBeGreaterThan(30 * hr);
  });
});
