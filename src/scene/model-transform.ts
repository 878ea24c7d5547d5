import { mat4, quat, vec3 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';

/** The smallest scale drawn (a zero one set at run time is drawn at this). */
export const MIN_SCALE = 1e-6;

const rotationQuat = quat.create();
const safeScale = vec3.create();

/**
 * A scene object's position, rotation (radians, XYZ Euler: X, then Y, then Z) and scale, and
 * the matrix built from them (MeshObject's and GLTFModel's): rebuilt only when one of the nine numbers changed, so asking for it in
 * every pass allocates and computes nothing. `version` counts the rebuilds, for matrices derived
 * from it.
 */
export class ModelTransform {
  readonly position = vec3.create();
  readonly rotation = vec3.create();
  readonly scale = vec3.fromValues(1, 1, 1);
  /** Incremented on every rebuild of {@link matrix}. */
  version = 0;
  private readonly model = mat4.create();
  private readonly key = new Float64Array(9).fill(Number.NaN);

  /**
   * A zero scale set at run time (an animation through 0) is drawn as MIN_SCALE: the matrix
   * stays invertible, so the normal matrix is the flat object's limit, not undefined.
   *
   * @throws PlanarMirrorError when a value is not finite (refused, not guessed: the element
   *   skips the frame and reports it, once)
   */
  matrix(): mat4 {
    const key = this.key;
    const p = this.position;
    const r = this.rotation;
    const s = this.scale;
    if (
      key[0] === p[0] && key[1] === p[1] && key[2] === p[2] &&
      key[3] === r[0] && key[4] === r[1] && key[5] === r[2] &&
      key[6] === s[0] && key[7] === s[1] && key[8] === s[2]
    ) {
      return this.model;
    }
    for (let i = 0; i < 3; i++) {
      if (!Number.isFinite(p[i]) || !Number.isFinite(r[i]) || !Number.isFinite(s[i])) {
        throw new PlanarMirrorError(`a scene object's position (${Array.from(p).join(', ')}), rotation (${Array.from(r).join(', ')}) or scale (${Array.from(s).join(', ')}) is not finite`);
      }
    }
    key.set(p, 0);
    key.set(r, 3);
    key.set(s, 6);
    quat.fromEuler(rotationQuat, (r[0] * 180) / Math.PI, (r[1] * 180) / Math.PI, (r[2] * 180) / Math.PI);
    vec3.set(safeScale, s[0] === 0 ? MIN_SCALE : s[0], s[1] === 0 ? MIN_SCALE : s[1], s[2] === 0 ? MIN_SCALE : s[2]);
    mat4.fromRotationTranslationScale(this.model, rotationQuat, p, safeScale);
    this.version++;
    return this.model;
  }
}
