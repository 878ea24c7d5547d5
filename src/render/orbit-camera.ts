import { mat4, vec3 } from 'gl-matrix';

const DEG = Math.PI / 180;

/**
 * A perspective camera orbiting a target: azimuth about +Y from +Z (degrees), elevation above
 * the XZ plane (degrees), distance (units). Matrices are recomputed by {@link update}.
 */
export class OrbitCamera {
  azimuth = 30;
  elevation = 25;
  distance = 9;
  readonly target = vec3.fromValues(0, 0.5, 0);
  /** Vertical field of view in degrees. */
  fov = 45;
  near = 0.1;
  far = 100;
  readonly position = vec3.create();
  readonly view = mat4.create();
  readonly projection = mat4.create();
  private static readonly UP = vec3.fromValues(0, 1, 0);

  update(aspect: number): void {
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
    mat4.perspectiveNO(this.projection, this.fov * DEG, aspect, this.near, this.far);
  }
}
