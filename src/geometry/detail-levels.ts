import type { MeshData } from './mesh-data.js';
import { createIndexArray } from './mesh-data.js';

/**
 * One simpler version of a mesh: its own compact arrays, and how far its surface may lie from
 * the full mesh's, in the mesh's own units (the simplifier's estimate, with a margin).
 */
export interface DetailLevel {
  readonly mesh: MeshData;
  readonly error: number;
}

/** The one call of meshoptimizer's simplifier these levels need (its `MeshoptSimplifier.simplifyWithAttributes`). */
export interface Simplify {
  (
    indices: Uint32Array, positions: Float32Array, stride: number, attributes: Float32Array, attributeStride: number,
    weights: number[], lock: null, targetIndexCount: number, targetError: number, flags: ['ErrorAbsolute'],
  ): [Uint32Array, number];
}

/**
 * How much the normals weigh in a level's error against its positions (meshoptimizer's attribute
 * weight: a change of 1 / weight in a normal across an edge counts as much as moving the edge by
 * its length). Positions alone let a level bend the normals over a larger triangle as far as it
 * likes: a sphere's silhouette stays within half a pixel while its highlights and reflections move.
 */
const NORMAL_WEIGHT = 1;

/** Meshes of fewer triangles get no levels: what a level could save is less than its draw call costs. */
export const MIN_DETAIL_TRIANGLES = 128;
/** The simplest level kept: below this, a mesh's silhouette is a handful of edges anyway. */
const FLOOR_TRIANGLES = 16;
/** Each level aims at half its predecessor's triangles; one that saves less than a quarter ends the chain. */
const KEEP_RATIO = 0.75;
/** At most this many levels below the full mesh (each half the last: 1/2 .. 1/64 of the triangles). */
const MAX_LEVELS = 6;
/** A level whose error passes this fraction of the mesh's bounding radius is not worth keeping. */
const MAX_RELATIVE_ERROR = 0.25;
/**
 * The simplifier's error is a quadric estimate, not a bound: on a UV sphere its levels' faces
 * sink up to 1.9 times as deep as it says (tests/unit/detail-levels.test.ts measures it). A
 * level's error is the simplifier's times this, so that it bounds the real distance.
 */
export const SIMPLIFIER_ERROR_MARGIN = 2;

/** Whether `mesh` can have levels: rigid (no skin, no morph targets) and large enough. */
export function canHaveDetailLevels(mesh: MeshData): boolean {
  if (mesh.joints !== undefined || (mesh.morphTargets?.length ?? 0) > 0) return false;
  return mesh.indices.length / 3 >= MIN_DETAIL_TRIANGLES;
}

/**
 * The levels of `mesh`, finest first, each about half the triangles of the one before and each
 * simplified from the full mesh (errors do not add up level on level). Positions only decide
 * what collapses: the vertices kept keep their normals, uvs, tangents and colours, so shading
 * and texturing follow the full mesh's at them, and vertices sharing a position across a uv or
 * normal seam keep the seam. `radius` is the mesh's bounding radius (the scale the errors are
 * judged at). Empty for a mesh {@link canHaveDetailLevels} refuses.
 */
export function buildDetailLevels(simplify: Simplify, mesh: MeshData, radius: number): DetailLevel[] {
  return [...detailLevelSteps(simplify, mesh, radius)];
}

/**
 * {@link buildDetailLevels} one level at a time, finest first: a caller may yield between
 * levels (the first of a mesh of 100,000 triangles takes tens of milliseconds). `weighNormals`
 * false: positions alone decide, for levels that shade with the full mesh's normals from a
 * baked map (normal-bake.ts), whose vertex normals then matter to nothing but their shadows.
 */
export function* detailLevelSteps(simplify: Simplify, mesh: MeshData, radius: number, weighNormals = true): Generator<DetailLevel, void, undefined> {
  if (!canHaveDetailLevels(mesh) || !(radius > 0)) return;
  const full = Uint32Array.from(mesh.indices);
  const limit = (radius * MAX_RELATIVE_ERROR) / SIMPLIFIER_ERROR_MARGIN;
  const weight = weighNormals ? NORMAL_WEIGHT : 0;
  const weights = [weight, weight, weight];
  let triangles = full.length / 3;
  for (let made = 0; made < MAX_LEVELS && triangles >= 2 * FLOOR_TRIANGLES; made++) {
    const target = 3 * Math.max(FLOOR_TRIANGLES, Math.floor(triangles / 2));
    const [indices, error] = simplify(full, mesh.positions, 3, mesh.normals, 3, weights, null, target, limit, ['ErrorAbsolute']);
    const kept = indices.length / 3;
    if (kept === 0 || kept > triangles * KEEP_RATIO || !(error <= limit)) return;
    yield { mesh: compactMesh(mesh, indices), error: error * SIMPLIFIER_ERROR_MARGIN };
    triangles = kept;
  }
}

/** Per-vertex arrays of MeshData that a level carries over, with their components per vertex. */
const VERTEX_ARRAYS = [
  ['positions', 3],
  ['normals', 3],
  ['uvs', 2],
  ['uvs1', 2],
  ['tangents', 4],
  ['colors', 4],
] as const;

/** `indices` over `mesh`'s vertices as a mesh of its own: only the vertices used, in first-use order. */
export function compactMesh(mesh: MeshData, indices: Uint32Array): MeshData {
  const vertexCount = mesh.positions.length / 3;
  const remap = new Int32Array(vertexCount).fill(-1);
  const order: number[] = [];
  for (let i = 0; i < indices.length; i++) {
    const v = indices[i];
    if (remap[v] < 0) {
      remap[v] = order.length;
      order.push(v);
    }
  }
  const out = createIndexArray(order.length, indices.length);
  for (let i = 0; i < indices.length; i++) out[i] = remap[indices[i]];
  const result: { -readonly [K in keyof MeshData]: MeshData[K] } = { positions: new Float32Array(0), normals: new Float32Array(0), indices: out };
  for (const [name, size] of VERTEX_ARRAYS) {
    const source = mesh[name];
    if (source === undefined) continue;
    const target = new Float32Array(order.length * size);
    for (let i = 0; i < order.length; i++) {
      for (let k = 0; k < size; k++) target[i * size + k] = source[order[i] * size + k];
    }
    result[name] = target;
  }
  return result;
}

/**
 * The coarsest of `levels` whose error stays within `maxPixels` drawing-buffer pixels on an
 * image `pixelRadius` pixels in radius of a mesh `radius` in radius (its error scales with the
 * image as the radius does); null: the full mesh. Levels are finest first, errors growing.
 */
export function chooseDetailLevel(levels: readonly DetailLevel[], pixelRadius: number, radius: number, maxPixels: number): DetailLevel | null {
  if (!(pixelRadius < Infinity) || !(radius > 0)) return null;
  const pixelsPerUnit = pixelRadius / radius;
  let chosen: DetailLevel | null = null;
  for (let i = 0; i < levels.length; i++) {
    if (levels[i].error * pixelsPerUnit > maxPixels) break;
    chosen = levels[i];
  }
  return chosen;
}
