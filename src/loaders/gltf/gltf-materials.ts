import type { Material, Texture as GLTFTexture, TextureInfo } from '@gltf-transform/core';
import type { EmissiveStrength, Transform } from '@gltf-transform/extensions';
import { PlanarMirrorError } from '../../errors.js';
import type { AlphaMode, MeshMaterial } from '../../scene/material.js';
import { Texture, type TextureColorSpace, type TextureImage, type TextureWrap } from '../../scene/texture.js';
import { quoteURL } from '../../text/url-text.js';
import type { ImageDecoder } from './image-decoder.js';
import { readPhysicalMaterial } from './gltf-physical.js';
import { decodeKTX2 } from '../ktx2/decode-ktx2.js';

/** glTF's sampler wrap modes (WebGL's enums). */
const WRAPS: Readonly<Record<number, TextureWrap>> = { 33071: 'clamp', 33648: 'mirror', 10497: 'repeat' };
const ALPHA_MODES: Readonly<Record<string, AlphaMode>> = { OPAQUE: 'opaque', MASK: 'mask', BLEND: 'blend' };

/**
 * glTF's default material (a primitive without one): white, fully metallic and rough, as the
 * specification's material defaults are.
 */
export const DEFAULT_GLTF_MATERIAL: MeshMaterial = Object.freeze({
  color: [1, 1, 1] as const,
  opacity: 1,
  metalness: 1,
  roughness: 1,
  emissive: [0, 0, 0] as const,
});

/**
 * Converts a document's materials: one {@link MeshMaterial} per glTF material, one decoded image
 * per glTF image, and one {@link Texture} per distinct image, sampler, colour space, texture
 * coordinate set and KHR_texture_transform, shared by every material that uses that combination.
 */
export class MaterialConverter {
  private readonly images = new Map<GLTFTexture, Promise<TextureImage>>();
  private readonly textures = new Map<string, Texture>();
  private readonly imageIds = new Map<GLTFTexture, number>();
  private readonly materials = new Map<Material, Promise<MeshMaterial>>();

  /** Each texture's image index in the file, for messages. */
  private readonly fileIndex: Map<GLTFTexture, number>;
  /**
   * The textures left out, each a sentence naming its image and why (over the size limit or
   * of unreadable size, or it did not decode, and no fallback did): the materials are drawn
   * without them. Read after the last `convert`.
   */
  readonly problems: string[] = [];

  /**
   * @param fileTextures the document's textures in file order (glTF-Transform's, one per glTF image)
   * @param fallbacks for an image given through EXT_texture_webp, EXT_texture_avif or
   *   KHR_texture_basisu, the texture's plain `source` (its fallback), decoded when it is not
   * @param refused images refused from their headers (checkImages), with the sentence why: never decoded
   */
  constructor(
    private readonly decode: ImageDecoder,
    private readonly name: string,
    fileTextures: readonly GLTFTexture[] = [],
    private readonly fallbacks: ReadonlyMap<GLTFTexture, GLTFTexture> = new Map(),
    private readonly refused: ReadonlyMap<GLTFTexture, string> = new Map(),
  ) {
    this.fileIndex = new Map(fileTextures.map((texture, i) => [texture, i]));
  }

  /**
   * Closes every image decoded so far (a refused model's: the bitmaps' memory goes now, not at
   * some later collection). The materials made are not to be drawn after this.
   */
  dispose(): void {
    for (const image of this.images.values()) {
      image.then((decoded) => (decoded as { close?: () => void }).close?.(), () => { /* never decoded: nothing to close */ });
    }
    this.images.clear();
  }

  /** The material of a primitive (null: glTF's default material). */
  convert(material: Material | null): Promise<MeshMaterial> {
    if (material === null) return Promise.resolve(DEFAULT_GLTF_MATERIAL);
    let converted = this.materials.get(material);
    if (converted === undefined) {
      converted = this.build(material);
      this.materials.set(material, converted);
    }
    return converted;
  }

  /** How many distinct textures the materials so far made (tests: sharing). */
  get textureCount(): number {
    return this.textures.size;
  }

