// Writes the benchmark's glTF model (committed; run again after changing this file):
//   node scripts/make-bench-model.mjs
// bench/models/bench-knot.glb: a (2, 3) torus knot with a bumpy tube, 100,800 triangles, uvs
// and a procedural 512 x 512 PNG base colour texture; plain (uncompressed) glTF, so both
// loaders in the bench read it without a decoder. It lives in bench/, outside public/ and out
// of the npm package.
import { mkdirSync, writeFileSync } from 'node:fs';
import { Document, NodeIO } from '@gltf-transform/core';
import { png } from './png.mjs';

const out = new URL('../bench/models/', import.meta.url);
mkdirSync(out, { recursive: true });

/** Segments along the knot and around its tube: 1200 x 42 x 2 = 100,800 triangles. */
const ALONG = 1200;
const AROUND = 42;
/**
 * The knot is written as two primitives of one mesh, each half of it, so that each has fewer
 * than 65,536 vertices and 16-bit indices (as exporters split large meshes): the file is about
 * 2.3 MB instead of 2.9 MB with 32-bit indices.
 */
const HALVES = 2;
/** Knot radius and tube radius (model units); the knot stands in the xy plane, about 2 high. */
const RADIUS = 0.62;
const TUBE = 0.17;
/** How far the bumps move the tube's surface, as a fraction of its radius. */
const BUMP = 0.18;
/** The texture repeats this many times along the knot (uv s from 0 to REPEAT). */
const REPEAT = 6;
const TEXTURE_SIZE = 512;

/** The knot's centre line at parameter u in 0..2π (three.js TorusKnotGeometry's curve, p = 2, q = 3). */
function curve(u, out) {
  const p = 2;
  const q = 3;
  const a = p * u;
  const b = q * u;
  const r = RADIUS * (2 + Math.cos(b)) * 0.5;
  out[0] = r * Math.cos(a);
  out[1] = r * Math.sin(a);
  out[2] = RADIUS * Math.sin(b) * 0.5;
  return out;
}

/** The bumpy tube's surface point at (u, v), u along the knot, v around the tube, both 0..2π. */
function surface(u, v, out) {
  const e = 1e-4;
  const c = curve(u, [0, 0, 0]);
  const ahead = curve(u + e, [0, 0, 0]);
  const behind = curve(u - e, [0, 0, 0]);
  // Frenet-like frame: tangent T, normal from the curvature (ahead + behind - 2c), binormal T x N.
  const t = normalize(sub(ahead, behind));
  const bend = [ahead[0] + behind[0] - 2 * c[0], ahead[1] + behind[1] - 2 * c[1], ahead[2] + behind[2] - 2 * c[2]];
  const b = normalize(cross(t, bend));
  const n = cross(b, t);
  const r = TUBE * (1 + BUMP * Math.sin(48 * u) * Math.sin(5 * v));
  for (let k = 0; k < 3; k++) out[k] = c[k] + r * (Math.cos(v) * n[k] + Math.sin(v) * b[k]);
  return out;
}

function sub(a, b) {
  return [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
}
function cross(a, b) {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}
function normalize(a) {
  const l = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / l, a[1] / l, a[2] / l];
}

/** One half of the knot: a grid of (ALONG / HALVES + 1) x (AROUND + 1) vertices (seams duplicated for the uvs). */
function half(index) {
  const along = ALONG / HALVES;
  const rows = along + 1;
  const columns = AROUND + 1;
  const positions = new Float32Array(rows * columns * 3);
  const normals = new Float32Array(rows * columns * 3);
  const uvs = new Float32Array(rows * columns * 2);
  const p = [0, 0, 0];
  const pu = [0, 0, 0];
  const pv = [0, 0, 0];
  const e = 1e-4;
  for (let i = 0; i < rows; i++) {
    const s = (index * along + i) / ALONG;
    const u = 2 * Math.PI * s;
    for (let j = 0; j < columns; j++) {
      const v = (2 * Math.PI * j) / AROUND;
      const k = i * columns + j;
      surface(u, v, p);
      // The normal from the surface's partial derivatives (central differences): exact enough
      // for shading and smooth across the seams, where both copies get the same one.
      const du = sub(surface(u + e, v, pu), surface(u - e, v, pv));
      const dv = sub(surface(u, v + e, pu), surface(u, v - e, pv));
      let normal = normalize(cross(du, dv));
      const centre = curve(u, [0, 0, 0]);
      if ((p[0] - centre[0]) * normal[0] + (p[1] - centre[1]) * normal[1] + (p[2] - centre[2]) * normal[2] < 0) {
        normal = [-normal[0], -normal[1], -normal[2]];
      }
      positions.set(p, k * 3);
      normals.set(normal, k * 3);
      uvs.set([s * REPEAT, j / AROUND], k * 2);
    }
  }
  const indices = new Uint16Array(along * AROUND * 6);
  let w = 0;
  for (let i = 0; i < along; i++) {
    for (let j = 0; j < AROUND; j++) {
      const a = i * columns + j;
      const b = a + columns;
      indices.set([a, a + 1, b, a + 1, b + 1, b], w);
      w += 6;
    }
  }
  return { positions, normals, uvs, indices };
}

