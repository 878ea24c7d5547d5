import { mat4, vec3, vec4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { GpuMesh } from '../gl/gpu-mesh.js';
import { mirrorQuadCorners } from '../math/mirror-quad.js';
import { reflectionMatrix } from '../math/reflection.js';
import { parseColor } from '../scene/color.js';
import type { LitMaterial } from '../scene/lit-program.js';
import { resolveMirrorOptions, type ClippingMode, type MirrorOptions, type ResolvedMirrorOptions } from './mirror-options.js';

export { CLIPPING_MODES, type ClippingMode, type MirrorOptions } from './mirror-options.js';

/**
 * One planar mirror: a rectangle on a plane, its reflection matrix and its surface. Derived
 * data (R, the corners, the quad on the GPU) is rebuilt only when the shape changes.
 */
export class Mirror {
  readonly plane = vec4.fromValues(0, 1, 0, 0);
  readonly size = new Float32Array([8, 8]);
  readonly up = vec3.create();
  hasUpHint = false;
  /** The centre as given (off the plane, perhaps); used only when {@link hasCenter}. */
  readonly center = vec3.create();
  hasCenter = false;
  clipping: ClippingMode = 'oblique';
  readonly reflection = mat4.create();
  /** Four corners, xyz each, counter-clockwise seen from the reflecting side. */
  readonly corners = new Float32Array(12);
  readonly material: LitMaterial & { color: vec3; opacity: number; fresnel: boolean };
  private readonly meshes = new Map<GLDevice, GpuMesh>();
  private shapeVersion = 0;
  private readonly meshVersions = new Map<GLDevice, number>();

  /**
   * @throws PlanarMirrorError on a bad option, as {@link set}
   */
  constructor(options: MirrorOptions = {}) {
    this.material = {
      color: parseColor('#9a9a9a'),
      opacity: 0.4,
      specular: vec3.fromValues(0.02, 0.02, 0.02),
      shininess: 80,
      fresnel: false,
      clipped: true,
    };
    this.apply(resolveMirrorOptions(options, 'new Mirror'));
  }

  get alpha(): number {
    return this.material.opacity;
  }

  /**
   * Changes any subset of the options. Every option is checked first, with the rules of its
   * attribute (strings are read as the attribute reads them: `plane: '1 0 0 4'`); one bad
   * value throws and changes nothing. `null` restores an option's default.
   *
   * @throws PlanarMirrorError naming the option, the value and what is allowed
   */
  set(options: MirrorOptions): void {
    this.apply(resolveMirrorOptions(options, 'Mirror.set'));
  }

  /**
   * Applies options that {@link resolveMirrorOptions} checked (it cannot fail).
   * @internal
   */
  apply(options: ResolvedMirrorOptions): void {
    let shapeChanged = false;
    if (options.plane) {
      vec4.copy(this.plane, options.plane);
      shapeChanged = true;
    }
    if (options.size) {
      this.size[0] = options.size[0];
      this.size[1] = options.size[1];
      shapeChanged = true;
    }
    if (options.up !== undefined) {
      this.hasUpHint = options.up !== null;
      if (options.up) vec3.copy(this.up, options.up);
      shapeChanged = true;
    }
    if (options.center !== undefined) {
      this.hasCenter = options.center !== null;
      if (options.center) vec3.copy(this.center, options.center);
      shapeChanged = true;
    }
    if (options.alpha !== undefined) this.material.opacity = options.alpha;
    if (options.clipping) this.clipping = options.clipping;
    if (options.fresnel !== undefined) this.material.fresnel = options.fresnel;
    if (options.color) vec3.copy(this.material.color, options.color);
    if (shapeChanged || this.shapeVersion === 0) {
      reflectionMatrix(this.reflection, this.plane);
      mirrorQuadCorners(
        this.corners,
        this.plane,
        this.size[0],
        this.size[1],
        this.hasUpHint ? this.up : undefined,
        this.hasCenter ? this.center : undefined,
      );
      this.shapeVersion++;
    }
  }

  /** The quad on the GPU of `device`, rebuilt after a change of shape. */
  quad(device: GLDevice): GpuMesh {
    let mesh = this.meshes.get(device);
    if (mesh && this.meshVersions.get(device) === this.shapeVersion) return mesh;
    mesh?.dispose();
    const n = this.plane;
    const normals = new Float32Array(12);
    for (let i = 0; i < 12; i += 3) normals.set([n[0], n[1], n[2]], i);
    mesh = new GpuMesh(device, { positions: this.corners.slice(), normals, indices: new Uint16Array([0, 1, 2, 0, 2, 3]) });
    this.meshes.set(device, mesh);
    this.meshVersions.set(device, this.shapeVersion);
    return mesh;
  }

  releaseGPU(device: GLDevice): void {
    this.meshes.get(device)?.dispose();
    this.meshes.delete(device);
    this.meshVersions.delete(device);
  }
}
