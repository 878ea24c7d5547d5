import { evaluateBezierPatch } from './bezier-patch.js';
import type { MeshData } from './mesh-data.js';
import { TEAPOT_PATCH_COUNT, TEAPOT_PATCHES, TEAPOT_VERTICES } from './teapot-patches.js';
import { requireIntegerInRange, requirePositiveFinite } from './validate.js';
import { weldVertices } from './weld-vertices.js';

/** Most segments per patch edge accepted: 32 · 129² ≈ 530k vertices before welding. */
export const TEAPOT_MAX_SEGMENTS = 128;

/** Normals closer than this across a seam are averaged; further apart they stay a crease. */
const CREASE_ANGLE = (60 * Math.PI) / 180;

/** How far (in patch parameters) to step off a pole, where ∂S/∂u vanishes, to find its normal. */
const POLE_STEP = 1e-4;
const poleSample = new Float64Array(9);

// The data's extremes along z: the bottom's centre (z = 0) and the lid's apex (z = 3.15).
const [Z_MIN, Z_MAX] = zRange(TEAPOT_VERTICES);

/**
 * The Utah teapot (Newell's 32 Bezier patches, with the bottom) as an indexed triangle mesh.
 *
 * Frame: y up, the spout towards +x and the handle towards -x; the data's z-up (x, y, z) becomes
 * (x, z, -y), a proper rotation, so winding is kept. Scaled and centred like three.js's
 * TeapotGeometry: y spans exactly -size..size (bottom to the lid's knob), x and z stay centred on
 * the body's axis (so x reaches further towards the spout than towards the handle).
 *
 * Each patch is sampled on a (segments + 1)² grid with analytic normals (∂S/∂u × ∂S/∂v, stepped
 * off the poles of the lid and the bottom where that cross product vanishes). Coincident vertices
 * along seams are welded with their normals averaged unless they differ by more than 60°, and the
 * zero-area triangles at the poles are dropped: 64 · segments² - 8 · segments triangles (4032 at
 * 8 segments, as three.js's; at 1 segment the spout's flat tip loses 4 more).
 * Fronts are counter-clockwise seen from outside. Note that the mesh is open (the rim, the spout's
 * mouth and the gap under the lid show its inside), so draw it without back-face culling if
 * those should be visible.
 */
export function createTeapotGeometry(size = 1, segments = 8): MeshData {
  requirePositiveFinite('createTeapotGeometry', 'size', size);
  const n = requireIntegerInRange('createTeapotGeometry', 'segments', segments, 1, TEAPOT_MAX_SEGMENTS);
  const perPatch = (n + 1) * (n + 1);
  const positions = new Float64Array(TEAPOT_PATCH_COUNT * perPatch * 3);
  const normals = new Float64Array(positions.length);
  // Each patch maps the whole image, (u, v) its Bézier parameters (as three.js's TeapotGeometry).
  const uvs = new Float64Array(TEAPOT_PATCH_COUNT * perPatch * 2);
  const indices = new Uint32Array(TEAPOT_PATCH_COUNT * n * n * 6);
  const control = new Float64Array(48);
  const sample = new Float64Array(9);
  const scale = size / ((Z_MAX - Z_MIN) / 2);
  const zCentre = (Z_MAX + Z_MIN) / 2;
  let o = 0;
  let t = 0;

  for (let patch = 0; patch < TEAPOT_PATCH_COUNT; patch++) {
    for (let k = 0; k < 16; k++) {
      const src = TEAPOT_PATCHES[patch * 16 + k] * 3;
      // z up → y up: (x, y, z) → (x, z, -y), then scale about the vertical centre.
      control[k * 3] = TEAPOT_VERTICES[src] * scale;
      control[k * 3 + 1] = (TEAPOT_VERTICES[src + 2] - zCentre) * scale;
      control[k * 3 + 2] = -TEAPOT_VERTICES[src + 1] * scale;
    }
    const first = o / 3;
    for (let j = 0; j <= n; j++) {
      for (let i = 0; i <= n; i++) {
        const u = i / n;
        const v = j / n;
        evaluateBezierPatch(sample, control, u, v);
        positions[o] = sample[0];
        positions[o + 1] = sample[1];
        positions[o + 2] = sample[2];
        uvs[(o / 3) * 2] = u;
        uvs[(o / 3) * 2 + 1] = 1 - v;
        patchNormal(normals, o, sample, control, u, v);
        o += 3;
      }
    }
    // Grid corners a (i, j), b (i+1, j), c (i+1, j+1), d (i, j+1): since b - a ≈ ∂S/∂u and
    // d - a ≈ ∂S/∂v, (a, b, c) and (a, c, d) are counter-clockwise about ∂S/∂u × ∂S/∂v, which
    // points outwards on every patch of this data set.
    for (let j = 0; j < n; j++) {
      for (let i = 0; i < n; i++) {
        const a = first + j * (n + 1) + i;
        const b = a + 1;
        const d = a + n + 1;
        const c = d + 1;
        indices[t++] = a;
        indices[t++] = b;
        indices[t++] = c;
        indices[t++] = a;
        indices[t++] = c;
        indices[t++] = d;
      }
    }
  }
  return weldVertices(positions, normals, indices, { tolerance: size * 1e-6, creaseAngle: CREASE_ANGLE, uvs });
}

/**
 * Writes the unit normal ∂S/∂u × ∂S/∂v at (u, v) into out[o..o+2]. Where it vanishes (a row of
 * coincident control points: the lid's and the bottom's poles) it steps a little into the patch;
 * if that fails too it writes zero and the welder falls back to the triangles' normals.
 */
function patchNormal(
  out: Float64Array,
  o: number,
  sample: Float64Array,
  control: Float64Array,
  u: number,
  v: number,
): void {
  let nx = sample[4] * sample[8] - sample[5] * sample[7];
  let ny = sample[5] * sample[6] - sample[3] * sample[8];
  let nz = sample[3] * sample[7] - sample[4] * sample[6];
  let len = Math.hypot(nx, ny, nz);
  const tiny = 1e-10 * (Math.hypot(sample[3], sample[4], sample[5]) + Math.hypot(sample[6], sample[7], sample[8])) ** 2;
  if (len <= tiny) {
    const scratch = evaluateBezierPatch(poleSample, control, stepInside(u), stepInside(v));
    nx = scratch[4] * scratch[8] - scratch[5] * scratch[7];
    ny = scratch[5] * scratch[6] - scratch[3] * scratch[8];
    nz = scratch[3] * scratch[7] - scratch[4] * scratch[6];
    len = Math.hypot(nx, ny, nz);
  }
  if (len > 0 && Number.isFinite(len)) {
    out[o] = nx / len;
    out[o + 1] = ny / len;
    out[o + 2] = nz / len;
  }
}

function stepInside(t: number): number {
  return t < 0.5 ? t + POLE_STEP : t - POLE_STEP;
}

function zRange(vertices: Float32Array): [number, number] {
  let min = Infinity;
  let max = -Infinity;
  for (let i = 2; i < vertices.length; i += 3) {
    min = Math.min(min, vertices[i]);
    max = Math.max(max, vertices[i]);
  }
  return [min, max];
}
