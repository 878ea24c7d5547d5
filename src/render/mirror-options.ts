import { vec3, vec4 } from 'gl-matrix';
import { ERROR_PREFIX, PlanarMirrorError } from '../errors.js';
import type { MeshArrays } from '../geometry/mesh-arrays.js';
import { MIRROR_SHAPES, type MirrorShape } from '../geometry/mirror-shape.js';
import { checkPlanarMesh, type PlanarMesh } from '../geometry/planar-mesh.js';
import { checkPolygon } from '../geometry/polygon-outline.js';
import { MAX_MIRROR_SIZE } from '../limits.js';
import { MIN_NORMAL_LENGTH, normalizeComponents } from '../math/plane.js';
import { parseColor, type ColorValue } from '../text/css-color.js';
import { checkBoolean, checkChoice, checkList, checkNumber, checkPointList, type PointList } from '../text/typed-checks.js';
import { MAX_POLYGON_POINTS } from '../text/points-text.js';
import { describeValue } from '../text/value-text.js';

/** How geometry behind a mirror is kept out of its reflection. */
export type ClippingMode = 'oblique' | 'discard' | 'none';
export const CLIPPING_MODES: readonly ClippingMode[] = ['oblique', 'discard', 'none'];

export { MIRROR_SHAPES, type MirrorShape } from '../geometry/mirror-shape.js';

/**
 * Everything that describes one mirror; every field is optional and typed: numbers, vectors,
 * words and booleans (attribute text is the element's to read, not the mirror's). `null`
 * restores the default (for `up` and `center`: no hint).
 */
export interface MirrorOptions {
  /** Plane equation a, b, c, d (normal towards the reflecting side; normalised when set). Default (0, 1, 0, 0). */
  plane?: readonly number[] | null;
  /** Width and height in scene units, each above 0 and at most `MAX_MIRROR_SIZE`. Default (8, 8). */
  size?: readonly number[] | null;
  /** Opacity of the surface blended over the reflection, 0..1. Default 0.4. */
  alpha?: number | null;
  /** 'oblique', 'discard' or 'none'. Default 'oblique'. */
  clipping?: ClippingMode | null;
  /** Direction of the quad's "up" edge (not zero); default world +Y (world -Z for floors and ceilings). */
  up?: readonly number[] | null;
  /**
   * A point the quad is centred on, projected onto the plane (so one a little off it works);
   * null or absent: the plane's point nearest the origin.
   */
  center?: readonly number[] | null;
  /** Opacity rises towards grazing angles (Schlick's approximation). Default false. */
  fresnel?: boolean | null;
  /**
   * How rough the mirror is, 0..1: 0 a perfect mirror; above 0 the reflection is blurred by a
   * cone of rays that widens with roughness, so it is sharp where an object touches the
   * mirror and softer the farther the reflected point is from it (glossy-blur.ts). Default 0.
   */
  roughness?: number | null;
  /** Surface colour: a CSS colour ('#9a9a9a', 'rgb(…)') or [r, g, b] in 0..1 (sRGB). Default '#9a9a9a'. */
  color?: ColorValue | null;
  /**
   * The outline: 'rectangle' (`size`), 'ellipse' (inscribed in `size`) or 'polygon' (`points`).
   * Default 'rectangle'.
   */
  shape?: MirrorShape | null;
  /**
   * A polygon's corners in the mirror's own frame (x along its right edge, y along `up`, from
   * its centre): [[x, y], …] or [x0, y0, x1, y1, …]; 3 to 1024 corners, each within half of
   * `MAX_MIRROR_SIZE` of the centre, either winding, not crossing itself. Used when
   * `shape` is 'polygon'; null: the `size` rectangle.
   */
  points?: PointList | null;
  /**
   * Any flat mesh, in world space, as `Mesh` takes it (`{ positions, indices }`), instead of
   * `shape`. Its plane is its own (the side its triangles wind counter-clockwise from
   * reflects), so `plane` is not given with it; every vertex must be within 1e-4 of the mesh's
   * extent of that plane (MESH_PLANARITY_TOLERANCE). null: back to `shape` (on the mesh's plane).
   */
  mesh?: MeshArrays | null;
}

export type MirrorOptionName = keyof MirrorOptions;
export const MIRROR_OPTION_NAMES: readonly MirrorOptionName[] = [
  'plane',
  'size',
  'alpha',
  'clipping',
  'up',
  'center',
  'fresnel',
  'roughness',
  'color',
  'shape',
  'points',
  'mesh',
];

