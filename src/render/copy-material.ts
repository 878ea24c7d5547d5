import type { MeshMaterial } from '../scene/material.js';

/**
 * The material fields a gathered copy carries itself (in its matrix's fourth row, which an affine
 * matrix leaves (0, 0, 0, 1)): its colour and, packed in one number, its metalness and
 * roughness. Materials that differ only in these are one class: their copies are one draw.
 */
export const PER_COPY_FIELDS: ReadonlySet<string> = new Set(['color', 'metalness', 'roughness']);

/** Whether `name` is one of PER_COPY_FIELDS: string comparisons, cheaper than the set's lookup once a field a material a frame. */
export function isPerCopyField(name: string): boolean {
  return name === 'color' || name === 'metalness' || name === 'roughness';
}

/** Steps of metalness and of roughness: 12 bits each, so that both fit a float's 24-bit mantissa exactly. */
const STEPS = 4095;

/** Metalness and roughness (each clamped to 0..1) in one float: round(m * 4095) * 4096 + round(r * 4095). */
export function packMetalRough(metalness: number, roughness: number): number {
  const m = Math.round(Math.min(Math.max(metalness, 0), 1) * STEPS);
  const r = Math.round(Math.min(Math.max(roughness, 0), 1) * STEPS);
  return m * 4096 + r;
}

/** The inverse of {@link packMetalRough} (as the lit shader's COPIES variant unpacks it), for tests. */
export function unpackMetalRough(packed: number): [number, number] {
  const m = Math.floor(packed / 4096);
  return [m / STEPS, (packed - m * 4096) / STEPS];
}

/** Writes `material`'s per-copy fields into the fourth row of the column-major matrix at `at`. */
export function writeCopyMaterial(matrices: Float32Array, at: number, material: MeshMaterial): void {
  const c = material.color;
  matrices[at + 3] = c[0];
  matrices[at + 7] = c[1];
  matrices[at + 11] = c[2];
  matrices[at + 15] = packMetalRough(material.metalness, material.roughness);
}
