// The glTF 2.0 metallic-roughness BRDF (the specification's appendix B), term by term, as the
// lit shader evaluates it (src/shaders/pbr-chunks.ts): Lambert diffuse and GGX specular with
// the height-correlated Smith visibility and Schlick's Fresnel. The CPU copies exist for the
// unit tests and for the panel program, which works a flat panel's light out once per draw.

/** The smallest GGX alpha used: a perfectly smooth lobe would be a delta the shader cannot sample. */
export const MIN_ALPHA = 0.002;

/** GGX alpha from the artist's (perceptual) roughness: alpha = roughness², at least MIN_ALPHA. */
export function alphaFromRoughness(roughness: number): number {
  return Math.max(roughness * roughness, MIN_ALPHA);
}

/**
 * The GGX (Trowbridge-Reitz) normal distribution D(h) = α² / (π ((n·h)² (α² − 1) + 1)²):
 * integrates, times n·h, to 1 over the hemisphere.
 */
export function distributionGGX(nDotH: number, alpha: number): number {
  const a2 = alpha * alpha;
  const f = nDotH * nDotH * (a2 - 1) + 1;
  return a2 / (Math.PI * f * f);
}

/**
 * The height-correlated Smith visibility V = G / (4 (n·l)(n·v)) for GGX (Heitz 2014), the form
 * the Khronos sample viewer uses: 0.5 / (n·l √((n·v)² (1 − α²) + α²) + n·v √((n·l)² (1 − α²) + α²)).
 */
export function visibilitySmithGGX(nDotL: number, nDotV: number, alpha: number): number {
  const a2 = alpha * alpha;
  const ggxV = nDotL * Math.sqrt(nDotV * nDotV * (1 - a2) + a2);
  const ggxL = nDotV * Math.sqrt(nDotL * nDotL * (1 - a2) + a2);
  const sum = ggxV + ggxL;
  return sum > 0 ? 0.5 / sum : 0;
}

/** Schlick's Fresnel F = f0 + (1 − f0)(1 − v·h)⁵ for one channel. */
export function fresnelSchlick(f0: number, vDotH: number): number {
  const m = Math.min(Math.max(1 - vDotH, 0), 1);
  return f0 + (1 - f0) * m * m * m * m * m;
}

/**
 * The split sum's environment BRDF (Karis 2013) for one roughness and n·v: the scale a and bias
 * b of f0 in ∫ f_spec (n·l) dl = f0 · a + b, for this file's D and V (so it agrees with the direct
 * light's specular), integrated with `sampleCount` half vectors drawn from the distribution of
 * visible normals ({@link sampleVisibleNormalGGX}): each weighs G2 / G1(v), nearly constant, so
 * 128 samples are within 0.5% even at roughness 1 and grazing views (GGX's own density, whose
 * samples fall below the horizon there, was 3% off). Writes [a, b] into `out`.
 */
export function integrateEnvironmentBRDF(
  out: Float32Array | Float64Array | number[],
  offset: number,
  roughness: number,
  nDotV: number,
  sampleCount: number,
): void {
  const alpha = alphaFromRoughness(roughness);
  const vx = Math.sqrt(Math.max(0, 1 - nDotV * nDotV));
  const vz = nDotV;
  const a2 = alpha * alpha;
  // Smith's masking of the view, G1(v) = 2 n·v / (n·v + √(α² + (1 − α²)(n·v)²)).
  const g1 = (2 * vz) / (vz + Math.sqrt(a2 + (1 - a2) * vz * vz));
  let a = 0;
  let b = 0;
  for (let i = 0; i < sampleCount; i++) {
    hammersley(point, i, sampleCount);
    sampleVisibleNormalGGX(half, vx, vz, point[0], point[1], alpha);
    const vDotH = vx * half[0] + vz * half[2];
    const nDotL = 2 * vDotH * half[2] - vz;
    if (nDotL <= 0 || vDotH <= 0) continue;
    // f_spec (n·l) / pdf(l) with pdf(l) = G1(v) D (v·h) / (n·v) / (4 v·h): G2 / G1(v), G2 = 4 V (n·l)(n·v).
    const weight = (4 * visibilitySmithGGX(nDotL, vz, alpha) * nDotL * vz) / g1;
    const m = 1 - vDotH;
    const fc = m * m * m * m * m;
    a += (1 - fc) * weight;
    b += fc * weight;
  }
  out[offset] = a / sampleCount;
  out[offset + 1] = b / sampleCount;
}

