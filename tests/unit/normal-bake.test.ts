import { describe, expect, it } from 'vitest';
import { bakeObjectNormals, normalBakeSize } from '../../src/geometry/normal-bake';
import { fillHoles } from '../../src/geometry/push-pull-fill';
import { createSphereGeometry } from '../../src/geometry/sphere';
import type { MeshData } from '../../src/geometry/mesh-data';

/** An n x n grid of quads over uv (u0..u1, v0..v1), its normal at each vertex from `normalAt(u, v)`. */
function grid(n: number, normalAt: (u: number, v: number) => [number, number, number], u0 = 0, u1 = 1, v0 = 0, v1 = 1): MeshData {
  const vertices = (n + 1) * (n + 1);
  const positions = new Float32Array(vertices * 3);
  const normals = new Float32Array(vertices * 3);
  const uvs = new Float32Array(vertices * 2);
  for (let j = 0; j <= n; j++) {
    for (let i = 0; i <= n; i++) {
      const k = j * (n + 1) + i;
      const u = u0 + ((u1 - u0) * i) / n;
      const v = v0 + ((v1 - v0) * j) / n;
      positions.set([i / n, 0, j / n], 3 * k);
      const m = normalAt(u, v);
      const l = Math.hypot(...m);
      normals.set([m[0] / l, m[1] / l, m[2] / l], 3 * k);
      uvs.set([u, v], 2 * k);
    }
  }
  const indices = new Uint32Array(n * n * 6);
  for (let j = 0, o = 0; j < n; j++) {
    for (let i = 0; i < n; i++) {
      const a = j * (n + 1) + i;
      indices.set([a, a + n + 1, a + 1, a + 1, a + n + 1, a + n + 2], o);
      o += 6;
    }
  }
  return { positions, normals, indices, uvs };
}

/** The baked normal at mesh uv (u, v): the texel its transform lands in, decoded. */
function bakedAt(bake: NonNullable<ReturnType<typeof bakeObjectNormals>>, u: number, v: number): [number, number, number] {
  const t = bake.uvTransform;
  const x = Math.floor((t[0] * u + t[3] * v + t[6]) * bake.size);
  const y = Math.floor((t[1] * u + t[4] * v + t[7]) * bake.size);
  const o = 4 * (y * bake.size + x);
  return [0, 1, 2].map((c) => bake.pixels[o + c] / 127.5 - 1) as [number, number, number];
}

const tilted = (u: number, v: number): [number, number, number] => [u - 0.5, 1, v - 0.5];

