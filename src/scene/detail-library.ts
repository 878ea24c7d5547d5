import { vec4 } from 'gl-matrix';
import { boundingSphere } from '../geometry/bounding-sphere.js';
import { canHaveDetailLevels, chooseDetailLevel, detailLevelSteps, type DetailLevel, type Simplify } from '../geometry/detail-levels.js';
import type { MeshData } from '../geometry/mesh-data.js';
import { normalBakeSteps, type NormalBake } from '../geometry/normal-bake.js';
import { bakedNormalTexture } from './baked-normals.js';
import type { Texture } from './texture.js';

// The simpler levels of each MeshData, made once and shared by every object and element that
// draws it. Made off the frame: asked for when a MeshObject joins a scene (and by a draw that
// could use them), they are usually ready by its first small image; a draw before then gets the
// full mesh (always right: the levels only save work). The simplifier (meshoptimizer's, its wasm
// inside the module) is a chunk of its own, loaded on the first ask.

/**
 * The most a simplified level may move a surface on screen, in drawing-buffer pixels, for the
 * renderer to draw it instead of the full geometry (`levelOfDetail`). Half a pixel: a
 * silhouette or a shading edge moves by less than the pixel it crosses.
 */
export const DETAIL_PIXEL_ERROR = 0.5;

/** The answer for a mesh without levels, and for one whose levels are still being made. */
const NONE: readonly DetailLevel[] = [];
const levelsOf = new WeakMap<MeshData, readonly DetailLevel[]>();
/** The full mesh's normals baked over its uvs, for meshes whose levels shade with them (positional levels). */
const bakedNormalsOf = new WeakMap<MeshData, Texture>();
/** Meshes waiting for levels, and whether each asked for baked normals. */
const queue: { mesh: MeshData; bake: boolean }[] = [];
const bounds = vec4.create();
let simplifier: Promise<Simplify | null> | null = null;
let working = false;

function loadSimplifier(): Promise<Simplify | null> {
  simplifier ??= import('meshoptimizer/simplifier')
    .then(async ({ MeshoptSimplifier }) => {
      await MeshoptSimplifier.ready;
      return MeshoptSimplifier.supported ? (MeshoptSimplifier.simplifyWithAttributes as Simplify) : null;
    })
    // Without it (no WebAssembly), every mesh draws in full: correct, only dearer.
    .catch(() => null);
  return simplifier;
}

/**
 * Levels are made in tasks of about TASK_MS, so that a scene of many large meshes never holds
 * the page for long: a task ends after the level that passes it (the first level of a
 * 100,000-triangle mesh alone takes tens of milliseconds), and many small meshes share one.
 */
const TASK_MS = 8;

/** A mesh's levels show as they are made (finest first, so a draw meanwhile picks from those). */
async function work(): Promise<void> {
  if (working) return;
  working = true;
  try {
    const simplify = await loadSimplifier();
    let taskStart = performance.now();
    while (queue.length > 0) {
      const { mesh, bake } = queue.shift()!;
      if (simplify === null) continue;
      const levels: DetailLevel[] = [];
      try {
        // The bake first: its levels are chosen by positions alone, so none may show before it.
        let baked = false;
        if (bake) {
          const steps = normalBakeSteps(mesh);
          let step = steps.next();
          for (; !step.done; step = steps.next()) {
            if (performance.now() - taskStart < TASK_MS) continue;
            await nextTask();
            taskStart = performance.now();
          }
          const texture = step.value === null ? null : bakedTexture(step.value);
          if (texture !== null) bakedNormalsOf.set(mesh, texture);
          baked = texture !== null;
        }
        for (const level of detailLevelSteps(simplify, mesh, boundingSphere(bounds, mesh.positions)[3], !baked)) {
          levels.push(level);
          levelsOf.set(mesh, levels.slice());
          if (performance.now() - taskStart < TASK_MS) continue;
          await nextTask();
          taskStart = performance.now();
        }
      } catch {
        // A simplifier failure keeps what was made (each level stands on its own).
      }
    }
  } finally {
    working = false;
  }
}

