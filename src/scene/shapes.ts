import { createBoxGeometry } from '../geometry/box.js';
import { meshDataFrom, type MeshArrays } from '../geometry/mesh-arrays.js';
import type { MeshData } from '../geometry/mesh-data.js';
import { createQuadGeometry } from '../geometry/quad.js';
import { createSphereGeometry } from '../geometry/sphere.js';
import { createTeapotGeometry } from '../geometry/teapot.js';
import { MeshObject, type MeshObjectOptions } from './mesh-object.js';

// The built-in scene objects: each is a MeshObject over one generated geometry.

let teapotGeometry: MeshData | null = null;
let coarseTeapotGeometry: MeshData | null = null;

/** Past this many sizes the shapes' geometry cache starts again (it only saves uploads and draws). */
const MAX_SHARED_SHAPES = 256;
const shapeGeometries = new Map<string, MeshData>();

/**
 * The geometry of a built-in shape of these dimensions, made once: boxes (spheres, quads) of one
 * size share one MeshData, so one GPU upload, and their draws can be gathered into one
 * instanced draw (RendererSettings.instancing).
 */
function sharedShape(key: string, create: () => MeshData): MeshData {
  let geometry = shapeGeometries.get(key);
  if (geometry === undefined) {
    if (shapeGeometries.size >= MAX_SHARED_SHAPES) shapeGeometries.clear();
    geometry = create();
    shapeGeometries.set(key, geometry);
  }
  return geometry;
}

/** The teapot's roughness unless its options say otherwise. */
export const TEAPOT_ROUGHNESS = 0.35;

/** The Utah teapot (Newell's patches, size 1: local y from -1 to 1), shared geometry. */
export class Teapot extends MeshObject {
  constructor(options: MeshObjectOptions = {}) {
    teapotGeometry ??= createTeapotGeometry(1, 8);
    // 992 triangles instead of 4,032, for small images (deep reflections): COARSE_BELOW_PIXEL_RADIUS.
    coarseTeapotGeometry ??= createTeapotGeometry(1, 4);
    // A warm, fairly glossy glaze unless the options say otherwise.
    super(teapotGeometry, { roughness: TEAPOT_ROUGHNESS, ...options }, coarseTeapotGeometry);
  }
}

/** An axis-aligned box of the given size, centred on its position. Boxes of one size share their geometry. */
export class Box extends MeshObject {
  constructor(options: MeshObjectOptions & { width?: number; height?: number; depth?: number } = {}) {
    const [width, height, depth] = [options.width ?? 1, options.height ?? 1, options.depth ?? 1];
    super(sharedShape(`box ${width} ${height} ${depth}`, () => createBoxGeometry(width, height, depth)), options);
  }
}

/** A UV sphere. Spheres of one radius and segment count share their geometry. */
export class Sphere extends MeshObject {
  constructor(options: MeshObjectOptions & { radius?: number; segments?: number } = {}) {
    const segments = options.segments ?? 24;
    const radius = options.radius ?? 0.5;
    super(sharedShape(`sphere ${radius} ${segments}`, () => createSphereGeometry(radius, segments, Math.max(3, Math.round(segments * 0.66)))), options);
  }
}

/** A flat rectangle in the XZ plane facing +Y (rotate it to face elsewhere). Quads of one size share their geometry. */
export class Quad extends MeshObject {
  constructor(options: MeshObjectOptions & { width?: number; height?: number } = {}) {
    const [width, height] = [options.width ?? 1, options.height ?? 1];
    super(sharedShape(`quad ${width} ${height}`, () => createQuadGeometry(width, height)), options);
  }
}

export type { MeshArrays } from '../geometry/mesh-arrays.js';

/**
 * Any indexed triangle mesh, e.g. from your own loader. The arrays are checked and copied:
 * indices that are not whole numbers below the vertex count (no wrapping to 16 bits),
 * non-finite positions and non-finite or zero normals are refused with a PlanarMirrorError;
 * other normals are normalised (geometry/mesh-arrays.ts).
 */
export class Mesh extends MeshObject {
  constructor(arrays: MeshArrays, options: MeshObjectOptions = {}) {
    super(meshDataFrom(arrays), options);
  }
}