  private async build(material: Material): Promise<MeshMaterial> {
    const [r, g, b, a] = material.getBaseColorFactor();
    const emissiveStrength = material.getExtension<EmissiveStrength>('KHR_materials_emissive_strength');
    const physical = readPhysicalMaterial(material, (texture, info, colorSpace) => this.texture(texture, info, colorSpace));
    const [map, metalnessRoughnessMap, normalMap, occlusionMap, emissiveMap, extensions] = await Promise.all([
      this.texture(material.getBaseColorTexture(), material.getBaseColorTextureInfo(), 'srgb'),
      this.texture(material.getMetallicRoughnessTexture(), material.getMetallicRoughnessTextureInfo(), 'linear'),
      this.texture(material.getNormalTexture(), material.getNormalTextureInfo(), 'linear'),
      this.texture(material.getOcclusionTexture(), material.getOcclusionTextureInfo(), 'linear'),
      this.texture(material.getEmissiveTexture(), material.getEmissiveTextureInfo(), 'srgb'),
      physical,
    ]);
    const [er, eg, eb] = material.getEmissiveFactor();
    return {
      color: [r, g, b],
      opacity: a,
      metalness: material.getMetallicFactor(),
      roughness: material.getRoughnessFactor(),
      emissive: [er, eg, eb],
      map,
      metalnessRoughnessMap,
      normalMap,
      normalScale: material.getNormalScale(),
      occlusionMap,
      occlusionStrength: material.getOcclusionStrength(),
      emissiveMap,
      emissiveIntensity: emissiveStrength?.getEmissiveStrength() ?? 1,
      doubleSided: material.getDoubleSided(),
      unlit: material.getExtension('KHR_materials_unlit') !== null,
      alphaMode: ALPHA_MODES[material.getAlphaMode()] ?? 'opaque',
      alphaCutoff: material.getAlphaCutoff(),
      ...extensions,
    };
  }

  private async texture(texture: GLTFTexture | null, info: TextureInfo | null, colorSpace: TextureColorSpace): Promise<Texture | null> {
    if (texture === null || info === null) return null;
    const transform = info.getExtension<Transform>('KHR_texture_transform');
    const uvSet = transform?.getTexCoord() ?? info.getTexCoord();
    const label = texture.getName() || texture.getURI();
    const where = `glTF ${this.name}: image ${this.fileIndex.get(texture) ?? '?'}${label ? ` (${quoteURL(label)})` : ''}`;
    if (uvSet !== 0 && uvSet !== 1) throw new PlanarMirrorError(`${where} reads TEXCOORD_${uvSet}: only TEXCOORD_0 and TEXCOORD_1 are drawn`);
    const wrap: [TextureWrap, TextureWrap] = [WRAPS[info.getWrapS()] ?? 'repeat', WRAPS[info.getWrapT()] ?? 'repeat'];
    const offset = transform?.getOffset();
    const repeat = transform?.getScale();
    const rotation = transform?.getRotation();
    const key = [this.imageId(texture), colorSpace, uvSet, wrap, offset, repeat, rotation].join('|');
    const known = this.textures.get(key);
    if (known !== undefined) return known;
    let image: TextureImage;
    try {
      image = await this.image(texture, where);
    } catch (error) {
      // One texture that does not decode costs that texture, not the model: it is named in the
      // model's problems (the element's `model` error) and the material draws with its factors.
      if (!(error instanceof PlanarMirrorError)) throw error;
      const problem = `${error.message.replace(/^planar-mirror:\s*/, '')}; the material is drawn without it`;
      if (!this.problems.includes(problem)) this.problems.push(problem);
      return null;
    }
    // Another material may have made the same texture while this one waited for the image.
    const made = this.textures.get(key);
    if (made !== undefined) return made;
    let created: Texture;
    try {
      created = new Texture(image, {
        wrap,
        colorSpace,
        uvSet,
        ...(transform && { offset: [offset![0], offset![1]] as const, repeat: [repeat![0], repeat![1]] as const, rotation: rotation! }),
      });
    } catch (error) {
      throw new PlanarMirrorError(`${where}: ${error instanceof Error ? error.message.replace(/^planar-mirror:\s*/, '') : String(error)}`);
    }
    this.textures.set(key, created);
    return created;
  }

  private imageId(texture: GLTFTexture): number {
    let id = this.imageIds.get(texture);
    if (id === undefined) {
      id = this.imageIds.size;
      this.imageIds.set(texture, id);
    }
    return id;
  }

  private image(texture: GLTFTexture, where: string): Promise<TextureImage> {
    let image = this.images.get(texture);
    if (image === undefined) {
      image = this.decodeImage(texture, where);
      const fallback = this.fallbacks.get(texture);
      if (fallback !== undefined) {
        // WebP, AVIF or KTX2 this browser cannot decode: the file's own fallback image instead.
        const fallbackWhere = `glTF ${this.name}: image ${this.fileIndex.get(fallback) ?? '?'} (the fallback of image ${this.fileIndex.get(texture) ?? '?'})`;
        image = image.catch((error: unknown) => this.image(fallback, fallbackWhere).catch(() => Promise.reject(error)));
      }
      this.images.set(texture, image);
    }
    return image;
  }

  /** The decode of `texture`'s image, or why there is none (refused from its header, no data). */
  private decodeImage(texture: GLTFTexture, where: string): Promise<TextureImage> {
    const refusal = this.refused.get(texture);
    if (refusal !== undefined) return Promise.reject(new PlanarMirrorError(refusal));
    const bytes = texture.getImage();
    if (bytes === null || bytes.byteLength === 0) return Promise.reject(new PlanarMirrorError(`${where} has no image data`));
    const mimeType = texture.getMimeType();
    return mimeType === 'image/ktx2' ? decodeKTX2(bytes, where) : this.decode(bytes, mimeType, where);
  }
}
