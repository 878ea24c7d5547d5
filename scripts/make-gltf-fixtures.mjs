// Writes the glTF fixtures (committed; run again after changing this file):
//   node scripts/make-gltf-fixtures.mjs
// public/models/: the bundled models the playground and the browser tests use, made with
// glTF-Transform (Draco and meshopt versions with its compression functions and the real
// encoders). tests/fixtures/gltf/: odd and broken files written as JSON by hand, each small
// enough to read.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { Document, NodeIO } from '@gltf-transform/core';
import { ALL_EXTENSIONS, KHRMeshQuantization } from '@gltf-transform/extensions';
import { draco, meshopt } from '@gltf-transform/functions';
import draco3d from 'draco3dgltf';
import { MeshoptEncoder } from 'meshoptimizer/encoder';
import { png } from './png.mjs';

const root = new URL('../', import.meta.url);
const models = new URL('public/models/', root);
const fixtures = new URL('tests/fixtures/gltf/', root);
mkdirSync(new URL('external/', models), { recursive: true });
mkdirSync(fixtures, { recursive: true });

// The asymmetric texture: red top-left, green top-right, blue bottom-left, white bottom-right
// (glTF's uv (0, 0) is the image's top-left), so a mirror image shows which way it was flipped.
const QUADRANTS = png(8, 8, (x, y) => (y < 4 ? (x < 4 ? [230, 20, 20, 255] : [20, 200, 40, 255]) : x < 4 ? [30, 40, 230, 255] : [240, 240, 240, 255]));
// Alpha mask: opaque yellow cells and fully transparent ones, a 4 x 4 checker.
const CHECKER = png(8, 8, (x, y) => (((x >> 1) + (y >> 1)) % 2 === 0 ? [240, 200, 20, 255] : [0, 0, 0, 0]));

/** A box of `size` centred on the origin: 24 vertices, a face's image upright as seen from outside. */
function boxArrays(size) {
  const h = size / 2;
  // [normal, right, up] per face; a face's vertices: bottom-left, bottom-right, top-right, top-left.
  const faces = [
    [[0, 0, 1], [1, 0, 0], [0, 1, 0]], [[0, 0, -1], [-1, 0, 0], [0, 1, 0]],
    [[1, 0, 0], [0, 0, -1], [0, 1, 0]], [[-1, 0, 0], [0, 0, 1], [0, 1, 0]],
    [[0, 1, 0], [1, 0, 0], [0, 0, -1]], [[0, -1, 0], [1, 0, 0], [0, 0, 1]],
  ];
  const positions = [], normals = [], uvs = [], indices = [];
  faces.forEach(([n, r, u], f) => {
    for (const [sx, sy] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
      for (let k = 0; k < 3; k++) positions.push(h * (n[k] + sx * r[k] + sy * u[k]));
      normals.push(...n);
      uvs.push((sx + 1) / 2, (1 - sy) / 2);
    }
    indices.push(f * 4, f * 4 + 1, f * 4 + 2, f * 4, f * 4 + 2, f * 4 + 3);
  });
  return { positions: new Float32Array(positions), normals: new Float32Array(normals), uvs: new Float32Array(uvs), indices: new Uint16Array(indices) };
}

function boxPrimitive(doc, buffer, size, material, extra = {}) {
  const a = boxArrays(size);
  const accessor = (type, array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const primitive = doc.createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', a.positions))
    .setAttribute('NORMAL', accessor('VEC3', a.normals))
    .setAttribute('TEXCOORD_0', accessor('VEC2', a.uvs))
    .setIndices(accessor('SCALAR', a.indices))
    .setMaterial(material);
  for (const [semantic, [type, array]] of Object.entries(extra)) primitive.setAttribute(semantic, accessor(type, array));
  return primitive;
}

function texturedBox() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const texture = doc.createTexture('quadrants').setImage(new Uint8Array(QUADRANTS)).setMimeType('image/png').setURI('textured-box.png');
  const material = doc.createMaterial('quadrants').setBaseColorTexture(texture).setRoughnessFactor(0.8).setMetallicFactor(0);
  const mesh = doc.createMesh('box').addPrimitive(boxPrimitive(doc, buffer, 1, material));
  const node = doc.createNode('box').setMesh(mesh).setTranslation([0, 0.75, 0]);
  doc.createScene('scene').addChild(node);
  return doc;
}

