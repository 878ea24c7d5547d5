import { describe, expect, it } from 'vitest';
import { mat4, vec3 } from 'gl-matrix';
import { createRayHit, rayMesh, rayPlacedMesh } from '../../src/math/ray-mesh';

// The hotspots' ray against a mesh (Möller–Trumbore): the nearest crossing, both faces, within
// the ray's reach; and the same through a placement matrix.

// A unit square in z = 0 (two triangles) and one in z = -1 behind it.
const positions = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0, 0, -1, 1, 0, -1, 1, 1, -1, 0, 1, -1]);
const indices = new Uint16Array([0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7]);

describe('rayMesh', () => {
  it('the nearest triangle the ray crosses, from either side', () => {
    const triangle = [0];
    expect(rayMesh(positions, indices, [0.25, 0.5, 2], [0, 0, -1], Infinity, triangle)).toBeCloseTo(2, 12);
    expect(triangle[0]).toBe(3);
    expect(rayMesh(positions, indices, [0.75, 0.25, -3], [0, 0, 1], Infinity, triangle)).toBeCloseTo(2, 12);
    expect(triangle[0]).toBe(6);
  });

  it('misses outside the triangles, behind the origin and beyond maxT', () => {
    const triangle = [0];
    expect(rayMesh(positions, indices, [1.5, 0.5, 2], [0, 0, -1], Infinity, triangle)).toBe(Infinity);
    expect(triangle[0]).toBe(-1);
    expect(rayMesh(positions, indices, [0.5, 0.5, 2], [0, 0, 1], Infinity, triangle)).toBe(Infinity);
    expect(rayMesh(positions, indices, [0.5, 0.5, 2], [0, 0, -1], 1.5, triangle)).toBe(Infinity);
  });

  it('through a placement: t along the world ray, point and normal in world space, facing the ray', () => {
    const world = mat4.fromRotationTranslationScale(mat4.create(), [0, 0, 0, 1], [10, 0, 0], [2, 2, 2]);
    const hit = createRayHit();
    expect(rayPlacedMesh(hit, positions, indices, world, vec3.fromValues(11, 1, 5), vec3.fromValues(0, 0, -1))).toBe(true);
    expect(hit.t).toBeCloseTo(5, 12);
    expect([...hit.point].map((v) => +v.toFixed(9))).toEqual([11, 1, 0]);
    expect([...hit.normal]).toEqual([0, 0, 1]);
    // A nearer hit already found is kept.
    hit.t = 1;
    expect(rayPlacedMesh(hit, positions, indices, world, vec3.fromValues(11, 1, 5), vec3.fromValues(0, 0, -1))).toBe(false);
  });
});
