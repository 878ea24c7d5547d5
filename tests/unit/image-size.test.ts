import { describe, expect, it } from 'vitest';
import { checkImageHeader } from '../../src/loaders/image-limits';
import { readImageHeader } from '../../src/loaders/image-size';
import { blackPNG, uniformJPEG } from '../helpers/hostile-files';
import { doublingRatio } from './helpers/timing';

// Image sizes read from headers, before any decoding (issue #32). The byte layouts follow each
// format's specification; tests/browser/hostile-models.spec.ts checks them against Chromium's
// decoder on images it encodes itself.

const bytes = (...parts: (number[] | string | Uint8Array)[]): Uint8Array =>
  new Uint8Array(parts.flatMap((part) => (typeof part === 'string' ? [...part].map((c) => c.charCodeAt(0)) : [...part])));
const u32be = (n: number) => [n >>> 24, (n >>> 16) & 0xff, (n >>> 8) & 0xff, n & 0xff];
const u32le = (n: number) => u32be(n).reverse();
const u16le = (n: number) => [n & 0xff, n >> 8];
/** An ISO BMFF box: size, type, payload. */
const box = (type: string, ...payload: (number[] | string | Uint8Array)[]) => {
  const body = bytes(...payload);
  return bytes(u32be(8 + body.length), type, body);
};

