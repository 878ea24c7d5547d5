// The generated bench scenes of issue #26, as plain numbers both sides build from (the element
// through `element.scene.add(new MeshObject(...))`, three.js through Mesh / InstancedMesh), so
// that they cannot drift apart. Deterministic: a seeded generator, no Math.random.
//  - The showroom: 2,000 separate meshes (10 low-poly shapes of 224-1,840 triangles, 32
//    materials) standing on a 30 x 30 floor mirror, two wall mirrors, the camera inside.
//  - The pebbles: 10,000 instances of one 36-triangle mesh on BENCH-SCENE's 8 x 8 floor mirror.
// Nothing moves in either; only the camera orbits.
import { createSphereGeometry, type MeshData } from '../src/core.js';
import { lathe, torus, type Triangles } from './low-poly.js';

/** mulberry32: a small, fast, seeded generator of floats in [0, 1). */
function random(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** One physically based material: an sRGB colour, metalness, roughness. */
export interface BuiltMaterial {
  readonly color: string;
  readonly metalness: number;
  readonly roughness: number;
}

/** One mesh of the showroom: which shape and material, where, turned about y, scaled uniformly. */
export interface ShowroomItem {
  readonly shape: number;
  readonly material: number;
  readonly position: readonly [number, number, number];
  readonly turn: number;
  readonly scale: number;
}

/** A room's camera: orbiting `target` at `distance`, `elevation` degrees up, azimuth BENCH-SCENE's (cameraAzimuth). */
export interface BuiltCamera {
  readonly target: readonly [number, number, number];
  readonly distance: number;
  readonly elevation: number;
}

/** Half the showroom's side: its floor mirror is 30 x 30, centred on the origin. */
export const SHOWROOM_HALF = 15;
export const SHOWROOM_COUNT = 2000;
/** The wall mirrors: 30 wide, 4 high, standing on the floor at x = -15 (facing +x) and z = -15 (facing +z). */
export const SHOWROOM_WALL_HEIGHT = 4;
/** Inside the room, 7 from its centre, 2.3 up, looking at its middle: most of the room is behind or beside the camera. */
export const SHOWROOM_CAMERA: BuiltCamera = { target: [0, 0.6, 0], distance: 7, elevation: 14 };

/** A standing shape of height 1 and radius 0.5 or less, its base on y = 0. */
function showroomShapes(): Triangles[] {
  const vase: [number, number][] = [[0, 0], [0.25, 0], [0.3, 0.1], [0.42, 0.35], [0.38, 0.6], [0.2, 0.8], [0.16, 0.9], [0.22, 1], [0, 1]];
  const column: [number, number][] = [[0, 0], [0.45, 0], [0.45, 0.08], [0.3, 0.12], [0.3, 0.88], [0.45, 0.92], [0.45, 1], [0, 1]];
  const cone: [number, number][] = [[0, 0], [0.45, 0], [0.3, 0.5], [0, 1]];
  const bottle: [number, number][] = [[0, 0], [0.3, 0], [0.32, 0.05], [0.32, 0.55], [0.2, 0.7], [0.1, 0.8], [0.1, 0.95], [0.13, 1], [0, 1]];
  const pawn: [number, number][] = [[0, 0], [0.4, 0], [0.4, 0.1], [0.25, 0.2], [0.15, 0.5], [0.25, 0.6], [0.15, 0.65], [0.25, 0.8], [0.22, 0.93], [0, 1]];
  // The sphere and the torus are centred on the origin: lift them onto the floor.
  const lift = (mesh: MeshData, by: number): Triangles => {
    const positions = Float32Array.from(mesh.positions);
    for (let i = 1; i < positions.length; i += 3) positions[i] += by;
    return { positions, normals: Float32Array.from(mesh.normals), indices: Uint16Array.from(mesh.indices) };
  };
  const standingTorus = (segments: number, sides: number): Triangles => {
    // Stood on its rim: (x, y, z) -> (x, z, -y) keeps it counter-clockwise (a rotation).
    const flat = torus(0.35, 0.12, segments, sides);
    const turn = (a: Float32Array) => {
      for (let i = 0; i < a.length; i += 3) {
        const y = a[i + 1];
        a[i + 1] = a[i + 2];
        a[i + 2] = -y;
      }
    };
    turn(flat.positions);
    turn(flat.normals);
    return lift(flat, 0.47);
  };
  return [
    lathe(vase, 16), // 256 triangles
    lathe(column, 24), // 336
    lathe(cone, 48), // 288
    lift(createSphereGeometry(0.5, 16, 8), 0.5), // 224
    standingTorus(24, 8), // 384
    lathe(bottle, 32), // 512
    lathe(pawn, 40), // 720
    lift(createSphereGeometry(0.5, 32, 16), 0.5), // 960
    standingTorus(40, 16), // 1,280
    lift(createSphereGeometry(0.5, 40, 24), 0.5), // 1,840
  ];
}

/**
 * How often each shape stands in the room (showroomShapes' order): mostly the small ones, so
 * that the 2,000 meshes average 420 triangles (840,000 in all) and a frame stays within a
 * few seconds on a software rasterizer.
 */
const SHAPE_WEIGHTS = [6, 6, 6, 6, 6, 3, 2, 1, 1, 1];

/** An index drawn with `weights`' odds. */
function pick(next: () => number, weights: readonly number[]): number {
  let x = next() * weights.reduce((sum, w) => sum + w, 0);
  for (let i = 0; i < weights.length; i++) {
    x -= weights[i];
    if (x < 0) return i;
  }
  return weights.length - 1;
}

/** 32 materials: dielectrics of varied colour and roughness, a quarter of them metals. */
function builtMaterials(next: () => number, count: number): BuiltMaterial[] {
  const hex = (x: number) => Math.round(x * 255).toString(16).padStart(2, '0');
  const out: BuiltMaterial[] = [];
  for (let i = 0; i < count; i++) {
    const color = `#${hex(0.2 + 0.8 * next())}${hex(0.2 + 0.8 * next())}${hex(0.2 + 0.8 * next())}`;
    out.push({ color, metalness: i % 4 === 3 ? 1 : 0, roughness: 0.2 + 0.6 * next() });
  }
  return out;
}

/** The showroom: its shapes, materials and 2,000 items on a jittered 50 x 40 grid over the floor. */
export function showroom(): { shapes: Triangles[]; materials: BuiltMaterial[]; items: ShowroomItem[] } {
  const next = random(26);
  const shapes = showroomShapes();
  const materials = builtMaterials(next, 32);
  const items: ShowroomItem[] = [];
  const columns = 50;
  const rows = SHOWROOM_COUNT / columns;
  const span = SHOWROOM_HALF - 1;
  for (let row = 0; row < rows; row++) {
    for (let column = 0; column < columns; column++) {
      const x = -span + (2 * span * column) / (columns - 1) + (next() - 0.5) * 0.15;
      const z = -span + (2 * span * row) / (rows - 1) + (next() - 0.5) * 0.15;
      items.push({
        shape: pick(next, SHAPE_WEIGHTS),
        material: Math.floor(next() * materials.length),
        position: [x, 0, z],
        turn: next() * 2 * Math.PI,
        scale: 0.3 + 0.2 * next(),
      });
    }
  }
  return { shapes, materials, items };
}

export const PEBBLE_COUNT = 10_000;
export const PEBBLE_MATERIAL: BuiltMaterial = { color: '#8a9bb0', metalness: 0, roughness: 0.6 };

/**
 * The pebbles: one flattened 36-triangle sphere (radius 0.03) and 10,000 world matrices
 * (column-major, 16 floats each) on a jittered 100 x 100 grid over [-3.9, 3.9]^2, each turned
 * about y and scaled 0.7-1.3, resting on the floor.
 */
export function pebbles(): { mesh: Triangles; matrices: Float32Array } {
  const next = random(10_000);
  const sphere = createSphereGeometry(0.03, 6, 4);
  const mesh: Triangles = { positions: Float32Array.from(sphere.positions), normals: Float32Array.from(sphere.normals), indices: Uint16Array.from(sphere.indices) };
  const matrices = new Float32Array(PEBBLE_COUNT * 16);
  const side = Math.sqrt(PEBBLE_COUNT);
  const flat = 0.6;
  for (let i = 0; i < PEBBLE_COUNT; i++) {
    const x = -3.9 + (7.8 * (i % side)) / (side - 1) + (next() - 0.5) * 0.04;
    const z = -3.9 + (7.8 * Math.floor(i / side)) / (side - 1) + (next() - 0.5) * 0.04;
    const turn = next() * 2 * Math.PI;
    const s = 0.7 + 0.6 * next();
    const c = Math.cos(turn) * s;
    const n = Math.sin(turn) * s;
    // T R_y S with S = (s, s flat, s): columns x, y, z, translation.
    matrices.set([c, 0, -n, 0, 0, s * flat, 0, 0, n, 0, c, 0, x, 0.03 * s * flat, z, 1], i * 16);
  }
  return { mesh, matrices };
}
