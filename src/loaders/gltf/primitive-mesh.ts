import type { Accessor, Primitive } from '@gltf-transform/core';
import { PlanarMirrorError } from '../../errors.js';
import { createIndexArray, normalizeNormals, type MeshData, type MorphTarget } from '../../geometry/mesh-data.js';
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
  const skin = skinAttributes(primitive, where, vertexCount);
  const morphTargets = morphTargetsOf(primitive, where, vertexCount, normal !== null, tangents !== null);
  if (normal === null) {
    return unweldFlat({ positions, uvs: uv0, uvs1: uv1, colors, skin, morphTargets }, triangles);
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
    ...(skin && skin),
    ...(morphTargets && { morphTargets }),
  };
}

/**
 * JOINTS_0 / WEIGHTS_0 (and JOINTS_1 / WEIGHTS_1 where both are present): joints as 16-bit
 * indices, weights as floats (normalized integers mapped to 0..1) rescaled so each vertex's sum
 * over both sets is 1 (glTF asks files for that; a sum of 0 keeps the vertex on joint 0).
 */
function skinAttributes(primitive: Primitive, where: string, vertexCount: number): { joints: Uint16Array; weights: Float32Array; joints1?: Uint16Array; weights1?: Float32Array } | null {
  const joints = primitive.getAttribute('JOINTS_0');
  const weights = primitive.getAttribute('WEIGHTS_0');
  if (joints === null || weights === null) return null;
  const read = (accessor: Accessor, semantic: string): Uint16Array => {
    if (accessor.getCount() !== vertexCount || accessor.getElementSize() !== 4) throw new PlanarMirrorError(`${where}: ${semantic} must be VEC4 with one item per vertex (${vertexCount})`);
    const array = accessor.getArray() as ComponentArray;
    if (array instanceof Float32Array) throw new PlanarMirrorError(`${where}: ${semantic} must be unsigned bytes or shorts, glTF's joint indices`);
    return Uint16Array.from(array);
  };
  const set0 = { joints: read(joints, 'JOINTS_0'), weights: floats(weights, 'WEIGHTS_0', where, vertexCount, 4) };
  const joints1 = primitive.getAttribute('JOINTS_1');
  const weights1 = primitive.getAttribute('WEIGHTS_1');
  const set1 = joints1 && weights1 ? { joints1: read(joints1, 'JOINTS_1'), weights1: floats(weights1, 'WEIGHTS_1', where, vertexCount, 4) } : null;
  for (let v = 0; v < vertexCount; v++) {
    let sum = 0;
    for (let k = 0; k < 4; k++) sum += set0.weights[4 * v + k] + (set1 ? set1.weights1[4 * v + k] : 0);
    if (sum > 0 && Math.abs(sum - 1) > 1e-6) {
      for (let k = 0; k < 4; k++) {
        set0.weights[4 * v + k] /= sum;
        if (set1) set1.weights1[4 * v + k] /= sum;
      }
    } else if (!(sum > 0)) {
      set0.weights.fill(0, 4 * v, 4 * v + 4);
      set0.weights[4 * v] = 1;
      set0.joints[4 * v] = 0;
    }
  }
  return set1 ? { ...set0, ...set1 } : set0;
}

/**
 * The primitive's morph targets: POSITION deltas (a target without them moves nothing: zeros),
 * and NORMAL and TANGENT deltas when every target has them and the mesh has what they change.
 */
function morphTargetsOf(primitive: Primitive, where: string, vertexCount: number, hasNormals: boolean, hasTangents: boolean): MorphTarget[] | null {
  const targets = primitive.listTargets();
  if (targets.length === 0) return null;
  const every = (semantic: string) => targets.every((target) => target.getAttribute(semantic) !== null);
  const normals = hasNormals && every('NORMAL');
  const tangents = hasTangents && every('TANGENT');
  return targets.map((target, t) => {
    const delta = (semantic: string): Float32Array => {
      const accessor = target.getAttribute(semantic);
      return accessor === null ? new Float32Array(vertexCount * 3) : floats(accessor, `target ${t} ${semantic}`, where, vertexCount, 3);
    };
    return {
      positions: delta('POSITION'),
      ...(normals && { normals: delta('NORMAL') }),
      ...(tangents && { tangents: delta('TANGENT') }),
    };
  });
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