/** The ranges of the numeric options, inclusive. */
export const MIRROR_RANGES = Object.freeze({
  alpha: Object.freeze([0, 1] as const),
  roughness: Object.freeze([0, 1] as const),
});

/**
 * The defaults: the floor y = 0, 8 x 8, 40% opaque, oblique clipping, a perfect mirror of a
 * neutral grey; no up or centre hint (null: world up, centred on the plane's point nearest the
 * origin); a rectangle.
 */
export const MIRROR_DEFAULTS = Object.freeze({
  plane: Object.freeze([0, 1, 0, 0]) as readonly number[],
  size: Object.freeze([8, 8]) as readonly number[],
  alpha: 0.4 as number,
  clipping: 'oblique' as ClippingMode,
  up: null,
  center: null,
  fresnel: false as boolean,
  roughness: 0 as number,
  color: '#9a9a9a',
  shape: 'rectangle' as MirrorShape,
  points: null,
  mesh: null,
});

/** Options after validation: typed, normalised (the plane), ready to apply without a check. */
export interface ResolvedMirrorOptions {
  plane?: vec4;
  size?: [number, number];
  alpha?: number;
  clipping?: ClippingMode;
  up?: vec3 | null;
  center?: vec3 | null;
  fresnel?: boolean;
  roughness?: number;
  /** Linear RGB. */
  color?: vec3;
  shape?: MirrorShape;
  /** The corners as given (flat x, y) and the outline drawn (checked: simple, counter-clockwise); null: none. */
  points?: { given: Float64Array; outline: Float64Array } | null;
  /** null: no mesh (the shape is `shape`'s). */
  mesh?: PlanarMesh | null;
}

/**
 * Validates every option of `options` before anything is applied (so a bad one changes
 * nothing), with the attribute parsers' rules. Unknown option names are refused too: a typo
 * would otherwise be ignored in silence.
 *
 * @param where what was called, named first in messages (e.g. 'addMirror'); none for attributes
 * @throws PlanarMirrorError naming the option, the value and what is allowed
 */
export function resolveMirrorOptions(options: unknown, where?: string): ResolvedMirrorOptions {
  try {
    return resolve(options);
  } catch (error) {
    if (!where || !(error instanceof PlanarMirrorError)) throw error;
    throw new PlanarMirrorError(`${where}: ${error.message.slice(ERROR_PREFIX.length).trimStart()}`);
  }
}

function resolve(options: unknown): ResolvedMirrorOptions {
  if (typeof options !== 'object' || options === null || Array.isArray(options)) {
    throw new PlanarMirrorError(
      `mirror options must be an object such as { plane: [0, 1, 0, 0], size: [8, 8] }, got ${describeValue(options)}`,
    );
  }
  const record = options as Record<string, unknown>;
  for (const key of Object.keys(record)) {
    if (!(MIRROR_OPTION_NAMES as readonly string[]).includes(key)) {
      throw new PlanarMirrorError(`${JSON.stringify(key)} is not a mirror option (allowed: ${MIRROR_OPTION_NAMES.join(', ')})`);
    }
  }
  const out: ResolvedMirrorOptions = {};
  for (const name of MIRROR_OPTION_NAMES) {
    const value = record[name];
    if (value !== undefined) resolveOne(out, name, value);
  }
  if (out.mesh) {
    // A mesh is a shape and a plane at once: giving either beside it says two things.
    for (const other of ['plane', 'shape'] as const) {
      if (out[other] !== undefined) {
        throw new PlanarMirrorError(`mesh and ${other} were both given: a mesh mirror's ${other === 'plane' ? 'plane is its mesh\'s' : 'shape is its mesh'} (give one of them)`);
      }
    }
  }
  return out;
}

