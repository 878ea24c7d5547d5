import { createBoxGeometry } from '../geometry/box.js';
import type { MeshData } from '../geometry/mesh-data.js';
import { computeSmoothNormals } from '../geometry/mesh-data.js';
import { createQuadGeometry } from '../geometry/quad.js';
import { createSphereGeometry } from '../geometry/sphere.js';
import { createTeapotGeometry } from '../geometry/teapot.js';
import { PlanarMirrorError } from '../errors.js';
import { MeshObject, type MeshObjectOptions } from './mesh-object.js';

// The built-in scene objects: each is a MeshObject over one generated geometry.

let teapotGeometry: MeshData | null = null;
let coarseTeapotGeometry: MeshData | null = null;

/** The Utah teapot (Newell's patches, size 1: local y from -1 to 1), shared geometry. */
export class Teapot extends MeshObject {
  constructor(options: MeshObjectOptions = {}) {
    teapotGeometry ??= createTeapotGeometry(1, 8);
    // 992 triangles instead of 4,032, for small images (deep reflections): COARSE_BELOW_PIXEL_RADIUS.
    coarseTeapotGeometry ??= createTeapotGeometry(1, 4);
    super(teapotGeometry, options, coarseTeapotGeometry);
  }
}

/** An axis-aligned box of the given size, centred on its position. */
export class Box extends MeshObject {
  constructor(options: MeshObjectOptions & { width?: number; height?: number; depth?: number } = {}) {
    super(createBoxGeometry(options.width ?? 1, options.height ?? 1, options.depth ?? 1), options);
  }
}

/** A UV sphere. */
export class Sphere extends MeshObject {
  constructor(options: MeshObjectOptions & { radius?: number; segments?: number } = {}) {
    const segments = options.segments ?? 24;
    super(createSphereGeometry(options.radius ?? 0.5, segments, Math.max(3, Math.round(segments * 0.66))), options);
  }
}

/** A flat rectangle in the XZ plane facing +Y (rotate it to face elsewhere). */
export class Quad extends MeshObject {
  constructor(options: MeshObjectOptions & { width?: number; height?: number } = {}) {
    super(createQuadGeometry(options.width ?? 1, options.height ?? 1), options);
  }
}

/** Triangles from typed arrays: positions (xyz), optional normals (computed when absent), indices. */
export interface MeshArrays {
  positions: Float32Array | readonly number[];
  normals?: Float32Array | readonly number[];
  indices: Uint16Array | Uint32Array | readonly number[];
}

/** Any indexed triangle mesh, e.g. from your own loader. */
export class Mesh extends MeshObject {
  constructor(arrays: MeshArrays, options: MeshObjectOptions = {}) {
    super(meshDataFrom(arrays), options);
  }
}

function meshDataFrom(arrays: MeshArrays): MeshData {
  const positions = Float32Array.from(arrays.positions);
  if (positions.length === 0 || positions.length % 3 !== 0) {
    throw new PlanarMirrorError(`Mesh positions must be xyz triples, got ${positions.length} numbers`);
  }
  const vertexCount = positions.length / 3;
  const indices = vertexCount > 0xffff ? Uint32Array.from(arrays.indices) : Uint16Array.from(arrays.indices);
  if (indices.length === 0 || indices.length % 3 !== 0) {
    throw new PlanarMirrorError(`Mesh indices must be triangles (a multiple of 3), got ${indices.length}`);
  }
  for (let i = 0; i < indices.length; i++) {
    if (indices[i] >= vertexCount || !Number.isInteger(Number(arrays.indices[i])) || Number(arrays.indices[i]) < 0) {
      throw new PlanarMirrorError(`Mesh index ${String(arrays.indices[i])} at ${i} is not a vertex (0..${vertexCount - 1})`);
    }
  }
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) throw new PlanarMirrorError(`Mesh position ${i} is ${positions[i]}, not finite`);
  }
  let normals: Float32Array;
  if (arrays.normals) {
    normals = Float32Array.from(arrays.normals);
    if (normals.length !== positions.length) {
      throw new PlanarMirrorError(`Mesh normals (${normals.length}) must match positions (${positions.length})`);
    }
  } else {
    normals = computeSmoothNormals(positions, indices);
  }
  return { positions, normals, indices };
}
