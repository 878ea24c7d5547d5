import { describe, expect, it } from 'vitest';
import { PlanarMirrorError } from '../../src/errors';
import { computeBounds, type MeshData } from '../../src/geometry/mesh-data';
import { createTeapotGeometry } from '../../src/geometry/teapot';
import { TEAPOT_PARTS, TEAPOT_PATCHES, TEAPOT_VERTICES } from '../../src/geometry/teapot-patches';
import { expectWellFormed, faceNormal, outwardFraction, windingAgreement } from './geometry-checks';

const SCALE = 1 / 1.575; // size 1: the data's height 3.15 becomes 2

function controlPoint(patch: number, k: number): [number, number, number] {
  const i = TEAPOT_PATCHES[patch * 16 + k] * 3;
  return [TEAPOT_VERTICES[i], TEAPOT_VERTICES[i + 1], TEAPOT_VERTICES[i + 2]];
}

/**
 * The edges used by one triangle only (a hole's rim), with vertices matched by position (to
 * 1e-4), since seams may keep two vertices at one point where the normals crease.
 */
function boundaryEdges(mesh: MeshData): [number[], number[]][] {
  const p = mesh.positions;
  const key = (i: number) => [0, 1, 2].map((k) => Math.round(p[i * 3 + k] * 1e4)).join();
  const point = (i: number) => [p[i * 3], p[i * 3 + 1], p[i * 3 + 2]];
  const edges = new Map<string, { uses: number; ends: [number[], number[]] }>();
  for (let t = 0; t < mesh.indices.length; t += 3) {
    for (let e = 0; e < 3; e++) {
      const a = mesh.indices[t + e];
      const b = mesh.indices[t + ((e + 1) % 3)];
      const [ka, kb] = [key(a), key(b)];
      if (ka === kb) continue;
      const k = ka < kb ? `${ka}|${kb}` : `${kb}|${ka}`;
      const edge = edges.get(k) ?? { uses: 0, ends: [point(a), point(b)] };
      edge.uses++;
      edges.set(k, edge);
    }
  }
  return [...edges.values()].filter((edge) => edge.uses === 1).map((edge) => edge.ends);
}

function expectSamePoint(a: readonly number[], b: readonly number[]): void {
  for (let k = 0; k < 3; k++) expect(a[k]).toBeCloseTo(b[k], 6);
}

describe('TEAPOT_VERTICES and TEAPOT_PATCHES (Newell data)', () => {
  it('has 306 vertices and 32 patches of 16 indices, all in range', () => {
    expect(TEAPOT_VERTICES.length).toBe(306 * 3);
    expect(TEAPOT_PATCHES.length).toBe(32 * 16);
    for (const i of TEAPOT_PATCHES) expect(i).toBeLessThan(306);
  });

  it('has the known values: rim start, rim height, widest body, lid apex, bottom centre', () => {
    expectSamePoint(controlPoint(0, 0), [1.4, 0, 2.4]);
    expectSamePoint(controlPoint(0, 12), [1.5, 0, 2.4]); // rim's outer edge, where the body starts
    expectSamePoint(controlPoint(4, 12), [2, 0, 0.9]); // the body's widest ring, radius 2
    expectSamePoint(controlPoint(20, 0), [0, 0, 3.15]); // the lid's apex
    expectSamePoint(controlPoint(28, 0), [0, 0, 0]); // the bottom's centre
    let zMin = Infinity;
    let zMax = -Infinity;
    for (let i = 2; i < TEAPOT_VERTICES.length; i += 3) {
      zMin = Math.min(zMin, TEAPOT_VERTICES[i]);
      zMax = Math.max(zMax, TEAPOT_VERTICES[i]);
    }
    expect([zMin, +zMax.toFixed(6)]).toEqual([0, 3.15]);
  });

  it('leaves exactly the four classic unused lid points unreferenced', () => {
    const used = new Set(TEAPOT_PATCHES);
    const unused = [];
    for (let i = 0; i < 306; i++) if (!used.has(i)) unused.push(i);
    expect(unused).toEqual([204, 205, 215, 222]);
  });

  it('is four-fold symmetric about the axis in the rim, body, lid and bottom', () => {
    const groups: [readonly [number, number], number][] = [
      [[0, 4], 1], [[4, 8], 1], [[8, 12], 1], [[20, 24], 1], [[24, 28], 1], [TEAPOT_PARTS.bottom, -1],
    ];
    for (const [[first, end], turn] of groups) {
      for (let p = first; p < end; p++) {
        const next = p + 1 < end ? p + 1 : first;
        for (let k = 0; k < 16; k++) {
          const [x, y, z] = controlPoint(p, k);
          // A quarter turn about z: clockwise seen from above for the top parts, the other way for the bottom.
          expectSamePoint(controlPoint(next, k), turn === 1 ? [y, -x, z] : [-y, x, z]);
        }
      }
    }
  });

  it('is mirror-symmetric (y → -y) in the handle and the spout', () => {
    for (const p of [12, 14, 16, 18]) {
      for (let r = 0; r < 4; r++) {
        for (let c = 0; c < 4; c++) {
          const [x, y, z] = controlPoint(p, r * 4 + c);
          expectSamePoint(controlPoint(p + 1, r * 4 + 3 - c), [x, -y, z]);
        }
      }
    }
  });

  it('closes the bottom onto the body: the bottom patches end where the body patches end', () => {
    const ring = (first: number, row: number) => {
      const keys = new Set<string>();
      for (let p = first; p < first + 4; p++) {
        for (let c = 0; c < 4; c++) keys.add(controlPoint(p, row * 4 + c).map((v) => v.toFixed(4)).join());
      }
      return [...keys].sort();
    };
    expect(ring(28, 3)).toEqual(ring(8, 3));
    expect(ring(28, 3)).toHaveLength(12);
  });
});

