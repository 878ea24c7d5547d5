import fc from 'fast-check';
import { mat4, vec4 } from 'gl-matrix';
import type { ReadonlyMat4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { obliqueProjectionNO } from '../../src/math/oblique';
import { polygonScreenRect } from '../../src/math/screen-rect';
import { RUNS } from './helpers/arbitraries';

const W = 320;
const H = 240;
const FOV = Math.PI / 2; // tan(fov / 2) = 1: NDC y = y / depth
const projection = mat4.perspectiveNO(new Float64Array(16), FOV, W / H, 0.1, 100);
/** The camera at the origin looking down -z: the view matrix is the identity. */
const viewProjection: ReadonlyMat4 = projection;
const whole = () => new Int32Array([0, 0, W, H]);

/** Pixel x, y (bottom-left origin) of an eye-space point in front of the camera. */
function pixel(m: ReadonlyMat4, p: readonly number[]): [number, number] {
  const c = vec4.transformMat4([0, 0, 0, 0], [p[0]!, p[1]!, p[2]!, 1], m);
  return [((c[0] / c[3]) * 0.5 + 0.5) * W, ((c[1] / c[3]) * 0.5 + 0.5) * H];
}

/** Each edge of `actual` within one pixel of `expected` (float32 corners round). */
function expectRectNear(actual: number[], expected: number[]): void {
  const edges = (r: number[]) => [r[0]!, r[1]!, r[0]! + r[2]!, r[1]! + r[3]!];
  const a = edges(actual);
  const e = edges(expected);
  for (let i = 0; i < 4; i++) expect(Math.abs(a[i]! - e[i]!), `edge ${i} of [${actual}] against [${expected}]`).toBeLessThanOrEqual(1);
}

function rect(corners: number[], m: ReadonlyMat4 = viewProjection, clip = whole()): { visible: boolean; rect: number[] } {
  const out = new Int32Array(4);
  const visible = polygonScreenRect(out, new Float32Array(corners), m, W, H, clip);
  return { visible, rect: Array.from(out) };
}

describe('polygonScreenRect', () => {
  it('a quad wholly in view: the tight pixel bounds of its corners', () => {
    // A wall at depth 5, x from -1 to 2, y from -0.5 to 1.5.
    const corners = [-1, -0.5, -5, 2, -0.5, -5, 2, 1.5, -5, -1, 1.5, -5];
    const [x0, y0] = pixel(viewProjection, [-1, -0.5, -5]);
    const [x1, y1] = pixel(viewProjection, [2, 1.5, -5]);
    expect(rect(corners)).toEqual({
      visible: true,
      rect: [Math.floor(x0), Math.floor(y0), Math.ceil(x1) - Math.floor(x0), Math.ceil(y1) - Math.floor(y0)],
    });
    // Worked out by hand: x_ndc = x / (5 · 4/3), y_ndc = y / 5.
    expect(rect(corners).rect).toEqual([136, 108, 72, 48]);
  });

  it('a floor running from behind the eye to depth 5: cut at the near plane, not the whole view', () => {
    // y = -1, x from -0.05 to 0.05, z from +5 (behind) to -5. The visible part starts at the
    // near plane (depth 0.1), where it spans x_ndc ±0.375 and y_ndc -10 (below the view).
    const corners = [-0.05, -1, 5, 0.05, -1, 5, 0.05, -1, -5, -0.05, -1, -5];
    const [, top] = pixel(viewProjection, [0, -1, -5]);
    const result = rect(corners);
    expect(result.visible).toBe(true);
    expectRectNear(result.rect, [100, 0, 120, Math.ceil(top)]);
    expect(Math.ceil(top)).toBe(96); // y_ndc = -1 / 5: pixel 0.4 · 240
  });

  it('a quad partly behind the eye, in view only as it nears the eye: bounds of the visible part', () => {
    // A strip at x = 0.1..0.2, y = 0.1..0.2, z from +1 to -1: its visible part (depth 0.1 to 1)
    // is nearest the axis at depth 1 and leaves the view (x_ndc > 1) as the depth falls.
    const corners = [0.1, 0.1, 1, 0.2, 0.1, 1, 0.2, 0.2, -1, 0.1, 0.2, -1];
    const result = rect(corners);
    // Its point nearest the axis on screen: (0.1, 0.2, -1), at x_ndc 0.075, y_ndc 0.2.
    const [x0, y0] = pixel(viewProjection, [0.1, 0.2, -1]);
    expect(result).toEqual({ visible: true, rect: [Math.floor(x0), Math.floor(y0), W - Math.floor(x0), H - Math.floor(y0)] });
  });

  it('wholly behind the eye, or wholly nearer than the near plane: nothing', () => {
    expect(rect([-1, -1, 2, 1, -1, 2, 1, 1, 2, -1, 1, 2])).toEqual({ visible: false, rect: [0, 0, 0, 0] });
    expect(rect([-1, -1, -0.05, 1, -1, -0.05, 1, 1, -0.05, -1, 1, -0.05])).toEqual({ visible: false, rect: [0, 0, 0, 0] });
  });

  it('wholly beyond the far plane: nothing; straddling it: the part before it', () => {
    expect(rect([-1, -1, -150, 1, -1, -150, 1, 1, -150, -1, 1, -150]).visible).toBe(false);
    // A floor y = -1 from depth 50 to 200: cut at depth 100, where y_ndc = -0.01.
    const result = rect([-1, -1, -50, 1, -1, -50, 1, -1, -200, -1, -1, -200]);
    expect(result.visible).toBe(true);
    const [, top] = pixel(viewProjection, [0, -1, -100]);
    expect(result.rect[1] + result.rect[3]).toBe(Math.ceil(top));
  });

  it('outside the view to one side: nothing', () => {
    expect(rect([20, -1, -5, 30, -1, -5, 30, 1, -5, 20, 1, -5]).visible).toBe(false);
    expect(rect([-1, 20, -5, 1, 20, -5, 1, 30, -5, -1, 30, -5]).visible).toBe(false);
  });

  it('clamped to the clip rectangle; nothing when outside it', () => {
    const everywhere = [-100, -100, -5, 100, -100, -5, 100, 100, -5, -100, 100, -5];
    expect(rect(everywhere).rect).toEqual([0, 0, W, H]);
    const clip = new Int32Array([40, 30, 100, 50]);
    expect(rect(everywhere, viewProjection, clip)).toEqual({ visible: true, rect: [40, 30, 100, 50] });
    // The wall of the first test ([136, 108, 72, 48]) against a clip rectangle beside it.
    const corners = [-1, -0.5, -5, 2, -0.5, -5, 2, 1.5, -5, -1, 1.5, -5];
    expect(rect(corners, viewProjection, new Int32Array([150, 100, 100, 100])).rect).toEqual([150, 108, 58, 48]);
    // A clip rectangle starting at the wall's right edge (pixel 208) or top edge (156).
    expect(rect(corners, viewProjection, new Int32Array([208, 0, 100, 240])).visible).toBe(false);
    expect(rect(corners, viewProjection, new Int32Array([0, 156, 320, 80])).visible).toBe(false);
    expect(rect(corners, viewProjection, new Int32Array([207, 155, 100, 80])).rect).toEqual([207, 155, 1, 1]);
    const beside = rect(corners, viewProjection, new Int32Array([0, 0, 100, 100]));
    expect(beside.visible).toBe(false);
    expect(beside.rect).toEqual([0, 0, 0, 0]);
    expect(rect(corners, viewProjection, new Int32Array([0, 0, 0, 0])).visible).toBe(false);
  });

  it('an oblique projection clips at its plane: a quad wholly behind it has no rectangle', () => {
    // Keep z < -3 (eye space), i.e. depth beyond 3: C = (0, 0, -1, -3).
    const oblique = obliqueProjectionNO(new Float64Array(16), projection, [0, 0, -1, -3]);
    expect(rect([-1, -1, -2, 1, -1, -2, 1, 1, -2, -1, 1, -2], oblique).visible).toBe(false);
    // A floor from depth 1 to 5: only depths 3 to 5 remain, y_ndc from -1/3 to -1/5.
    const floor = rect([-1, -1, -1, 1, -1, -1, 1, -1, -5, -1, -1, -5], oblique);
    // Widest at depth 3 (x_ndc ±0.25, y_ndc -1/3), highest at depth 5 (y_ndc -1/5).
    expect(floor.visible).toBe(true);
    expectRectNear(floor.rect, [120, 80, 80, 16]);
  });

  it('a polygon of more than four corners (a hexagon), also cut by the near plane', () => {
    const corners: number[] = [];
    for (let i = 0; i < 6; i++) corners.push(Math.cos((i * Math.PI) / 3), Math.sin((i * Math.PI) / 3), -4);
    const [x0] = pixel(viewProjection, [-1, 0, -4]);
    const [x1] = pixel(viewProjection, [1, 0, -4]);
    const [, y0] = pixel(viewProjection, [0, -Math.sin(Math.PI / 3), -4]);
    const [, y1] = pixel(viewProjection, [0, Math.sin(Math.PI / 3), -4]);
    expect(rect(corners).rect).toEqual([Math.floor(x0), Math.floor(y0), Math.ceil(x1) - Math.floor(x0), Math.ceil(y1) - Math.floor(y0)]);
    // A twelve-sided floor polygon (y = -1) round the eye, radius 10: its visible part (the
    // near half, cut at the near plane and the frustum) reaches the bottom of the view and,
    // at depth 10 straight ahead, y_ndc = -0.1.
    const floor: number[] = [];
    for (let i = 0; i < 12; i++) floor.push(10 * Math.cos((i * Math.PI) / 6), -1, 10 * Math.sin((i * Math.PI) / 6));
    const result = rect(floor);
    expect(result.visible).toBe(true);
    expectRectNear(result.rect, [0, 0, W, 108]);
  });

  it('a camera turned and moved: the tight bounds of the projected corners', () => {
    const view = mat4.lookAt(new Float64Array(16), [3, 2, 4], [0, 0.5, 0], [0, 1, 0]);
    const m = mat4.multiply(new Float64Array(16), projection, view);
    const corners = [-1, 0, 1, 1, 0.5, 1, 1, 1, -1, -1, 0.5, -1]; // a tilted parallelogram
    const xs: number[] = [];
    const ys: number[] = [];
    for (let i = 0; i < 12; i += 3) {
      const [x, y] = pixel(m, corners.slice(i, i + 3));
      xs.push(x);
      ys.push(y);
    }
    const x0 = Math.floor(Math.min(...xs));
    const y0 = Math.floor(Math.min(...ys));
    expectRectNear(rect(corners, m).rect, [x0, y0, Math.ceil(Math.max(...xs)) - x0, Math.ceil(Math.max(...ys)) - y0]);
  });

  it('leaves its inputs alone and writes only out', () => {
    const corners = new Float32Array([0.1, 0.1, 1, 0.2, 0.1, 1, 0.2, 0.2, -1, 0.1, 0.2, -1]);
    const copy = Float32Array.from(corners);
    const m = new Float64Array(viewProjection);
    const clip = whole();
    polygonScreenRect(new Int32Array(4), corners, m, W, H, clip);
    expect(Array.from(corners)).toEqual(Array.from(copy));
    expect(Array.from(m)).toEqual(Array.from(viewProjection));
    expect(Array.from(clip)).toEqual([0, 0, W, H]);
  });

  it('property: contains the image of every point of the quad the rasterizer would draw', () => {
    const coordinate = fc.integer({ min: -6000, max: 6000 }).map((i) => i / 1000);
    const point = fc.tuple(coordinate, coordinate, coordinate);
    const camera = mat4.lookAt(new Float64Array(16), [0.5, 1, 3], [0, 0, -2], [0, 1, 0]);
    const m = mat4.multiply(new Float64Array(16), projection, camera);
    fc.assert(
      fc.property(point, point, point, (a, b, c) => {
        // A parallelogram a, b, c, a + c - b.
        const d = [a[0] + c[0] - b[0], a[1] + c[1] - b[1], a[2] + c[2] - b[2]];
        const out = new Int32Array(4);
        const visible = polygonScreenRect(out, new Float32Array([...a, ...b, ...c, ...d]), m, W, H, whole());
        let outside = 0;
        for (let i = 0; i <= 10; i++) {
          for (let j = 0; j <= 10; j++) {
            const s = i / 10;
            const t = j / 10;
            const p = [0, 1, 2].map((k) => b[k]! + s * (a[k]! - b[k]!) + t * (c[k]! - b[k]!));
            const clip = vec4.transformMat4([0, 0, 0, 0], [p[0]!, p[1]!, p[2]!, 1], m);
            const w = clip[3];
            // Drawn: inside the clip volume, with a margin for float32 corners.
            const margin = 1e-4 * w;
            if (!(w > 1e-3) || Math.abs(clip[0]) > w - margin || Math.abs(clip[1]) > w - margin) continue;
            if (Math.abs(clip[2]) > w - margin) continue;
            const x = ((clip[0] / w) * 0.5 + 0.5) * W;
            const y = ((clip[1] / w) * 0.5 + 0.5) * H;
            const inside = x >= out[0]! - 1e-3 && x <= out[0]! + out[2]! + 1e-3 && y >= out[1]! - 1e-3 && y <= out[1]! + out[3]! + 1e-3;
            if (!visible || !inside) outside++;
          }
        }
        expect(outside, `drawn points outside [${Array.from(out)}]`).toBe(0);
      }),
      { numRuns: RUNS / 4 },
    );
  });
});

// Cases that mutation testing (npm run mutate) showed missing: each fails with one mutant.
describe('polygonScreenRect: clipping edge cases', () => {
  /** Clip space = (x, y, z, 1): NDC is the point itself, z inside -1..1 passes near and far. */
  const IDENTITY = mat4.create();

  it('a polygon of 11 corners, more than the first scratch holds: every corner counts', () => {
    // A regular 11-gon of radius 0.5 in NDC, corner 9 at angle π: x = -0.5, pixel 80. (The
    // scratch first holds 8 vertices: without growing, corners 8 to 10 would be lost and the
    // left edge be corner 7's, 0.5 cos(π - 4π/11) → pixel 112.)
    const corners: number[] = [];
    const xs: number[] = [];
    const ys: number[] = [];
    for (let i = 0; i < 11; i++) {
      const angle = Math.PI + ((i - 9) * 2 * Math.PI) / 11;
      corners.push(0.5 * Math.cos(angle), 0.5 * Math.sin(angle), 0);
      const [x, y] = pixel(IDENTITY, corners.slice(-3));
      xs.push(x);
      ys.push(y);
    }
    const result = rect(corners, IDENTITY);
    expect(result.visible).toBe(true);
    expect(result.rect[0]).toBe(80);
    const x0 = Math.floor(Math.min(...xs));
    const y0 = Math.floor(Math.min(...ys));
    expectRectNear(result.rect, [x0, y0, Math.ceil(Math.max(...xs)) - x0, Math.ceil(Math.max(...ys)) - y0]);
  });

  it('a rolled camera: x on screen depends on y in the scene', () => {
    // A 30° roll: screen x = x cos 30° - y sin 30°, y = x sin 30° + y cos 30°. The rectangle
    // x -0.4..0.4, y 0..0.4 spans x -0.5464..0.3464 (pixels 72.6 to 215.4) and y -0.2..0.5464
    // (pixels 96 to 185.6); were y added to x, it would span -0.3464..0.5464 instead.
    const roll = mat4.fromZRotation(new Float64Array(16), Math.PI / 6);
    const corners = [-0.4, 0, 0, 0.4, 0, 0, 0.4, 0.4, 0, -0.4, 0.4, 0];
    const result = rect(corners, roll);
    expect(result.visible).toBe(true);
    expectRectNear(result.rect, [72, 96, 216 - 72, 186 - 96]);
  });

  it('a corner nearly at the eye (w = 1e-7) is cut at w = 1e-6, as the rasterizer would', () => {
    // This matrix makes clip space (x, y, 0, z): the third coordinate of a corner is its w.
    // Corner B = (6e-8, 0, w 1e-7) projects to x = 0.6 (pixel 256); the edge A-B to it is cut at
    // w = 1e-6, where x / w is about 0.06: pixel 169.6, the right edge. The edge B-C is cut at
    // x / w = -0.39, y / w = 0.45. A = (0, 0, 1): pixel (160, 120); C = (-0.5, 0.5, 1): (80, 180).
    const m = mat4.fromValues(1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0);
    expect(rect([0, 0, 1, 6e-8, 0, 1e-7, -0.5, 0.5, 1], m)).toEqual({ visible: true, rect: [80, 120, 90, 60] });
  });

  it('fewer than three corners have no area', () => {
    expect(rect([-0.5, -0.5, 0, 0.5, 0.5, 0], IDENTITY)).toEqual({ visible: false, rect: [0, 0, 0, 0] });
    expect(rect([0.5, 0.5, 0], IDENTITY)).toEqual({ visible: false, rect: [0, 0, 0, 0] });
  });

  it('a corner exactly on the near plane is kept, whichever way round the polygon runs', () => {
    // A (-0.75, 0) at z = -1, on the near plane; P (0, 0.5) at z = -1.5 beyond it; B (0.5, -0.5)
    // at z = 0. The edge B-P is cut at z = -1, two thirds along: (1/6, 1/6). Pixels: A 40,
    // B 240 across; B 60, the cut 140 up.
    const P = [0, 0.5, -1.5];
    const A = [-0.75, 0, -1];
    const B = [0.5, -0.5, 0];
    const expected = { visible: true, rect: [40, 60, 200, 80] };
    expect(rect([...P, ...A, ...B], IDENTITY)).toEqual(expected);
    expect(rect([...B, ...A, ...P], IDENTITY)).toEqual(expected);
  });
});
