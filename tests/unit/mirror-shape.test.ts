import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { triangulatePolygon } from '../../src/geometry/ear-clipping';
import {
  ellipseOutline,
  ellipseSegments,
  ELLIPSE_EDGE_ERROR_PX,
  MAX_ELLIPSE_SEGMENTS,
  MIN_ELLIPSE_SEGMENTS,
  outlineIndices,
} from '../../src/geometry/mirror-shape';
import { checkPolygon, signedArea2 } from '../../src/geometry/polygon-outline';
import { Mirror } from '../../src/render/mirror';
import { parsePointsText } from '../../src/text/points-text';
import { RUNS } from './helpers/arbitraries';

// Mirror outlines: the ellipse's segment count, polygon checks, ear clipping, the `points`
// text, and what a Mirror of each shape hands the passes (its surface and bounding corners).

/** Twice the signed area of each triangle of `indices` over `points` (flat x, y). */
function triangleAreas2(points: ArrayLike<number>, indices: ArrayLike<number>): number[] {
  const areas: number[] = [];
  for (let t = 0; t < indices.length; t += 3) {
    const [a, b, c] = [indices[t], indices[t + 1], indices[t + 2]];
    areas.push((points[2 * b] - points[2 * a]) * (points[2 * c + 1] - points[2 * a + 1]) - (points[2 * b + 1] - points[2 * a + 1]) * (points[2 * c] - points[2 * a]));
  }
  return areas;
}

/** Even-odd point-in-polygon. */
function inside(points: ArrayLike<number>, x: number, y: number): boolean {
  let result = false;
  const n = points.length / 2;
  for (let i = 0, j = n - 1; i < n; j = i++) {
    const [xi, yi, xj, yj] = [points[2 * i], points[2 * i + 1], points[2 * j], points[2 * j + 1]];
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) result = !result;
  }
  return result;
}

/** Checks a triangulation: n - 2 triangles, each counter-clockwise and inside, summing to the area. */
function expectTriangulates(points: Float64Array): void {
  const indices = triangulatePolygon(points);
  expect(indices.length).toBe(3 * (points.length / 2 - 2));
  const areas = triangleAreas2(points, indices);
  for (const area of areas) expect(area).toBeGreaterThan(0);
  const total = areas.reduce((a, b) => a + b, 0);
  expect(Math.abs(total - signedArea2(points)) / signedArea2(points)).toBeLessThan(1e-9);
  for (let t = 0; t < indices.length; t += 3) {
    const cx = (points[2 * indices[t]] + points[2 * indices[t + 1]] + points[2 * indices[t + 2]]) / 3;
    const cy = (points[2 * indices[t] + 1] + points[2 * indices[t + 1] + 1] + points[2 * indices[t + 2] + 1]) / 3;
    expect(inside(points, cx, cy), `triangle ${t / 3}'s centre inside the polygon`).toBe(true);
  }
}

/** An arch window: a rectangle 2 wide, 1.5 high to the springing line, a semicircle on top. */
function arch(segments: number): Float64Array {
  const points = [-1, -1.5, 1, -1.5];
  for (let i = 0; i <= segments; i++) points.push(Math.cos((Math.PI * i) / segments), Math.sin((Math.PI * i) / segments));
  return new Float64Array(points);
}

