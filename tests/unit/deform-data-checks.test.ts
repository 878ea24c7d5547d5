import { describe, expect, it } from 'vitest';
import { checkMeshData, type MeshData } from '../../src/geometry/mesh-data';
import { morphAttributes, morphTexels } from '../../src/geometry/morph-layout';

// A page's own skinned or morphed MeshData, checked before upload (checkMeshData), and the
// layout of the morph texture the loader keeps targets within.

const triangle = (extra: Partial<MeshData> = {}): MeshData => ({
  positions: new Float32Array([0, 0, 0, 1, 0, 0, 0, 1, 0]),
  normals: new Float32Array([0, 0, 1, 0, 0, 1, 0, 0, 1]),
  indices: new Uint16Array([0, 1, 2]),
  ...extra,
});
const check = (extra: Partial<MeshData>) => () => checkMeshData(triangle(extra), 'test');

describe('checkMeshData: skins and morph targets', () => {
  it('accepts four joints and weights a vertex, and targets with the same deltas', () => {
    expect(check({ joints: new Uint16Array(12), weights: new Float32Array(12) })).not.toThrow();
    expect(check({ morphTargets: [{ positions: new Float32Array(9), normals: new Float32Array(9) }, { positions: new Float32Array(9), normals: new Float32Array(9) }] })).not.toThrow();
  });

  it('refuses joints of the wrong type or length, weights without joints, a second set alone', () => {
    expect(check({ joints: new Uint16Array(8), weights: new Float32Array(12) })).toThrow(/test: joints must be a Uint16Array of four joint indices a vertex \(12 numbers\)/);
    expect(check({ joints: new Float32Array(12) as unknown as Uint16Array, weights: new Float32Array(12) })).toThrow(/joints must be a Uint16Array/);
    expect(check({ weights: new Float32Array(12) })).toThrow(/joints must be a Uint16Array/);
    expect(check({ joints1: new Uint16Array(12), weights1: new Float32Array(12) })).toThrow(/joints1 needs joints/);
  });

  it('refuses targets of the wrong length, or mixing kinds of delta', () => {
    expect(check({ morphTargets: [{ positions: new Float32Array(6) }] })).toThrow(/morphTargets\[0\]\.positions must be a Float32Array of xyz deltas, one per vertex \(9 numbers\)/);
    expect(check({ morphTargets: [{ positions: new Float32Array(9) }, { positions: new Float32Array(9), normals: new Float32Array(9) }] })).toThrow(/morphTargets\[1\] has other deltas than morphTargets\[0\]/);
    expect(check({ morphTargets: [{ positions: new Float32Array(9), tangents: new Float32Array(9) }] })).toThrow(/tangent deltas without normal deltas/);
    expect(check({ morphTargets: {} as unknown as [] })).toThrow(/morphTargets must be an array/);
  });
});

describe('the morph texture layout', () => {
  it('takes a texel per target, vertex and kind of delta', () => {
    const d = new Float32Array(30);
    expect(morphAttributes([{ positions: d }])).toBe(1);
    expect(morphAttributes([{ positions: d, normals: d }])).toBe(2);
    expect(morphAttributes([{ positions: d, normals: d, tangents: d }])).toBe(3);
    expect(morphTexels([{ positions: d, normals: d }, { positions: d, normals: d }], 10)).toBe(40);
  });
});
