// Writes the models of the fidelity harness (tests/fidelity, `npm run fidelity`; committed, run
// again after changing this file): node scripts/make-fidelity-models.mjs
// - sweep.glb: the metal-rough sweep, two rows of six spheres at roughness 0, 0.2, .. 1: a white
//   metal above (the furnace's material: energy compensation shows most at roughness 1), a red
//   dielectric below (its diffuse under the specular lobe);
// - visor.glb: a helmet's kind of shape, a glossy black dielectric dome (roughness 0.05: a sharp
//   image of the panorama, which shows its orientation) in a gold metal ring (roughness 0.3);
// - rough-metals.glb: a rough white metal box (roughness 1), a copper sphere (0.6) and a brushed
//   steel cylinder (0.45): the rough metals that single scattering made half as bright.
// The other models are the playground's (public/models: vase.glb, textured-box.glb,
// vertex-colors.glb), made by scripts/make-sample-models.mjs and scripts/make-gltf-fixtures.mjs.
import { mkdirSync, writeFileSync } from 'node:fs';
import { Document, NodeIO } from '@gltf-transform/core';

/** A UV sphere (or the part of it with latitude above `fromLatitude`, radians) of `radius`. */
function sphere(radius, around = 48, along = 24, fromLatitude = -Math.PI / 2) {
  const positions = [], normals = [], indices = [];
  for (let j = 0; j <= along; j++) {
    const latitude = fromLatitude + ((Math.PI / 2 - fromLatitude) * j) / along;
    for (let i = 0; i <= around; i++) {
      const a = (i / around) * 2 * Math.PI;
      const n = [Math.cos(latitude) * Math.sin(a), Math.sin(latitude), Math.cos(latitude) * Math.cos(a)];
      normals.push(...n);
      positions.push(...n.map((v) => v * radius));
    }
  }
  for (let j = 0; j < along; j++) {
    for (let i = 0; i < around; i++) {
      const a = j * (around + 1) + i;
      const b = a + around + 1;
      indices.push(a, a + 1, b + 1, a, b + 1, b);
    }
  }
  return { positions, normals, indices };
}

/** A torus about +Y: ring radius R, tube radius r. */
function torus(R, r, around = 64, tube = 16) {
  const positions = [], normals = [], indices = [];
  for (let j = 0; j <= around; j++) {
    const a = (j / around) * 2 * Math.PI;
    for (let i = 0; i <= tube; i++) {
      const b = (i / tube) * 2 * Math.PI;
      const n = [Math.cos(b) * Math.sin(a), Math.sin(b), Math.cos(b) * Math.cos(a)];
      normals.push(...n);
      positions.push(R * Math.sin(a) + r * n[0], r * n[1], R * Math.cos(a) + r * n[2]);
    }
  }
  for (let j = 0; j < around; j++) {
    for (let i = 0; i < tube; i++) {
      const a = j * (tube + 1) + i;
      const b = a + tube + 1;
      indices.push(a, b, b + 1, a, b + 1, a + 1);
    }
  }
  return { positions, normals, indices };
}

