import { messageOf, PlanarMirrorError } from '../../errors.js';
import { checkImageHeader } from '../image-limits.js';
import { readImageHeader } from '../image-size.js';
import { readKTX2Header } from '../ktx2/ktx2-header.js';
import { MAX_TEXTURE_SIZE } from '../../scene/texture.js';
import type { GLTFJSON } from './gltf-json.js';

/** Material keys whose value may name a texture: `baseColorTexture`, `normalTexture`, an extension's `clearcoatTexture`. */
const TEXTURE_KEY_SUFFIX = 'Texture';
/** How deep a material's JSON is searched for texture references (extensions nest two levels). */
const MATERIAL_DEPTH = 4;

/**
 * Checks, from their headers and before any is decoded, the images the materials use: each a
 * format whose size can be read and at most `MAX_TEXTURE_SIZE` (4096) on a side, so at most
 * 64 MiB decoded (RGBA8); an image that is not is refused, never decoded, and the materials draw
 * without it. The images kept must together be at most `maxTexturePixels` (each image counted
 * once, however many textures share it), or the model is refused. An image no material uses is
 * never decoded, so it is not checked.
 *
 * @param imageBytes the bytes of image `i` (a fetched or data: URI, or its bufferView), null when absent
 * @param fail throws a PlanarMirrorError with the problem (the caller names the file)
 * @returns the images refused: image index → the sentence why, naming it
 */
export function checkImages(
  json: GLTFJSON,
  imageBytes: (image: number) => Uint8Array | null,
  maxTexturePixels: number,
  where: string,
  fail: (problem: string) => never,
): Map<number, string> {
  const images = new Set<number>();
  const textures = json.textures ?? [];
  for (const material of json.materials ?? []) {
    forEachTextureIndex(material, MATERIAL_DEPTH, (t) => {
      const texture = textures[t];
      if (texture === undefined) return;
      if (typeof texture.source === 'number') images.add(texture.source);
      for (const extension of Object.values((texture as { extensions?: Record<string, { source?: unknown }> }).extensions ?? {})) {
        if (typeof extension?.source === 'number') images.add(extension.source);
      }
    });
  }
  const refused = new Map<number, string>();
  let pixels = 0;
  for (const image of images) {
    const bytes = imageBytes(image);
    if (bytes === null) continue;
    try {
      const header = checkImageHeader(bytes, `${where}: image ${image}`, MAX_TEXTURE_SIZE, MAX_TEXTURE_SIZE, readKTX2Header(bytes) ?? readImageHeader(bytes));
      pixels += header.width * header.height;
    } catch (error) {
      if (!(error instanceof PlanarMirrorError)) throw error;
      refused.set(image, messageOf(error));
    }
  }
  if (pixels > maxTexturePixels) {
    fail(`its ${images.size - refused.size} images take ${pixels} pixels, over the limit of ${maxTexturePixels} (maxTexturePixels)`);
  }
  return refused;
}

/** The extensions that give a texture an image in a format of their own, its plain `source` being the fallback. */
const IMAGE_EXTENSIONS = ['KHR_texture_basisu', 'EXT_texture_webp', 'EXT_texture_avif'];

/**
 * For each image that a texture takes through an image extension (KTX2, WebP, AVIF) and that
 * has a fallback (the texture's own `source`, a PNG or JPEG for viewers without the
 * extension): image index → fallback image index.
 */
export function imageFallbacks(json: GLTFJSON): Map<number, number> {
  const fallbacks = new Map<number, number>();
  for (const texture of json.textures ?? []) {
    const extensions = (texture as { extensions?: Record<string, { source?: unknown } | undefined> }).extensions ?? {};
    for (const name of IMAGE_EXTENSIONS) {
      const source = extensions[name]?.source;
      if (typeof source === 'number' && typeof texture.source === 'number' && texture.source !== source) fallbacks.set(source, texture.source);
    }
  }
  return fallbacks;
}

/** Calls `visit` with the `index` of every `…Texture` object in `value`, `depth` levels down at most. */
function forEachTextureIndex(value: unknown, depth: number, visit: (index: number) => void): void {
  if (depth === 0 || value === null || typeof value !== 'object') return;
  for (const [key, child] of Object.entries(value as Record<string, unknown>)) {
    const index = (child as { index?: unknown } | null)?.index;
    if (key.endsWith(TEXTURE_KEY_SUFFIX) && typeof index === 'number') visit(index);
    else forEachTextureIndex(child, depth - 1, visit);
  }
}
