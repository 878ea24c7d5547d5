// Writes the scene models of the culling tests (committed; run again after changing this file):
//   node scripts/make-scene-models.mjs
// public/models/box-grid-instanced.glb (below): the same grid drawn with EXT_mesh_gpu_instancing.
// public/models/box-grid.glb: a 12 x 12 grid of unit boxes, one node each (144 parts), 2 units
//   apart (22 units across), in six materials: a camera near one corner sees a few of them, so
//   culling removes most parts from the view, the reflections and the shadow map.
import { Document, NodeIO } from '@gltf-transform/core';

const io = new NodeIO();
const COLORS = [[0.8, 0.2, 0.2], [0.2, 0.7, 0.3], [0.2, 0.4, 0.9], [0.9, 0.8, 0.2], [0.7, 0.3, 0.8], [0.9, 0.9, 0.9]];
const models = new URL('../public/models/', import.meta.url);

/** A unit box's 24 vertices (4 a face, flat normals) and 36 indices, centred on the origin. */
function boxArrays() {
  const positions = [];
  const normals = [];
  const indices = [];
  const faces = [
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
    [[-1, 0, 0], [0, 1, 0], [0, 0, -1]],
    [[0, 1, 0], [0, 0, 1], [1, 0, 0]],
    [[0, -1, 0], [0, 0, -1], [1, 0, 0]],
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]],
    [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],
  ];
  for (const [n, u, v] of faces) {
    const base = positions.length / 3;
    for (const [a, b] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
      positions.push(...n.map((x, i) => 0.5 * (x + a * u[i] + b * v[i])));
      normals.push(...n);
    }
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return { positions: new Float32Array(positions), normals: new Float32Array(normals), indices: new Uint16Array(indices) };
}

function boxGrid() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const { positions, normals, indices } = boxArrays();
  const position = doc.createAccessor().setType('VEC3').setArray(positions).setBuffer(buffer);
  const normal = doc.createAccessor().setType('VEC3').setArray(normals).setBuffer(buffer);
  const index = doc.createAccessor().setType('SCALAR').setArray(indices).setBuffer(buffer);
  const materials = COLORS.map((c, i) => doc.createMaterial(`m${i}`).setBaseColorFactor([...c, 1]).setRoughnessFactor(0.6));
  const meshes = materials.map((material, i) =>
    doc.createMesh(`box${i}`).addPrimitive(doc.createPrimitive().setAttribute('POSITION', position).setAttribute('NORMAL', normal).setIndices(index).setMaterial(material)));
  const scene = doc.createScene('grid');
  for (let row = 0; row < 12; row++) {
    for (let column = 0; column < 12; column++) {
      const node = doc.createNode(`box ${row},${column}`).setMesh(meshes[(row * 12 + column) % meshes.length]).setTranslation([column * 2 - 11, 0.5, row * 2 - 11]);
      scene.addChild(node);
    }
  }
  return doc;
}

await io.write(new URL('box-grid.glb', models).pathname, boxGrid());
console.log('wrote public/models/box-grid.glb');

// public/models/box-grid-instanced.glb: the same grid as box-grid.glb, as six nodes (one a
//   material) whose copies are EXT_mesh_gpu_instancing translations: the same image in 6 draws a
//   pass instead of 144.
async function boxGridInstanced() {
  const { EXTMeshGPUInstancing } = await import('@gltf-transform/extensions');
  const doc = new Document();
  const instancing = doc.createExtension(EXTMeshGPUInstancing).setRequired(true);
  const buffer = doc.createBuffer();
  const { positions, normals, indices } = boxArrays();
  const position = doc.createAccessor().setType('VEC3').setArray(positions).setBuffer(buffer);
  const normal = doc.createAccessor().setType('VEC3').setArray(normals).setBuffer(buffer);
  const index = doc.createAccessor().setType('SCALAR').setArray(indices).setBuffer(buffer);
  const scene = doc.createScene('grid');
  COLORS.forEach((c, m) => {
    const material = doc.createMaterial(`m${m}`).setBaseColorFactor([...c, 1]).setRoughnessFactor(0.6);
    const mesh = doc.createMesh(`box${m}`).addPrimitive(doc.createPrimitive().setAttribute('POSITION', position).setAttribute('NORMAL', normal).setIndices(index).setMaterial(material));
    const translations = [];
    for (let k = m; k < 144; k += COLORS.length) translations.push((k % 12) * 2 - 11, 0.5, Math.floor(k / 12) * 2 - 11);
    const copies = instancing.createInstancedMesh().setAttribute('TRANSLATION', doc.createAccessor().setType('VEC3').setArray(new Float32Array(translations)).setBuffer(buffer));
    scene.addChild(doc.createNode(`boxes ${m}`).setMesh(mesh).setExtension('EXT_mesh_gpu_instancing', copies));
  });
  return doc;
}

await new NodeIO().registerExtensions([(await import('@gltf-transform/extensions')).EXTMeshGPUInstancing]).write(new URL('box-grid-instanced.glb', models).pathname, await boxGridInstanced());
console.log('wrote public/models/box-grid-instanced.glb');