/** A box of half-sizes (x, y, z), flat faces. */
function box([x, y, z]) {
  const positions = [], normals = [], indices = [];
  const faces = [[[1, 0, 0], [0, 0, -1], [0, 1, 0]], [[-1, 0, 0], [0, 0, 1], [0, 1, 0]], [[0, 1, 0], [1, 0, 0], [0, 0, -1]],
    [[0, -1, 0], [1, 0, 0], [0, 0, 1]], [[0, 0, 1], [1, 0, 0], [0, 1, 0]], [[0, 0, -1], [-1, 0, 0], [0, 1, 0]]];
  for (const [n, u, v] of faces) {
    const base = positions.length / 3;
    for (const [su, sv] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
      positions.push((n[0] + su * u[0] + sv * v[0]) * x, (n[1] + su * u[1] + sv * v[1]) * y, (n[2] + su * u[2] + sv * v[2]) * z);
      normals.push(...n);
    }
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return { positions, normals, indices };
}

/** A cylinder about +Y, radius r, height h (from 0), with caps. */
function cylinder(r, h, around = 48) {
  const positions = [], normals = [], indices = [];
  for (let i = 0; i <= around; i++) {
    const a = (i / around) * 2 * Math.PI;
    const n = [Math.sin(a), 0, Math.cos(a)];
    positions.push(r * n[0], 0, r * n[2], r * n[0], h, r * n[2]);
    normals.push(...n, ...n);
  }
  for (let i = 0; i < around; i++) indices.push(2 * i, 2 * i + 2, 2 * i + 3, 2 * i, 2 * i + 3, 2 * i + 1);
  for (const [y, ny] of [[h, 1], [0, -1]]) {
    const centre = positions.length / 3;
    positions.push(0, y, 0);
    normals.push(0, ny, 0);
    for (let i = 0; i <= around; i++) {
      const a = (i / around) * 2 * Math.PI;
      positions.push(r * Math.sin(a), y, r * Math.cos(a));
      normals.push(0, ny, 0);
    }
    for (let i = 0; i < around; i++) {
      if (ny > 0) indices.push(centre, centre + 1 + i, centre + 2 + i);
      else indices.push(centre, centre + 2 + i, centre + 1 + i);
    }
  }
  return { positions, normals, indices };
}

/** A document with one scene; `add(name, shape, material, translation)` adds a node. */
function model(name) {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const scene = doc.createScene(name);
  const accessor = (type, array) => doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
  // One set of accessors per shape: the sweep's twelve spheres share theirs.
  const accessors = new Map();
  const arrays = (shape) => {
    if (!accessors.has(shape)) {
      accessors.set(shape, [accessor('VEC3', new Float32Array(shape.positions)), accessor('VEC3', new Float32Array(shape.normals)), accessor('SCALAR', new Uint16Array(shape.indices))]);
    }
    return accessors.get(shape);
  };
  return {
    doc,
    material: (label, baseColor, metallic, roughness) =>
      doc.createMaterial(label).setBaseColorFactor([...baseColor, 1]).setMetallicFactor(metallic).setRoughnessFactor(roughness),
    add(label, shape, material, translation = [0, 0, 0]) {
      const [position, normal, indices] = arrays(shape);
      const primitive = doc.createPrimitive().setAttribute('POSITION', position).setAttribute('NORMAL', normal).setIndices(indices).setMaterial(material);
      const mesh = doc.createMesh(label).addPrimitive(primitive);
      scene.addChild(doc.createNode(label).setMesh(mesh).setTranslation(translation));
    },
  };
}

const out = new URL('../tests/fidelity/models/', import.meta.url);
mkdirSync(out, { recursive: true });
const io = new NodeIO();
async function write(name, m) {
  const bytes = await io.writeBinary(m.doc);
  writeFileSync(new URL(`${name}.glb`, out), bytes);
  console.log(`wrote tests/fidelity/models/${name}.glb: ${bytes.length} bytes`);
}

const sweep = model('metal-rough sweep');
const ball = sphere(0.4, 40, 20);
for (let i = 0; i <= 5; i++) {
  const roughness = i / 5;
  sweep.add(`metal ${roughness}`, ball, sweep.material(`white metal, roughness ${roughness}`, [0.95, 0.93, 0.88], 1, roughness), [-2.25 + 0.9 * i, 1.3, 0]);
  sweep.add(`dielectric ${roughness}`, ball, sweep.material(`red dielectric, roughness ${roughness}`, [0.7, 0.08, 0.05], 0, roughness), [-2.25 + 0.9 * i, 0.4, 0]);
}
await write('sweep', sweep);

const visor = model('visor');
visor.add('dome', sphere(0.8, 64, 32, -0.15), visor.material('black glossy dielectric', [0.02, 0.02, 0.025], 0, 0.05), [0, 0.25, 0]);
visor.add('ring', torus(0.82, 0.12), visor.material('gold', [1, 0.77, 0.34], 1, 0.3), [0, 0.13, 0]);
await write('visor', visor);

const metals = model('rough metals');
metals.add('box', box([0.4, 0.4, 0.4]), metals.material('white metal, roughness 1', [0.95, 0.95, 0.95], 1, 1), [-1.1, 0.4, 0]);
metals.add('sphere', sphere(0.45), metals.material('copper, roughness 0.6', [0.95, 0.64, 0.54], 1, 0.6), [0, 0.45, 0]);
metals.add('cylinder', cylinder(0.35, 0.9), metals.material('steel, roughness 0.45', [0.56, 0.57, 0.58], 1, 0.45), [1.1, 0, 0]);
await write('rough-metals', metals);
