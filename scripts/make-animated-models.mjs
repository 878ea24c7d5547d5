// Writes the animated glTF models (committed; run again after changing this file):
//   node scripts/make-animated-models.mjs
// public/models/walker.glb: a walking figure, 20 joints and about 5,000 vertices (the playground's
//   animated sample and the benchmark's character): "Walk" (LINEAR, a 1 s loop) and "Idle"
//   (CUBICSPLINE, 2 s).
// public/models/morph-shape.glb: a sphere with two morph targets (position and normal deltas),
//   "Pulse" animating their weights.
// public/models/bent-bar.glb: two joints along a bar 2 tall, "Bend" turning the upper joint 90°
//   about +Z in 1 s (the view, reflection and shadow tests).
// public/models/morph-cube.glb: a unit cube whose one target lifts its top face by 1, "Grow"
//   weighing it from 0 to 1 in 1 s.
// public/models/joints-200.glb: a tube on a chain of 200 joints curling into an arch ("Coil").
// tests/fixtures/gltf/bad-animations.gltf: a box with one good animation ("Spin") and three bad
//   ones: key times that go back, an output too short for its times, a channel on a missing node.
import { writeFileSync } from 'node:fs';
import { Document, NodeIO } from '@gltf-transform/core';

const root = new URL('../', import.meta.url);
const models = new URL('public/models/', root);
const fixtures = new URL('tests/fixtures/gltf/', root);
const io = new NodeIO();

// ---- small vector helpers -------------------------------------------------------------------
const add = (a, b) => a.map((v, i) => v + b[i]);
const sub = (a, b) => a.map((v, i) => v - b[i]);
const scale = (a, s) => a.map((v) => v * s);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const length = (a) => Math.hypot(...a);
const unit = (a) => scale(a, 1 / length(a));
/** A quaternion (x, y, z, w) of `angle` radians about the unit `axis`. */
const axisAngle = (axis, angle) => [...scale(axis, Math.sin(angle / 2)), Math.cos(angle / 2)];
const smoothstep = (e0, e1, x) => {
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
};

function accessorOf(doc, buffer, type, array) {
  return doc.createAccessor().setType(type).setArray(array).setBuffer(buffer);
}

/** Adds an animation of `channels` ({ node, path, times, values, interpolation }) to `doc`. */
function animate(doc, buffer, name, channels) {
  const animation = doc.createAnimation(name);
  for (const { node, path, times, values, interpolation = 'LINEAR' } of channels) {
    const type = path === 'weights' ? 'SCALAR' : path === 'rotation' ? 'VEC4' : 'VEC3';
    const sampler = doc.createAnimationSampler()
      .setInput(accessorOf(doc, buffer, 'SCALAR', new Float32Array(times)))
      .setOutput(accessorOf(doc, buffer, type, new Float32Array(values)))
      .setInterpolation(interpolation);
    animation.addSampler(sampler).addChannel(doc.createAnimationChannel().setTargetNode(node).setTargetPath(path).setSampler(sampler));
  }
  return animation;
}

// ---- the walking figure ---------------------------------------------------------------------

/**
 * The skeleton: name, parent, the joint's position in the model (rest pose, standing, facing +Z,
 * feet on y = 0). Rest rotations are the identity, so inverse bind matrices are translations.
 */
const BONES = [
  ['root', null, [0, 0, 0]],
  ['hips', 'root', [0, 0.95, 0]],
  ['spine', 'hips', [0, 1.08, 0]],
  ['chest', 'spine', [0, 1.26, 0]],
  ['neck', 'chest', [0, 1.48, 0]],
  ['head', 'neck', [0, 1.56, 0]],
];
for (const [side, x] of [['L', 1], ['R', -1]]) {
  BONES.push(
    [`shoulder.${side}`, 'chest', [0.07 * x, 1.44, 0]],
    [`upperArm.${side}`, `shoulder.${side}`, [0.2 * x, 1.44, 0]],
    [`forearm.${side}`, `upperArm.${side}`, [0.23 * x, 1.16, 0]],
    [`hand.${side}`, `forearm.${side}`, [0.25 * x, 0.9, 0.02]],
    [`thigh.${side}`, 'hips', [0.1 * x, 0.92, 0]],
    [`shin.${side}`, `thigh.${side}`, [0.1 * x, 0.5, 0.01]],
    [`foot.${side}`, `shin.${side}`, [0.1 * x, 0.09, 0]],
  );
}
const boneIndex = new Map(BONES.map(([name], i) => [name, i]));