/** The bake as a texture; null where none can be made (no ImageData outside a browser): its levels then weigh normals. */
function bakedTexture(bake: NormalBake): Texture | null {
  try {
    return bakedNormalTexture(bake);
  } catch {
    return null;
  }
}

function nextTask(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}

/**
 * The simpler levels of `mesh` (finest first), or an empty list while they are being made or
 * when it has none (too small, deformed, or no simplifier). The first call for a mesh starts
 * making them; `bakeNormals` (that first call's): bake the mesh's normals over its uvs
 * (normal-bake.ts) and, where that works (a layout without overlaps), choose the levels by
 * their positions alone, for draws that shade with the bake ({@link bakedNormals}).
 */
export function detailLevels(mesh: MeshData, bakeNormals = false): readonly DetailLevel[] {
  const known = levelsOf.get(mesh);
  if (known !== undefined) return known;
  if (!canHaveDetailLevels(mesh)) {
    levelsOf.set(mesh, NONE);
    return NONE;
  }
  levelsOf.set(mesh, NONE);
  queue.push({ mesh, bake: bakeNormals && mesh.uvs !== undefined });
  void work();
  return NONE;
}

/** The object-space normal map baked from `mesh` for its levels, or null (none asked for, not made yet, or refused). */
export function bakedNormals(mesh: MeshData): Texture | null {
  return bakedNormalsOf.get(mesh) ?? null;
}

/**
 * What to draw of `mesh` (bounding radius `radius` in its own units) where its image is
 * `pixelRadius` pixels in radius: the coarsest level within {@link DETAIL_PIXEL_ERROR}, else
 * `mesh` itself (also while its levels are being made, which this starts). Levels chosen by
 * their positions alone (a baked mesh's) are only for a draw that shades with the bake:
 * `withBakedNormals` false gets the full mesh for those.
 */
export function meshAtDetail(mesh: MeshData, pixelRadius: number, radius: number, withBakedNormals = false): MeshData {
  if (!(pixelRadius < Infinity)) return mesh;
  const level = chooseDetailLevel(detailLevels(mesh, withBakedNormals), pixelRadius, radius, DETAIL_PIXEL_ERROR);
  if (level === null || (!withBakedNormals && bakedNormalsOf.has(mesh))) return mesh;
  return level.mesh;
}

/**
 * The shadow map's level of `mesh`, `texelsPerUnit` shadow-map texels to one of its units: the
 * coarsest within {@link DETAIL_PIXEL_ERROR} texels, or null for the full mesh (also while its
 * levels are being made; this starts none, a colour pass does). Any level will do, chosen by
 * its normals or not: the map keeps depth alone.
 */
export function shadowLevel(mesh: MeshData, texelsPerUnit: number): DetailLevel | null {
  const levels = levelsOf.get(mesh);
  if (levels === undefined || levels.length === 0 || !(texelsPerUnit > 0)) return null;
  // Errors are in the mesh's units: a sphere of radius 1 spans texelsPerUnit texels.
  return chooseDetailLevel(levels, texelsPerUnit, 1, DETAIL_PIXEL_ERROR);
}

/** What starts making the levels of an object made of parts (a GLTFModel), when it joins a scene. */
const partPreparers = new WeakMap<object, () => void>();

/**
 * Registers `prepare` as what `scene.add(object)` calls to start making the levels of the
 * parts `object` draws (it asks {@link detailLevels} for each), so that they are usually ready
 * before its first small image, as a MeshObject's are.
 */
export function prepareDetailPartsOnAdd(object: object, prepare: () => void): void {
  partPreparers.set(object, prepare);
}

/** Calls what {@link prepareDetailPartsOnAdd} registered for `object`, if anything. */
export function prepareDetailParts(object: object): void {
  partPreparers.get(object)?.();
}

/** Resolves once every mesh asked for so far has its levels or is known to have none (tests wait on it). */
export async function detailLevelsSettled(): Promise<void> {
  while (working || queue.length > 0) await new Promise((resolve) => setTimeout(resolve, 5));
}
