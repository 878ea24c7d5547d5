// Writes the playground's showcase model (committed; run again after changing this file):
//   node scripts/make-sample-models.mjs
// public/models/vase.glb: a turned vase, 64 segments around and 48 along its profile (6,144
// triangles), glazed blue ceramic with a gold band (a metalness-roughness texture), fine
// vertical ribs in a normal map and an occlusion texture darkening its neck: every texture slot
// of the metallic-roughness material on one small model, to see the materials on a mirror.
import { writeFileSync } from 'node:fs';
import { Document, NodeIO } from '@gltf-transform/core';
import { png } from './png.mjs';

const AROUND = 64;
const ALONG = 48;

/** The profile: radius at height t (0 foot .. 1 lip), in units; the vase is 1.6 tall. */
function radius(t) {
  return 0.28 + 0.3 * Math.sin(Math.PI * (0.15 + 0.85 * t)) ** 2 * (1 - 0.55 * t) + 0.1 * Math.max(0, t - 0.82) / 0.18;
}
const HEIGHT = 1.6;
// Where the gold band lies along the profile (v = 1 - t: glTF's v runs down the image).
const BAND = [0.58, 0.66];

function lathe() {
  const positions = [], normals = [], uvs = [], indices = [];
  const dt = 1e-3;
  for (let j = 0; j <= ALONG; j++) {
    const t = j / ALONG;
    const r = radius(t);
    // The profile's slope gives the normal's tilt: (1, -dr/dy) in the (radial, up) plane.
    const slope = (radius(t + dt) - radius(t - dt)) / (2 * dt * HEIGHT);
    const tilt = Math.hypot(1, slope);
    for (let i = 0; i <= AROUND; i++) {
      const a = (i / AROUND) * 2 * Math.PI;
      const [c, s] = [Math.cos(a), Math.sin(a)];
      positions.push(r * s, t * HEIGHT, r * c);
      normals.push(s / tilt, -slope / tilt, c / tilt);
      uvs.push(i / AROUND, 1 - t);
    }
  }
  for (let j = 0; j < ALONG; j++) {
    for (let i = 0; i < AROUND; i++) {
      const a = j * (AROUND + 1) + i;
      const b = a + AROUND + 1;
      indices.push(a, a + 1, b + 1, a, b + 1, b);
    }
  }
  return { positions: new Float32Array(positions), normals: new Float32Array(normals), uvs: new Float32Array(uvs), indices: new Uint16Array(indices) };
}

const inBand = (v) => v > BAND[0] && v < BAND[1];
// Base colour: a deep blue glaze, the band gold (its metal colour).
const BASE = png(64, 64, (_x, y) => (inBand((y + 0.5) / 64) ? [230, 180, 90, 255] : [40, 70, 150, 255]));
// Metalness (B) and roughness (G): the glaze a glossy dielectric, the band a satin metal.
const METAL_ROUGH = png(64, 64, (_x, y) => (inBand((y + 0.5) / 64) ? [0, 90, 255, 255] : [0, 40, 0, 255]));
// Ribs: the normal tilts sinusoidally along u (32 ribs around), none on the band.
const NORMAL = png(128, 64, (x, y) => {
  if (inBand((y + 0.5) / 64)) return [128, 128, 255, 255];
  const nx = 0.35 * Math.sin(((x + 0.5) / 128) * 2 * Math.PI * 32);
  const nz = Math.sqrt(1 - nx * nx);
  return [Math.round((nx * 0.5 + 0.5) * 255), 128, Math.round((nz * 0.5 + 0.5) * 255), 255];
});
// Occlusion: darker inside the neck's curve towards the lip's underside.
const OCCLUSION = png(8, 64, (_x, y) => {
  const v = (y + 0.5) / 64;
  const o = Math.round(255 * (1 - 0.45 * Math.exp(-(((v - 0.12) / 0.08) ** 2))));
  return [o, o, o, 255];
});

const doc = new Document();
const buffer = doc.createBuffer();
const texture = (name, bytes) => doc.createTexture(name).setImage(new Uint8Array(bytes)).setMimeType('image/png');
const material = doc.createMaterial('glaze and gold')
  .setBaseColorTexture(texture('base colour', BASE))
  .setMetallicRoughnessTexture(texture('metalness roughness', METAL_ROUGH))
  .setMetallicFactor(1)
  .setRoughnessFactor(1)
  .setNormalTexture(texture('ribs', NORMAL))
  .setOcclusionTexture(texture('occlusion', OCCLUSION))
  // Open at the lip: its inside shows.
  .setDoubleSided(true);
const a = lathe();
const accessor = (type, array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
const primitive = doc.createPrimitive()
  .setAttribute('POSITION', accessor('VEC3', a.positions))
  .setAttribute('NORMAL', accessor('VEC3', a.normals))
  .setAttribute('TEXCOORD_0', accessor('VEC2', a.uvs))
  .setIndices(accessor('SCALAR', a.indices))
  .setMaterial(material);
doc.createScene('vase').addChild(doc.createNode('vase').setMesh(doc.createMesh('vase').addPrimitive(primitive)));
const target = new URL('../public/models/vase.glb', import.meta.url);
const bytes = await new NodeIO().writeBinary(doc);
writeFileSync(target, bytes);
console.log(`wrote public/models/vase.glb: ${bytes.length} bytes, ${a.indices.length / 3} triangles`);
