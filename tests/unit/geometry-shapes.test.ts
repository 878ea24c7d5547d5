import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { createBoxGeometry } from '../../src/geometry/box';
import { computeBounds } from '../../src/geometry/mesh-data';
import { createQuadGeometry } from '../../src/geometry/quad';
import { createSphereGeometry } from '../../src/geometry/sphere';
import { expectWellFormed, faceNormal, outwardFraction, windingAgreement } from './geometry-checks';

const BAD_LENGTHS = [0, -1, NaN, Infinity, -Infinity];

describe('createQuadGeometry', () => {
  it('is a centred rectangle in the XZ plane facing +Y', () => {
    const quad = createQuadGeometry(4, 2);
    expectWellFormed(quad);
    expect(quad.positions.length / 3).toBe(4);
    expect(quad.indices.length / 3).toBe(2);
    expect(computeBounds(quad)).toEqual({ min: [-2, 0, -1], max: [2, 0, 1] });
    for (let i = 0; i < 4; i++) expect(Array.from(quad.normals.subarray(i * 3, i * 3 + 3))).toEqual([0, 1, 0]);
  });
  it('winds both triangles counter-clockwise seen from +Y', () => {
    const quad = createQuadGeometry();
    for (let t = 0; t < 2; t++) {
      const [x, y, z] = faceNormal(quad, t);
      expect(y).toBeGreaterThan(0);
      expect([x + 0, z + 0]).toEqual([0, 0]);
    }
    expect(windingAgreement(quad)).toBe(1);
  });
  it('rejects bad sizes', () => {
    for (const bad of BAD_LENGTHS) {
      expect(() => createQuadGeometry(bad)).toThrow(PlanarMirrorError);
      expect(() => createQuadGeometry(1, bad)).toThrow(`height must be a positive finite number, got ${bad}`);
    }
  });
});

describe('createBoxGeometry', () => {
  const box = createBoxGeometry(2, 4, 6);
  it('has 24 vertices and 12 triangles with the given size', () => {
    expectWellFormed(box);
    expect(box.positions.length / 3).toBe(24);
    expect(box.indices.length / 3).toBe(12);
    expect(computeBounds(box)).toEqual({ min: [-1, -2, -3], max: [1, 2, 3] });
  });
  it('has flat, axis-aligned normals pointing out of each face', () => {
    for (let f = 0; f < 6; f++) {
      const n = Array.from(box.normals.subarray(f * 12, f * 12 + 3));
      expect(n.filter((v) => v !== 0)).toHaveLength(1);
      for (let c = 0; c < 4; c++) {
        const v = f * 4 + c;
        expect(Array.from(box.normals.subarray(v * 3, v * 3 + 3))).toEqual(n);
        // Each vertex lies on its face's plane.
        const axis = n.findIndex((x) => x !== 0);
        expect(box.positions[v * 3 + axis]).toBe(n[axis] * [1, 2, 3][axis]);
      }
    }
    expect(outwardFraction(box, [0, 0, 0])).toBe(1);
  });
  it('winds each triangle counter-clockwise seen from outside', () => {
    expect(windingAgreement(box)).toBe(1);
    for (let t = 0; t < 12; t++) {
      const g = faceNormal(box, t);
      const v = box.indices[t * 3] * 3;
      const dot = g[0] * box.normals[v] + g[1] * box.normals[v + 1] + g[2] * box.normals[v + 2];
      expect(dot).toBeCloseTo(Math.hypot(...g), 9); // parallel, same direction
    }
  });
  it('defaults to a unit cube', () => {
    expect(computeBounds(createBoxGeometry())).toEqual({ min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] });
  });
  it('rejects bad sizes, naming the argument', () => {
    for (const bad of BAD_LENGTHS) {
      expect(() => createBoxGeometry(bad)).toThrow(`createBoxGeometry: width must be a positive finite number, got ${bad}`);
      expect(() => createBoxGeometry(1, bad)).toThrow('height');
      expect(() => createBoxGeometry(1, 1, bad)).toThrow('depth');
    }
    expect(() => createBoxGeometry('2' as unknown as number)).toThrow('got "2"');
  });
});

describe('createSphereGeometry', () => {
  it('has (w + 1)(h + 1) vertices and 2w(h - 1) triangles', () => {
    for (const [w, h] of [[24, 16], [3, 2], [7, 5]]) {
      const sphere = createSphereGeometry(1, w, h);
      expectWellFormed(sphere);
      expect(sphere.positions.length / 3).toBe((w + 1) * (h + 1));
      expect(sphere.indices.length / 3).toBe(2 * w * (h - 1));
    }
  });
  it('puts every vertex on the sphere with its radial normal', () => {
    const sphere = createSphereGeometry(2.5);
    for (let i = 0; i < sphere.positions.length; i += 3) {
      const p = sphere.positions;
      expect(Math.hypot(p[i], p[i + 1], p[i + 2])).toBeCloseTo(2.5, 5);
      for (let k = 0; k < 3; k++) expect(sphere.normals[i + k]).toBeCloseTo(p[i + k] / 2.5, 6);
    }
    expect(computeBounds(sphere).max[1]).toBe(2.5);
    expect(computeBounds(sphere).min[1]).toBe(-2.5);
    expect(outwardFraction(sphere, [0, 0, 0])).toBe(1);
  });
  it('winds every triangle counter-clockwise seen from outside, with no zero-area ones', () => {
    const sphere = createSphereGeometry(1, 12, 8);
    expect(windingAgreement(sphere)).toBe(1);
    for (let t = 0; t < sphere.indices.length / 3; t++) expect(Math.hypot(...faceNormal(sphere, t))).toBeGreaterThan(1e-4);
  });
  it('uses 32-bit indices when it needs them', () => {
    expect(createSphereGeometry(1, 300, 300).indices).toBeInstanceOf(Uint32Array);
    expect(createSphereGeometry(1, 24, 16).indices).toBeInstanceOf(Uint16Array);
  });
  it('rejects bad arguments', () => {
    for (const bad of BAD_LENGTHS) expect(() => createSphereGeometry(bad)).toThrow(PlanarMirrorError);
    expect(() => createSphereGeometry(1, 2)).toThrow('widthSegments must be an integer from 3 to 1024, got 2');
    expect(() => createSphereGeometry(1, 8.5)).toThrow('widthSegments');
    expect(() => createSphereGeometry(1, 8, 1)).toThrow('heightSegments must be an integer from 2 to 1024, got 1');
    expect(() => createSphereGeometry(1, 8, 5000)).toThrow('heightSegments');
  });
});