describe('bakeObjectNormals', () => {
  it('holds the interpolated normal of the triangle under each texel', () => {
    const mesh = grid(8, tilted);
    const bake = bakeObjectNormals(mesh, 256)!;
    expect(bake).not.toBeNull();
    expect(bake.size).toBe(256);
    // Inside a quad the normals interpolate linearly between the vertices' (then normalized).
    for (const [u, v] of [[0.3, 0.7], [0.5, 0.5], [0.9, 0.1], [0.06, 0.94]]) {
      const got = bakedAt(bake, u, v);
      const want = tilted(u, v);
      const l = Math.hypot(...want);
      // The texel centre is within half a texel of (u, v): the normal moves by less than 1/100 there.
      for (let c = 0; c < 3; c++) expect(got[c]).toBeCloseTo(want[c] / l, 1);
      expect(Math.acos(Math.min(1, (got[0] * want[0] + got[1] * want[1] + got[2] * want[2]) / (l * Math.hypot(...got))))).toBeLessThan(0.02);
    }
  });

  it('maps the uv box, wherever it lies, into the map inside its margin', () => {
    const bake = bakeObjectNormals(grid(4, tilted, 2, 6, -1, 0), 256)!;
    const t = bake.uvTransform;
    const margin = 4 / 256;
    expect(t[0] * 2 + t[6]).toBeCloseTo(margin, 6);
    expect(t[0] * 6 + t[6]).toBeCloseTo(1 - margin, 6);
    expect(t[4] * -1 + t[7]).toBeCloseTo(margin, 6);
    expect(t[4] * 0 + t[7]).toBeCloseTo(1 - margin, 6);
    expect(t[1]).toBe(0);
    expect(t[3]).toBe(0);
  });

  it('fills the texels no triangle covers from the nearest ones', () => {
    // Half the uv square covered, with normal +X: the margin and the empty half read +X too.
    const quarter = grid(4, () => [1, 0, 0], 0, 0.5, 0, 0.5);
    // A vertex no triangle uses stretches the uv box to (1, 1): three quarters of the map stay empty.
    const half: MeshData = { ...quarter, uvs: new Float32Array([...quarter.uvs!, 1, 1]), positions: new Float32Array([...quarter.positions, 0, 0, 0]), normals: new Float32Array([...quarter.normals, 0, 0, 1]) };
    const bake = bakeObjectNormals(half, 256)!;
    expect(bake.uvTransform[0]).toBeCloseTo((1 - 8 / 256) / 1, 6);
    let far = 0;
    for (let i = 0; i < bake.pixels.length; i += 4) if (Math.abs(bake.pixels[i] - 255) > 1) far++;
    expect(far).toBe(0);
  });

  it('refuses layouts that overlap, and meshes without uv area', () => {
    const mesh = grid(4, tilted);
    const mirrored = grid(4, tilted);
    const twice: MeshData = {
      positions: new Float32Array([...mesh.positions, ...mirrored.positions]),
      normals: new Float32Array([...mesh.normals, ...mirrored.normals]),
      uvs: new Float32Array([...mesh.uvs!, ...mirrored.uvs!]),
      indices: new Uint32Array([...mesh.indices, ...Array.from(mirrored.indices, (i) => i + mesh.positions.length / 3)]),
    };
    expect(bakeObjectNormals(twice, 256)).toBeNull();
    expect(bakeObjectNormals({ ...mesh, uvs: undefined }, 256)).toBeNull();
    expect(bakeObjectNormals({ ...mesh, uvs: new Float32Array(mesh.uvs!.length).fill(0.5) }, 256)).toBeNull();
    const nan = Float32Array.from(mesh.uvs!);
    nan[3] = NaN;
    expect(bakeObjectNormals({ ...mesh, uvs: nan }, 256)).toBeNull();
  });

  it('bakes a UV sphere (its seam and poles) into normals that point outwards', () => {
    const sphere = createSphereGeometry(1, 32, 16);
    const bake = bakeObjectNormals(sphere, 256)!;
    expect(bake).not.toBeNull();
    // At uv (u, v) the sphere's normal is its position: compare at a few points away from the poles.
    for (const [u, v] of [[0.25, 0.5], [0.6, 0.3], [0.9, 0.7]]) {
      const n = bakedAt(bake, u, v);
      expect(Math.hypot(...n)).toBeCloseTo(1, 1);
      const row = v * Math.PI;
      expect(Math.abs(n[1])).toBeCloseTo(Math.abs(Math.cos(row)), 1);
    }
  });

  it('sizes the map by the triangles, in powers of two from 256 to 2048', () => {
    const tris = (n: number) => ({ indices: new Uint32Array(3 * n) }) as MeshData;
    expect(normalBakeSize(tris(100))).toBe(256);
    expect(normalBakeSize(tris(50_400))).toBe(1024);
    expect(normalBakeSize(tris(10_000_000))).toBe(2048);
  });
});

describe('fillHoles', () => {
  it('gives every empty texel the value of the filled ones near it, and keeps the filled', () => {
    const size = 8;
    const values = new Float32Array(size * size * 3);
    const filled = new Uint8Array(size * size);
    filled[0] = 1;
    values.set([1, 2, 3], 0);
    filled[63] = 1;
    values.set([7, 8, 9], 63 * 3);
    fillHoles(values, filled, size);
    expect(Array.from(values.subarray(0, 3))).toEqual([1, 2, 3]);
    expect(Array.from(values.subarray(63 * 3))).toEqual([7, 8, 9]);
    // The top-left quadrant's texels take the top-left value, the bottom-right's the other.
    expect(Array.from(values.subarray((1 * size + 2) * 3, (1 * size + 2) * 3 + 3))).toEqual([1, 2, 3]);
    expect(Array.from(values.subarray((6 * size + 5) * 3, (6 * size + 5) * 3 + 3))).toEqual([7, 8, 9]);
    // Texels under neither: the mean of both, not zero.
    const o = (0 * size + 7) * 3;
    expect(Array.from(values.subarray(o, o + 3))).toEqual([4, 5, 6]);
  });
});
