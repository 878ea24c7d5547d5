import { vec4 } from 'gl-matrix';
import { boundingSphere } from '../geometry/bounding-sphere.js';
import { buildDetailLevels, canHaveDetailLevels, type DetailLevel, type Simplify } from '../geometry/detail-levels.js';
import type { MeshData } from '../geometry/mesh-data.js';

// The simpler levels of each MeshData, made once and shared by every object and element that
// draws it. Made off the frame: asked for when a MeshObject joins a scene (and by a draw that
// could use them), they are usually ready by its first small image; a draw before then gets the
// full mesh (always right: the levels only save work). The simplifier (meshoptimizer's, its wasm
// inside the module) is a chunk of its own, loaded on the first ask.

/** The answer for a mesh without levels, and for one whose levels are still being made. */
const NONE: readonly DetailLevel[] = [];
const levelsOf = new WeakMap<MeshData, readonly DetailLevel[]>();
const queue: MeshData[] = [];
const bounds = vec4.create();
let simplifier: Promise<Simplify | null> | null = null;
let working = false;

function loadSimplifier(): Promise<Simplify | null> {
  simplifier ??= import('meshoptimizer/simplifier')
    .then(async ({ MeshoptSimplifier }) => {
      await MeshoptSimplifier.ready;
      return MeshoptSimplifier.supported ? (MeshoptSimplifier.simplify as Simplify) : null;
    })
    // Without it (no WebAssembly), every mesh draws in full: correct, only dearer.
    .catch(() => null);
  return simplifier;
}

/** One mesh a task, so that a scene of many large meshes never holds the page for long. */
async function work(): Promise<void> {
  if (working) return;
  working = true;
  try {
    const simplify = await loadSimplifier();
    while (queue.length > 0) {
      const mesh = queue.shift()!;
      let levels: readonly DetailLevel[] = NONE;
      if (simplify !== null) {
        try {
          levels = buildDetailLevels(simplify, mesh, boundingSphere(bounds, mesh.positions)[3]);
        } catch {
          levels = NONE;
        }
      }
      levelsOf.set(mesh, levels);
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
  } finally {
    working = false;
  }
}

/**
 * The simpler levels of `mesh` (finest first), or an empty list while they are being made or
 * when it has none (too small, deformed, or no simplifier). The first call for a mesh starts
 * making them.
 */
export function detailLevels(mesh: MeshData): readonly DetailLevel[] {
  const known = levelsOf.get(mesh);
  if (known !== undefined) return known;
  if (!canHaveDetailLevels(mesh)) {
    levelsOf.set(mesh, NONE);
    return NONE;
  }
  levelsOf.set(mesh, NONE);
  queue.push(mesh);
  void work();
  return NONE;
}

/** Resolves once every mesh asked for so far has its levels or is known to have none (tests wait on it). */
export async function detailLevelsSettled(): Promise<void> {
  while (working || queue.length > 0) await new Promise((resolve) => setTimeout(resolve, 5));
}