const point = [0, 0];
const half = [0, 0, 0];

/**
 * A GGX half vector about +Z drawn from the distribution of normals visible from v = (vx, 0, vz)
 * (Heitz, "Sampling the GGX Distribution of Visible Normals", JCGT 7(4), 2018), for the point
 * (u1, u2) of the unit square; its density is G1(v) max(0, v·h) D(h) / (n·v). Writes (x, y, z).
 */
export function sampleVisibleNormalGGX(out: Float64Array | number[], vx: number, vz: number, u1: number, u2: number, alpha: number): Float64Array | number[] {
  // The view stretched to the hemisphere configuration (α = 1).
  const hx = alpha * vx;
  const length = Math.hypot(hx, vz);
  const sx = hx / length;
  const sz = vz / length;
  // An orthonormal frame about it: T1 = (0, 1, 0) (v has no y), T2 = S × T1 = (−sz, 0, sx).
  const r = Math.sqrt(u1);
  const phi = 2 * Math.PI * u2;
  const t1 = r * Math.cos(phi);
  const s = 0.5 * (1 + sz);
  const t2 = (1 - s) * Math.sqrt(Math.max(0, 1 - t1 * t1)) + s * r * Math.sin(phi);
  const up = Math.sqrt(Math.max(0, 1 - t1 * t1 - t2 * t2));
  // N = t1 T1 + t2 T2 + up S, then unstretched.
  const nx = alpha * (-t2 * sz + up * sx);
  const ny = alpha * t1;
  const nz = Math.max(0, t2 * sx + up * sz);
  const n = Math.hypot(nx, ny, nz);
  out[0] = nx / n;
  out[1] = ny / n;
  out[2] = nz / n;
  return out;
}

/**
 * The environment BRDF table the lit shader reads: `size` x `size` (a, b) pairs, n·v along x
 * (texel centres, from 0.5 / size) and roughness along y from 0 to 1 inclusive (row y is
 * roughness y / (size − 1), so the common 0 and 1 are read exactly: the shader reads row
 * coordinate (roughness (size − 1) + 0.5) / size). Made once per context at start-up, on the CPU
 * (32 x 32 with 128 samples: 35-45 ms on this project's 2-core machine, so a context makes it a few
 * rows a task: gl/brdf-table-slices.ts).
 */
export function environmentBRDFTable(size: number, sampleCount: number): Float32Array {
  const table = new Float32Array(size * size * 2);
  environmentBRDFRows(table, size, sampleCount, 0, size);
  return table;
}

/**
 * Rows `from` to `to` (exclusive) of {@link environmentBRDFTable} written into `table` (size x
 * size x 2), so the table can be made a few rows a task (gl/brdf-table-slices.ts).
 */
export function environmentBRDFRows(table: Float32Array, size: number, sampleCount: number, from: number, to: number): void {
  for (let y = from; y < to; y++) {
    for (let x = 0; x < size; x++) {
      integrateEnvironmentBRDF(table, 2 * (y * size + x), y / (size - 1), (x + 0.5) / size, sampleCount);
    }
  }
}

/**
 * Khronos PBR Neutral tone mapping (the Khronos 3D Commerce group's operator for product
 * images): colours below 0.76 pass through unchanged but for a small toe offset, so a base
 * colour under neutral light is shown as authored; brighter ones compress towards white and
 * desaturate a little, hue kept. Linear RGB in, linear RGB in 0..1 out; writes into `out`.
 */
