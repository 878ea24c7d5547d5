import type { Material, Texture as GLTFTexture, TextureInfo } from '@gltf-transform/core';
import {
  KHRMaterialsClearcoat,
  KHRMaterialsIOR,
  KHRMaterialsSheen,
  KHRMaterialsSpecular,
  KHRMaterialsTransmission,
  KHRMaterialsVolume,
  type Clearcoat,
  type IOR,
  type Sheen,
  type Specular,
  type Transmission,
  type Volume,
} from '@gltf-transform/extensions';
import type { MeshMaterial } from '../../scene/material.js';
import type { Texture, TextureColorSpace } from '../../scene/texture.js';

/** glTF-Transform's readers of the material extensions this file converts. */
export const PHYSICAL_EXTENSIONS = [
  KHRMaterialsClearcoat,
  KHRMaterialsIOR,
  KHRMaterialsSheen,
  KHRMaterialsSpecular,
  KHRMaterialsTransmission,
  KHRMaterialsVolume,
];

/** Makes (or shares) the texture of a texture reference, as MaterialConverter does for the core maps. */
export type TextureMaker = (texture: GLTFTexture | null, info: TextureInfo | null, colorSpace: TextureColorSpace) => Promise<Texture | null>;

type Mutable<T> = { -readonly [K in keyof T]: T[K] };

/**
 * The fields of KHR_materials_clearcoat, _sheen, _ior, _specular, _transmission and _volume
 * that `material` has (none for an extension it lacks, so a plain material stays plain), with
 * their textures and texture transforms; the factors as the files hold them (glTF-Transform
 * gives each specification's defaults for the ones left out).
 */
export async function readPhysicalMaterial(material: Material, texture: TextureMaker): Promise<Partial<MeshMaterial>> {
  const out: Mutable<Partial<MeshMaterial>> = {};
  const jobs: Promise<void>[] = [];
  const map = (get: Promise<Texture | null>, set: (t: Texture) => void): void => {
    jobs.push(get.then((t) => {
      if (t !== null) set(t);
    }));
  };
  const coat = material.getExtension<Clearcoat>('KHR_materials_clearcoat');
  if (coat !== null) {
    out.clearcoat = coat.getClearcoatFactor();
    out.clearcoatRoughness = coat.getClearcoatRoughnessFactor();
    out.clearcoatNormalScale = coat.getClearcoatNormalScale();
    map(texture(coat.getClearcoatTexture(), coat.getClearcoatTextureInfo(), 'linear'), (t) => (out.clearcoatMap = t));
    map(texture(coat.getClearcoatRoughnessTexture(), coat.getClearcoatRoughnessTextureInfo(), 'linear'), (t) => (out.clearcoatRoughnessMap = t));
    map(texture(coat.getClearcoatNormalTexture(), coat.getClearcoatNormalTextureInfo(), 'linear'), (t) => (out.clearcoatNormalMap = t));
  }
  const sheen = material.getExtension<Sheen>('KHR_materials_sheen');
  if (sheen !== null) {
    const [r, g, b] = sheen.getSheenColorFactor();
    out.sheenColor = [r, g, b];
    out.sheenRoughness = sheen.getSheenRoughnessFactor();
    map(texture(sheen.getSheenColorTexture(), sheen.getSheenColorTextureInfo(), 'srgb'), (t) => (out.sheenColorMap = t));
    map(texture(sheen.getSheenRoughnessTexture(), sheen.getSheenRoughnessTextureInfo(), 'linear'), (t) => (out.sheenRoughnessMap = t));
  }
  const ior = material.getExtension<IOR>('KHR_materials_ior');
  if (ior !== null) out.ior = ior.getIOR();
  const specular = material.getExtension<Specular>('KHR_materials_specular');
  if (specular !== null) {
    const [r, g, b] = specular.getSpecularColorFactor();
    out.specular = specular.getSpecularFactor();
    out.specularColor = [r, g, b];
    map(texture(specular.getSpecularTexture(), specular.getSpecularTextureInfo(), 'linear'), (t) => (out.specularMap = t));
    map(texture(specular.getSpecularColorTexture(), specular.getSpecularColorTextureInfo(), 'srgb'), (t) => (out.specularColorMap = t));
  }
  const transmission = material.getExtension<Transmission>('KHR_materials_transmission');
  if (transmission !== null) {
    out.transmission = transmission.getTransmissionFactor();
    map(texture(transmission.getTransmissionTexture(), transmission.getTransmissionTextureInfo(), 'linear'), (t) => (out.transmissionMap = t));
  }
  // The volume is the transmission's (or diffuse transmission's) inside: glTF ignores it alone.
  const volume = material.getExtension<Volume>('KHR_materials_volume');
  if (volume !== null && transmission !== null) {
    const [r, g, b] = volume.getAttenuationColor();
    out.thickness = volume.getThicknessFactor();
    out.attenuationColor = [r, g, b];
    out.attenuationDistance = volume.getAttenuationDistance();
    map(texture(volume.getThicknessTexture(), volume.getThicknessTextureInfo(), 'linear'), (t) => (out.thicknessMap = t));
  }
  await Promise.all(jobs);
  return out;
}