describe('ellipseSegments: the count that keeps the edge within a quarter pixel', () => {
  it('follows the size on screen: 16 for a speck, more as it grows, 4096 at most', () => {
    expect(ellipseSegments(1, 1)).toBe(MIN_ELLIPSE_SEGMENTS);
    expect(ellipseSegments(4, 1e9)).toBe(MAX_ELLIPSE_SEGMENTS);
    expect(ellipseSegments(4, Number.POSITIVE_INFINITY)).toBe(MAX_ELLIPSE_SEGMENTS);
    // A 100-pixel radius: the gap r (1 - cos(π/n)) < 0.25 px needs n > π / acos(1 - 0.0025) = 44.4.
    expect(ellipseSegments(1, 100)).toBe(64);
    expect(ellipseSegments(1, 1000)).toBe(256);
  });
  it('the smallest power of two within the budget: half of it would not be', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.01, max: 5000, noNaN: true }), fc.double({ min: 0.01, max: 1e5, noNaN: true }), (radius, pixelsPerUnit) => {
        const n = ellipseSegments(radius, pixelsPerUnit);
        expect(Math.log2(n) % 1).toBe(0);
        const gap = (count: number) => radius * (1 - Math.cos(Math.PI / count)) * pixelsPerUnit;
        if (n < MAX_ELLIPSE_SEGMENTS) expect(gap(n)).toBeLessThanOrEqual(ELLIPSE_EDGE_ERROR_PX);
        if (n > MIN_ELLIPSE_SEGMENTS) expect(gap(n / 2)).toBeGreaterThan(ELLIPSE_EDGE_ERROR_PX);
      }),
      { numRuns: RUNS },
    );
  });
  it('an outline of n corners on the ellipse, counter-clockwise, fanned into n - 2 triangles', () => {
    const outline = ellipseOutline(4, 2, 32);
    expect(outline.length).toBe(64);
    for (let i = 0; i < 32; i++) expect((outline[2 * i] / 2) ** 2 + outline[2 * i + 1] ** 2).toBeCloseTo(1, 12);
    const areas = triangleAreas2(outline, outlineIndices(outline, true));
    expect(areas.length).toBe(30);
    for (const area of areas) expect(area).toBeGreaterThan(0);
    // Area of the 32-gon inscribed in the 4 x 2 ellipse: (n/2) a b sin(2π/n).
    expect(areas.reduce((a, b) => a + b, 0) / 2).toBeCloseTo(16 * 2 * 1 * Math.sin(Math.PI / 16), 10);
  });
});

describe('checkPolygon: what ear clipping needs', () => {
  it('makes the order counter-clockwise and drops repeated and collinear corners', () => {
    const clockwise = checkPolygon([0, 0, 0, 1, 1, 1, 1, 0]);
    expect(signedArea2(clockwise)).toBeCloseTo(2, 12);
    // The first corner repeated at the end, a repeat in the middle and a corner on an edge.
    const messy = checkPolygon([0, 0, 1, 0, 1, 0, 2, 0, 2, 2, 0, 2, 0, 0]);
    expect(Array.from(messy)).toEqual([2, 0, 2, 2, 0, 2, 0, 0]);
  });
  it('refuses a self-crossing outline, naming the edges as given', () => {
    // A bow tie: edges 1-2 and 3-4 cross.
    expect(() => checkPolygon([0, 0, 1, 1, 1, 0, 0, 1])).toThrow(/edges 1-2 and 3-4 cross or touch/);
    // A corner touching another edge.
    expect(() => checkPolygon([0, 0, 4, 0, 4, 4, 2, 0.0, 0, 4])).toThrow(/cross or touch/);
  });
  it('refuses an outline with no area', () => {
    expect(() => checkPolygon([0, 0, 1, 1, 2, 2])).toThrow(/no area/);
    expect(() => checkPolygon([1, 1, 1, 1, 1, 1, 1, 1])).toThrow(/no area/);
  });
});

describe('triangulatePolygon (ear clipping)', () => {
  it('an arch window, an L, a U and a comb: n - 2 counter-clockwise triangles inside, exactly the area', () => {
    expectTriangulates(checkPolygon(arch(32)));
    expectTriangulates(checkPolygon([0, 0, 2, 0, 2, 1, 1, 1, 1, 3, 0, 3]));
    expectTriangulates(checkPolygon([0, 0, 3, 0, 3, 3, 2, 3, 2, 1, 1, 1, 1, 3, 0, 3]));
    const comb = [0, 0, 9, 0];
    for (let i = 4; i >= 0; i--) comb.push(2 * i + 1, 4, 2 * i + 0.5, 1);
    expectTriangulates(checkPolygon(comb));
  });
  it('random star-shaped polygons (simple by construction, often concave)', () => {
    const star = fc
      .array(fc.tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0.05, max: 10, noNaN: true })), { minLength: 3, maxLength: 60 })
      .map((corners) => {
        const angles = corners.map(([a], i) => (2 * Math.PI * (i + 0.1 + 0.8 * a)) / corners.length);
        return corners.flatMap(([, r], i) => [r * Math.cos(angles[i]), r * Math.sin(angles[i])]);
      });
    fc.assert(
      fc.property(star, (points) => {
        let outline: Float64Array;
        try {
          outline = checkPolygon(points);
        } catch {
          return; // corners on one line after rounding: refused, nothing to triangulate
        }
        expectTriangulates(outline);
      }),
      { numRuns: RUNS },
    );
  });
  it('1024 corners in well under a second', () => {
    const points: number[] = [];
    for (let i = 0; i < 1024; i++) {
      const r = i % 2 === 0 ? 1 : 0.5;
      points.push(r * Math.cos((2 * Math.PI * i) / 1024), r * Math.sin((2 * Math.PI * i) / 1024));
    }
    const start = performance.now();
    expectTriangulates(checkPolygon(points));
    expect(performance.now() - start).toBeLessThan(1000);
  });
});