/** Whether every triangle is counter-clockwise seen from outside (its face normal agrees with its vertex normal). */
function woundOutward({ positions, normals, indices }) {
  const at = (array, i) => [array[i * 3], array[i * 3 + 1], array[i * 3 + 2]];
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]];
    const face = cross(sub(at(positions, b), at(positions, a)), sub(at(positions, c), at(positions, a)));
    const n = at(normals, a);
    if (!(face[0] * n[0] + face[1] * n[1] + face[2] * n[2] > 0)) return false;
  }
  return true;
}

// The texture: 16 x 16 cells in two palettes (warm and teal) by diagonal bands, each cell
// split by a thin dark line, so the uv mapping, its repeat and any flip show in a screenshot.
const texture = png(TEXTURE_SIZE, TEXTURE_SIZE, (x, y) => {
  const cell = TEXTURE_SIZE / 16;
  const cx = Math.floor(x / cell);
  const cy = Math.floor(y / cell);
  if (x % cell === 0 || y % cell === 0) return [40, 30, 25, 255];
  const warm = ((cx + cy) >> 2) % 2 === 0;
  const light = (cx + cy) % 2 === 0;
  if (warm) return light ? [235, 170, 70, 255] : [200, 80, 40, 255];
  return light ? [90, 200, 190, 255] : [30, 110, 140, 255];
});

const doc = new Document();
const buffer = doc.createBuffer();
const image = doc.createTexture('cells').setImage(new Uint8Array(texture)).setMimeType('image/png');
const material = doc.createMaterial('knot').setBaseColorTexture(image).setMetallicFactor(0).setRoughnessFactor(0.45);
// Trilinear filtering and repeat, written out so that neither loader falls back to a default of its own.
material.getBaseColorTextureInfo()
  .setMinFilter(9987) // LINEAR_MIPMAP_LINEAR
  .setMagFilter(9729) // LINEAR
  .setWrapS(10497) // REPEAT
  .setWrapT(10497);
const mesh = doc.createMesh('knot');
const halves = [];
for (let h = 0; h < HALVES; h++) halves.push(half(h));
// Stand the knot on y = 0, its footprint centred on the origin (where the element would put it too).
const min = [Infinity, Infinity, Infinity];
const max = [-Infinity, -Infinity, -Infinity];
for (const { positions } of halves) {
  for (let i = 0; i < positions.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k], positions[i + k]);
      max[k] = Math.max(max[k], positions[i + k]);
    }
  }
}
const shift = [-(min[0] + max[0]) / 2, -min[1], -(min[2] + max[2]) / 2];
let triangles = 0;
for (const part of halves) {
  for (let i = 0; i < part.positions.length; i += 3) for (let k = 0; k < 3; k++) part.positions[i + k] += shift[k];
  if (!woundOutward(part)) throw new Error('a triangle of the knot is wound clockwise from outside');
  const accessor = (type, array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  mesh.addPrimitive(doc.createPrimitive()
    .setAttribute('POSITION', accessor('VEC3', part.positions))
    .setAttribute('NORMAL', accessor('VEC3', part.normals))
    .setAttribute('TEXCOORD_0', accessor('VEC2', part.uvs))
    .setIndices(accessor('SCALAR', part.indices))
    .setMaterial(material));
  triangles += part.indices.length / 3;
}
doc.createScene('scene').addChild(doc.createNode('knot').setMesh(mesh));
doc.getRoot().getAsset().generator = 'planar-mirror scripts/make-bench-model.mjs';

const bytes = await new NodeIO().writeBinary(doc);
writeFileSync(new URL('bench-knot.glb', out), bytes);
const size = [max[0] - min[0], max[1] - min[1], max[2] - min[2]].map((x) => x.toFixed(3)).join(' x ');
console.log(`bench/models/bench-knot.glb: ${triangles} triangles, ${size} units, ${bytes.length} bytes (texture ${texture.length})`);
