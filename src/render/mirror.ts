import { mat4, vec3, vec4, type ReadonlyVec3 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import type { MeshData } from '../geometry/mesh-data.js';
import { ellipseOutline, ellipseSegments, outlineBounds, outlineIndices, placeOutline, rectangleOutline, type MirrorShape } from '../geometry/mirror-shape.js';
import type { PlanarMesh } from '../geometry/planar-mesh.js';
import { mirrorBasis } from '../math/mirror-quad.js';
import { reflectionMatrix } from '../math/reflection.js';
import { parseColor } from '../text/css-color.js';
import type { MeshMaterial } from '../scene/material.js';
import { MIRROR_DEFAULTS, resolveMirrorOptions, type ClippingMode, type MirrorOptions, type ResolvedMirrorOptions } from './mirror-options.js';

export { CLIPPING_MODES, MIRROR_SHAPES, type ClippingMode, type MirrorOptions, type MirrorShape } from './mirror-options.js';

/** A mirror's surface: lit like a mesh, blended over its reflection with `opacity` (alpha). */
export interface MirrorMaterial extends MeshMaterial {
  readonly color: vec3;
  opacity: number;
  /** Opacity rises towards grazing angles (Schlick). */
  fresnel: boolean;
}

/** What a mirror's outline is: one of the `shape` option's, or a script's planar mesh. */
export type MirrorSurfaceKind = MirrorShape | 'mesh';

/** The segments an ellipse is drawn with before a frame has measured it on screen. */
const FIRST_ELLIPSE_SEGMENTS = 64;

const bounds = new Float64Array(4);
const offset = vec3.create();

/**
 * One planar mirror: an outline on a plane (a rectangle, an ellipse, a polygon or a flat mesh),
 * its reflection matrix and its surface. Derived data (R, the bounding corners, the surface
 * mesh) is rebuilt only when the shape changes; an ellipse's segment count follows its size on
 * screen (`updateDetail`).
 */
export class Mirror {
  readonly plane = vec4.fromValues(MIRROR_DEFAULTS.plane[0], MIRROR_DEFAULTS.plane[1], MIRROR_DEFAULTS.plane[2], MIRROR_DEFAULTS.plane[3]);
  readonly size = new Float32Array(MIRROR_DEFAULTS.size);
  readonly up = vec3.create();
  hasUpHint = false;
  /** The centre as given (off the plane, perhaps); used only when `hasCenter`. */
  readonly center = vec3.create();
  hasCenter = false;
  clipping: ClippingMode = MIRROR_DEFAULTS.clipping;
  /**
   * The reflection's roughness, 0..1 (the `roughness` option): 0 a perfect mirror, drawn as
   * before; above 0 the renderer blurs the reflection in the mirror's pixels (glossy-pass.ts).
   */
  roughness = MIRROR_DEFAULTS.roughness;
  readonly reflection = mat4.create();
  /**
   * Four corners, xyz each, counter-clockwise seen from the reflecting side: the rectangle for
   * `rectangle`, the bounding rectangle of the outline otherwise (in the mirror's right / up
   * frame), which culling, the screen rectangle and the depth range use (conservative).
   */
  readonly corners = new Float32Array(12);
  readonly material: MirrorMaterial;
  /** The mirror's frame: the centre on the plane, the right and up directions (mirrorBasis). */
  private readonly frameCenter = vec3.create();
  private readonly frameRight = vec3.create();
  private readonly frameUp = vec3.create();
  private shapeValue: MirrorShape = MIRROR_DEFAULTS.shape;
  private pointsGiven: Float64Array | null = null;
  private outline: Float64Array | null = null;
  private planarMesh: PlanarMesh | null = null;
  private shaped = false;
  private surface: MeshData | null = null;
  private segments = FIRST_ELLIPSE_SEGMENTS;
  /** An ellipse's surfaces by segment count, kept until the shape changes. */
  private readonly ellipses = new Map<number, MeshData>();

  /**
   * @param where what made it, named first in messages ('new Mirror', 'addMirror')
   * @throws PlanarMirrorError on a bad option, as `set`
   */
  constructor(options: MirrorOptions = {}, where = 'new Mirror') {
    this.material = {
      color: parseColor(MIRROR_DEFAULTS.color),
      opacity: MIRROR_DEFAULTS.alpha,
      // The surface is a diffuse film over the reflection (the lit shader leaves out its
      // specular: the reflection pass is the mirror's specular); these are for custom use.
      metalness: 0,
      roughness: 1,
      emissive: vec3.create(),
      fresnel: MIRROR_DEFAULTS.fresnel,
    };
    this.apply(resolveMirrorOptions(options, where));
  }

  get alpha(): number {
    return this.material.opacity;
  }

  /** The outline drawn: the `shape` option's, or 'mesh' while a mesh is set. */
  get shape(): MirrorSurfaceKind {
    return this.planarMesh ? 'mesh' : this.shapeValue;
  }

  /** The polygon's corners as given (x, y in the mirror's frame), or null when none were. */
  get points(): [number, number][] | null {
    const p = this.pointsGiven;
    if (!p) return null;
    const out: [number, number][] = [];
    for (let i = 0; i < p.length; i += 2) out.push([p[i], p[i + 1]]);
    return out;
  }

  /**
   * Changes any subset of the options. Every option is checked first (typed values: numbers,
   * vectors, words, booleans; a colour may be any CSS colour); one bad value throws and changes
   * nothing. `null` restores an option's default. While a mesh is the
   * shape, `plane` and `shape` are refused (the mesh is both): set `mesh: null` first.
   *
   * @throws PlanarMirrorError naming the option, the value and what is allowed
   */
  set(options: MirrorOptions): void {
    const resolved = resolveMirrorOptions(options, 'Mirror.set');
    if (this.planarMesh && resolved.mesh === undefined) {
      for (const name of ['plane', 'shape'] as const) {
        if (resolved[name] !== undefined) {
          throw new PlanarMirrorError(`Mirror.set: ${name}: this mirror is a mesh, which gives its ${name}; set mesh: null first, or give a new mesh`);
        }
      }
    }
    this.apply(resolved);
  }

  /** Applies options that resolveMirrorOptions checked (it cannot fail); see `applyMirrorOptions`. */
  private apply(options: ResolvedMirrorOptions): void {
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
    if (options.shape) {
      this.shapeValue = options.shape;
      shapeChanged = true;
    }
    if (options.points !== undefined) {
      this.pointsGiven = options.points?.given ?? null;
      this.outline = options.points?.outline ?? null;
      shapeChanged = true;
    }
    if (options.mesh !== undefined) {
      this.planarMesh = options.mesh;
      // The mesh's plane stays the mirror's when the mesh is taken away (mesh: null).
      if (options.mesh) vec4.copy(this.plane, options.mesh.plane);
      shapeChanged = true;
    }
    if (options.alpha !== undefined) this.material.opacity = options.alpha;
    if (options.clipping) this.clipping = options.clipping;
    if (options.fresnel !== undefined) this.material.fresnel = options.fresnel;
    if (options.roughness !== undefined) this.roughness = options.roughness;
    if (options.color) vec3.copy(this.material.color, options.color);
    if (shapeChanged || !this.shaped) {
      reflectionMatrix(this.reflection, this.plane);
      this.reshape();
      this.shaped = true;
      this.surface = null;
      this.ellipses.clear();
    }
  }

  /** The frame and the bounding corners of the current outline. */
  private reshape(): void {
    const mesh = this.planarMesh;
    // A mesh is placed already: the frame (about the plane's point nearest the origin) only
    // measures its bounds.
    mirrorBasis(this.frameCenter, this.frameRight, this.frameUp, this.plane, this.hasUpHint ? this.up : undefined, this.hasCenter && !mesh ? this.center : undefined);
    if (mesh) {
      meshBounds(bounds, mesh.data.positions, this.frameCenter, this.frameRight, this.frameUp);
    } else if (this.shapeValue === 'polygon' && this.outline) {
      outlineBounds(bounds, this.outline);
    } else {
      bounds[0] = -this.size[0] / 2;
      bounds[1] = -this.size[1] / 2;
      bounds[2] = this.size[0] / 2;
      bounds[3] = this.size[1] / 2;
    }
    for (let corner = 0; corner < 4; corner++) {
      // bottom-left, bottom-right, top-right, top-left: counter-clockwise from the reflecting side
      const x = corner === 1 || corner === 2 ? bounds[2] : bounds[0];
      const y = corner >= 2 ? bounds[3] : bounds[1];
      for (let axis = 0; axis < 3; axis++) {
        this.corners[3 * corner + axis] = this.frameCenter[axis] + x * this.frameRight[axis] + y * this.frameUp[axis];
      }
    }
  }

  /**
   * Fits an ellipse's segment count to the largest it can appear this frame
   * (`ellipseSegments`): `eye` is the camera, `pixelsPerUnit` the pixels one scene unit
   * spans at distance 1 (projection[5] · height / 2). Reflections never bring the mirror
   * closer: an image's distance is a path through mirrors, at least the straight one. The
   * nearest point of the bounding rectangle stands for the mirror. Other shapes: nothing to do.
   * Allocates only the first time a count is used.
   */
  updateDetail(eye: ReadonlyVec3, pixelsPerUnit: number): void {
    if (this.planarMesh || this.shapeValue !== 'ellipse') return;
    vec3.subtract(offset, eye, this.frameCenter);
    const u = Math.abs(vec3.dot(offset, this.frameRight)) - this.size[0] / 2;
    const v = Math.abs(vec3.dot(offset, this.frameUp)) - this.size[1] / 2;
    const h = this.plane[0] * eye[0] + this.plane[1] * eye[1] + this.plane[2] * eye[2] + this.plane[3];
    const distance = Math.hypot(Math.max(u, 0), Math.max(v, 0), h);
    const segments = ellipseSegments(Math.max(this.size[0], this.size[1]) / 2, pixelsPerUnit / distance);
    if (segments === this.segments) return;
    this.segments = segments;
    this.surface = this.ellipses.get(segments) ?? null;
  }

  /**
   * The surface as triangles (the outline on the plane, every normal the plane's,
   * counter-clockwise seen from the reflecting side), drawn by the mask, the depth reset, the
   * surface and the panel passes: a new object after each change of shape (or of an ellipse's
   * segment count), so the GPU cache, keyed by it, uploads the new one.
   */
  get surfaceData(): MeshData {
    if (this.surface) return this.surface;
    if (this.planarMesh) {
      this.surface = this.planarMesh.data;
      return this.surface;
    }
    let outline: Float64Array;
    let convex = true;
    if (this.shapeValue === 'ellipse') {
      outline = ellipseOutline(this.size[0], this.size[1], this.segments);
    } else if (this.shapeValue === 'polygon' && this.outline) {
      outline = this.outline;
      convex = false;
    } else {
      outline = rectangleOutline(this.size[0], this.size[1]);
    }
    const normal = vec3.fromValues(this.plane[0], this.plane[1], this.plane[2]);
    this.surface = placeOutline(outline, outlineIndices(outline, convex), this.frameCenter, this.frameRight, this.frameUp, normal);
    if (this.shapeValue === 'ellipse') this.ellipses.set(this.segments, this.surface);
    return this.surface;
  }
}

/** The bounds `[minX, minY, maxX, maxY]` of world positions in the frame (center, right, up). */
function meshBounds(out: Float64Array, positions: Float32Array, center: ReadonlyVec3, right: ReadonlyVec3, up: ReadonlyVec3): void {
  out[0] = out[1] = Infinity;
  out[2] = out[3] = -Infinity;
  for (let i = 0; i < positions.length; i += 3) {
    const dx = positions[i] - center[0];
    const dy = positions[i + 1] - center[1];
    const dz = positions[i + 2] - center[2];
    const x = dx * right[0] + dy * right[1] + dz * right[2];
    const y = dx * up[0] + dy * up[1] + dz * up[2];
    out[0] = Math.min(out[0], x);
    out[1] = Math.min(out[1], y);
    out[2] = Math.max(out[2], x);
    out[3] = Math.max(out[3], y);
  }
}

/**
 * Applies options that resolveMirrorOptions checked to `mirror`: for the elements, which check
 * attribute text and script options themselves and name their own caller in errors. (A module
 * function, so Mirror's public surface keeps only {@link Mirror.set}.)
 */
export function applyMirrorOptions(mirror: Mirror, options: ResolvedMirrorOptions): void {
  // The one caller allowed past `private`: TypeScript permits the bracket form for this.
  mirror['apply'](options);
}