function hierarchy() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const blue = doc.createMaterial('blue').setBaseColorFactor([0.1, 0.2, 0.9, 1]).setMetallicFactor(0).setRoughnessFactor(0.7);
  const red = doc.createMaterial('red').setBaseColorFactor([0.9, 0.05, 0.05, 1]).setMetallicFactor(0).setRoughnessFactor(0.7);
  const s = Math.SQRT1_2;
  // The parent turns 90 degrees about +Y and doubles: the child's (0.75, 0, 0) lands at world
  // (0, 0.5, -1.5), a 0.5 cube; without the rotation it would be at (1.5, 0.5, 0).
  const child = doc.createNode('child').setMesh(doc.createMesh('small').addPrimitive(boxPrimitive(doc, buffer, 1, red)))
    .setTranslation([0.75, 0, 0]).setScale([0.25, 0.25, 0.25]);
  const parent = doc.createNode('parent').setMesh(doc.createMesh('big').addPrimitive(boxPrimitive(doc, buffer, 0.5, blue)))
    .setTranslation([0, 0.5, 0]).setRotation([0, s, 0, s]).setScale([2, 2, 2]).addChild(child);
  doc.createScene('scene').addChild(parent);
  return doc;
}

function nonIndexed() {
  // A square pyramid as a plain triangle list without indices or normals (flat normals).
  const doc = new Document();
  const buffer = doc.createBuffer();
  const apex = [0, 1.2, 0];
  const base = [[-0.6, 0.2, 0.6], [0.6, 0.2, 0.6], [0.6, 0.2, -0.6], [-0.6, 0.2, -0.6]];
  const positions = [];
  for (let i = 0; i < 4; i++) positions.push(...base[i], ...base[(i + 1) % 4], ...apex);
  positions.push(...base[0], ...base[2], ...base[1], ...base[0], ...base[3], ...base[2]);
  const material = doc.createMaterial('orange').setBaseColorFactor([0.95, 0.4, 0.05, 1]).setMetallicFactor(0).setRoughnessFactor(0.6);
  const primitive = doc.createPrimitive().setMaterial(material)
    .setAttribute('POSITION', doc.createAccessor().setType('VEC3').setArray(new Float32Array(positions)).setBuffer(buffer));
  doc.createScene().addChild(doc.createNode('pyramid').setMesh(doc.createMesh('pyramid').addPrimitive(primitive)));
  return doc;
}

function vertexColors() {
  // A box whose faces are coloured by COLOR_0 (normalized unsigned bytes, RGB): +X red, -X
  // green, +Y blue, -Y black, +Z yellow, -Z magenta; the material is white.
  const doc = new Document();
  const buffer = doc.createBuffer();
  const faceColors = [[255, 255, 0], [255, 0, 255], [255, 0, 0], [0, 255, 0], [0, 0, 255], [0, 0, 0]];
  const colors = new Uint8Array(24 * 3);
  for (let v = 0; v < 24; v++) colors.set(faceColors[Math.floor(v / 4)], v * 3);
  const material = doc.createMaterial('white').setMetallicFactor(0).setRoughnessFactor(0.8);
  const primitive = boxPrimitive(doc, buffer, 1, material);
  primitive.setAttribute('COLOR_0', doc.createAccessor().setType('VEC3').setArray(colors).setNormalized(true).setBuffer(buffer));
  doc.createScene().addChild(doc.createNode('box').setMesh(doc.createMesh().addPrimitive(primitive)).setTranslation([0, 0.75, 0]));
  return doc;
}

function alphaMask() {
  // A 2 x 2 upright quad facing +Z with the checker texture, cut out where alpha is 0.
  const doc = new Document();
  const buffer = doc.createBuffer();
  const texture = doc.createTexture('checker').setImage(new Uint8Array(CHECKER)).setMimeType('image/png');
  const material = doc.createMaterial('mask').setBaseColorTexture(texture).setAlphaMode('MASK').setAlphaCutoff(0.5)
    .setDoubleSided(true).setMetallicFactor(0).setRoughnessFactor(0.8);
  const acc = (type, array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  const primitive = doc.createPrimitive().setMaterial(material)
    .setAttribute('POSITION', acc('VEC3', new Float32Array([-1, 0.2, 0, 1, 0.2, 0, 1, 2.2, 0, -1, 2.2, 0])))
    .setAttribute('NORMAL', acc('VEC3', new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1])))
    .setAttribute('TEXCOORD_0', acc('VEC2', new Float32Array([0, 1, 1, 1, 1, 0, 0, 0])))
    .setIndices(acc('SCALAR', new Uint16Array([0, 1, 2, 0, 2, 3])));
  doc.createScene().addChild(doc.createNode('quad').setMesh(doc.createMesh().addPrimitive(primitive)));
  return doc;
}

