import type { Accessor, Primitive } from '@gltf-transform/core';
import { PlanarMirrorError } from '../../errors.js';
import { createIndexArray, normalizeNormals, type MeshData } from '../../geometry/mesh-data.js';
import { toFloat32, toLinearRGBA, type ComponentArray } from './accessor-arrays.js';
import { unweldFlat } from './flat-normals.js';
import { isTriangleMode, sequentialIndices, toTriangleList } from './triangle-lists.js';

/**
 * A glTF primitive as drawable triangles: positions (KHR_mesh_quantization's integers and
 * normalized integers as floats), normals (the file's, normalised; without them the triangles
 * are unwelded and get flat normals, as glTF says), texture coordinates 0 and 1, tangents,
 * COLOR_0 as linear RGBA, and a triangle list (strips and fans converted; 8-bit indices widened;
 * a primitive without indices numbered in order). Returns null for primitives without triangles
 * (points, lines) or without vertices.
 *
 * @throws PlanarMirrorError (with `where`) for an index that names no vertex, a non-finite
 *   position, or attributes of different lengths (the model's totals are checked before: gltf-totals.ts)
 */
export function primitiveToMesh(primitive: Primitive, where: string): MeshData | null {
  if (!isTriangleMode(primitive.getMode())) return null;
  const position = primitive.getAttribute('POSITION');
  if (position === null || position.getCount() === 0) return null;
  const vertexCount = position.getCount();
  const positions = floats(position, 'POSITION', where, vertexCount, 3);
  for (let i = 0; i < positions.length; i++) {
    if (!Number.isFinite(positions[i])) {
      throw new PlanarMirrorError(`${where}: POSITION of vertex ${Math.floor(i / 3)} is not finite (${positions[i]})`);
    }
  }
  const indexAccessor = primitive.getIndices();
  const sequence = indexAccessor === null ? sequentialIndices(vertexCount) : (indexAccessor.getArray() ?? new Uint32Array(0));
  for (let i = 0; i < sequence.length; i++) {
    if (sequence[i] >= vertexCount) {
      throw new PlanarMirrorError(`${where}: index ${sequence[i]} (at ${i}) names no vertex (there are ${vertexCount})`);
    }
  }
  const triangles = toTriangleList(primitive.getMode(), sequence, where);
  if (triangles.length === 0) return null;
  const normal = primitive.getAttribute('NORMAL');
  const uv0 = optionalFloats(primitive, 'TEXCOORD_0', where, vertexCount, 2);
  const uv1 = optionalFloats(primitive, 'TEXCOORD_1', where, vertexCount, 2);
  const tangents = normal === null ? null : optionalFloats(primitive, 'TANGENT', where, vertexCount, 4);
  const colors = vertexColors(primitive.getAttribute('COLOR_0'), where, vertexCount);
  if (normal === null) {
    return unweldFlat({ positions, uvs: uv0, uvs1: uv1, colors }, triangles);
  }
  const normals = floats(normal, 'NORMAL', where, vertexCount, 3);
  normalizeNormals(normals);
  const indices = createIndexArray(vertexCount, triangles.length);
  indices.set(triangles);
  return {
    positions,
    normals,
    indices,
    ...(uv0 && { uvs: uv0 }),
    ...(uv1 && { uvs1: uv1 }),
    ...(tangents && { tangents }),
    ...(colors && { colors }),
  };
}

function floats(accessor: Accessor, semantic: string, where: string, vertexCount: number, itemSize: number): Float32Array {
  if (accessor.getCount() !== vertexCount) {
    throw new PlanarMirrorError(`${where}: ${semantic} has ${accessor.getCount()} elements, POSITION ${vertexCount}`);
  }
  if (accessor.getElementSize() !== itemSize) {
    throw new PlanarMirrorError(`${where}: ${semantic} is ${accessor.getType()}, glTF requires ${itemSize} components`);
  }
  return toFloat32(accessor.getArray() as ComponentArray, accessor.getNormalized());
}

function optionalFloats(primitive: Primitive, semantic: string, where: string, vertexCount: number, itemSize: number): Float32Array | null {
  const accessor = primitive.getAttribute(semantic);
  return accessor === null ? null : floats(accessor, semantic, where, vertexCount, itemSize);
}

function vertexColors(accessor: Accessor | null, where: string, vertexCount: number): Float32Array | null {
  if (accessor === null) return null;
  const size = accessor.getElementSize();
  if (accessor.getCount() !== vertexCount || (size !== 3 && size !== 4)) {
    throw new PlanarMirrorError(`${where}: COLOR_0 must be VEC3 or VEC4 with one colour per vertex (${vertexCount})`);
  }
  return toLinearRGBA(accessor.getArray() as ComponentArray, accessor.getNormalized(), size);
}