export function toneMapPBRNeutral(out: Float64Array | number[], r: number, g: number, b: number): Float64Array | number[] {
  const startCompression = 0.8 - 0.04;
  const desaturation = 0.15;
  const x = Math.min(r, g, b);
  const offset = x < 0.08 ? x - 6.25 * x * x : 0.04;
  r -= offset;
  g -= offset;
  b -= offset;
  const peak = Math.max(r, g, b);
  if (peak < startCompression) {
    out[0] = r;
    out[1] = g;
    out[2] = b;
    return out;
  }
  const d = 1 - startCompression;
  const newPeak = 1 - (d * d) / (peak + d - startCompression);
  const scale = newPeak / peak;
  const mixAmount = 1 - 1 / (desaturation * (peak - newPeak) + 1);
  out[0] = r * scale * (1 - mixAmount) + newPeak * mixAmount;
  out[1] = g * scale * (1 - mixAmount) + newPeak * mixAmount;
  out[2] = b * scale * (1 - mixAmount) + newPeak * mixAmount;
  return out;
}

/** The sRGB transfer function (IEC 61966-2-1): linear 0..1 to the encoded value 0..1. */
export function linearToSRGB(value: number): number {
  if (value <= 0.0031308) return 12.92 * Math.max(value, 0);
  return 1.055 * Math.pow(Math.min(value, 1), 1 / 2.4) - 0.055;
}

/** The inverse of {@link linearToSRGB}. */
export function srgbToLinear(value: number): number {
  if (value <= 0.04045) return value / 12.92;
  return Math.pow((value + 0.055) / 1.055, 2.4);
}

/**
 * The i-th of n points of the Hammersley set on the unit square, (i / n, radical inverse of i
 * in base 2): a low-discrepancy sequence for the environment prefilter's samples.
 */
export function hammersley(out: Float64Array | number[], i: number, n: number): Float64Array | number[] {
  let bits = i >>> 0;
  bits = ((bits << 16) | (bits >>> 16)) >>> 0;
  bits = (((bits & 0x55555555) << 1) | ((bits & 0xaaaaaaaa) >>> 1)) >>> 0;
  bits = (((bits & 0x33333333) << 2) | ((bits & 0xcccccccc) >>> 2)) >>> 0;
  bits = (((bits & 0x0f0f0f0f) << 4) | ((bits & 0xf0f0f0f0) >>> 4)) >>> 0;
  bits = (((bits & 0x00ff00ff) << 8) | ((bits & 0xff00ff00) >>> 8)) >>> 0;
  out[0] = i / n;
  out[1] = bits / 4294967296;
  return out;
}

/**
 * A GGX-distributed half vector about +Z for the point (u, v) of the unit square: cos θ =
 * √((1 − v) / (1 + (α² − 1) v)), φ = 2πu. Its density over half vectors is D(h)(n·h).
 * Writes (x, y, z) into `out`.
 */
export function importanceSampleGGX(out: Float64Array | number[], u: number, v: number, alpha: number): Float64Array | number[] {
  const a2 = alpha * alpha;
  const cosTheta = Math.sqrt((1 - v) / (1 + (a2 - 1) * v));
  const sinTheta = Math.sqrt(Math.max(0, 1 - cosTheta * cosTheta));
  const phi = 2 * Math.PI * u;
  out[0] = sinTheta * Math.cos(phi);
  out[1] = sinTheta * Math.sin(phi);
  out[2] = cosTheta;
  return out;
}

/**
 * The source mip level to read one prefilter sample from (filtered importance sampling,
 * Křivánek and Colbert 2008): half the log2 ratio of the sample's solid angle 1 / (count · pdf)
 * to a source texel's 4π / (6 size²), where the pdf of the reflected direction is D (n·h) / (4 v·h)
 * and n = v. Never below 0.
 */
export function prefilterSourceLod(nDotH: number, alpha: number, sampleCount: number, sourceSize: number): number {
  // With n = v, v·h = n·h, so pdf = D / 4.
  const pdf = distributionGGX(nDotH, alpha) / 4;
  const sampleSolidAngle = 1 / (sampleCount * pdf + 1e-4);
  const texelSolidAngle = (4 * Math.PI) / (6 * sourceSize * sourceSize);
  return Math.max(0.5 * Math.log2(sampleSolidAngle / texelSolidAngle), 0);
}