describe('points: "x y, x y, …" (the text), and points as values (the mirror)', () => {
  it('reads points separated by commas, two numbers each; a trailing comma is allowed', () => {
    expect(Array.from(parsePointsText('0 0, 1 0, 1 1,'))).toEqual([0, 0, 1, 0, 1, 1]);
    expect(Array.from(parsePointsText(' -1.5 2e-1 ,3 4,5 6'))).toEqual([-1.5, 0.2, 3, 4, 5, 6]);
  });
  it('refuses a point of one or three numbers, or not a number, naming it', () => {
    expect(() => parsePointsText('0 0, 1, 1 1')).toThrow(/points: point 2 "1" must have 2 numbers, got 1/);
    expect(() => parsePointsText('0 0, 1 1 1, 1 0')).toThrow(/point 2 .* must have 2 numbers, got 3/);
    expect(() => parsePointsText('0 0, 1 NaN, 1 0')).toThrow(/"NaN" is not a finite number/);
    expect(() => parsePointsText(`${'0 0,'.repeat(1030)}`)).toThrow(/has 1030 points: at most 1024 are allowed/);
  });
  it('the mirror takes pairs or a flat list; fewer than 3, past the largest mirror, or the wrong shape are refused', () => {
    expect(new Mirror({ points: [[0, 0], [1, 0], [1, 1]] }).points).toEqual([[0, 0], [1, 0], [1, 1]]);
    expect(new Mirror({ points: [0, 0, 1, 0, 1, 1] }).points).toEqual([[0, 0], [1, 0], [1, 1]]);
    expect(new Mirror({ points: new Float32Array([0, 0, 1, 0, 1, 1]) as unknown as number[] }).points).toEqual([[0, 0], [1, 0], [1, 1]]);
    expect(() => new Mirror({ points: [0, 0, 1, 1] })).toThrow(/points \[0, 0, 1, 1\] has 2 points: from 3 to 1024/);
    expect(() => new Mirror({ points: [0, 0, 6000, 0, 0, 1] })).toThrow(/point 2 \(6000 0\) is more than 5000 from the centre/);
    expect(() => new Mirror({ points: 5 as never })).toThrow(/points must be \[\[x, y\], …\] or \[x0, y0, x1, y1, …\]/);
    expect(() => new Mirror({ points: { length: 2 ** 32 } as never })).toThrow(/4294967296 numbers; at most 1024 points/);
    expect(() => new Mirror({ points: [[0, 0, 0]] as never })).toThrow(/points\[0\] \[0, 0, 0\] must have 2 numbers, got 3/);
    expect(() => new Mirror({ points: [0, 0, 1] })).toThrow(/3 numbers/);
  });
});

