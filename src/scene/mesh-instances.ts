import { vec4 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import { maxStretch } from '../geometry/bounding-sphere.js';

/** The most copies one {@link MeshInstances} holds (a 64 MB matrix buffer). */
export const MAX_INSTANCES = 1_000_000;

/**
 * Copies of one mesh drawn in one call per pass ({@link DrawContext.drawMesh}): a matrix per copy
 * (16 numbers, column-major) taking the mesh into the space the draw's model matrix takes on
 * from. The GPU copy is made on first use and uploaded again when {@link MeshInstances.version}
 * moved (bump it after changing `matrices`, and call {@link MeshInstances.updateBounds} when the
 * copies moved apart).
 */
export class MeshInstances {
  /** Bump after changing the matrices. */
  version = 0;
  /** How many copies: `matrices.length / 16`. */
  readonly count: number;
  /**
   * A sphere (x, y, z, r) holding every copy of a mesh whose own sphere is `meshSphere`, in the
   * space of the matrices (set by {@link MeshInstances.updateBounds}).
   */
  readonly bounds = vec4.create();

  /**
   * @throws PlanarMirrorError when `matrices` is not 16 finite numbers a copy, or holds more
   *   than MAX_INSTANCES copies
   */
  constructor(readonly matrices: Float32Array) {
    if (!(matrices instanceof Float32Array) || matrices.length % 16 !== 0) {
      throw new PlanarMirrorError(`instance matrices must be a Float32Array of 16 numbers a copy (got ${matrices instanceof Float32Array ? `${matrices.length} numbers` : typeof matrices})`);
    }
    this.count = matrices.length / 16;
    if (this.count > MAX_INSTANCES) throw new PlanarMirrorError(`${this.count} instances is over the limit of ${MAX_INSTANCES}`);
    for (let i = 0; i < matrices.length; i++) {
      if (!Number.isFinite(matrices[i])) throw new PlanarMirrorError(`instance ${Math.floor(i / 16)}'s matrix has a number that is not finite (${matrices[i]})`);
    }
  }

  /**
   * Recomputes {@link MeshInstances.bounds} for a mesh whose bounding sphere is `meshSphere`: each copy's
   * sphere (its centre moved, its radius stretched as the matrix stretches), and a sphere
   * around their box.
   */
  updateBounds(meshSphere: Readonly<vec4>): void {
    const m = this.matrices;
    let minX = Infinity, minY = Infinity, minZ = Infinity;
    let maxX = -Infinity, maxY = -Infinity, maxZ = -Infinity;
    const [sx, sy, sz, sr] = meshSphere;
    for (let k = 0; k < m.length; k += 16) {
      const x = m[k] * sx + m[k + 4] * sy + m[k + 8] * sz + m[k + 12];
      const y = m[k + 1] * sx + m[k + 5] * sy + m[k + 9] * sz + m[k + 13];
      const z = m[k + 2] * sx + m[k + 6] * sy + m[k + 10] * sz + m[k + 14];
      const r = sr * maxStretch(m, k);
      minX = Math.min(minX, x - r);
      maxX = Math.max(maxX, x + r);
      minY = Math.min(minY, y - r);
      maxY = Math.max(maxY, y + r);
      minZ = Math.min(minZ, z - r);
      maxZ = Math.max(maxZ, z + r);
    }
    if (this.count === 0) {
      vec4.set(this.bounds, 0, 0, 0, 0);
      return;
    }
    vec4.set(this.bounds, (minX + maxX) / 2, (minY + maxY) / 2, (minZ + maxZ) / 2, Math.hypot(maxX - minX, maxY - minY, maxZ - minZ) / 2);
  }
}
