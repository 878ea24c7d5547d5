import { expect } from 'vitest';
import type { MeshData } from '../../src/geometry/mesh-data';

/** Checks every mesh invariant: array sizes, indices in range, finite positions, unit normals. */
export function expectWellFormed(mesh: MeshData): void {
  const vertexCount = mesh.positions.length / 3;
  expect(Number.isInteger(vertexCount)).toBe(true);
  expect(mesh.normals.length).toBe(mesh.positions.length);
  expect(mesh.indices.length % 3).toBe(0);
  expect(mesh.indices instanceof (vertexCount > 0xffff ? Uint32Array : Uint16Array)).toBe(true);
  for (const v of mesh.positions) expect(Number.isFinite(v)).toBe(true);
  for (const i of mesh.indices) expect(i).toBeLessThan(vertexCount);
  for (let i = 0; i < mesh.normals.length; i += 3) {
    const len = Math.hypot(mesh.normals[i], mesh.normals[i + 1], mesh.normals[i + 2]);
    expect(Math.abs(len - 1)).toBeLessThan(1e-5);
  }
}

/** Geometric (CCW) normal of triangle t, unnormalised. */
export function faceNormal(mesh: MeshData, t: number): [number, number, number] {
  const p = mesh.positions;
  const a = mesh.indices[t * 3] * 3;
  const b = mesh.indices[t * 3 + 1] * 3;
  const c = mesh.indices[t * 3 + 2] * 3;
  const ab = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
  const ac = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
  return [ab[1] * ac[2] - ab[2] * ac[1], ab[2] * ac[0] - ab[0] * ac[2], ab[0] * ac[1] - ab[1] * ac[0]];
}

/** Fraction of triangles whose CCW geometric normal points the way their vertex normals do. */
export function windingAgreement(mesh: MeshData): number {
  const n = mesh.normals;
  const triangles = mesh.indices.length / 3;
  let agree = 0;
  for (let t = 0; t < triangles; t++) {
    const g = faceNormal(mesh, t);
    let dot = 0;
    for (let k = 0; k < 3; k++) {
      const v = mesh.indices[t * 3 + k] * 3;
      dot += g[0] * n[v] + g[1] * n[v + 1] + g[2] * n[v + 2];
    }
    if (dot > 0) agree++;
  }
  return agree / triangles;
}

/** Fraction of vertices whose normal points away from `centre`. */
export function outwardFraction(mesh: MeshData, centre: readonly number[], include = (_i: number) => true): number {
  let outward = 0;
  let total = 0;
  for (let i = 0; i < mesh.positions.length / 3; i++) {
    if (!include(i)) continue;
    total++;
    let dot = 0;
    for (let k = 0; k < 3; k++) dot += (mesh.positions[i * 3 + k] - centre[k]) * mesh.normals[i * 3 + k];
    if (dot > 0) outward++;
  }
  return outward / total;
}
