import { mat4, vec3, type ReadonlyVec4 } from 'gl-matrix';

/** Maps clip space -1..1 to texture space 0..1, for shadow-map lookups. */
/** Where the sun stands by default (the benchmark scene's light), seen from its target at the origin. */
export const DEFAULT_SUN_POSITION: readonly [number, number, number] = Object.freeze([3, 8, 4]);

const CLIP_TO_TEXTURE = mat4.fromValues(0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1);

/**
 * The scene's sun: a directional light at `position` aimed at `target`, with an orthographic
 * shadow frustum of half-size `extent` between `near` and `far` (the benchmark scene's light:
 * (3, 8, 4), extent 5). The frustum grows past those to hold the casters it is given, so a
 * model wider than it still casts its whole shadow; it never shrinks below them (a small scene
 * keeps the shadow's texel size, and its image).
 */
export class DirectionalLight {
  readonly position = vec3.fromValues(DEFAULT_SUN_POSITION[0], DEFAULT_SUN_POSITION[1], DEFAULT_SUN_POSITION[2]);
  readonly target = vec3.fromValues(0, 0, 0);
  extent = 5;
  near = 1;
  far = 20;
  /** Unit vector from the scene towards the light. */
  readonly direction = vec3.create();
  readonly viewProjection = mat4.create();
  /** World position to shadow-map texture coordinates and depth. */
  readonly shadowMatrix = mat4.create();
  private readonly view = mat4.create();
  private readonly projection = mat4.create();
  private static readonly UP = vec3.fromValues(0, 1, 0);

  /**
   * Puts the sun in unit direction `towards` from the target, at its current distance (so the
   * shadow frustum's near and far planes still enclose the scene).
   */
  setDirection(towards: ArrayLike<number>): void {
    const p = this.position;
    const t = this.target;
    const distance = Math.hypot(p[0] - t[0], p[1] - t[1], p[2] - t[2]);
    vec3.set(p, t[0] + towards[0] * distance, t[1] + towards[1] * distance, t[2] + towards[2] * distance);
  }

  /**
   * Rebuilds the matrices. `casters`, when given, is a world-space sphere (x, y, z, r) around
   * every shadow caster: the frustum is widened (about the target) and deepened to hold it.
   */
  update(casters?: ReadonlyVec4): void {
    vec3.subtract(this.direction, this.position, this.target);
    vec3.normalize(this.direction, this.direction);
    mat4.lookAt(this.view, this.position, this.target, DirectionalLight.UP);
    let e = this.extent;
    let near = this.near;
    let far = this.far;
    if (casters && casters[3] > 0) {
      // The sphere's centre in the light's view space (looking down -Z): its extent across and
      // its depth range.
      const v = this.view;
      const x = v[0] * casters[0] + v[4] * casters[1] + v[8] * casters[2] + v[12];
      const y = v[1] * casters[0] + v[5] * casters[1] + v[9] * casters[2] + v[13];
      const z = v[2] * casters[0] + v[6] * casters[1] + v[10] * casters[2] + v[14];
      const r = casters[3];
      e = Math.max(e, Math.abs(x) + r, Math.abs(y) + r);
      near = Math.min(near, -z - r);
      far = Math.max(far, -z + r);
    }
    mat4.orthoNO(this.projection, -e, e, -e, e, near, far);
    mat4.multiply(this.viewProjection, this.projection, this.view);
    mat4.multiply(this.shadowMatrix, CLIP_TO_TEXTURE, this.viewProjection);
  }
}
