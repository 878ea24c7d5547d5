import type { ReadonlyVec3, ReadonlyVec4, vec3, vec4 } from 'gl-matrix';
import { parseChoice, parseDirection, parseNumberInRange, parseSwitch, parseVector3 } from '../text/attribute-parsers.js';
import { describeValue, listValueText, numberValueText, stringValueText, switchValueText } from '../text/value-text.js';
import { ERROR_PREFIX, PlanarMirrorError } from '../errors.js';
import { quoteText } from '../text/quote-text.js';
import { parsePlane } from '../text/plane-text.js';
import { parseSize } from '../text/size-text.js';
import { parseColor } from '../scene/color.js';
import type { MeshArrays } from '../geometry/mesh-arrays.js';
import { MIRROR_SHAPES, type MirrorShape } from '../geometry/mirror-shape.js';
import { checkPlanarMesh, type PlanarMesh } from '../geometry/planar-mesh.js';
import { checkPolygon } from '../geometry/polygon-outline.js';
import { parsePoints, pointsValueText } from '../text/points-text.js';

/** How geometry behind a mirror is kept out of its reflection. */
export type ClippingMode = 'oblique' | 'discard' | 'none';
export const CLIPPING_MODES: readonly ClippingMode[] = ['oblique', 'discard', 'none'];

export { MIRROR_SHAPES, type MirrorShape } from '../geometry/mirror-shape.js';

/**
 * Everything that describes one mirror; every field is optional. Each takes its typed value or
 * the text its attribute takes (`plane: '1 0 0 4'`, `fresnel: 'off'`, `alpha: '0.3'`), checked by
 * the attribute's own parser; `null` restores the default (for `up` and `center`: no hint).
 */