describe('createTeapotGeometry', () => {
  const teapot = createTeapotGeometry();

  it('has 4032 triangles and 2082 distinct positions at the default 8 segments', () => {
    // 32 patches · 8² quads · 2, less the 8 · 8 that collapse at the lid's and the bottom's poles
    // (three.js's TeapotGeometry gives 4032 too).
    expect(teapot.indices.length / 3).toBe(4032);
    const distinct = new Set<string>();
    for (let i = 0; i < teapot.positions.length; i += 3) distinct.add(Array.from(teapot.positions.subarray(i, i + 3)).join());
    // (2082 before texture coordinates: 2081 positions, one twice at the handle's crease.)
    expect(distinct.size).toBe(2081);
    // Each patch maps the whole texture, so vertices on the seams between patches (and the
    // poles) are split by their (u, v): 2524 vertices in all.
    expect(teapot.positions.length / 3).toBe(2524);
    expect(teapot.uvs?.length).toBe(2524 * 2);
    expect(teapot.indices).toBeInstanceOf(Uint16Array);
  });

  it('has 64 · n² - 8 · n triangles for n segments', () => {
    for (const n of [2, 3, 5, 10]) {
      expect(createTeapotGeometry(1, n).indices.length / 3).toBe(64 * n * n - 8 * n);
    }
    // At 1 segment the spout's tip patches are flat strips: their 4 triangles have no area.
    expect(createTeapotGeometry(1, 1).indices.length / 3).toBe(56 - 4);
  });

  it('is closed at the bottom, fine and coarse: its only open edges are the classic ones, all above y = -0.75', () => {
    // The Newell set is open only at the top (the rim's and the lid's lower edges, the spout's
    // mouth: 80 edges at 8 segments, all at the rim's height, y = 0.52) and where the handle's
    // and the spout's ends meet the body (48 edges, down to y = -0.61). Without the four bottom
    // patches, the body's lowest ring (y = -0.905) would be open too: 32 more edges at 8 segments.
    for (const [segments, open] of [[8, 128], [4, 64]] as const) {
      const edges = boundaryEdges(createTeapotGeometry(1, segments));
      expect(edges.length).toBe(open);
      expect(edges.length).toBe(16 * segments);
      const lowest = Math.min(...edges.map(([a, b]) => Math.max(a[1], b[1])));
      expect(lowest).toBeGreaterThan(-0.75);
      const atRim = edges.filter(([a, b]) => Math.abs(a[1] - 0.5238) < 1e-3 && Math.abs(b[1] - 0.5238) < 1e-3);
      expect(atRim.length).toBe(10 * segments);
    }
  });

  it('faces the bottom down: its triangles wind counter-clockwise seen from below', () => {
    // Every triangle lying wholly below the body's lowest ring belongs to the bottom patches.
    for (const segments of [8, 4]) {
      const mesh = createTeapotGeometry(1, segments);
      let down = 0;
      let other = 0;
      for (let t = 0; t < mesh.indices.length / 3; t++) {
        const ys = [0, 1, 2].map((k) => mesh.positions[mesh.indices[t * 3 + k] * 3 + 1]);
        if (Math.max(...ys) > -0.91) continue;
        if (faceNormal(mesh, t)[1] < 0) down++;
        else other++;
      }
      // The bottom's 8n² - 4n triangles (4n collapse at the pole), less its outermost row of 8n,
      // which curls up to the seam at y = -0.905.
      expect(down).toBe(8 * segments * segments - 12 * segments);
      expect(other).toBe(0);
    }
  });

  it('is well formed: indices in range, finite positions, unit normals', () => {
    expectWellFormed(teapot);
    expectWellFormed(createTeapotGeometry(3, 2));
  });

  it('spans y from -size to size and has the teapot\'s proportions', () => {
    for (const size of [1, 2.5]) {
      const { min, max } = computeBounds(createTeapotGeometry(size));
      expect(Math.abs(min[1] + size)).toBeLessThan(1e-4);
      expect(Math.abs(max[1] - size)).toBeLessThan(1e-4);
      // The handle's outer corner is at x = -3 in the data, the body's widest ring has radius 2.
      expect(min[0]).toBeCloseTo(-3 * SCALE * size, 4);
      expect(max[2]).toBeCloseTo(2 * SCALE * size, 4);
      expect(min[2]).toBeCloseTo(-2 * SCALE * size, 4);
      // The spout's lip reaches about x = 3.43, short of its outermost control point (3.525).
      expect(max[0]).toBeGreaterThan(3.4 * SCALE * size);
      expect(max[0]).toBeLessThan(3.525 * SCALE * size);
    }
  });

  it('scales linearly with size', () => {
    const big = createTeapotGeometry(2);
    expect(big.positions.length).toBe(teapot.positions.length);
    for (let i = 0; i < big.positions.length; i++) expect(big.positions[i]).toBeCloseTo(2 * teapot.positions[i], 5);
    expect(Array.from(big.indices)).toEqual(Array.from(teapot.indices));
  });

  it('winds every triangle counter-clockwise about its vertex normals', () => {
    expect(windingAgreement(teapot)).toBeGreaterThan(0.98);
    expect(windingAgreement(teapot)).toBe(1);
  });

  it('has normals pointing out of the body', () => {
    // In the data's units and frame (z up, r from the axis).
    const p = (i: number) => {
      const [x, y, z] = [0, 1, 2].map((k) => teapot.positions[i * 3 + k] / SCALE);
      return { x, y: -z, z: y + 1.575, r: Math.hypot(x, z) };
    };
    // The handle and the spout (with a sliver of the body beside them) point away from their tubes.
    const handleOrSpout = (i: number) => {
      const { x, y, z } = p(i);
      return (x < -1.45 && Math.abs(y) < 0.31 && z > 0.55 && z < 2.3) || (x > 1.45 && Math.abs(y) < 0.67 && z > 0.55);
    };
    // The inner face of the rim's curl and the underside of the lid's knob rightly face the axis.
    const facesAxis = (i: number) => {
      const { z, r } = p(i);
      return (z >= 2.4 && r < 1.45 && r > 1.35) || (z > 2.65 && z < 3.1 && r < 0.8);
    };
    const centre = [0, (1.2 - 1.575) * SCALE, 0];
    const notHandleOrSpout = (i: number) => !handleOrSpout(i);
    const elsewhere = (i: number) => !handleOrSpout(i) && !facesAxis(i);
    // About 83%: the rim's inner curl and the knob's underside are 256 of the 1490 vertices counted.
    expect(outwardFraction(teapot, centre, notHandleOrSpout)).toBeGreaterThan(0.8);
    expect(outwardFraction(teapot, centre, elsewhere)).toBe(1);
  });

  it('points the normals at the lid\'s apex straight up and at the bottom\'s centre straight down', () => {
    const p = teapot.positions;
    // The vertices nearest (0, ±1, 0).
    const nearest = (y: number) => {
      let best = 0;
      const distance = (i: number) => Math.hypot(p[i * 3], p[i * 3 + 1] - y, p[i * 3 + 2]);
      for (let i = 1; i < p.length / 3; i++) if (distance(i) < distance(best)) best = i;
      return best;
    };
    const top = nearest(1);
    const bottom = nearest(-1);
    expect(Array.from(p.subarray(top * 3, top * 3 + 3)).map((v) => +v.toFixed(5) + 0)).toEqual([0, 1, 0]);
    expect(teapot.normals[top * 3 + 1]).toBeGreaterThan(0.9999);
    expect(Array.from(p.subarray(bottom * 3, bottom * 3 + 3)).map((v) => +v.toFixed(5) + 0)).toEqual([0, -1, 0]);
    expect(teapot.normals[bottom * 3 + 1]).toBeLessThan(-0.9999);
  });

  it('welds the seams: coincident vertices remain only at a crease or a texture seam, and a texture seam shades smooth', () => {
    const cells = new Map<string, number[]>();
    const p = teapot.positions;
    for (let i = 0; i < p.length / 3; i++) {
      const key = [0, 1, 2].map((k) => Math.round(p[i * 3 + k] * 1e4)).join();
      cells.set(key, [...(cells.get(key) ?? []), i]);
    }
    let creases = 0;
    const creasePositions = new Set<string>();
    for (const ids of cells.values()) {
      for (let a = 0; a < ids.length; a++) {
        for (let b = a + 1; b < ids.length; b++) {
          const n = teapot.normals;
          const uv = teapot.uvs!;
          const dot = n[ids[a] * 3] * n[ids[b] * 3] + n[ids[a] * 3 + 1] * n[ids[b] * 3 + 1] + n[ids[a] * 3 + 2] * n[ids[b] * 3 + 2];
          const sameUv = uv[ids[a] * 2] === uv[ids[b] * 2] && uv[ids[a] * 2 + 1] === uv[ids[b] * 2 + 1];
          if (sameUv || dot < 0.5) {
            expect(dot).toBeLessThan(0.5);
            creases++;
            creasePositions.add(Array.from(p.subarray(ids[a] * 3, ids[a] * 3 + 3)).join());
          } else {
            // A texture seam only: the two copies share the welded normal.
            expect(dot).toBeGreaterThan(0.999999);
          }
        }
      }
    }
    // Only where the handle's lower end touches the body, at the data's vertex (-2, 0, 0.9):
    // the body's 4 patch corners meet the handle's 2 there, each with its own (u, v), so 8 pairs
    // of copies face across the crease.
    expect(creasePositions.size).toBe(1);
    expect(creases).toBe(8);
  });

  it('shades smoothly: finely tessellated, neighbouring vertex normals differ by less than 60°', () => {
    // (At 8 segments one edge spans most of the spout lip's tight curl, so this is checked finer.)
    const fine = createTeapotGeometry(1, 32);
    const n = fine.normals;
    const ix = fine.indices;
    let minDot = 1;
    for (let t = 0; t < ix.length; t += 3) {
      for (let e = 0; e < 3; e++) {
        const a = ix[t + e] * 3;
        const b = ix[t + ((e + 1) % 3)] * 3;
        minDot = Math.min(minDot, n[a] * n[b] + n[a + 1] * n[b + 1] + n[a + 2] * n[b + 2]);
      }
    }
    expect(minDot).toBeGreaterThan(0.5);
  });

  it('is deterministic', () => {
    const again = createTeapotGeometry();
    expect(Array.from(again.positions)).toEqual(Array.from(teapot.positions));
    expect(Array.from(again.normals)).toEqual(Array.from(teapot.normals));
  });

  it('rejects bad arguments with a PlanarMirrorError naming the value', () => {
    for (const size of [0, -1, NaN, Infinity]) {
      expect(() => createTeapotGeometry(size)).toThrow(PlanarMirrorError);
      expect(() => createTeapotGeometry(size)).toThrow(`size must be a positive finite number, got ${size}`);
    }
    for (const segments of [0, 1.5, 129, NaN]) {
      expect(() => createTeapotGeometry(1, segments)).toThrow(`segments must be an integer from 1 to 128, got ${segments}`);
    }
  });
});
