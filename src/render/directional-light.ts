import { mat4, vec3 } from 'gl-matrix';

/** Maps clip space -1..1 to texture space 0..1, for shadow-map lookups. */
/** Where the sun stands by default (the benchmark scene's light), seen from its target at the origin. */
export const DEFAULT_SUN_POSITION: readonly [number, number, number] = Object.freeze([3, 8, 4]);

const CLIP_TO_TEXTURE = mat4.fromValues(0.5, 0, 0, 0, 0, 0.5, 0, 0, 0, 0, 0.5, 0, 0.5, 0.5, 0.5, 1);

/**
 * The scene's sun: a directional light at `position` aimed at `target`, with an orthographic
 * shadow frustum of half-size `extent` (the benchmark scene's light: (3, 8, 4), extent 4).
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

  update(): void {
    vec3.subtract(this.direction, this.position, this.target);
    vec3.normalize(this.direction, this.direction);
    mat4.lookAt(this.view, this.position, this.target, DirectionalLight.UP);
    const e = this.extent;
    mat4.orthoNO(this.projection, -e, e, -e, e, this.near, this.far);
    mat4.multiply(this.viewProjection, this.projection, this.view);
    mat4.multiply(this.shadowMatrix, CLIP_TO_TEXTURE, this.viewProjection);
  }
}