/**
 * The body as ellipsoids: the bone it rides on, its centre, its principal axes (orthogonal,
 * their lengths the radii), and whether it is skin (head, hands) or clothes.
 */
function bodyParts() {
  const parts = [
    ['hips', [0, 0.96, 0], [[0.17, 0, 0], [0, 0.11, 0], [0, 0, 0.1]], false],
    ['spine', [0, 1.16, 0], [[0.15, 0, 0], [0, 0.13, 0], [0, 0, 0.09]], false],
    ['chest', [0, 1.35, 0], [[0.19, 0, 0], [0, 0.14, 0], [0, 0, 0.11]], false],
    ['neck', [0, 1.52, 0], [[0.045, 0, 0], [0, 0.06, 0], [0, 0, 0.045]], true],
    ['head', [0, 1.67, 0.01], [[0.09, 0, 0], [0, 0.115, 0], [0, 0, 0.105]], true],
  ];
  const limb = (bone, from, to, radius, skin) => {
    const axis = sub(to, from);
    const u = unit(axis);
    const side = unit(cross(u, Math.abs(u[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0]));
    const third = cross(u, side);
    parts.push([bone, scale(add(from, to), 0.5), [scale(u, length(axis) / 2 + radius * 0.6), scale(side, radius), scale(third, radius)], skin]);
  };
  const at = (name) => BONES[boneIndex.get(name)][2];
  for (const side of ['L', 'R']) {
    limb(`upperArm.${side}`, at(`upperArm.${side}`), at(`forearm.${side}`), 0.05, false);
    limb(`forearm.${side}`, at(`forearm.${side}`), at(`hand.${side}`), 0.042, true);
    limb(`hand.${side}`, at(`hand.${side}`), add(at(`hand.${side}`), [0.01 * (side === 'L' ? 1 : -1), -0.14, 0.01]), 0.035, true);
    limb(`thigh.${side}`, at(`thigh.${side}`), at(`shin.${side}`), 0.07, false);
    limb(`shin.${side}`, at(`shin.${side}`), at(`foot.${side}`), 0.055, false);
    const foot = at(`foot.${side}`);
    parts.push([`foot.${side}`, add(foot, [0, -0.045, 0.07]), [[0.05, 0, 0], [0, 0.045, 0], [0, 0, 0.12]], false]);
  }
  return parts;
}

/** An ellipsoid's vertices (rings x segments), skinned to `bone` and, near its root, to the bone's parent. */
function ellipsoid(out, [bone, centre, axes], rings = 14, segments = 20) {
  const base = out.positions.length / 3;
  const own = boneIndex.get(bone);
  const parentName = BONES[own][1];
  const parent = parentName === null || parentName === 'root' ? own : boneIndex.get(parentName);
  const jointAt = BONES[own][2];
  // The bone's direction: towards its first child, or along the part's long axis.
  const child = BONES.findIndex(([, p]) => p === bone);
  const direction = child >= 0 ? unit(sub(BONES[child][2], jointAt)) : unit(axes[0]);
  const boneLength = child >= 0 ? length(sub(BONES[child][2], jointAt)) : 2 * length(axes[0]);
  const lengths = axes.map(length);
  const units = axes.map(unit);
  for (let r = 0; r <= rings; r++) {
    const theta = (Math.PI * r) / rings;
    for (let s = 0; s <= segments; s++) {
      const phi = (2 * Math.PI * s) / segments;
      const sphere = [Math.cos(theta), Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi)];
      const p = add(centre, add(add(scale(axes[0], sphere[0]), scale(axes[1], sphere[1])), scale(axes[2], sphere[2])));
      const n = unit(add(add(scale(units[0], sphere[0] / lengths[0]), scale(units[1], sphere[1] / lengths[1])), scale(units[2], sphere[2] / lengths[2])));
      out.positions.push(...p);
      out.normals.push(...n);
      // Along the bone from its joint (0) to its end (1): the first fifth blends into the parent.
      const along = dot(sub(p, jointAt), direction) / boneLength;
      const toParent = parent === own ? 0 : 0.5 * (1 - smoothstep(-0.1, 0.2, along));
      out.joints.push(own, parent, 0, 0);
      out.weights.push(1 - toParent, toParent, 0, 0);
    }
  }
  for (let r = 0; r < rings; r++) {
    for (let s = 0; s < segments; s++) {
      const a = base + r * (segments + 1) + s;
      const b = a + segments + 1;
      out.indices.push(a, b, a + 1, a + 1, b, b + 1);
    }
  }
}

