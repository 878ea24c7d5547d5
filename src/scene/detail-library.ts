import { buildDetailLevels, canHaveDetailLevels, type DetailLevel, type Simplify } from '../geometry/detail-levels.js';
import type { MeshData } from '../geometry/mesh-data.js';

// The simpler levels of each MeshData, made once and shared by every object and element that
// draws it. Made off the frame: the first draw that could use them asks, and gets the full mesh
// until they are ready (drawing it is always right; the levels only save work). The simplifier
// (meshoptimizer's, its wasm inside the module) is a chunk of its own, loaded on that first ask.

const NONE: readonly DetailLevel[] = [];
const PENDING: readonly DetailLevel[] = [];
const levelsOf = new WeakMap<MeshData, readonly DetailLevel[]>();
const queue: { mesh: MeshData; radius: number }[] = [];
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
      const { mesh, radius } = queue.shift()!;
      let levels = NONE;
      if (simplify !== null) {
        try {
          levels = buildDetailLevels(simplify, mesh, radius);
        } catch {
          levels = NONE;
        }
      }
      levelsOf.set(mesh, levels.length > 0 ? levels : NONE);
      await new Promise((resolve) => setTimeout(resolve, 0));
    }
  } finally {
    working = false;
  }
}

/**
 * The simpler levels of `mesh` (finest first; `radius` its bounding radius), or an empty list
 * while they are being made or when it has none (too small, deformed, or no simplifier). The
 * first call for a mesh starts making them.
 */
export function detailLevels(mesh: MeshData, radius: number): readonly DetailLevel[] {
  const known = levelsOf.get(mesh);
  if (known !== undefined) return known;
  if (!canHaveDetailLevels(mesh)) {
    levelsOf.set(mesh, NONE);
    return NONE;
  }
  levelsOf.set(mesh, PENDING);
  queue.push({ mesh, radius });
  void work();
  return PENDING;
}
