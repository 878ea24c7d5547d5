// Writes the models of the glTF material extensions (committed; run again after changing this file):
//   node scripts/make-material-models.mjs
// public/models/materials.glb: the playground's sample of #27, three objects on the floor
// mirror: a lacquered sphere (KHR_materials_clearcoat over a rough, half-metallic red: car
// paint), a glass sphere with a tinted volume (KHR_materials_transmission, _volume, _ior) and a
// fabric cushion (KHR_materials_sheen over a matte purple, with KHR_materials_specular turned
// down as exporters write it for cloth): one sphere of 1,024 triangles, three times, made by
// this script (no third-party assets).
// tests/fixtures/gltf/: physical-materials.gltf (every factor and a texture per extension, for
// the loader's unit test), unread-extensions.gltf (uses KHR_materials_anisotropy and
// KHR_materials_iridescence, not required) and required-anisotropy.gltf (requires it).
import { writeFileSync } from 'node:fs';
import { Document, NodeIO } from '@gltf-transform/core';
import {
  KHRMaterialsClearcoat,
  KHRMaterialsIOR,
  KHRMaterialsSheen,
  KHRMaterialsSpecular,
  KHRMaterialsTransmission,
  KHRMaterialsVolume,
  KHRTextureTransform,
} from '@gltf-transform/extensions';
import { png } from './png.mjs';

const root = new URL('../', import.meta.url);

/** A UV sphere of `radius` (`around` x `along` quads), centred on the origin. */
function sphere(radius, around, along) {
  const positions = [], normals = [], uvs = [], indices = [];
  for (let j = 0; j <= along; j++) {
    const theta = (j / along) * Math.PI;
    for (let i = 0; i <= around; i++) {
      const phi = (i / around) * 2 * Math.PI;
      const n = [Math.sin(theta) * Math.sin(phi), Math.cos(theta), Math.sin(theta) * Math.cos(phi)];
      positions.push(n[0] * radius, n[1] * radius, n[2] * radius);
      normals.push(...n);
      uvs.push(i / around, j / along);
    }
  }
  for (let j = 0; j < along; j++) {
    for (let i = 0; i < around; i++) {
      const a = j * (around + 1) + i;
      const b = a + around + 1;
      indices.push(a, b, a + 1, a + 1, b, b + 1);
    }
  }
  return { positions: new Float32Array(positions), normals: new Float32Array(normals), uvs: new Float32Array(uvs), indices: new Uint16Array(indices) };
}

