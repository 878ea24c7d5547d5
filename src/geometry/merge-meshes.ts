import { mat3, type ReadonlyMat4 } from 'gl-matrix';
import { createIndexArray, type MeshData } from './mesh-data.js';

/** One mesh placed in the world: what {@link mergeMeshes} bakes into the merged arrays. */
export interface PlacedMesh {
  readonly mesh: MeshData;
  readonly model: ReadonlyMat4;
}

const normalMatrix = mat3.create();

/**
 * The placed meshes as one mesh in world space (static batching): what the lit vertex shader
 * would compute for each under its model matrix, done once on the CPU. Positions go through
 * the matrix, normals through its inverse transpose (renormalised), tangents' xyz through its
 * 3 x 3 (w kept: the shader forms the bitangent from the turned vectors), the uv sets and
 * colours are copied; the triangles keep their winding, except under a matrix that mirrors
 * (negative determinant), where each is turned over, as a draw with that matrix turns the
 * winding (the renderer's rule, glTF's and three.js's). The optional arrays are kept only when every mesh has them
 * (callers group by that). Skinning and morph data are dropped: a placed mesh is drawn as its
 * arrays stand.
 */
export function mergeMeshes(parts: readonly PlacedMesh[]): MeshData {
  let vertices = 0;
  let indexCount = 0;
  let uvs = parts.length > 0, uvs1 = uvs, tangents = uvs, colors = uvs;
  for (const { mesh } of parts) {
    vertices += mesh.positions.length / 3;
    indexCount += mesh.indices.length;
    uvs &&= mesh.uvs !== undefined;
    uvs1 &&= mesh.uvs1 !== undefined;
    tangents &&= mesh.tangents !== undefined;
    colors &&= mesh.colors !== undefined;
  }
  const out = {
    positions: new Float32Array(vertices * 3),
    normals: new Float32Array(vertices * 3),
    indices: createIndexArray(vertices, indexCount),
    uvs: uvs ? new Float32Array(vertices * 2) : undefined,
    uvs1: uvs1 ? new Float32Array(vertices * 2) : undefined,
    tangents: tangents ? new Float32Array(vertices * 4) : undefined,
    colors: colors ? new Float32Array(vertices * 4) : undefined,
  };
  let base = 0;
  let at = 0;
  for (const { mesh, model: m } of parts) {
    const count = mesh.positions.length / 3;
    const p = mesh.positions, n = mesh.normals;
    mat3.normalFromMat4(normalMatrix, m as Parameters<typeof mat3.normalFromMat4>[1]);
    const nm = normalMatrix;
    for (let v = 0; v < count; v++) {
      const x = p[3 * v], y = p[3 * v + 1], z = p[3 * v + 2];
      const o = 3 * (base + v);
      out.positions[o] = m[0] * x + m[4] * y + m[8] * z + m[12];
      out.positions[o + 1] = m[1] * x + m[5] * y + m[9] * z + m[13];
      out.positions[o + 2] = m[2] * x + m[6] * y + m[10] * z + m[14];
      const nx = n[3 * v], ny = n[3 * v + 1], nz = n[3 * v + 2];
      const wx = nm[0] * nx + nm[3] * ny + nm[6] * nz;
      const wy = nm[1] * nx + nm[4] * ny + nm[7] * nz;
      const wz = nm[2] * nx + nm[5] * ny + nm[8] * nz;
      const length = Math.hypot(wx, wy, wz) || 1;
      out.normals[o] = wx / length;
      out.normals[o + 1] = wy / length;
      out.normals[o + 2] = wz / length;
    }
    if (out.uvs) out.uvs.set(mesh.uvs!.subarray(0, count * 2), base * 2);
    if (out.uvs1) out.uvs1.set(mesh.uvs1!.subarray(0, count * 2), base * 2);
    if (out.colors) out.colors.set(mesh.colors!.subarray(0, count * 4), base * 4);
    if (out.tangents) {
      const t = mesh.tangents!;
      for (let v = 0; v < count; v++) {
        const x = t[4 * v], y = t[4 * v + 1], z = t[4 * v + 2];
        const tx = m[0] * x + m[4] * y + m[8] * z;
        const ty = m[1] * x + m[5] * y + m[9] * z;
        const tz = m[2] * x + m[6] * y + m[10] * z;
        const length = Math.hypot(tx, ty, tz) || 1;
        const o = 4 * (base + v);
        out.tangents[o] = tx / length;
        out.tangents[o + 1] = ty / length;
        out.tangents[o + 2] = tz / length;
        out.tangents[o + 3] = t[4 * v + 3];
      }
    }
    const indices = mesh.indices;
    if (mat3.determinant(nm) < 0) {
      // Baked by a mirroring matrix: the triangles turn over, as the draw with the matrix turns its winding.
      for (let i = 0; i < indices.length; i += 3) {
        out.indices[at++] = base + indices[i];
        out.indices[at++] = base + indices[i + 2];
        out.indices[at++] = base + indices[i + 1];
      }
    } else {
      for (let i = 0; i < indices.length; i++) out.indices[at++] = base + indices[i];
    }
    base += count;
  }
  const merged: { -readonly [K in keyof MeshData]: MeshData[K] } = { positions: out.positions, normals: out.normals, indices: out.indices };
  if (out.uvs) merged.uvs = out.uvs;
  if (out.uvs1) merged.uvs1 = out.uvs1;
  if (out.tangents) merged.tangents = out.tangents;
  if (out.colors) merged.colors = out.colors;
  return merged;
}
