import { mat4, vec3 } from 'gl-matrix';
import { frustumCornerCos } from '../math/depth-range.js';

const DEG = Math.PI / 180;

/** The camera's vertical field of view unless set otherwise. */
export const DEFAULT_FOV_DEGREES = 45;

/**
 * A perspective camera orbiting a target: azimuth about +Y from +Z (degrees), elevation above
 * the XZ plane (degrees), distance (units). Matrices are recomputed by `update`; the
 * renderer then fits the depth range to the scene with `setDepthRange`.
 */
export class OrbitCamera {
  azimuth = 30;
  elevation = 25;
  distance = 9;
  readonly target = vec3.fromValues(0, 0.5, 0);
  /** Vertical field of view in degrees. */
  fov = DEFAULT_FOV_DEGREES;
  near = 0.1;
  far = 100;
  readonly position = vec3.create();
  /** The unit view direction, towards the target (eye space -z). */
  readonly forward = vec3.create();
  readonly view = mat4.create();
  readonly projection = mat4.create();
  private aspect = 1;
  private static readonly UP = vec3.fromValues(0, 1, 0);

  update(aspect: number): void {
    this.aspect = aspect;
    const a = this.azimuth * DEG;
    const e = Math.max(-89.9, Math.min(89.9, this.elevation)) * DEG;
    const t = this.target;
    vec3.set(
      this.position,
      t[0] + this.distance * Math.cos(e) * Math.sin(a),
      t[1] + this.distance * Math.sin(e),
      t[2] + this.distance * Math.cos(e) * Math.cos(a),
    );
    mat4.lookAt(this.view, this.position, t, OrbitCamera.UP);
    // The view matrix's third row is eye space +z in world space: the eye looks down -z.
    const v = this.view;
    vec3.set(this.forward, -v[2], -v[6], -v[10]);
    mat4.perspectiveNO(this.projection, this.fov * DEG, aspect, this.near, this.far);
  }

  /** Sets the near and far distances and rebuilds the projection (with the last aspect). */
  setDepthRange(near: number, far: number): void {
    this.near = near;
    this.far = far;
    mat4.perspectiveNO(this.projection, this.fov * DEG, this.aspect, near, far);
  }

  /** `frustumCornerCos` of this camera's projection. */
  cornerCos(): number {
    return frustumCornerCos(this.fov * DEG, this.aspect);
  }
}
