import { vec4 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import { MAX_MIRROR_SIZE } from '../limits.js';
import { meshDataFrom, type MeshArrays } from './mesh-arrays.js';
import type { MeshData } from './mesh-data.js';

/**
 * How far a mirror mesh's vertex may lie off its plane, as a fraction of the mesh's extent (the
 * diagonal of its bounding box): 1e-4, 0.8 mm on an 8 m mirror, far below a pixel at any view
 * that shows the whole mirror, and well above float32's rounding (6e-8) of meshes exported flat.
 */
export const MESH_PLANARITY_TOLERANCE = 1e-4;

/** A mirror mesh after its check: the geometry drawn (every normal the plane's) and its plane. */
export interface PlanarMesh {
  readonly data: MeshData;
  /** Normalised; the normal points to the side its triangles wind counter-clockwise from. */
  readonly plane: vec4;
}

/**
 * Checks a mirror's mesh (world-space triangles, as {@link meshDataFrom} takes them: its rules
 * for positions and indices hold) and finds its plane: the normal is the area-weighted sum of
 * the triangles' normals (Newell's method, exact for a planar mesh), through the mean of its
 * vertices; the reflecting side is the one its triangles wind counter-clockwise seen from, as
 * for every mesh here. Given normals are ignored: a mirror's are its plane's.
 *
 * @throws PlanarMirrorError naming `what` when the mesh has no area, is larger than
 *   MAX_MIRROR_SIZE, has a vertex further than {@link MESH_PLANARITY_TOLERANCE} × its extent
 *   off that plane (naming the vertex, its distance and the tolerance), or has a triangle wound
 *   the other way (which the passes would cull: the mirror would have a hole)
 */
export function checkPlanarMesh(arrays: MeshArrays, what = 'mesh'): PlanarMesh {
  let mesh: MeshData;
  try {
    mesh = meshDataFrom(arrays);
  } catch (error) {
    if (!(error instanceof PlanarMirrorError)) throw error;
    throw new PlanarMirrorError(`${what}: ${error.message.replace(/^planar-mirror: (Mesh )?/, '')}`);
  }
  const p = mesh.positions;
  const indices = mesh.indices;
  const min = [Infinity, Infinity, Infinity];
  const max = [-Infinity, -Infinity, -Infinity];
  const mean = [0, 0, 0];
  const vertexCount = p.length / 3;
  for (let i = 0; i < p.length; i += 3) {
    for (let k = 0; k < 3; k++) {
      min[k] = Math.min(min[k], p[i + k]);
      max[k] = Math.max(max[k], p[i + k]);
      mean[k] += p[i + k] / vertexCount;
    }
  }
  const sides = [max[0] - min[0], max[1] - min[1], max[2] - min[2]];
  const extent = Math.hypot(sides[0], sides[1], sides[2]);
  if (Math.max(sides[0], sides[1], sides[2]) > MAX_MIRROR_SIZE) {
    throw new PlanarMirrorError(`${what}: the mesh is ${Math.max(...sides)} across, larger than ${MAX_MIRROR_SIZE} (the largest mirror drawn right in float32)`);
  }
  // Newell's normal, in double precision: the sum of the triangles' (b - a) × (c - a).
  const normal = [0, 0, 0];
  const face = [0, 0, 0];
  for (let t = 0; t < indices.length; t += 3) {
    triangleNormal(face, p, indices[t], indices[t + 1], indices[t + 2]);
    for (let k = 0; k < 3; k++) normal[k] += face[k];
  }
  const length = Math.hypot(normal[0], normal[1], normal[2]);
  if (!(length > 1e-12 * extent * extent)) {
    throw new PlanarMirrorError(`${what}: the mesh has no area (or its triangles wind both ways and cancel out)`);
  }
  for (let k = 0; k < 3; k++) normal[k] /= length;
  const d = -(normal[0] * mean[0] + normal[1] * mean[1] + normal[2] * mean[2]);
  const tolerance = MESH_PLANARITY_TOLERANCE * extent;
  for (let i = 0; i < vertexCount; i++) {
    const off = normal[0] * p[3 * i] + normal[1] * p[3 * i + 1] + normal[2] * p[3 * i + 2] + d;
    if (Math.abs(off) > tolerance) {
      throw new PlanarMirrorError(
        `${what}: vertex ${i} (${p[3 * i]}, ${p[3 * i + 1]}, ${p[3 * i + 2]}) is ${Math.abs(off).toPrecision(3)} off the plane of the mesh; ` +
          `a mirror mesh must be flat, every vertex within ${tolerance.toPrecision(3)} of one plane (${MESH_PLANARITY_TOLERANCE} of its extent, ${extent.toPrecision(3)})`,
      );
    }
  }
  for (let t = 0; t < indices.length; t += 3) {
    triangleNormal(face, p, indices[t], indices[t + 1], indices[t + 2]);
    const area2 = Math.hypot(face[0], face[1], face[2]);
    const facing = face[0] * normal[0] + face[1] * normal[1] + face[2] * normal[2];
    if (area2 > 1e-12 * extent * extent && facing < 0) {
      throw new PlanarMirrorError(
        `${what}: triangle ${t / 3} winds the other way from the rest; every triangle of a mirror must be counter-clockwise seen from its reflecting side`,
      );
    }
  }
  const normals = new Float32Array(p.length);
  for (let i = 0; i < p.length; i += 3) normals.set(normal, i);
  return { data: { positions: p, normals, indices }, plane: vec4.fromValues(normal[0], normal[1], normal[2], d) };
}

function triangleNormal(out: number[], p: Float32Array, a: number, b: number, c: number): void {
  const abx = p[3 * b] - p[3 * a];
  const aby = p[3 * b + 1] - p[3 * a + 1];
  const abz = p[3 * b + 2] - p[3 * a + 2];
  const acx = p[3 * c] - p[3 * a];
  const acy = p[3 * c + 1] - p[3 * a + 1];
  const acz = p[3 * c + 2] - p[3 * a + 2];
  out[0] = aby * acz - abz * acy;
  out[1] = abz * acx - abx * acz;
  out[2] = abx * acy - aby * acx;
}