/** The arrays as accessors, made once: every primitive of a shape shares them (the file holds one copy). */
function accessors(doc, buffer, arrays) {
  const accessor = (type, array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  return { POSITION: accessor('VEC3', arrays.positions), NORMAL: accessor('VEC3', arrays.normals), TEXCOORD_0: accessor('VEC2', arrays.uvs), indices: accessor('SCALAR', arrays.indices) };
}

function addMesh(doc, shape, name, material, translation, scale = [1, 1, 1]) {
  const primitive = doc.createPrimitive()
    .setAttribute('POSITION', shape.POSITION)
    .setAttribute('NORMAL', shape.NORMAL)
    .setAttribute('TEXCOORD_0', shape.TEXCOORD_0)
    .setIndices(shape.indices)
    .setMaterial(material);
  return doc.createNode(name).setMesh(doc.createMesh(name).addPrimitive(primitive)).setTranslation(translation).setScale(scale);
}

function extensions(doc) {
  return {
    clearcoat: doc.createExtension(KHRMaterialsClearcoat),
    sheen: doc.createExtension(KHRMaterialsSheen),
    ior: doc.createExtension(KHRMaterialsIOR),
    specular: doc.createExtension(KHRMaterialsSpecular),
    transmission: doc.createExtension(KHRMaterialsTransmission),
    volume: doc.createExtension(KHRMaterialsVolume),
  };
}

// The sample model.
{
  const doc = new Document();
  const buffer = doc.createBuffer();
  const x = extensions(doc);
  const arrays = sphere(0.5, 32, 16);
  const ball = accessors(doc, buffer, arrays);
  const paint = doc.createMaterial('car paint')
    .setBaseColorFactor([0.45, 0.02, 0.03, 1]).setMetallicFactor(0.5).setRoughnessFactor(0.55)
    .setExtension('KHR_materials_clearcoat', x.clearcoat.createClearcoat().setClearcoatFactor(1).setClearcoatRoughnessFactor(0.03));
  const glass = doc.createMaterial('tinted glass')
    .setBaseColorFactor([1, 1, 1, 1]).setMetallicFactor(0).setRoughnessFactor(0.05)
    .setExtension('KHR_materials_transmission', x.transmission.createTransmission().setTransmissionFactor(1))
    .setExtension('KHR_materials_ior', x.ior.createIOR().setIOR(1.5))
    // The sphere's diameter: the ray through its middle crosses 1 unit of tinted glass.
    .setExtension('KHR_materials_volume', x.volume.createVolume().setThicknessFactor(1).setAttenuationColor([0.35, 0.8, 0.7]).setAttenuationDistance(0.6));
  const velvet = doc.createMaterial('velvet')
    .setBaseColorFactor([0.12, 0.03, 0.2, 1]).setMetallicFactor(0).setRoughnessFactor(1)
    .setExtension('KHR_materials_sheen', x.sheen.createSheen().setSheenColorFactor([1, 0.55, 0.8]).setSheenRoughnessFactor(0.35))
    .setExtension('KHR_materials_specular', x.specular.createSpecular().setSpecularFactor(0.3));
  doc.createScene('materials')
    .addChild(addMesh(doc, ball, 'lacquered sphere', paint, [-1.2, 0.5, 0]))
    .addChild(addMesh(doc, ball, 'glass sphere', glass, [0, 0.5, 0.2]))
    // A squashed ball: a cushion.
    .addChild(addMesh(doc, ball, 'velvet cushion', velvet, [1.2, 0.3, 0], [1.2, 0.6, 1.2]));
  const bytes = await new NodeIO().registerExtensions(Object.values(x).map((e) => e.constructor)).writeBinary(doc);
  writeFileSync(new URL('public/models/materials.glb', root), bytes);
  console.log(`wrote public/models/materials.glb: ${bytes.length} bytes, 3 x ${arrays.indices.length / 3} triangles`);
}

// The loader's fixture: every extension's factors and a texture each (one 2 x 2 image, shared).
{
  const doc = new Document();
  const buffer = doc.createBuffer();
  const x = extensions(doc);
  const transformExtension = doc.createExtension(KHRTextureTransform);
  const image = doc.createTexture('grey').setImage(png(2, 2, () => [128, 128, 128, 255])).setMimeType('image/png');
  const ball = accessors(doc, buffer, sphere(0.5, 4, 2));
  const all = doc.createMaterial('all')
    .setExtension('KHR_materials_clearcoat', x.clearcoat.createClearcoat().setClearcoatFactor(0.9).setClearcoatRoughnessFactor(0.2)
      .setClearcoatTexture(image).setClearcoatRoughnessTexture(image).setClearcoatNormalTexture(image).setClearcoatNormalScale(0.5))
    .setExtension('KHR_materials_sheen', x.sheen.createSheen().setSheenColorFactor([0.5, 0.25, 1]).setSheenRoughnessFactor(0.4)
      .setSheenColorTexture(image).setSheenRoughnessTexture(image))
    .setExtension('KHR_materials_ior', x.ior.createIOR().setIOR(1.33))
    .setExtension('KHR_materials_specular', x.specular.createSpecular().setSpecularFactor(0.7).setSpecularColorFactor([1, 0.5, 2])
      .setSpecularTexture(image).setSpecularColorTexture(image))
    .setExtension('KHR_materials_transmission', x.transmission.createTransmission().setTransmissionFactor(0.8).setTransmissionTexture(image))
    .setExtension('KHR_materials_volume', x.volume.createVolume().setThicknessFactor(0.25).setThicknessTexture(image)
      .setAttenuationColor([0.9, 0.5, 0.25]).setAttenuationDistance(3));
  // The transmission texture is read through a transform: its own texture, the others share one.
  all.getExtension('KHR_materials_transmission').getTransmissionTextureInfo()
    .setExtension('KHR_texture_transform', transformExtension.createTransform().setScale([2, 2]));
  const plain = doc.createMaterial('plain');
  doc.createScene('fixture')
    .addChild(addMesh(doc, ball, 'all', all, [0, 0, 0]))
    .addChild(addMesh(doc, ball, 'plain', plain, [1, 0, 0]));
  const io = new NodeIO().registerExtensions([...Object.values(x).map((e) => e.constructor), KHRTextureTransform]);
  const { json, resources } = await io.writeJSON(doc, { format: 'gltf', basename: 'physical-materials' });
  // One file: the buffer and the image inline as data: URIs.
  for (const buffer of json.buffers ?? []) buffer.uri = `data:application/octet-stream;base64,${Buffer.from(resources[buffer.uri]).toString('base64')}`;
  for (const image of json.images ?? []) image.uri = `data:image/png;base64,${Buffer.from(resources[image.uri]).toString('base64')}`;
  writeFileSync(new URL('tests/fixtures/gltf/physical-materials.gltf', root), `${JSON.stringify(json, null, 1)}\n`);
  console.log('wrote tests/fixtures/gltf/physical-materials.gltf');
}

// Extensions the loader does not read: used (drawn without them, one problem) and required (refused).
const triangle = {
  asset: { version: '2.0', generator: 'planar-mirror scripts/make-material-models.mjs' },
  scene: 0,
  scenes: [{ nodes: [0] }],
  nodes: [{ mesh: 0 }],
  meshes: [{ primitives: [{ attributes: { POSITION: 0 }, material: 0 }] }],
  materials: [{ extensions: { KHR_materials_anisotropy: { anisotropyStrength: 0.5 }, KHR_materials_iridescence: { iridescenceFactor: 1 } } }],
  accessors: [{ bufferView: 0, componentType: 5126, count: 3, type: 'VEC3', min: [0, 0, 0], max: [1, 1, 0] }],
  bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: 36 }],
  buffers: [{ uri: 'data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA', byteLength: 36 }],
};
const write = (name, json) => {
  writeFileSync(new URL(`tests/fixtures/gltf/${name}`, root), `${JSON.stringify(json, null, 1)}\n`);
  console.log(`wrote tests/fixtures/gltf/${name}`);
};
write('unread-extensions.gltf', { ...triangle, extensionsUsed: ['KHR_materials_anisotropy', 'KHR_materials_iridescence'] });
write('required-anisotropy.gltf', { ...triangle, extensionsUsed: ['KHR_materials_anisotropy', 'KHR_materials_iridescence'], extensionsRequired: ['KHR_materials_anisotropy'] });