function walkerPrimitive(doc, buffer, parts, material) {
  const out = { positions: [], normals: [], joints: [], weights: [], indices: [] };
  for (const part of parts) ellipsoid(out, part);
  return doc.createPrimitive()
    .setAttribute('POSITION', accessorOf(doc, buffer, 'VEC3', new Float32Array(out.positions)))
    .setAttribute('NORMAL', accessorOf(doc, buffer, 'VEC3', new Float32Array(out.normals)))
    .setAttribute('JOINTS_0', accessorOf(doc, buffer, 'VEC4', new Uint16Array(out.joints)))
    .setAttribute('WEIGHTS_0', accessorOf(doc, buffer, 'VEC4', new Float32Array(out.weights)))
    .setIndices(accessorOf(doc, buffer, 'SCALAR', new Uint16Array(out.indices)))
    .setMaterial(material);
}

/** Builds the skeleton's nodes under a scene; returns them in BONES order. */
function skeleton(doc, bones) {
  const nodes = bones.map(([name, , position], i) => {
    const parent = bones[i][1];
    const offset = parent === null ? position : sub(position, bones[boneIndex.get(parent)][2]);
    return doc.createNode(name).setTranslation(offset);
  });
  bones.forEach(([, parent], i) => {
    if (parent !== null) nodes[boneIndex.get(parent)].addChild(nodes[i]);
  });
  return nodes;
}

/** Rotation keys of `fn(phase)` radians about `axis` over one loop of `duration`, `keys` + 1 keys. */
function loopRotation(axis, duration, keys, fn) {
  const times = [];
  const values = [];
  for (let k = 0; k <= keys; k++) {
    times.push((duration * k) / keys);
    values.push(...axisAngle(axis, fn((2 * Math.PI * k) / keys)));
  }
  return { times, values };
}

/** CUBICSPLINE keys (in-tangent, value, out-tangent each) of a rotation from finite differences. */
function splineRotation(axis, duration, keys, fn) {
  const { times, values } = loopRotation(axis, duration, keys, fn);
  const dt = duration / keys;
  const out = [];
  for (let k = 0; k <= keys; k++) {
    const prev = values.slice(4 * Math.max(0, k - 1), 4 * Math.max(0, k - 1) + 4);
    const next = values.slice(4 * Math.min(keys, k + 1), 4 * Math.min(keys, k + 1) + 4);
    const span = (Math.min(keys, k + 1) - Math.max(0, k - 1)) * dt;
    const tangent = next.map((v, i) => (v - prev[i]) / span);
    out.push(...tangent, ...values.slice(4 * k, 4 * k + 4), ...tangent);
  }
  return { times, values: out, interpolation: 'CUBICSPLINE' };
}

