import { MeshoptSimplifier } from 'meshoptimizer/simplifier';
import { beforeAll, describe, expect, it } from 'vitest';
import { buildDetailLevels, canHaveDetailLevels, chooseDetailLevel, compactMesh, MIN_DETAIL_TRIANGLES, type DetailLevel, type Simplify } from '../../src/geometry/detail-levels';
import { createBoxGeometry } from '../../src/geometry/box';
import { createSphereGeometry } from '../../src/geometry/sphere';
import type { MeshData } from '../../src/geometry/mesh-data';

let simplify: Simplify;
beforeAll(async () => {
  await MeshoptSimplifier.ready;
  simplify = MeshoptSimplifier.simplifyWithAttributes as Simplify;
});

/**
 * How far inside a sphere of `radius` about the origin the mesh's surface sinks at its deepest,
 * sampled on a barycentric grid of 45 points a triangle.
 */
function deepestSink(mesh: MeshData, radius: number): number {
  const p = mesh.positions;
  let deepest = 0;
  for (let t = 0; t < mesh.indices.length; t += 3) {
    const a = mesh.indices[t] * 3, b = mesh.indices[t + 1] * 3, c = mesh.indices[t + 2] * 3;
    for (let i = 0; i <= 8; i++) {
      for (let j = 0; i + j <= 8; j++) {
        const u = i / 8, v = j / 8, w = 1 - u - v;
        const x = p[a] * w + p[b] * u + p[c] * v;
        const y = p[a + 1] * w + p[b + 1] * u + p[c + 1] * v;
        const z = p[a + 2] * w + p[b + 2] * u + p[c + 2] * v;
        deepest = Math.max(deepest, radius - Math.hypot(x, y, z));
      }
    }
  }
  return deepest;
}

describe('buildDetailLevels', () => {
  const radius = 0.5;
  const sphere = createSphereGeometry(radius, 40, 24); // 1,840 triangles

  it('halves the triangles level by level, errors growing', () => {
    const levels = buildDetailLevels(simplify, sphere, radius);
    expect(levels.length).toBeGreaterThanOrEqual(4);
    let triangles = sphere.indices.length / 3;
    let error = 0;
    for (const level of levels) {
      const count = level.mesh.indices.length / 3;
      expect(count).toBeLessThanOrEqual(triangles * 0.75);
      expect(count).toBeGreaterThanOrEqual(16);
      expect(level.error).toBeGreaterThan(0);
      expect(level.error).toBeGreaterThanOrEqual(error * 0.9);
      expect(level.error).toBeLessThanOrEqual(radius / 4);
      triangles = count;
      error = level.error;
    }
  });

  it('keeps each level within about its stated error of the sphere (the surface sinks inwards)', () => {
    for (const level of buildDetailLevels(simplify, sphere, radius)) {
      // Every kept vertex is a vertex of the sphere, so the level's surface lies inside it: how
      // deep its faces sink, less the full mesh's own sag, is its distance from the full surface.
      // The stated error includes SIMPLIFIER_ERROR_MARGIN; without it, this fails.
      const sag = deepestSink(sphere, radius);
      const sink = deepestSink(level.mesh, radius);
      expect(sink - sag).toBeLessThanOrEqual(level.error);
      expect(sink).toBeGreaterThan(sag);
    }
  });

  it('makes compact levels that carry every vertex array over', () => {
    const withExtras: MeshData = {
      ...sphere,
      uvs1: new Float32Array((sphere.positions.length / 3) * 2).map((_, i) => i),
      colors: new Float32Array((sphere.positions.length / 3) * 4).map((_, i) => i % 7),
    };
    const [level] = buildDetailLevels(simplify, withExtras, radius);
    const vertices = level.mesh.positions.length / 3;
    expect(vertices).toBeLessThan(sphere.positions.length / 3);
    expect(level.mesh.normals.length).toBe(vertices * 3);
    expect(level.mesh.uvs!.length).toBe(vertices * 2);
    expect(level.mesh.uvs1!.length).toBe(vertices * 2);
    expect(level.mesh.colors!.length).toBe(vertices * 4);
    expect(level.mesh.tangents).toBeUndefined();
    expect(Math.max(...level.mesh.indices)).toBe(vertices - 1);
  });

  it('gives no levels to small, skinned or morphed meshes', () => {
    const box = createBoxGeometry(1, 1, 1);
    expect(canHaveDetailLevels(box)).toBe(false);
    expect(buildDetailLevels(simplify, box, 1)).toEqual([]);
    const vertices = sphere.positions.length / 3;
    expect(canHaveDetailLevels({ ...sphere, joints: new Uint16Array(vertices * 4), weights: new Float32Array(vertices * 4) })).toBe(false);
    expect(canHaveDetailLevels({ ...sphere, morphTargets: [{ positions: new Float32Array(vertices * 3) }] })).toBe(false);
    expect(canHaveDetailLevels(createSphereGeometry(1, 16, 8))).toBe(16 * 8 * 2 - 32 >= MIN_DETAIL_TRIANGLES);
  });
});