const io = new NodeIO().registerExtensions(ALL_EXTENSIONS).registerDependencies({
  'draco3d.encoder': await draco3d.createEncoderModule(),
  'meshopt.encoder': MeshoptEncoder,
});
await MeshoptEncoder.ready;

const write = async (name, doc) => writeFileSync(new URL(name, models), await io.writeBinary(doc));
await write('textured-box.glb', texturedBox());
await write('hierarchy.glb', hierarchy());
await write('non-indexed.glb', nonIndexed());
await write('vertex-colors.glb', vertexColors());
await write('alpha-mask.glb', alphaMask());
const dracoBox = texturedBox();
await dracoBox.transform(draco({ method: 'edgebreaker' }));
await write('textured-box-draco.glb', dracoBox);
const meshoptBox = texturedBox();
await meshoptBox.transform(meshopt({ encoder: MeshoptEncoder, level: 'medium' }));
await write('textured-box-meshopt.glb', meshoptBox);
// The same box as .gltf + .bin + .png beside it (relative URIs).
const external = texturedBox();
external.getRoot().listBuffers()[0].setURI('textured-box.bin');
await io.write(new URL('external/textured-box.gltf', models).pathname, external);

// ---- Odd and broken files (tests/fixtures/gltf/), written by hand ----

const base64 = (...arrays) => `data:application/octet-stream;base64,${Buffer.concat(arrays.map((a) => Buffer.from(a.buffer, a.byteOffset, a.byteLength))).toString('base64')}`;
const asset = { version: '2.0', generator: 'planar-mirror scripts/make-gltf-fixtures.mjs' };
const writeJSON = (name, json) => writeFileSync(new URL(name, fixtures), `${JSON.stringify(json, null, 1)}\n`);
const triangle = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);

/** One triangle (or `indices`) with positions `positions`, everything in a data: URI. */
function simple(positions, indices = null, extra = {}) {
  const buffers = [positions, ...(indices ? [indices] : [])];
  const json = {
    asset,
    scene: 0,
    scenes: [{ nodes: [0] }],
    nodes: [{ mesh: 0 }],
    meshes: [{ primitives: [{ attributes: { POSITION: 0 }, ...(indices && { indices: 1 }) }] }],
    accessors: [{ bufferView: 0, componentType: 5126, count: positions.length / 3, type: 'VEC3' }],
    bufferViews: [{ buffer: 0, byteOffset: 0, byteLength: positions.byteLength }],
    buffers: [{ uri: base64(...buffers), byteLength: buffers.reduce((n, a) => n + a.byteLength, 0) }],
    ...extra,
  };
  if (indices) {
    json.accessors.push({ bufferView: 1, componentType: indices instanceof Uint8Array ? 5121 : 5123, count: indices.length, type: 'SCALAR' });
    json.bufferViews.push({ buffer: 0, byteOffset: positions.byteLength, byteLength: indices.byteLength });
  }
  return json;
}

writeFileSync(new URL('malformed.gltf', fixtures), '{"asset": {"version": "2.0"}, "nodes": [{"mesh": 0}\n');
const glb = readFileSync(new URL('textured-box.glb', models));
writeFileSync(new URL('truncated.glb', fixtures), glb.subarray(0, Math.floor(glb.length / 2)));
writeJSON('missing-buffer.gltf', { ...simple(triangle), buffers: [{ uri: 'missing.bin', byteLength: 36 }] });
writeJSON('missing-image.gltf', {
  ...simple(triangle),
  materials: [{ pbrMetallicRoughness: { baseColorTexture: { index: 0 } } }],
  textures: [{ source: 0 }],
  images: [{ uri: 'missing.png' }],
  meshes: [{ primitives: [{ attributes: { POSITION: 0 }, material: 0 }] }],
});
const overrun = simple(triangle);
overrun.accessors[0].count = 100;
writeJSON('overrun.gltf', overrun);
writeJSON('index-out-of-range.gltf', simple(triangle, new Uint16Array([0, 1, 5])));
writeJSON('nan-positions.gltf', simple(new Float32Array([0, 0, 0, NaN, 0, 0, 0, 1, 0])));
writeJSON('unsupported-extension.gltf', { ...simple(triangle), extensionsUsed: ['EXT_lights_image_based'], extensionsRequired: ['EXT_lights_image_based'] });
writeJSON('node-cycle.gltf', { ...simple(triangle), nodes: [{ mesh: 0, children: [1] }, { children: [0] }] });

