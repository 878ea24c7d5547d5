import type { MeshData } from './mesh-data.js';
import { fillHoles } from './push-pull-fill.js';

// The full mesh's normals as an object-space normal map over its own uv layout, so that a
// simplified level (the same uvs at the vertices it keeps) can shade with the full mesh's
// normals: a level chosen by its positions alone keeps the silhouette within half a pixel, and
// its interior then lights as the full mesh does instead of bending the normals over larger
// triangles (docs/FIDELITY.md measured what that bending costs). Only a layout where no two
// triangles share uv space can carry this: a mirrored or tiled layout would give one texel two
// normals, so such a mesh is refused.

/** An object-space normal map of a mesh: xyz = 2 rgb - 1, in its uv layout. */
export interface NormalBake {
  /** Width and height in texels (square). */
  readonly size: number;
  /** RGBA8, row 0 at the smallest v (glTF's top of the image), alpha 255. */
  readonly pixels: Uint8ClampedArray;
  /** The mesh's uv to the map's coordinates (column-major 3 x 3, as a texture's uvTransform). */
  readonly uvTransform: Float32Array;
}

/** Texels kept empty around the layout, so that filtering at its edge reads filled texels. */
const MARGIN_TEXELS = 4;
/** Texels claimed by two triangles, as a fraction of those covered, above which the layout overlaps. */
const MAX_OVERLAP = 0.01;
/** Triangles rasterized between the yields of {@link normalBakeSteps}. */
const TRIANGLES_PER_STEP = 4096;
/** Texels a triangle of the full mesh gets on average, at least: its normals vary within it by no more than across it. */
const TEXELS_PER_TRIANGLE = 16;
const MIN_SIZE = 256;
const MAX_SIZE = 2048;

/** The map's size for `mesh`: a power of two giving each triangle about TEXELS_PER_TRIANGLE texels. */
export function normalBakeSize(mesh: MeshData): number {
  const wanted = Math.sqrt((mesh.indices.length / 3) * TEXELS_PER_TRIANGLE);
  let size = MIN_SIZE;
  while (size < wanted && size < MAX_SIZE) size *= 2;
  return size;
}

/** {@link bakeObjectNormals} in steps: yields between batches of triangles (a caller may end its task there). */
export function* normalBakeSteps(mesh: MeshData, size = normalBakeSize(mesh)): Generator<void, NormalBake | null, undefined> {
  const uvs = mesh.uvs;
  if (uvs === undefined) return null;
  const box = uvBox(uvs);
  if (box === null) return null;
  const [uMin, vMin, uMax, vMax] = box;
  const inner = 1 - (2 * MARGIN_TEXELS) / size;
  const su = inner / (uMax - uMin);
  const sv = inner / (vMax - vMin);
  const ou = MARGIN_TEXELS / size - uMin * su;
  const ov = MARGIN_TEXELS / size - vMin * sv;
  const normals = new Float32Array(size * size * 3);
  const owner = new Int32Array(size * size);
  const raster = { normals, owner, size, covered: 0, overlapped: 0 };
  const indices = mesh.indices;
  const triangles = indices.length / 3;
  for (let t = 0; t < triangles; t++) {
    rasterizeTriangle(raster, mesh, indices[3 * t], indices[3 * t + 1], indices[3 * t + 2], t + 1, su, sv, ou, ov);
    if ((t + 1) % TRIANGLES_PER_STEP === 0) yield;
  }
  if (raster.covered === 0 || raster.overlapped > raster.covered * MAX_OVERLAP) return null;
  yield;
  fillHoles(normals, owner, size);
  return { size, pixels: encodeNormals(normals), uvTransform: new Float32Array([su, 0, 0, 0, sv, 0, ou, ov, 1]) };
}

/**
 * The object-space normal map of `mesh`'s interpolated normals over its first uv set, or null
 * when it has no uvs, its uvs span no area, or its triangles overlap in uv space (more than
 * MAX_OVERLAP of the covered texels claimed twice).
 */
export function bakeObjectNormals(mesh: MeshData, size = normalBakeSize(mesh)): NormalBake | null {
  const steps = normalBakeSteps(mesh, size);
  for (;;) {
    const step = steps.next();
    if (step.done) return step.value;
  }
}

/** [uMin, vMin, uMax, vMax] of the uvs, or null when one is not finite or they span no area. */
function uvBox(uvs: Float32Array): [number, number, number, number] | null {
  let uMin = Infinity;
  let vMin = Infinity;
  let uMax = -Infinity;
  let vMax = -Infinity;
  for (let i = 0; i < uvs.length; i += 2) {
    const u = uvs[i];
    const v = uvs[i + 1];
    if (!Number.isFinite(u) || !Number.isFinite(v)) return null;
    if (u < uMin) uMin = u;
    if (u > uMax) uMax = u;
    if (v < vMin) vMin = v;
    if (v > vMax) vMax = v;
  }
  return uMax > uMin && vMax > vMin ? [uMin, vMin, uMax, vMax] : null;
}

