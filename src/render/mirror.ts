import { mat4, vec3, vec4, type ReadonlyVec3, type ReadonlyVec4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { GpuMesh } from '../gl/gpu-mesh.js';
import { mirrorQuadCorners } from '../math/mirror-quad.js';
import { normalizePlane } from '../math/plane.js';
import { reflectionMatrix } from '../math/reflection.js';
import { parseColor } from '../scene/color.js';
import type { LitMaterial } from '../scene/lit-program.js';

/** How geometry behind a mirror is kept out of its reflection. */
export type ClippingMode = 'oblique' | 'discard' | 'none';
export const CLIPPING_MODES: readonly ClippingMode[] = ['oblique', 'discard', 'none'];

/** Everything that describes one mirror; every field is optional when creating one. */
export interface MirrorOptions {
  /** Plane equation a, b, c, d (normal towards the reflecting side). Default (0, 1, 0, 0). */
  plane?: ReadonlyVec4 | readonly number[];
  /** Width and height in scene units. Default (8, 8). */
  size?: readonly [number, number];
  /** Opacity of the surface blended over the reflection, 0..1. Default 0.4. */
  alpha?: number;
  clipping?: ClippingMode;
  /** Direction of the quad's "up" edge; default world +Y (world -Z for floors and ceilings). */
  up?: ReadonlyVec3 | readonly number[] | null;
  /**
   * A point the quad is centred on, projected onto the plane (so one a little off it works);
   * null or absent: the plane's point nearest the origin.
   */
  center?: ReadonlyVec3 | readonly number[] | null;
  /** Opacity rises towards grazing angles (Schlick's approximation). Default false. */
  fresnel?: boolean;
  /** Surface colour, '#rrggbb'. Default '#9a9a9a'. */
  color?: string;
}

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

  constructor(options: MirrorOptions = {}) {
    this.material = {
      color: parseColor(options.color ?? '#9a9a9a'),
      opacity: 0.4,
      specular: vec3.fromValues(0.02, 0.02, 0.02),
      shininess: 80,
      fresnel: false,
      clipped: false,
    };
    this.set(options);
  }

  get alpha(): number {
    return this.material.opacity;
  }

  /** Applies any subset of options; values are assumed valid (the element validates them). */
  set(options: MirrorOptions): void {
    let shapeChanged = false;
    if (options.plane) {
      normalizePlane(this.plane, options.plane as ReadonlyVec4);
      shapeChanged = true;
    }
    if (options.size) {
      this.size[0] = options.size[0];
      this.size[1] = options.size[1];
      shapeChanged = true;
    }
    if (options.up !== undefined) {
      this.hasUpHint = options.up !== null;
      if (options.up) vec3.copy(this.up, options.up as ReadonlyVec3);
      shapeChanged = true;
    }
    if (options.center !== undefined) {
      this.hasCenter = options.center !== null;
      if (options.center) vec3.copy(this.center, options.center as ReadonlyVec3);
      shapeChanged = true;
    }
    if (options.alpha !== undefined) this.material.opacity = options.alpha;
    if (options.clipping) this.clipping = options.clipping;
    if (options.fresnel !== undefined) this.material.fresnel = options.fresnel;
    if (options.color) parseColor(options.color, this.material.color);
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