describe('readImageHeader', () => {
  it('PNG: the IHDR width and height', () => {
    expect(readImageHeader(blackPNG(300, 7))).toEqual({ format: 'png', width: 300, height: 7 });
  });

  it('JPEG: the frame header after other segments, whatever comes before it', () => {
    expect(readImageHeader(uniformJPEG(16384, 1000))).toEqual({ format: 'jpeg', width: 16384, height: 1000 });
    // An APP0 (JFIF) segment, fill bytes, then a progressive frame (SOF2).
    const jfif = bytes([0xff, 0xd8, 0xff, 0xe0, 0, 16], 'JFIF', [0, 1, 1, 0, 0, 1, 0, 1, 0, 0], [0xff, 0xff, 0xff, 0xc2, 0, 11, 8, 0x01, 0x2c, 0x02, 0x58, 1, 1, 0x11, 0]);
    expect(readImageHeader(jfif)).toEqual({ format: 'jpeg', width: 600, height: 300 });
    // DHT (C4) is not a frame header; a scan before any frame means no size.
    expect(readImageHeader(bytes([0xff, 0xd8, 0xff, 0xc4, 0, 4, 0, 0, 0xff, 0xda, 0, 2]))).toBeNull();
  });

  it('WebP: lossy (VP8), lossless (VP8L) and extended (VP8X)', () => {
    const riff = (chunk: string, payload: number[]) => bytes('RIFF', u32le(4 + 8 + payload.length), 'WEBP', chunk, u32le(payload.length), payload);
    // VP8: frame tag (3 bytes), start code 9d 01 2a, then 14-bit width and height.
    expect(readImageHeader(riff('VP8 ', [0, 0, 0, 0x9d, 0x01, 0x2a, ...u16le(640), ...u16le(480), 0, 0]))).toEqual({ format: 'webp', width: 640, height: 480 });
    // VP8L: signature 0x2f, then width-1 and height-1 in 14 bits each.
    const packed = (4000 - 1) | ((3000 - 1) << 14);
    expect(readImageHeader(riff('VP8L', [0x2f, ...u32le(packed), 0]))).toEqual({ format: 'webp', width: 4000, height: 3000 });
    // VP8X: flags, 3 reserved bytes, then 24-bit width-1 and height-1.
    const w = 16384 - 1;
    const h = 20000 - 1;
    expect(readImageHeader(riff('VP8X', [0, 0, 0, 0, w & 0xff, (w >> 8) & 0xff, w >> 16, h & 0xff, (h >> 8) & 0xff, h >> 16]))).toEqual({ format: 'webp', width: 16384, height: 20000 });
  });

  it('AVIF: the largest image spatial extent in meta/iprp/ipco, boxes walked by size', () => {
    const ispe = (w: number, h: number) => box('ispe', [0, 0, 0, 0], u32be(w), u32be(h));
    const file = bytes(
      box('ftyp', 'avif', [0, 0, 0, 0], 'mif1'),
      box('meta', [0, 0, 0, 0], box('hdlr', new Array<number>(24).fill(0)), box('iprp', box('ipco', box('colr', 'nclx', [0, 1, 0, 13, 0, 6, 0x80]), ispe(512, 256), ispe(16384, 8192)))),
      box('mdat', [1, 2, 3]),
    );
    expect(readImageHeader(file)).toEqual({ format: 'avif', width: 16384, height: 8192 });
    // An ispe outside the path (in mdat's place) is not read; a box that claims more than the file ends the walk.
    expect(readImageHeader(bytes(box('ftyp', 'avif', [0, 0, 0, 0]), box('free', ispe(9, 9))))).toBeNull();
    expect(readImageHeader(bytes(box('ftyp', 'avif', [0, 0, 0, 0]), u32be(1 << 30), 'meta'))).toBeNull();
    // HEIF is named as such.
    expect(readImageHeader(bytes(box('ftyp', 'heic', [0, 0, 0, 0]), box('meta', [0, 0, 0, 0], box('iprp', box('ipco', ispe(10, 20)))))))
      .toEqual({ format: 'heif', width: 10, height: 20 });
  });

  it('walks a file of 100,000 nested boxes in linear time, without recursion beyond three levels', () => {
    // n `meta` boxes, each inside the one before, written outside in (12 bytes of header each).
    const nested = (n: number) => {
      const head = box('ftyp', 'avif', [0, 0, 0, 0]);
      const inner = box('ipco', box('ispe', [0, 0, 0, 0], u32be(1), u32be(1)));
      const file = new Uint8Array(head.length + 12 * n + inner.length);
      file.set(head);
      const view = new DataView(file.buffer);
      for (let i = 0; i < n; i++) {
        const offset = head.length + 12 * i;
        view.setUint32(offset, file.length - offset);
        file.set(bytes('meta'), offset + 4);
      }
      file.set(inner, head.length + 12 * n);
      return file;
    };
    expect(readImageHeader(nested(100_000))).toBeNull();
    expect(doublingRatio(nested, (file) => readImageHeader(file), 20_000)).toBeLessThan(3);
  });

  it('GIF and BMP', () => {
    expect(readImageHeader(bytes('GIF89a', u16le(320), u16le(200), [0, 0, 0]))).toEqual({ format: 'gif', width: 320, height: 200 });
    const bmp = bytes('BM', new Array<number>(16).fill(0), u32le(1024), u32le(-768 >>> 0), [0, 0]);
    expect(readImageHeader(bmp)).toEqual({ format: 'bmp', width: 1024, height: 768 });
  });

  it('null for other bytes and for headers cut short', () => {
    expect(readImageHeader(new Uint8Array(0))).toBeNull();
    expect(readImageHeader(bytes('<svg xmlns="http://www.w3.org/2000/svg"/>'))).toBeNull();
    expect(readImageHeader(blackPNG(4, 4).subarray(0, 20))).toBeNull();
    expect(readImageHeader(uniformJPEG(8, 8).subarray(0, 60))).toBeNull();
  });
});

describe('checkImageHeader', () => {
  it('names the image, the size its header states and the limit', () => {
    expect(() => checkImageHeader(uniformJPEG(8192, 8), 'image 3', 4096, 4096)).toThrow('planar-mirror: image 3 is 8192 x 8 (its JPEG header): at most 4096 x 4096 is accepted, so it is not decoded');
    expect(() => checkImageHeader(bytes('not an image at all'), 'image 3', 4096, 4096)).toThrow('image 3 (19 bytes) is not a PNG, JPEG, WebP, AVIF, GIF or BMP image whose size can be read from its header');
    expect(checkImageHeader(blackPNG(4096, 2048), 'panorama', 4096, 2048)).toEqual({ format: 'png', width: 4096, height: 2048 });
  });
});