interface Raster {
  readonly normals: Float32Array;
  /** The triangle (its index + 1) whose normal a texel holds; 0: none yet. */
  readonly owner: Int32Array;
  readonly size: number;
  covered: number;
  overlapped: number;
}

/**
 * One edge's function, its ends taken in a fixed order (by x, then y), so that the two triangles
 * sharing the edge compute the same value at a texel, one with each sign: a texel centre on the
 * edge belongs to exactly one of them (the one whose `side` is +1), none to both.
 */
class Edge {
  x0 = 0;
  y0 = 0;
  dx = 0;
  dy = 0;
  /** +1 or -1: the sign that makes the value positive inside the triangle; +1 also owns a texel centre on the edge. */
  side = 1;

  set(px: number, py: number, qx: number, qy: number, interiorSign: number): void {
    const swap = px > qx || (px === qx && py > qy);
    this.x0 = swap ? qx : px;
    this.y0 = swap ? qy : py;
    this.dx = swap ? px - qx : qx - px;
    this.dy = swap ? py - qy : qy - py;
    this.side = swap ? -interiorSign : interiorSign;
  }

  /** The edge function at (x, y), positive inside the triangle; NaN-free for finite input. */
  at(x: number, y: number): number {
    return this.side * (this.dx * (y - this.y0) - this.dy * (x - this.x0));
  }
}

const edgeA = new Edge();
const edgeB = new Edge();
const edgeC = new Edge();

function inside(edge: Edge, value: number): boolean {
  return value > 0 || (value === 0 && edge.side > 0);
}

/** Writes triangle (a, b, c)'s interpolated normal into the texels whose centres it covers. */
function rasterizeTriangle(r: Raster, mesh: MeshData, a: number, b: number, c: number, id: number, su: number, sv: number, ou: number, ov: number): void {
  const uvs = mesh.uvs!;
  const size = r.size;
  const ax = (uvs[2 * a] * su + ou) * size;
  const ay = (uvs[2 * a + 1] * sv + ov) * size;
  const bx = (uvs[2 * b] * su + ou) * size;
  const by = (uvs[2 * b + 1] * sv + ov) * size;
  const cx = (uvs[2 * c] * su + ou) * size;
  const cy = (uvs[2 * c + 1] * sv + ov) * size;
  const area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  if (!(Math.abs(area) > 1e-12)) return;
  const sign = area > 0 ? 1 : -1;
  // Edge k is opposite vertex k: its value over the area is that vertex's barycentric weight.
  edgeA.set(bx, by, cx, cy, sign);
  edgeB.set(cx, cy, ax, ay, sign);
  edgeC.set(ax, ay, bx, by, sign);
  const x0 = Math.max(0, Math.ceil(Math.min(ax, bx, cx) - 0.5));
  const x1 = Math.min(size - 1, Math.floor(Math.max(ax, bx, cx) - 0.5));
  const y0 = Math.max(0, Math.ceil(Math.min(ay, by, cy) - 0.5));
  const y1 = Math.min(size - 1, Math.floor(Math.max(ay, by, cy) - 0.5));
  const n = mesh.normals;
  const inverse = 1 / Math.abs(area);
  for (let y = y0; y <= y1; y++) {
    const py = y + 0.5;
    for (let x = x0; x <= x1; x++) {
      const px = x + 0.5;
      const ea = edgeA.at(px, py);
      const eb = edgeB.at(px, py);
      const ec = edgeC.at(px, py);
      if (!inside(edgeA, ea) || !inside(edgeB, eb) || !inside(edgeC, ec)) continue;
      const wa = ea * inverse;
      const wb = eb * inverse;
      const wc = ec * inverse;
      const texel = y * size + x;
      const held = r.owner[texel];
      if (held === 0) r.covered++;
      else if (held !== id) r.overlapped++;
      r.owner[texel] = id;
      const o = texel * 3;
      r.normals[o] = wa * n[3 * a] + wb * n[3 * b] + wc * n[3 * c];
      r.normals[o + 1] = wa * n[3 * a + 1] + wb * n[3 * b + 1] + wc * n[3 * c + 1];
      r.normals[o + 2] = wa * n[3 * a + 2] + wb * n[3 * b + 2] + wc * n[3 * c + 2];
    }
  }
}

/** Unit normals as RGBA8 (xyz = 2 rgb - 1, alpha 255); a zero vector becomes +Z. */
function encodeNormals(normals: Float32Array): Uint8ClampedArray {
  const texels = normals.length / 3;
  const out = new Uint8ClampedArray(texels * 4);
  for (let i = 0; i < texels; i++) {
    let x = normals[3 * i];
    let y = normals[3 * i + 1];
    let z = normals[3 * i + 2];
    const length = Math.hypot(x, y, z);
    if (length > 0) {
      x /= length;
      y /= length;
      z /= length;
    } else {
      z = 1;
    }
    out[4 * i] = Math.round((x * 0.5 + 0.5) * 255);
    out[4 * i + 1] = Math.round((y * 0.5 + 0.5) * 255);
    out[4 * i + 2] = Math.round((z * 0.5 + 0.5) * 255);
    out[4 * i + 3] = 255;
  }
  return out;
}
