import { describe, expect, it } from 'vitest';
import { computeTangents } from '../../src/geometry/tangents.js';
import { createBoxGeometry } from '../../src/geometry/box.js';
import { createSphereGeometry } from '../../src/geometry/sphere.js';
import { uvTransformOf } from '../../src/scene/texture.js';

// A unit quad facing +z, corners counter-clockwise from the bottom left, with glTF's uvs: u to
// the right, v down the image (so the top edge, y = 1, has v = 0).
const quadPositions = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0];
const quadNormals = [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1];
const quadIndices = [0, 1, 2, 0, 2, 3];
const quadUvs = [0, 1, 1, 1, 1, 0, 0, 0];

function bitangent(t: Float32Array, normals: ArrayLike<number>, v: number): [number, number, number] {
  const [nx, ny, nz] = [normals[v * 3], normals[v * 3 + 1], normals[v * 3 + 2]];
  const [tx, ty, tz, w] = [t[v * 4], t[v * 4 + 1], t[v * 4 + 2], t[v * 4 + 3]];
  return [(ny * tz - nz * ty) * w, (nz * tx - nx * tz) * w, (nx * ty - ny * tx) * w];
}

describe('computeTangents', () => {
  it('points along increasing u, with the bitangent "up" the image (decreasing glTF v)', () => {
    const t = computeTangents(quadPositions, quadNormals, quadUvs, quadIndices);
    for (let v = 0; v < 4; v++) {
      expect([t[v * 4], t[v * 4 + 1], t[v * 4 + 2]].map((x) => x + 0)).toEqual([1, 0, 0]);
      expect(t[v * 4 + 3]).toBe(1);
      expect(bitangent(t, quadNormals, v).map((x) => x + 0)).toEqual([0, 1, 0]);
    }
  });

  it('flips the handedness where the uvs are mirrored left to right', () => {
    const mirroredUvs = [1, 1, 0, 1, 0, 0, 1, 0];
    const t = computeTangents(quadPositions, quadNormals, mirroredUvs, quadIndices);
    expect([t[0], t[1], t[2], t[3]].map((x) => x + 0)).toEqual([-1, 0, 0, -1]);
    // The bitangent still points up the image: v is not mirrored.
    expect(bitangent(t, quadNormals, 0).map((x) => x + 0)).toEqual([0, 1, 0]);
  });

  it('gives unit tangents perpendicular to the normals on a sphere and a box', () => {
    for (const mesh of [createSphereGeometry(1, 16, 12), createBoxGeometry(1, 2, 3)]) {
      const t = computeTangents(mesh.positions, mesh.normals, mesh.uvs as Float32Array, mesh.indices);
      const n = mesh.normals;
      for (let v = 0; v < n.length / 3; v++) {
        const length = Math.hypot(t[v * 4], t[v * 4 + 1], t[v * 4 + 2]);
        expect(length).toBeCloseTo(1, 5);
        expect(Math.abs(t[v * 4] * n[v * 3] + t[v * 4 + 1] * n[v * 3 + 1] + t[v * 4 + 2] * n[v * 3 + 2])).toBeLessThan(1e-5);
        expect(Math.abs(t[v * 4 + 3])).toBe(1);
      }
    }
  });

  it('falls back to a perpendicular unit vector where the uvs have no area', () => {
    const t = computeTangents(quadPositions, quadNormals, [0, 0, 0, 0, 0, 0, 0, 0], quadIndices);
    for (let v = 0; v < 4; v++) {
      expect(Math.hypot(t[v * 4], t[v * 4 + 1], t[v * 4 + 2])).toBeCloseTo(1, 6);
      expect(t[v * 4 + 2] + 0).toBe(0);
      expect(Number.isNaN(t[v * 4])).toBe(false);
    }
  });
});

describe('uvTransformOf (KHR_texture_transform)', () => {
  const apply = (m: Float32Array, u: number, v: number): [number, number] => [m[0] * u + m[3] * v + m[6], m[1] * u + m[4] * v + m[7]];

  it('is null when nothing is asked for, and offset · scale without rotation', () => {
    expect(uvTransformOf({})).toBeNull();
    const m = uvTransformOf({ offset: [0.25, 0.5], repeat: [2, 3] }) as Float32Array;
    expect(apply(m, 1, 1)).toEqual([2.25, 3.5]);
  });

  it("reads the extension's example: offset [0, 1], rotation pi/2, scale 0.5 is the lower-left quadrant", () => {
    const m = uvTransformOf({ offset: [0, 1], rotation: Math.PI / 2, repeat: [0.5, 0.5] }) as Float32Array;
    for (const [u, v] of [[0, 0], [1, 0], [0, 1], [1, 1], [0.5, 0.5]]) {
      const [tu, tv] = apply(m, u, v);
      expect(tu).toBeGreaterThanOrEqual(-1e-6);
      expect(tu).toBeLessThanOrEqual(0.5 + 1e-6);
      expect(tv).toBeGreaterThanOrEqual(0.5 - 1e-6);
      expect(tv).toBeLessThanOrEqual(1 + 1e-6);
    }
    // Turned clockwise on the image: the uv origin lands at the quadrant's bottom-left corner.
    expect(apply(m, 0, 0).map((x) => Math.round(x * 1e6) / 1e6 + 0)).toEqual([0, 1]);
  });

  it('refuses values that are not finite pairs, naming the option', () => {
    expect(() => uvTransformOf({ offset: [0, Number.NaN] })).toThrow(/offset/);
    expect(() => uvTransformOf({ repeat: [1] as unknown as [number, number] })).toThrow(/repeat/);
    expect(() => uvTransformOf({ rotation: Number.POSITIVE_INFINITY })).toThrow(/rotation/);
  });
});
