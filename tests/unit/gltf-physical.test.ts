import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { loadGLTF } from '../../src/loaders/gltf/load-gltf';
import type { GLTFModel } from '../../src/loaders/gltf/gltf-model';
import { Texture, type TextureImage } from '../../src/scene/texture';
import { expectNear } from './helpers/near';

// loadGLTF reading the material extensions (scripts/make-material-models.mjs writes the
// fixtures): every factor and texture of KHR_materials_clearcoat, _sheen, _ior, _specular,
// _transmission and _volume; a material without them left plain; the unread ones named once.

const root = new URL('../../', import.meta.url);
const asFile = (path: string): File => new File([new Uint8Array(readFileSync(new URL(path, root))) as BlobPart], path.split('/').pop()!);
const decodeImage = async (): Promise<TextureImage> => ({ width: 2, height: 2 }) as unknown as TextureImage;
const load = (path: string): Promise<GLTFModel> => loadGLTF(asFile(path), { decodeImage });

describe('loadGLTF: the material extensions', () => {
  it('reads every factor of the six extensions', async () => {
    const model = await load('tests/fixtures/gltf/physical-materials.gltf');
    const m = model.parts[0].material;
    expectNear([m.clearcoat!, m.clearcoatRoughness!, m.clearcoatNormalScale!], [0.9, 0.2, 0.5]);
    expectNear(m.sheenColor!, [0.5, 0.25, 1]);
    expectNear(m.sheenRoughness!, 0.4);
    expectNear(m.ior!, 1.33);
    expectNear(m.specular!, 0.7);
    expectNear(m.specularColor!, [1, 0.5, 2]);
    expectNear(m.transmission!, 0.8);
    expectNear(m.thickness!, 0.25);
    expectNear(m.attenuationColor!, [0.9, 0.5, 0.25]);
    expect(m.attenuationDistance).toBe(3);
    expect(model.problems).toEqual([]);
  });

  it('reads their textures, sRGB for colours and linear for data, with their transforms', async () => {
    const m = (await load('tests/fixtures/gltf/physical-materials.gltf')).parts[0].material;
    const maps = [m.clearcoatMap, m.clearcoatRoughnessMap, m.clearcoatNormalMap, m.sheenColorMap, m.sheenRoughnessMap, m.specularMap, m.specularColorMap, m.transmissionMap, m.thicknessMap];
    for (const map of maps) expect(map).toBeInstanceOf(Texture);
    expect([m.sheenColorMap!.colorSpace, m.specularColorMap!.colorSpace]).toEqual(['srgb', 'srgb']);
    expect([m.clearcoatMap, m.clearcoatNormalMap, m.sheenRoughnessMap, m.specularMap, m.thicknessMap].map((t) => t!.colorSpace)).toEqual(['linear', 'linear', 'linear', 'linear', 'linear']);
    // One image: the linear maps share one texture, the two sRGB ones another; the transformed one is its own.
    expect(m.clearcoatMap).toBe(m.thicknessMap);
    expect(m.sheenColorMap).toBe(m.specularColorMap);
    expect(m.transmissionMap).not.toBe(m.clearcoatMap);
    expectNear(Array.from(m.transmissionMap!.uvTransform!).slice(0, 5), [2, 0, 0, 0, 2]);
  });

  it('leaves a material without them plain (no extension fields: the plain shader)', async () => {
    const m = (await load('tests/fixtures/gltf/physical-materials.gltf')).parts[1].material;
    for (const key of ['clearcoat', 'sheenColor', 'ior', 'specular', 'transmission', 'thickness']) expect(m, key).not.toHaveProperty(key);
  });

  it('reads the sample model: a coat, a tinted glass and a velvet', async () => {
    const [paint, glass, velvet] = (await load('public/models/materials.glb')).parts.map((part) => part.material);
    expect(paint.clearcoat).toBe(1);
    expect([glass.transmission, glass.ior, glass.thickness]).toEqual([1, 1.5, 1]);
    expect(glass.attenuationDistance).toBeCloseTo(0.6, 6);
    expect(velvet.sheenRoughness).toBeCloseTo(0.35, 6);
    expect(velvet.specular).toBeCloseTo(0.3, 6);
  });

  it('names the extensions it does not read, once, and draws the model without them', async () => {
    const model = await load('tests/fixtures/gltf/unread-extensions.gltf');
    expect(model.parts.length).toBe(1);
    expect(model.problems).toHaveLength(1);
    expect(model.problems[0]).toMatch(/^glTF "unread-extensions.gltf": uses KHR_materials_anisotropy, KHR_materials_iridescence, which are not read: drawn without them \(read: .*KHR_materials_clearcoat/);
  });

  it('refuses a model that requires one, naming it', async () => {
    const result = load('tests/fixtures/gltf/required-anisotropy.gltf');
    await expect(result).rejects.toThrow(PlanarMirrorError);
    await expect(result).rejects.toThrow(/glTF "required-anisotropy.gltf": requires the extension "KHR_materials_anisotropy", which is not supported \(supported: .*KHR_materials_transmission/);
  });
});
