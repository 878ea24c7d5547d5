import { PlanarMirrorError } from '../../errors.js';
import type { TranscodeTarget } from '../../gl/compressed-formats.js';
import type { BasisKTX2File, BasisModule } from './basis-transcoder.js';

/** The transcoder's format for each target (its `transcoder_texture_format` names). */
const BASIS_FORMATS: Readonly<Record<TranscodeTarget, string>> = {
  astc: 'cTFASTC_4x4_RGBA',
  bc7: 'cTFBC7_RGBA',
  etc2: 'cTFETC2_RGBA',
  rgba8: 'cTFRGBA32',
};

/** One mip level as the GPU takes it. */
export interface TranscodedLevel {
  readonly width: number;
  readonly height: number;
  readonly data: Uint8Array;
}

/**
 * A KTX2 texture with Basis Universal data (KHR_texture_basisu: ETC1S or UASTC), checked when
 * made and kept in its compressed form: each device transcodes it to the format it samples
 * ({@link KTX2Image.transcode}), so one model shows on any GPU and its file's bytes are all it
 * holds in memory. Mip levels come from the file.
 */
export class KTX2Image {
  readonly width: number;
  readonly height: number;
  /** Mip levels in the file (1: the GPU makes none, it samples level 0). */
  readonly levels: number;
  readonly codec: 'uastc' | 'etc1s';
  readonly hasAlpha: boolean;

  /**
   * @throws PlanarMirrorError naming `where`: not a KTX2 file the transcoder opens, HDR, a cube
   *   map or an array, or data it cannot start transcoding (a corrupt codebook)
   */
  constructor(
    private readonly module: BasisModule,
    private readonly bytes: Uint8Array,
    private readonly where: string,
  ) {
    // The transcoder reads level data only when asked for it: a file cut short opens as valid.
    const outside = rangeOutside(bytes);
    if (outside !== null) throw this.refused(`is not a KTX2 file the Basis Universal transcoder can read (corrupt or truncated: ${outside})`);
    const file = this.open();
    try {
      this.width = file.getWidth();
      this.height = file.getHeight();
      this.levels = Math.max(1, file.getLevels());
      this.codec = file.isUASTC() ? 'uastc' : 'etc1s';
      this.hasAlpha = file.getHasAlpha();
      if (file.isHDR()) throw this.refused('is an HDR texture (UASTC HDR): only LDR ETC1S and UASTC are drawn');
      if (!file.isUASTC() && !file.isETC1S()) throw this.refused('holds neither ETC1S nor UASTC data (KHR_texture_basisu allows only those)');
      if (file.getFaces() !== 1 || file.getLayers() > 1) throw this.refused('is a cube map or an array: a material takes one 2D image');
    } finally {
      file.close();
      file.delete();
    }
  }

  /**
   * Every level transcoded to `target`, largest first.
   *
   * @throws PlanarMirrorError naming the image when a level does not transcode (corrupt data)
   */
  transcode(target: TranscodeTarget): TranscodedLevel[] {
    const file = this.open();
    const format = this.module.transcoder_texture_format[BASIS_FORMATS[target]].value;
    try {
      const levels: TranscodedLevel[] = [];
      for (let level = 0; level < this.levels; level++) {
        const { origWidth, origHeight } = file.getImageLevelInfo(level, 0, 0);
        const data = new Uint8Array(file.getImageTranscodedSizeInBytes(level, 0, 0, format));
        if (!file.transcodeImage(data, level, 0, 0, format, 0, -1, -1)) throw this.refused(`level ${level} does not transcode to ${target.toUpperCase()} (corrupt data)`);
        levels.push({ width: origWidth, height: origHeight, data });
      }
      return levels;
    } finally {
      file.close();
      file.delete();
    }
  }

  private open(): BasisKTX2File {
    const file = new this.module.KTX2File(this.bytes);
    if (!file.isValid() || !file.startTranscoding()) {
      file.close();
      file.delete();
      throw this.refused('is not a KTX2 file the Basis Universal transcoder can read (corrupt or truncated)');
    }
    return file;
  }

  private refused(problem: string): PlanarMirrorError {
    return new PlanarMirrorError(`${this.where} (KTX2, ${this.bytes.byteLength} bytes) ${problem}`);
  }
}

/**
 * The first part of a KTX2 file whose range in its header (level index, supercompression
 * global data) runs past the file's end, or null when every one is inside.
 */
function rangeOutside(bytes: Uint8Array): string | null {
  if (bytes.byteLength < 80) return `${bytes.byteLength} bytes, shorter than a KTX2 header`;
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const end = bytes.byteLength;
  const ends = (offset: number) => view.getUint32(offset, true) + view.getUint32(offset + 4, true) * 2 ** 32;
  const levels = Math.max(1, view.getUint32(40, true));
  if (80 + levels * 24 > end) return `its index of ${levels} levels runs past the end`;
  if (ends(64) + ends(72) > end) return 'its supercompression data runs past the end';
  for (let level = 0; level < levels; level++) {
    const at = 80 + level * 24;
    if (ends(at) + ends(at + 8) > end) return `level ${level} runs past the end (${ends(at) + ends(at + 8)} of ${end} bytes)`;
  }
  return null;
}