async function walker() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const scene = doc.createScene('walker');
  const nodes = skeleton(doc, BONES);
  scene.addChild(nodes[0]);
  const inverseBind = new Float32Array(16 * BONES.length);
  BONES.forEach(([, , p], j) => inverseBind.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -p[0], -p[1], -p[2], 1], 16 * j));
  const skin = doc.createSkin('figure').setSkeleton(nodes[0]).setInverseBindMatrices(accessorOf(doc, buffer, 'MAT4', inverseBind));
  for (const node of nodes) skin.addJoint(node);
  const clothes = doc.createMaterial('clothes').setBaseColorFactor([0.18, 0.32, 0.62, 1]).setRoughnessFactor(0.7).setMetallicFactor(0);
  const skinTone = doc.createMaterial('skin').setBaseColorFactor([0.86, 0.62, 0.48, 1]).setRoughnessFactor(0.55).setMetallicFactor(0);
  const parts = bodyParts();
  const mesh = doc.createMesh('body')
    .addPrimitive(walkerPrimitive(doc, buffer, parts.filter((part) => !part[3]), clothes))
    .addPrimitive(walkerPrimitive(doc, buffer, parts.filter((part) => part[3]), skinTone));
  // glTF places a skinned mesh by its joints: the node holding it is not a joint.
  scene.addChild(doc.createNode('body').setMesh(mesh).setSkin(skin));
  const node = (name) => nodes[boneIndex.get(name)];
  const X = [1, 0, 0];
  const Y = [0, 1, 0];
  const Z = [0, 0, 1];
  const KEYS = 24;
  // Walk: legs swing ±30°, knees bend on the way forward, arms swing against the legs, the hips
  // bob twice a stride, the chest turns against the hips.
  const walk = [
    { node: node('thigh.L'), path: 'rotation', ...loopRotation(X, 1, KEYS, (p) => -0.52 * Math.sin(p)) },
    { node: node('thigh.R'), path: 'rotation', ...loopRotation(X, 1, KEYS, (p) => 0.52 * Math.sin(p)) },
    { node: node('shin.L'), path: 'rotation', ...loopRotation(X, 1, KEYS, (p) => 0.8 * Math.max(0, Math.sin(p + 1.2))) },
    { node: node('shin.R'), path: 'rotation', ...loopRotation(X, 1, KEYS, (p) => 0.8 * Math.max(0, Math.sin(p + 1.2 + Math.PI))) },
    { node: node('foot.L'), path: 'rotation', ...loopRotation(X, 1, KEYS, (p) => 0.25 * Math.sin(p)) },
    { node: node('foot.R'), path: 'rotation', ...loopRotation(X, 1, KEYS, (p) => -0.25 * Math.sin(p)) },
    { node: node('upperArm.L'), path: 'rotation', ...loopRotation(X, 1, KEYS, (p) => 0.45 * Math.sin(p)) },
    { node: node('upperArm.R'), path: 'rotation', ...loopRotation(X, 1, KEYS, (p) => -0.45 * Math.sin(p)) },
    { node: node('forearm.L'), path: 'rotation', ...loopRotation(X, 1, KEYS, (p) => -0.35 - 0.2 * Math.max(0, Math.sin(p))) },
    { node: node('forearm.R'), path: 'rotation', ...loopRotation(X, 1, KEYS, (p) => -0.35 - 0.2 * Math.max(0, -Math.sin(p))) },
    { node: node('chest'), path: 'rotation', ...loopRotation(Y, 1, KEYS, (p) => 0.12 * Math.sin(p)) },
    { node: node('hips'), path: 'rotation', ...loopRotation(Y, 1, KEYS, (p) => -0.08 * Math.sin(p)) },
    {
      node: node('hips'), path: 'translation',
      times: Array.from({ length: KEYS + 1 }, (_, k) => k / KEYS),
      values: Array.from({ length: KEYS + 1 }, (_, k) => [0, 0.95 - 0.025 + 0.025 * Math.cos((4 * Math.PI * k) / KEYS), 0]).flat(),
    },
  ];
  animate(doc, buffer, 'Walk', walk);
  // Idle: breathing and a slow sway, as splines.
  animate(doc, buffer, 'Idle', [
    { node: node('chest'), path: 'rotation', ...splineRotation(X, 2, 8, (p) => 0.05 * Math.sin(p)) },
    { node: node('spine'), path: 'rotation', ...splineRotation(Z, 2, 8, (p) => 0.04 * Math.sin(p)) },
    { node: node('upperArm.L'), path: 'rotation', ...splineRotation(Z, 2, 8, (p) => 0.12 + 0.05 * Math.sin(p)) },
    { node: node('upperArm.R'), path: 'rotation', ...splineRotation(Z, 2, 8, (p) => -0.12 - 0.05 * Math.sin(p)) },
    { node: node('head'), path: 'rotation', ...splineRotation(Y, 2, 8, (p) => 0.3 * Math.sin(p)) },
  ]);
  return doc;
}

// ---- the morphing shape ---------------------------------------------------------------------