describe('compactMesh', () => {
  it('keeps only the vertices used, in first-use order, with their attributes', () => {
    const mesh: MeshData = {
      positions: new Float32Array([0, 0, 0, 1, 0, 0, 2, 0, 0, 3, 0, 0]),
      normals: new Float32Array([0, 1, 0, 0, 0, 1, 1, 0, 0, 0, -1, 0]),
      uvs: new Float32Array([0, 0, 0.1, 0.1, 0.2, 0.2, 0.3, 0.3]),
      indices: new Uint16Array([0, 1, 2, 0, 1, 3]),
    };
    const out = compactMesh(mesh, new Uint32Array([3, 1, 0]));
    expect(Array.from(out.indices)).toEqual([0, 1, 2]);
    expect(out.indices).toBeInstanceOf(Uint16Array);
    expect(Array.from(out.positions)).toEqual([3, 0, 0, 1, 0, 0, 0, 0, 0]);
    expect(Array.from(out.normals)).toEqual([0, -1, 0, 0, 0, 1, 0, 1, 0]);
    expect(Array.from(out.uvs!)).toEqual([0.3, 0.3, 0.1, 0.1, 0, 0].map(Math.fround));
  });
});

describe('chooseDetailLevel', () => {
  const mesh = createBoxGeometry(1, 1, 1);
  const levels: DetailLevel[] = [
    { mesh, error: 0.001 },
    { mesh, error: 0.004 },
    { mesh, error: 0.016 },
  ];

  it('picks the coarsest level within the pixel error on the image', () => {
    // A radius-1 mesh 100 px in radius: 100 px a unit, so errors of 0.1, 0.4 and 1.6 px.
    expect(chooseDetailLevel(levels, 100, 1, 0.5)).toBe(levels[1]);
    expect(chooseDetailLevel(levels, 100, 1, 2)).toBe(levels[2]);
    expect(chooseDetailLevel(levels, 25, 1, 0.5)).toBe(levels[2]);
    // Twice as large on screen, or a radius half as large for the same image: finer.
    expect(chooseDetailLevel(levels, 200, 1, 0.5)).toBe(levels[0]);
    expect(chooseDetailLevel(levels, 100, 0.5, 0.5)).toBe(levels[0]);
  });

  it('draws the full mesh when even the finest level shows, or the size is unknown', () => {
    expect(chooseDetailLevel(levels, 1000, 1, 0.5)).toBeNull();
    expect(chooseDetailLevel(levels, Infinity, 1, 0.5)).toBeNull();
    expect(chooseDetailLevel([], 10, 1, 0.5)).toBeNull();
    expect(chooseDetailLevel(levels, 10, 0, 0.5)).toBeNull();
  });
});
