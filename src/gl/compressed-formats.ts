import type { TextureColorSpace } from '../scene/texture.js';

/**
 * What a KTX2 (Basis Universal) texture is transcoded to on a device: a block format the GPU
 * samples as it is (one byte a texel, 4 x 4 blocks), or plain RGBA8 (four bytes a texel) where
 * it has none of them.
 */
export type TranscodeTarget = 'astc' | 'bc7' | 'etc2' | 'rgba8';

/** The GL internal format of each target, [sRGB, linear] (the enums of the WebGL extensions). */
const INTERNAL_FORMATS: Readonly<Record<Exclude<TranscodeTarget, 'rgba8'>, readonly [number, number]>> = {
  astc: [0x93d0, 0x93b0], // COMPRESSED_SRGB8_ALPHA8_ASTC_4x4_KHR, COMPRESSED_RGBA_ASTC_4x4_KHR
  bc7: [0x8e8d, 0x8e8c], // COMPRESSED_SRGB_ALPHA_BPTC_UNORM_EXT, COMPRESSED_RGBA_BPTC_UNORM_EXT
  etc2: [0x9279, 0x9278], // COMPRESSED_SRGB8_ALPHA8_ETC2_EAC, COMPRESSED_RGBA8_ETC2_EAC
};

/** The extension that lets a context sample each block format. */
const EXTENSIONS: Readonly<Record<Exclude<TranscodeTarget, 'rgba8'>, string>> = {
  astc: 'WEBGL_compressed_texture_astc',
  bc7: 'EXT_texture_compression_bptc',
  etc2: 'WEBGL_compressed_texture_etc',
};

/**
 * The order each codec prefers, as the Basis documentation ranks its outputs: UASTC is ASTC
 * with hints, so ASTC is a copy and BC7 a close second; ETC1S is ETC1 with a codebook, so ETC2
 * is a copy. ETC2 and its EAC alpha were dropped from WebGL2's core, so they too need their
 * extension (SwiftShader and most phones have it, desktop GPUs mostly not).
 */
const PREFERENCE: Readonly<Record<'uastc' | 'etc1s', readonly TranscodeTarget[]>> = {
  uastc: ['astc', 'bc7', 'etc2', 'rgba8'],
  etc1s: ['etc2', 'bc7', 'astc', 'rgba8'],
};

let forced: readonly TranscodeTarget[] | null = null;

/**
 * Limits the targets to `targets` (in that order; RGBA8 is always last), or lifts the limit
 * (null): the tests and the bench measure each format on one device this way.
 *
 * @public (for tests/browser/production-gltf.spec.ts, which imports it in the page)
 */
export function restrictTranscodeTargets(targets: readonly TranscodeTarget[] | null): void {
  forced = targets;
}

/** The best target `gl` samples for a texture of `codec`. */
export function transcodeTarget(gl: WebGL2RenderingContext, codec: 'uastc' | 'etc1s'): TranscodeTarget {
  for (const target of PREFERENCE[codec]) {
    if (forced !== null && !forced.includes(target) && target !== 'rgba8') continue;
    if (target === 'rgba8' || gl.getExtension(EXTENSIONS[target]) !== null) return target;
  }
  return 'rgba8';
}

/** The internal format of a block target in a colour space. */
export function compressedInternalFormat(target: Exclude<TranscodeTarget, 'rgba8'>, colorSpace: TextureColorSpace): number {
  return INTERNAL_FORMATS[target][colorSpace === 'srgb' ? 0 : 1];
}