// A strip and a fan with 8-bit indices: each a unit square in z = 0, at x 0..1 and x 2..3.
const quadStrip = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0]);
const quadFan = new Float32Array([2, 0, 0, 3, 0, 0, 3, 1, 0, 2, 1, 0]);
const stripIndices = new Uint8Array([0, 1, 2, 3]);
const fanIndices = new Uint8Array([0, 1, 2, 3]);
writeJSON('strip-fan.gltf', {
  asset,
  scenes: [{ nodes: [0] }],
  nodes: [{ mesh: 0 }],
  meshes: [{ primitives: [
    { attributes: { POSITION: 0 }, indices: 2, mode: 5 },
    { attributes: { POSITION: 1 }, indices: 3, mode: 6 },
  ] }],
  accessors: [
    { bufferView: 0, componentType: 5126, count: 4, type: 'VEC3' },
    { bufferView: 0, byteOffset: 48, componentType: 5126, count: 4, type: 'VEC3' },
    { bufferView: 1, componentType: 5121, count: 4, type: 'SCALAR' },
    { bufferView: 1, byteOffset: 4, componentType: 5121, count: 4, type: 'SCALAR' },
  ],
  bufferViews: [{ buffer: 0, byteLength: 96 }, { buffer: 0, byteOffset: 96, byteLength: 8 }],
  buffers: [{ uri: base64(quadStrip, quadFan, stripIndices, fanIndices), byteLength: 104 }],
});

// Interleaved POSITION + TEXCOORD_0 (stride 20) and a sparse POSITION that moves vertex 2 up.
const interleaved = new Float32Array([0, 0, 0, 0, 1, 1, 0, 0, 1, 1, 0, 1, 0, 0, 0]);
const sparseIndex = new Uint16Array([2, 0]); // padded to 4 bytes
const sparseValue = new Float32Array([0, 2, 0]);
writeJSON('sparse-interleaved.gltf', {
  asset,
  scenes: [{ nodes: [0] }],
  nodes: [{ mesh: 0 }],
  meshes: [{ primitives: [{ attributes: { POSITION: 0, TEXCOORD_0: 1 } }] }],
  accessors: [
    { bufferView: 0, componentType: 5126, count: 3, type: 'VEC3',
      sparse: { count: 1, indices: { bufferView: 1, componentType: 5123 }, values: { bufferView: 2 } } },
    { bufferView: 0, byteOffset: 12, componentType: 5126, count: 3, type: 'VEC2' },
  ],
  bufferViews: [
    { buffer: 0, byteLength: 60, byteStride: 20 },
    { buffer: 0, byteOffset: 60, byteLength: 2 },
    { buffer: 0, byteOffset: 64, byteLength: 12 },
  ],
  buffers: [{ uri: base64(interleaved, sparseIndex, sparseValue), byteLength: 76 }],
});

// KHR_mesh_quantization: positions as normalized shorts (the node scales them back to 2 units),
// normals as normalized bytes, uvs as normalized unsigned bytes.
const qPositions = new Int16Array([0, 0, 0, 0, 32767, 0, 0, 0, 0, 32767, 0, 0]); // 8 bytes per vertex (padded)
const qNormals = new Int8Array([0, 0, 127, 0, 0, 0, 127, 0, 0, 0, 127, 0]); // 4 bytes per vertex
const qUvs = new Uint8Array([0, 255, 255, 255, 0, 0, 0, 0]); // 2 per vertex, 8 bytes total with padding
writeJSON('quantized.gltf', {
  asset,
  extensionsUsed: ['KHR_mesh_quantization'],
  extensionsRequired: ['KHR_mesh_quantization'],
  scenes: [{ nodes: [0] }],
  nodes: [{ mesh: 0, scale: [2, 2, 2] }],
  meshes: [{ primitives: [{ attributes: { POSITION: 0, NORMAL: 1, TEXCOORD_0: 2 } }] }],
  accessors: [
    { bufferView: 0, componentType: 5122, normalized: true, count: 3, type: 'VEC3' },
    { bufferView: 1, componentType: 5120, normalized: true, count: 3, type: 'VEC3' },
    { bufferView: 2, componentType: 5121, normalized: true, count: 3, type: 'VEC2' },
  ],
  bufferViews: [
    { buffer: 0, byteLength: 24, byteStride: 8 },
    { buffer: 0, byteOffset: 24, byteLength: 12, byteStride: 4 },
    { buffer: 0, byteOffset: 36, byteLength: 6 },
  ],
  buffers: [{ uri: base64(qPositions, qNormals, qUvs), byteLength: 44 }],
});
console.log('glTF fixtures written');
