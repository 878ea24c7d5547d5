import { messageOf } from '../errors.js';
import type { KTX2Image, TranscodedLevel } from '../loaders/ktx2/ktx2-image.js';
import type { TextureColorSpace } from '../scene/texture.js';
import { compressedInternalFormat, transcodeTarget, type TranscodeTarget } from './compressed-formats.js';

/** What {@link uploadKTX2} made: the format chosen and the bytes its levels take on the GPU. */
export interface KTX2Upload {
  readonly target: TranscodeTarget;
  readonly bytes: number;
}

/**
 * In the glTF pipeline's lazy chunk (install-extension-code.ts), not the entry.
 *
 * Transcodes a KTX2 image to the best format this context samples and uploads every level of
 * the file into the bound TEXTURE_2D; a file without a full mip chain samples only the levels
 * it has (TEXTURE_MAX_LEVEL), none are made up. Synchronous: the first frame that draws the
 * texture pays for the transcoding (see docs/ for the figures per format).
 */
export function uploadKTX2(gl: WebGL2RenderingContext, image: KTX2Image, colorSpace: TextureColorSpace): KTX2Upload {
  const target = transcodeTarget(gl, image.codec);
  try {
    return upload(gl, target, image.transcode(target), colorSpace);
  } catch (error) {
    // Level data the load could not check (it is read only here) did not transcode: a white
    // texel, so the material draws with its factors and the frame goes on.
    console.warn(messageOf(error));
    return upload(gl, 'rgba8', [{ width: 1, height: 1, data: WHITE }], colorSpace);
  }
}

const WHITE = new Uint8Array([255, 255, 255, 255]);

function upload(gl: WebGL2RenderingContext, target: TranscodeTarget, levels: readonly TranscodedLevel[], colorSpace: TextureColorSpace): KTX2Upload {
  let bytes = 0;
  for (let level = 0; level < levels.length; level++) {
    const { width, height, data } = levels[level];
    if (target === 'rgba8') {
      gl.texImage2D(gl.TEXTURE_2D, level, colorSpace === 'srgb' ? gl.SRGB8_ALPHA8 : gl.RGBA8, width, height, 0, gl.RGBA, gl.UNSIGNED_BYTE, data);
    } else {
      gl.compressedTexImage2D(gl.TEXTURE_2D, level, compressedInternalFormat(target, colorSpace), width, height, 0, data);
    }
    bytes += data.byteLength;
  }
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAX_LEVEL, levels.length - 1);
  return { target, bytes };
}