async function morphShape() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const rings = 32;
  const segments = 48;
  const positions = [];
  const normals = [];
  const indices = [];
  const spiky = { p: [], n: [] };
  const squash = { p: [], n: [] };
  const R = 0.6;
  for (let r = 0; r <= rings; r++) {
    const theta = (Math.PI * r) / rings;
    for (let s = 0; s <= segments; s++) {
      const phi = (2 * Math.PI * s) / segments;
      const n = [Math.sin(theta) * Math.cos(phi), Math.cos(theta), Math.sin(theta) * Math.sin(phi)];
      positions.push(n[0] * R, n[1] * R + R, n[2] * R);
      normals.push(...n);
      // Spiky: six lobes around and three along, pushed out radially (the normals follow roughly).
      const bump = 0.25 * Math.max(0, Math.sin(3 * theta) * Math.cos(6 * phi));
      spiky.p.push(...scale(n, bump * R));
      spiky.n.push(0, 0, 0);
      // Squash: flattened and widened, standing on the same base.
      const p = [n[0] * R, n[1] * R + R, n[2] * R];
      const squashed = [p[0] * 1.3, p[1] * 0.6, p[2] * 1.3];
      squash.p.push(...sub(squashed, p));
      const sn = unit([n[0] / 1.3, n[1] / 0.6, n[2] / 1.3]);
      squash.n.push(...sub(sn, n));
    }
  }
  for (let r = 0; r < rings; r++) {
    for (let s = 0; s < segments; s++) {
      const a = r * (segments + 1) + s;
      const b = a + segments + 1;
      indices.push(a, a + 1, b, a + 1, b + 1, b);
    }
  }
  const acc = (type, array) => accessorOf(doc, buffer, type, array);
  const target = (name, { p, n }) => doc.createPrimitiveTarget(name).setAttribute('POSITION', acc('VEC3', new Float32Array(p))).setAttribute('NORMAL', acc('VEC3', new Float32Array(n)));
  const material = doc.createMaterial('lacquer').setBaseColorFactor([0.85, 0.22, 0.18, 1]).setRoughnessFactor(0.3).setMetallicFactor(0);
  const primitive = doc.createPrimitive()
    .setAttribute('POSITION', acc('VEC3', new Float32Array(positions)))
    .setAttribute('NORMAL', acc('VEC3', new Float32Array(normals)))
    .setIndices(acc('SCALAR', new Uint16Array(indices)))
    .setMaterial(material)
    .addTarget(target('spiky', spiky))
    .addTarget(target('squash', squash));
  const mesh = doc.createMesh('shape').addPrimitive(primitive).setWeights([0, 0]).setExtras({ targetNames: ['spiky', 'squash'] });
  const node = doc.createNode('shape').setMesh(mesh);
  doc.createScene('shape').addChild(node);
  // Pulse: spiky, back, squashed, back, over 3 s.
  animate(doc, buffer, 'Pulse', [{
    node, path: 'weights',
    times: [0, 0.75, 1.5, 2.25, 3],
    values: [0, 0, 1, 0, 0, 0, 0, 1, 0, 0],
  }]);
  return doc;
}

// ---- test fixtures --------------------------------------------------------------------------

/** A box from (x0, y0, z0) to (x1, y1, z1), subdivided along y into `rows` rows (flat faces, 4 vertices per face and row). */
function boxRows(min, max, rows) {
  const positions = [];
  const normals = [];
  const indices = [];
  const quad = (corners, n) => {
    const base = positions.length / 3;
    for (const c of corners) positions.push(...c);
    for (let i = 0; i < 4; i++) normals.push(...n);
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  };
  const [x0, y0, z0] = min;
  const [x1, y1, z1] = max;
  for (let r = 0; r < rows; r++) {
    const a = y0 + ((y1 - y0) * r) / rows;
    const b = y0 + ((y1 - y0) * (r + 1)) / rows;
    quad([[x0, a, z1], [x1, a, z1], [x1, b, z1], [x0, b, z1]], [0, 0, 1]);
    quad([[x1, a, z0], [x0, a, z0], [x0, b, z0], [x1, b, z0]], [0, 0, -1]);
    quad([[x1, a, z1], [x1, a, z0], [x1, b, z0], [x1, b, z1]], [1, 0, 0]);
    quad([[x0, a, z0], [x0, a, z1], [x0, b, z1], [x0, b, z0]], [-1, 0, 0]);
  }
  quad([[x0, y1, z1], [x1, y1, z1], [x1, y1, z0], [x0, y1, z0]], [0, 1, 0]);
  quad([[x0, y0, z0], [x1, y0, z0], [x1, y0, z1], [x0, y0, z1]], [0, -1, 0]);
  return { positions, normals, indices };
}

