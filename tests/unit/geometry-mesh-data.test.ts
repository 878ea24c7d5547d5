import { describe, expect, it } from 'vitest';
import { bernstein, evaluateBezierPatch } from '../../src/geometry/bezier-patch';
import {
  computeBounds,
  computeSmoothNormals,
  createIndexArray,
  normalizeNormals,
  toIndexArray,
} from '../../src/geometry/mesh-data';
import { weldVertices } from '../../src/geometry/weld-vertices';

describe('computeBounds', () => {
  it('finds the min and max of each axis', () => {
    const b = computeBounds({ positions: new Float32Array([1, -2, 3, -4, 5, 0.5, 0, 0, 9]) });
    expect(b).toEqual({ min: [-4, -2, 0.5], max: [1, 5, 9] });
  });
  it('gives zeros for an empty mesh', () => {
    expect(computeBounds({ positions: new Float32Array(0) })).toEqual({ min: [0, 0, 0], max: [0, 0, 0] });
  });
});

describe('computeSmoothNormals', () => {
  it('gives a CCW triangle its face normal', () => {
    const n = computeSmoothNormals([0, 0, 0, 1, 0, 0, 0, 1, 0], [0, 1, 2]);
    expect(Array.from(n)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
  });
  it('weights by area', () => {
    // Vertex 0 is shared by a big triangle facing +z and a small one facing +x.
    const positions = [0, 0, 0, 10, 0, 0, 0, 10, 0, 0, 1, 0, 0, 0, 1];
    const n = computeSmoothNormals(positions, [0, 1, 2, 0, 3, 4]);
    expect(n[2]).toBeGreaterThan(0.99);
    expect(n[0]).toBeGreaterThan(0);
    expect(n[0]).toBeLessThan(0.02);
  });
  it('gives unused and degenerate vertices (0, 1, 0), never NaN', () => {
    const n = computeSmoothNormals([0, 0, 0, 1, 1, 1, 2, 2, 2, 5, 5, 5], [0, 1, 2]);
    expect(Array.from(n)).toEqual([0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0]);
  });
  it('does not modify its inputs', () => {
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    const indices = new Uint16Array([0, 1, 2]);
    computeSmoothNormals(positions, indices);
    expect(Array.from(positions)).toEqual([0, 0, 0, 1, 0, 0, 0, 1, 0]);
    expect(Array.from(indices)).toEqual([0, 1, 2]);
  });
});

describe('normalizeNormals', () => {
  it('normalises in place and replaces zero and non-finite vectors', () => {
    const n = new Float32Array([3, 0, 4, 0, 0, 0, NaN, 1, 0]);
    normalizeNormals(n);
    expect(Array.from(n).map((x) => Math.round(x * 1e6) / 1e6)).toEqual([0.6, 0, 0.8, 0, 1, 0, 0, 1, 0]);
  });
});

describe('index arrays', () => {
  it('use 16 bits up to 65535 vertices and 32 bits above', () => {
    expect(createIndexArray(65535, 3)).toBeInstanceOf(Uint16Array);
    expect(createIndexArray(65536, 3)).toBeInstanceOf(Uint32Array);
    expect(Array.from(toIndexArray(70000, [1, 69999]))).toEqual([1, 69999]);
  });
});

describe('bezier patch', () => {
  it('has a Bernstein basis that sums to 1 with derivatives summing to 0', () => {
    const b = new Float64Array(8);
    for (const t of [0, 0.25, 0.5, 0.9, 1]) {
      bernstein(b, t);
      expect(b[0] + b[1] + b[2] + b[3]).toBeCloseTo(1, 12);
      expect(b[4] + b[5] + b[6] + b[7]).toBeCloseTo(0, 12);
    }
  });
  it('reproduces a bilinear plane z = x + 2y with its derivatives', () => {
    const control = new Float64Array(48);
    for (let r = 0; r < 4; r++) {
      for (let c = 0; c < 4; c++) control.set([c / 3, r / 3, c / 3 + (2 * r) / 3], (r * 4 + c) * 3);
    }
    const out = evaluateBezierPatch(new Float64Array(9), control, 0.3, 0.7);
    expect(out[0]).toBeCloseTo(0.3, 12);
    expect(out[1]).toBeCloseTo(0.7, 12);
    expect(out[2]).toBeCloseTo(1.7, 12);
    expect(Array.from(out.subarray(3, 6)).map((x) => +x.toFixed(12) + 0)).toEqual([1, 0, 1]);
    expect(Array.from(out.subarray(6, 9)).map((x) => +x.toFixed(12) + 0)).toEqual([0, 1, 2]);
  });
});

describe('weldVertices', () => {
  // Two triangles of a square, given as a soup with the diagonal duplicated.
  const positions = new Float64Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0]);
  const up = [0, 0, 1];
  it('merges coincident vertices and averages their normals', () => {
    const normals = new Float64Array([...up, ...up, 0, 0.1, 1, 0, -0.1, 1, 0, 0.1, 1, ...up]);
    const mesh = weldVertices(positions, normals, [0, 1, 2, 3, 4, 5], { tolerance: 1e-6, creaseAngle: Math.PI / 3 });
    expect(mesh.positions.length / 3).toBe(4);
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2, 0, 2, 3]);
    expect(mesh.normals[0]).toBeCloseTo(0, 6);
    expect(mesh.normals[1]).toBeCloseTo(-0.05 / Math.hypot(0.05, 1), 6);
  });
  it('keeps creases split', () => {
    const normals = new Float64Array([...up, ...up, ...up, 1, 0, 0, 1, 0, 0, 1, 0, 0]);
    const mesh = weldVertices(positions, normals, [0, 1, 2, 3, 4, 5], { tolerance: 1e-6, creaseAngle: Math.PI / 3 });
    expect(mesh.positions.length / 3).toBe(6);
  });
  it('drops triangles that collapse or have no area, and the vertices only they used', () => {
    const p = new Float64Array([0, 0, 0, 1, 0, 0, 0, 1, 0, 1e-9, 0, 0, 2, 0, 0, 5, 5, 5]);
    const normals = new Float64Array(18);
    const mesh = weldVertices(p, normals, [0, 1, 2, 0, 3, 2, 0, 1, 4], { tolerance: 1e-6, creaseAngle: Math.PI / 3 });
    expect(Array.from(mesh.indices)).toEqual([0, 1, 2]);
    expect(mesh.positions.length / 3).toBe(3);
    // Unknown normals fall back to the triangles' normal.
    expect(Array.from(mesh.normals)).toEqual([0, 0, 1, 0, 0, 1, 0, 0, 1]);
  });
});
