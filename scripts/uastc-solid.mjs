// A KTX2 writer for UASTC textures made of solid 4 x 4 blocks, for the fixtures
// (make-gltf-fixtures.mjs): UASTC's mode 8 stores a block's one RGBA colour exactly, with hints
// for the transcoder's ETC1 output, so an image whose colours change only at block edges is
// encoded without loss and without an encoder (none ships in node_modules). Layouts from the
// KTX 2.0 specification (header, level index, data format descriptor) and the UASTC
// specification (mode 8: 5-bit mode code, R, G, B, A, then ETC1 diff, table, selector, base).

/** ETC1's intensity modifiers, selectors in order from the most negative (basisu's order). */
const ETC1_MODIFIERS = [[-8, -2, 2, 8], [-17, -5, 5, 17], [-29, -9, 9, 29], [-42, -13, 13, 42], [-60, -18, 18, 60], [-80, -24, 24, 80], [-106, -33, 33, 106], [-183, -47, 47, 183]];
/** The mode code of UASTC's solid-colour mode (8), read least significant bit first. */
const MODE_8_CODE = 0b10111;
const MODE_8_BITS = 5;

/** The ETC1 (differential) block closest to one colour: 5-bit base, intensity table, selector. */
function etc1Solid([r, g, b]) {
  let best = { error: Infinity, table: 0, selector: 0, base: [0, 0, 0] };
  for (let table = 0; table < 8; table++) {
    for (let selector = 0; selector < 4; selector++) {
      const modifier = ETC1_MODIFIERS[table][selector];
      let error = 0;
      const base = [r, g, b].map((target) => {
        let bestC = 0;
        let bestE = Infinity;
        for (let c = 0; c < 32; c++) {
          const value = Math.min(255, Math.max(0, ((c << 3) | (c >> 2)) + modifier));
          const e = (value - target) ** 2;
          if (e < bestE) { bestE = e; bestC = c; }
        }
        error += bestE;
        return bestC;
      });
      if (error < best.error) best = { error, table, selector, base };
    }
  }
  return best;
}

/** One mode-8 block (16 bytes) of a colour [r, g, b, a]. */
export function uastcSolidBlock(rgba) {
  const block = new Uint8Array(16);
  let bit = 0;
  const put = (value, bits) => {
    for (let i = 0; i < bits; i++, bit++) if ((value >> i) & 1) block[bit >> 3] |= 1 << (bit & 7);
  };
  put(MODE_8_CODE, MODE_8_BITS);
  for (const channel of rgba) put(channel, 8);
  const etc = etc1Solid(rgba);
  put(1, 1);
  put(etc.table, 3);
  put(etc.selector, 2);
  for (const c of etc.base) put(c, 5);
  return block;
}

/** A level's blocks, each the colour of its top-left texel: `texel(x, y)` gives [r, g, b, a]. */
function levelBlocks(width, height, texel) {
  const bx = Math.ceil(width / 4);
  const by = Math.ceil(height / 4);
  const out = new Uint8Array(bx * by * 16);
  for (let y = 0; y < by; y++) for (let x = 0; x < bx; x++) out.set(uastcSolidBlock(texel(x * 4, y * 4)), (y * bx + x) * 16);
  return out;
}

/**
 * A KTX2 file (UASTC, no supercompression, sRGB) of `width` x `height` with its whole mip chain:
 * `texel(level, x, y)` is the colour at (x, y) of that level (block-constant: read at each
 * block's top-left texel).
 */
export function uastcKTX2(width, height, texel) {
  const levels = [];
  for (let level = 0, w = width, h = height; ; level++, w = Math.max(1, w >> 1), h = Math.max(1, h >> 1)) {
    levels.push(levelBlocks(w, h, (x, y) => texel(level, x, y)));
    if (w === 1 && h === 1) break;
  }
  // Data format descriptor: one basic block, one sample (UASTC RGBA).
  const dfd = new DataView(new ArrayBuffer(4 + 24 + 16));
  dfd.setUint32(0, dfd.byteLength, true);
  dfd.setUint32(4, 0, true); // vendor 0 (Khronos), descriptor type 0 (basic)
  dfd.setUint16(8, 2, true); // version 2
  dfd.setUint16(10, 24 + 16, true);
  dfd.setUint8(12, 166); // KHR_DF_MODEL_UASTC
  dfd.setUint8(13, 1); // BT.709 primaries
  dfd.setUint8(14, 2); // sRGB transfer
  dfd.setUint8(15, 0); // straight alpha
  dfd.setUint8(16, 3); // 4 x 4 texel blocks (dimension - 1)
  dfd.setUint8(17, 3);
  dfd.setUint8(20, 16); // 16 bytes a block in plane 0
  dfd.setUint16(28, 0, true); // sample: bit offset 0
  dfd.setUint8(30, 127); // 128 bits (length - 1)
  dfd.setUint8(31, 3); // KHR_DF_CHANNEL_UASTC_RGBA
  dfd.setUint32(36, 0, true);
  dfd.setUint32(40, 0xffffffff, true);
  const headerBytes = 80 + levels.length * 24;
  const dfdOffset = headerBytes;
  let offset = dfdOffset + dfd.byteLength;
  // Level data, smallest level first, each on a 16-byte boundary (lcm of the block size and 4).
  const offsets = new Array(levels.length);
  for (let i = levels.length - 1; i >= 0; i--) {
    offset = Math.ceil(offset / 16) * 16;
    offsets[i] = offset;
    offset += levels[i].byteLength;
  }
  const file = new Uint8Array(offset);
  const view = new DataView(file.buffer);
  file.set([0xab, 0x4b, 0x54, 0x58, 0x20, 0x32, 0x30, 0xbb, 0x0d, 0x0a, 0x1a, 0x0a]);
  const header = [0, 1, width, height, 0, 0, 1, levels.length, 0];
  header.forEach((value, i) => view.setUint32(12 + i * 4, value, true));
  view.setUint32(48, dfdOffset, true);
  view.setUint32(52, dfd.byteLength, true);
  // No key/value data, no supercompression global data (offsets and lengths 0).
  levels.forEach((data, i) => {
    view.setBigUint64(80 + i * 24, BigInt(offsets[i]), true);
    view.setBigUint64(88 + i * 24, BigInt(data.byteLength), true);
    view.setBigUint64(96 + i * 24, BigInt(data.byteLength), true);
    file.set(data, offsets[i]);
  });
  file.set(new Uint8Array(dfd.buffer), dfdOffset);
  return file;
}