/** Checks one option into `out`; null gives the default. */
function resolveOne(out: ResolvedMirrorOptions, name: MirrorOptionName, given: unknown): void {
  const value = given === null && name !== 'up' && name !== 'center' && name !== 'points' && name !== 'mesh' ? MIRROR_DEFAULTS[name] : given;
  switch (name) {
    case 'plane':
      out.plane = checkPlane(value);
      return;
    case 'size':
      out.size = checkSize(value);
      return;
    case 'alpha':
      out.alpha = checkNumber(value, name, MIRROR_RANGES.alpha[0], MIRROR_RANGES.alpha[1]);
      return;
    case 'clipping':
      out.clipping = checkChoice(value, name, CLIPPING_MODES);
      return;
    case 'up': {
      if (value === null) {
        out.up = null;
        return;
      }
      const up = checkFloat32Vector(value, name);
      if (Math.hypot(up[0], up[1], up[2]) < 1e-8) throw new PlanarMirrorError(`up ${describeValue(value)} must not be the zero vector`);
      out.up = up;
      return;
    }
    case 'center':
      out.center = value === null ? null : checkFloat32Vector(value, name);
      return;
    case 'fresnel':
      out.fresnel = checkBoolean(value, name);
      return;
    case 'roughness':
      out.roughness = checkNumber(value, name, MIRROR_RANGES.roughness[0], MIRROR_RANGES.roughness[1]);
      return;
    case 'color':
      out.color = parseColor(value as ColorValue, name);
      return;
    case 'shape':
      out.shape = checkChoice(value, name, MIRROR_SHAPES);
      return;
    case 'points':
      out.points = value === null ? null : checkPoints(value);
      return;
    case 'mesh':
      if (value !== null && (typeof value !== 'object' || Array.isArray(value))) {
        throw new PlanarMirrorError(`mesh must be { positions, indices } (as Mesh takes), got ${describeValue(value)}`);
      }
      out.mesh = value === null ? null : checkPlanarMesh(value as MeshArrays, 'mesh');
      return;
  }
}

/** Scratch for a plane being normalised (float64, before it is stored in float32). */
const scratch = new Float64Array(4);

/** Four numbers whose normal is not (near) zero, normalised; the offset must survive the reflection matrix in float32. */
function checkPlane(value: unknown): vec4 {
  const [a, b, c, d] = checkList(value, 4, 'plane');
  const length = normalizeComponents(scratch, a, b, c, d);
  if (!(length >= MIN_NORMAL_LENGTH)) {
    throw new PlanarMirrorError(`plane ${describeValue(value)}: the normal (${a}, ${b}, ${c}) has length ${length}; it must be at least ${MIN_NORMAL_LENGTH} (e.g. [0, 1, 0, 0] is the floor y = 0)`);
  }
  // R holds 2d (TECHNIQUE.md stage 1): past 1.7e38 it is Infinity in float32.
  if (!Number.isFinite(Math.fround(2 * scratch[3]))) {
    throw new PlanarMirrorError(`plane ${describeValue(value)}: its distance from the origin (${scratch[3]}) overflows the reflection matrix (float32)`);
  }
  return vec4.fromValues(scratch[0], scratch[1], scratch[2], scratch[3]);
}

/** Width and height, each positive in float32 (as the GPU sees it: 5e-324 is 0) and at most MAX_MIRROR_SIZE. */
function checkSize(value: unknown): [number, number] {
  const [width, height] = checkList(value, 2, 'size');
  const sides = [['width', width], ['height', height]] as const;
  for (const [which, v] of sides) {
    if (!(Math.fround(v) > 0)) throw new PlanarMirrorError(`size ${describeValue(value)}: ${which} ${v} must be a positive number (e.g. [8, 8])`);
  }
  for (const [which, v] of sides) {
    if (v > MAX_MIRROR_SIZE) throw new PlanarMirrorError(`size ${describeValue(value)}: ${which} ${v} is larger than ${MAX_MIRROR_SIZE} (the largest mirror drawn right in float32)`);
  }
  return [width, height];
}

/** Three numbers, each within float32's range (the GPU's). */
function checkFloat32Vector(value: unknown, name: string): vec3 {
  const [x, y, z] = checkList(value, 3, name);
  if (![x, y, z].every((v) => Number.isFinite(Math.fround(v)))) {
    throw new PlanarMirrorError(`${name} ${describeValue(value)}: each number must be within ±3.4e38 (float32)`);
  }
  return vec3.fromValues(x, y, z);
}

/** A polygon of 3 to MAX_POLYGON_POINTS corners, each within half of MAX_MIRROR_SIZE of the centre, simple (checkPolygon). */
function checkPoints(value: unknown): { given: Float64Array; outline: Float64Array } {
  const given = checkPointList(value, 'points', MAX_POLYGON_POINTS);
  const count = given.length / 2;
  if (count < 3) throw new PlanarMirrorError(`points ${describeValue(value)} has ${count} point${count === 1 ? '' : 's'}: from 3 to ${MAX_POLYGON_POINTS} are allowed`);
  const limit = MAX_MIRROR_SIZE / 2;
  for (let i = 0; i < count; i++) {
    if (Math.abs(given[2 * i]) > limit || Math.abs(given[2 * i + 1]) > limit) {
      throw new PlanarMirrorError(`points: point ${i + 1} (${given[2 * i]} ${given[2 * i + 1]}) is more than ${limit} from the centre (the largest mirror is ${MAX_MIRROR_SIZE} across)`);
    }
  }
  return { given, outline: checkPolygon(given, `points ${describeValue(value)}`) };
}