export interface MirrorOptions {
  /** Plane equation a, b, c, d (normal towards the reflecting side). Default (0, 1, 0, 0). */
  plane?: ReadonlyVec4 | readonly number[] | string | null;
  /** Width and height in scene units, each > 0. Default (8, 8). */
  size?: readonly [number, number] | readonly number[] | string | null;
  /** Opacity of the surface blended over the reflection, 0..1. Default 0.4. */
  alpha?: number | string | null;
  /** 'oblique', 'discard' or 'none'. Default 'oblique'. */
  clipping?: ClippingMode | string | null;
  /** Direction of the quad's "up" edge; default world +Y (world -Z for floors and ceilings). */
  up?: ReadonlyVec3 | readonly number[] | string | null;
  /**
   * A point the quad is centred on, projected onto the plane (so one a little off it works);
   * null or absent: the plane's point nearest the origin.
   */
  center?: ReadonlyVec3 | readonly number[] | string | null;
  /** Opacity rises towards grazing angles (Schlick's approximation): a boolean or on/off. Default false. */
  fresnel?: boolean | string | null;
  /**
   * How rough the mirror is, 0..1: 0 a perfect mirror; above 0 the reflection is blurred by a
   * cone of rays that widens with roughness, so it is sharp where an object touches the
   * mirror and softer the farther the reflected point is from it (glossy-blur.ts). Default 0.
   */
  roughness?: number | string | null;
  /** Surface colour, '#rgb', '#rrggbb' or [r, g, b] in 0..1 (sRGB). Default '#9a9a9a'. */
  color?: string | readonly [number, number, number] | null;
  /**
   * The outline: 'rectangle' (`size`), 'ellipse' (inscribed in `size`) or 'polygon' (`points`).
   * Default 'rectangle'.
   */
  shape?: MirrorShape | string | null;
  /**
   * A polygon's corners in the mirror's own frame (x along its right edge, y along `up`, from
   * its centre): 'x y, x y, …', [[x, y], …] or [x0, y0, x1, y1, …]; 3 to 1024 corners, either
   * winding, not crossing itself. Used when `shape` is 'polygon'; null: the `size` rectangle.
   */
  points?: string | readonly (readonly [number, number])[] | readonly number[] | null;
  /**
   * Script only: any flat mesh, in world space, as `Mesh` takes it (`{ positions, indices }`),
   * instead of `shape`. Its plane is its own (the side its triangles wind counter-clockwise
   * from reflects), so `plane` is not given with it; every vertex must be within 1e-4 of the
   * mesh's extent of that plane (MESH_PLANARITY_TOLERANCE). null: back to `shape` (on the
   * mesh's plane).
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

/**
 * Defaults, as attribute text: the floor y = 0, 8 x 8, 40% opaque, oblique clipping; no up or
 * centre hint (null: world up, centred on the plane's point nearest the origin).
 */
export const MIRROR_DEFAULTS: Readonly<Record<MirrorOptionName, string | null>> = Object.freeze({
  plane: '0 1 0 0',
  size: '8 8',
  alpha: '0.4',
  clipping: 'oblique',
  up: null,
  center: null,
  fresnel: 'off',
  roughness: '0',
  color: '#9a9a9a',
  shape: 'rectangle',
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

/** Parses one option into `out`; null gives the default. */
function resolveOne(out: ResolvedMirrorOptions, name: MirrorOptionName, value: unknown): void {
  const text = (given: string | null) => given ?? MIRROR_DEFAULTS[name];
  switch (name) {
    case 'plane': {
      const given = text(listValueText(value, 4, name)) ?? '';
      const plane = parsePlane(given);
      // R holds 2d (TECHNIQUE.md stage 1): past 1.7e38 it is Infinity in float32.
      if (!Number.isFinite(Math.fround(2 * plane[3]))) {
        throw new PlanarMirrorError(`plane ${describeValue(given)}: its distance from the origin (${plane[3]}) overflows the reflection matrix (float32)`);
      }
      out.plane = plane;
      return;
    }
    case 'size':
      out.size = parseSize(text(listValueText(value, 2, name)) ?? '');
      return;
    case 'alpha':
      out.alpha = parseNumberInRange(text(numberValueText(value, name)) ?? '', name, 0, 1);
      return;
    case 'clipping':
      out.clipping = parseChoice(text(stringValueText(value, name)) ?? '', name, CLIPPING_MODES);
      return;
    case 'up': {
      const given = listValueText(value, 3, name);
      out.up = given === null ? null : parseDirection(given, name);
      return;
    }
    case 'center': {
      const given = listValueText(value, 3, name);
      out.center = given === null ? null : parseVector3(given, name);
      return;
    }
    case 'fresnel':
      out.fresnel = parseSwitch(text(switchValueText(value, name)) ?? '', name);
      return;
    case 'roughness':
      out.roughness = parseNumberInRange(text(numberValueText(value, name)) ?? '', name, 0, 1);
      return;
    case 'color':
      if (value !== null && typeof value !== 'string' && !Array.isArray(value)) {
        throw new PlanarMirrorError(`color must be '#rrggbb' or [r, g, b], got ${describeValue(value)}`);
      }
      out.color = parseColor(value ?? MIRROR_DEFAULTS.color ?? '');
      return;
    case 'shape':
      out.shape = parseChoice(text(stringValueText(value, name)) ?? '', name, MIRROR_SHAPES);
      return;
    case 'points': {
      const given = pointsValueText(value, name);
      if (given === null) {
        out.points = null;
        return;
      }
      const points = parsePoints(given);
      out.points = { given: points, outline: checkPolygon(points, `points ${quoteText(given, 80)}`) };
      return;
    }
    case 'mesh':
      if (value !== null && (typeof value !== 'object' || Array.isArray(value))) {
        throw new PlanarMirrorError(`mesh must be { positions, indices } (as Mesh takes), got ${describeValue(value)}`);
      }
      out.mesh = value === null ? null : checkPlanarMesh(value as MeshArrays, 'mesh');
      return;
  }
}