async function bentBar() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const scene = doc.createScene('bar');
  const lower = doc.createNode('lower');
  const upper = doc.createNode('upper').setTranslation([0, 1, 0]);
  lower.addChild(upper);
  scene.addChild(lower);
  const { positions, normals, indices } = boxRows([-0.15, 0, -0.15], [0.15, 2, 0.15], 20);
  const joints = [];
  const weights = [];
  for (let i = 0; i < positions.length; i += 3) {
    // Below 0.85 the lower joint alone, above 1.15 the upper alone, a blend between.
    const w = smoothstep(0.85, 1.15, positions[i + 1]);
    joints.push(0, 1, 0, 0);
    weights.push(1 - w, w, 0, 0);
  }
  const acc = (type, array) => accessorOf(doc, buffer, type, array);
  const material = doc.createMaterial('red').setBaseColorFactor([0.9, 0.05, 0.05, 1]).setRoughnessFactor(0.6).setMetallicFactor(0);
  const primitive = doc.createPrimitive()
    .setAttribute('POSITION', acc('VEC3', new Float32Array(positions)))
    .setAttribute('NORMAL', acc('VEC3', new Float32Array(normals)))
    .setAttribute('JOINTS_0', acc('VEC4', new Uint8Array(joints)))
    .setAttribute('WEIGHTS_0', acc('VEC4', new Float32Array(weights)))
    .setIndices(acc('SCALAR', new Uint16Array(indices)))
    .setMaterial(material);
  const inverseBind = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1]);
  const skin = doc.createSkin('bar').addJoint(lower).addJoint(upper).setInverseBindMatrices(acc('MAT4', inverseBind));
  scene.addChild(doc.createNode('bar').setMesh(doc.createMesh('bar').addPrimitive(primitive)).setSkin(skin));
  animate(doc, buffer, 'Bend', [{ node: upper, path: 'rotation', times: [0, 1], values: [0, 0, 0, 1, ...axisAngle([0, 0, 1], Math.PI / 2)] }]);
  return doc;
}

async function morphCube() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const { positions, normals, indices } = boxRows([-0.5, 0, -0.5], [0.5, 1, 0.5], 1);
  const lift = [];
  for (let i = 0; i < positions.length; i += 3) lift.push(0, positions[i + 1] > 0.5 ? 1 : 0, 0);
  const acc = (type, array) => accessorOf(doc, buffer, type, array);
  const material = doc.createMaterial('red').setBaseColorFactor([0.9, 0.05, 0.05, 1]).setRoughnessFactor(0.6).setMetallicFactor(0);
  const primitive = doc.createPrimitive()
    .setAttribute('POSITION', acc('VEC3', new Float32Array(positions)))
    .setAttribute('NORMAL', acc('VEC3', new Float32Array(normals)))
    .setIndices(acc('SCALAR', new Uint16Array(indices)))
    .setMaterial(material)
    .addTarget(doc.createPrimitiveTarget('lift').setAttribute('POSITION', acc('VEC3', new Float32Array(lift))));
  const node = doc.createNode('cube').setMesh(doc.createMesh('cube').addPrimitive(primitive).setWeights([0]));
  doc.createScene('cube').addChild(node);
  animate(doc, buffer, 'Grow', [{ node, path: 'weights', times: [0, 1], values: [0, 1] }]);
  return doc;
}