describe('Mirror shapes: the surface the passes draw and the corners culling uses', () => {
  /** Twice the area of a mesh's triangles, each signed by its facing along `n` (the plane normal). */
  function facingAreas2(m: Mirror): number[] {
    const { positions: p, indices } = m.surfaceData;
    const out: number[] = [];
    for (let t = 0; t < indices.length; t += 3) {
      const [a, b, c] = [3 * indices[t], 3 * indices[t + 1], 3 * indices[t + 2]];
      const u = [p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]];
      const v = [p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]];
      const cross = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
      out.push(cross[0] * m.plane[0] + cross[1] * m.plane[1] + cross[2] * m.plane[2]);
    }
    return out;
  }
  const sum = (values: number[]) => values.reduce((a, b) => a + b, 0);

  it('an ellipse on a wall: its area, every triangle facing the reflecting side, the rectangle as corners', () => {
    const wall = new Mirror({ plane: [1, 0, 0, 4], size: [2, 1], center: [-4, 1, 0], shape: 'ellipse' });
    const rectangle = new Mirror({ plane: [1, 0, 0, 4], size: [2, 1], center: [-4, 1, 0] });
    expect(Array.from(wall.corners)).toEqual(Array.from(rectangle.corners));
    const areas = facingAreas2(wall);
    for (const area of areas) expect(area).toBeGreaterThan(0);
    expect(sum(areas) / 2).toBeCloseTo(32 * 1 * 0.5 * Math.sin(Math.PI / 32), 5);
    for (let i = 0; i < wall.surfaceData.normals.length; i += 3) expect(Array.from(wall.surfaceData.normals.slice(i, i + 3))).toEqual([1, 0, 0]);
  });
  it('the segment count follows the camera: near a big ellipse, many; far from it, few; a new surface each time', () => {
    const m = new Mirror({ shape: 'ellipse', size: [8, 8] });
    // 0.01 above its centre, 600 px per unit at distance 1: 4096 segments (the most).
    m.updateDetail([0, 0.01, 0], 600);
    const near = m.surfaceData;
    m.updateDetail([0, 500, 0], 600);
    const far = m.surfaceData;
    expect(near.indices.length / 3 + 2).toBe(4096);
    expect(far.indices.length / 3 + 2).toBe(16);
    m.updateDetail([0, 0.01, 0], 600);
    expect(m.surfaceData).toBe(near); // kept while the shape is unchanged
    m.set({ size: [4, 4] });
    expect(m.surfaceData).not.toBe(near);
  });
  it('a polygon (an arch) in the mirror frame: corners bound its points, triangles face the reflecting side', () => {
    const points = Array.from(arch(16));
    const m = new Mirror({ plane: [0, 0, 1, 2], center: [0, 1.5, -2], shape: 'polygon', points });
    // The wall z = -2 faces +z: right = +x, up = +y; the arch spans x -1..1, y -1.5..1 about (0, 1.5).
    expect(Array.from(m.corners)).toEqual([-1, 0, -2, 1, 0, -2, 1, 2.5, -2, -1, 2.5, -2]);
    const areas = facingAreas2(m);
    for (const area of areas) expect(area).toBeGreaterThan(0);
    expect(sum(areas) / 2).toBeCloseTo(signedArea2(arch(16)) / 2, 5);
  });
  it('a polygon without points is the size rectangle; a bad polygon changes nothing', () => {
    const m = new Mirror({ shape: 'polygon', size: [2, 2] });
    expect(m.surfaceData.indices.length).toBe(6);
    const before = m.surfaceData;
    expect(() => m.set({ points: [0, 0, 1, 1, 1, 0, 0, 1] })).toThrow(/Mirror.set: points \[0, 0, 1, 1, 1, 0, 0, 1\]: the polygon's edges 1-2 and 3-4 cross/);
    expect(m.surfaceData).toBe(before);
    expect(m.points).toBe(null);
    m.set({ points: [[0, 0], [1, 0], [0, 1]] });
    expect(m.points).toEqual([[0, 0], [1, 0], [0, 1]]);
    expect(m.surfaceData.indices.length).toBe(3);
  });
  it('shape is checked like clipping: one of its words, exactly', () => {
    expect(() => new Mirror({ shape: 'circle' as 'ellipse' })).toThrow(/shape "circle" is not one of "rectangle", "ellipse", "polygon"/);
    expect(() => new Mirror({ shape: 'ELLIPSE' as 'ellipse' })).toThrow(/shape "ELLIPSE" is not one of/);
    const m = new Mirror({ shape: 'ellipse' });
    m.set({ shape: null });
    expect(m.shape).toBe('rectangle');
  });
});