async function joints200() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const scene = doc.createScene('chain');
  const COUNT = 200;
  const STEP = 0.02;
  const nodes = [];
  for (let j = 0; j < COUNT; j++) {
    const node = doc.createNode(`joint ${j}`).setTranslation(j === 0 ? [0, 0, 0] : [0, STEP, 0]);
    if (j === 0) scene.addChild(node);
    else nodes[j - 1].addChild(node);
    nodes.push(node);
  }
  // A square tube up the chain: four vertices a joint, each on that joint alone.
  const positions = [];
  const normals = [];
  const joints = [];
  const weights = [];
  const indices = [];
  const h = 0.05;
  for (let j = 0; j < COUNT; j++) {
    for (const [x, z] of [[-h, -h], [h, -h], [h, h], [-h, h]]) {
      positions.push(x, j * STEP, z);
      normals.push(...unit([x, 0, z]));
      joints.push(j, 0, 0, 0);
      weights.push(1, 0, 0, 0);
    }
  }
  for (let j = 0; j + 1 < COUNT; j++) {
    for (let k = 0; k < 4; k++) {
      const a = 4 * j + k;
      const b = 4 * j + ((k + 1) % 4);
      indices.push(a, b + 4, b, a, a + 4, b + 4);
    }
  }
  const acc = (type, array) => accessorOf(doc, buffer, type, array);
  const inverseBind = new Float32Array(16 * COUNT);
  for (let j = 0; j < COUNT; j++) inverseBind.set([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -j * STEP, 0, 1], 16 * j);
  const skin = doc.createSkin('chain').setInverseBindMatrices(acc('MAT4', inverseBind));
  for (const node of nodes) skin.addJoint(node);
  const material = doc.createMaterial('green').setBaseColorFactor([0.1, 0.7, 0.2, 1]).setRoughnessFactor(0.5).setMetallicFactor(0);
  const primitive = doc.createPrimitive()
    .setAttribute('POSITION', acc('VEC3', new Float32Array(positions)))
    .setAttribute('NORMAL', acc('VEC3', new Float32Array(normals)))
    .setAttribute('JOINTS_0', acc('VEC4', new Uint16Array(joints)))
    .setAttribute('WEIGHTS_0', acc('VEC4', new Float32Array(weights)))
    .setIndices(acc('SCALAR', new Uint16Array(indices)))
    .setMaterial(material);
  scene.addChild(doc.createNode('tube').setMesh(doc.createMesh('tube').addPrimitive(primitive)).setSkin(skin));
  // Coil: every joint turns up to 0.9° about +Z (the chain curls into an arch, half a circle).
  animate(doc, buffer, 'Coil', nodes.slice(1).map((node) => ({ node, path: 'rotation', times: [0, 1], values: [0, 0, 0, 1, ...axisAngle([0, 0, 1], (0.9 * Math.PI) / 180)] })));
  return doc;
}

/** The bad-animations fixture: a box that spins, and three animations the loader leaves out. */
async function badAnimations() {
  const doc = new Document();
  const buffer = doc.createBuffer();
  const { positions, normals, indices } = boxRows([-0.5, 0, -0.5], [0.5, 1, 0.5], 1);
  const acc = (type, array) => accessorOf(doc, buffer, type, array);
  const material = doc.createMaterial('red').setBaseColorFactor([0.9, 0.05, 0.05, 1]).setMetallicFactor(0);
  const primitive = doc.createPrimitive()
    .setAttribute('POSITION', acc('VEC3', new Float32Array(positions)))
    .setAttribute('NORMAL', acc('VEC3', new Float32Array(normals)))
    .setIndices(acc('SCALAR', new Uint16Array(indices)))
    .setMaterial(material);
  const node = doc.createNode('box').setMesh(doc.createMesh('box').addPrimitive(primitive));
  doc.createScene('box').addChild(node);
  animate(doc, buffer, 'Spin', [{ node, path: 'rotation', times: [0, 1], values: [0, 0, 0, 1, ...axisAngle([0, 1, 0], Math.PI / 2)] }]);
  animate(doc, buffer, 'Backwards', [{ node, path: 'translation', times: [0, 1, 0.5], values: [0, 0, 0, 0, 1, 0, 0, 2, 0] }]);
  animate(doc, buffer, 'Short', [{ node, path: 'scale', times: [0, 1, 2], values: [1, 1, 1, 2, 2, 2] }]);
  animate(doc, buffer, 'Lost', [{ node, path: 'translation', times: [0, 1], values: [0, 0, 0, 0, 1, 0] }]);
  const { json, resources } = await io.writeJSON(doc, { format: 'gltf' });
  // The last animation's channel names a node the file does not have.
  json.animations[3].channels[0].target.node = 7;
  // One file: the buffer as a data: URI.
  const uri = json.buffers[0].uri;
  json.buffers[0].uri = `data:application/octet-stream;base64,${Buffer.from(resources[uri]).toString('base64')}`;
  return json;
}

const write = async (name, doc) => writeFileSync(new URL(name, models), await io.writeBinary(await doc));
await write('walker.glb', walker());
await write('morph-shape.glb', morphShape());
await write('bent-bar.glb', bentBar());
await write('morph-cube.glb', morphCube());
await write('joints-200.glb', joints200());
writeFileSync(new URL('bad-animations.gltf', fixtures), `${JSON.stringify(await badAnimations(), null, 1)}\n`);
