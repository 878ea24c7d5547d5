import type { ReadonlyMat4 } from 'gl-matrix';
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

/**
 * Writes a gathered copy's row at `at` of `rows`: `model`'s upper three rows, and in the fourth
 * `material`'s PER_COPY_FIELDS (its colour, and metalness and roughness packed in one number);
 * whether any of the 16 numbers changed.
 */
export function writeCopyRow(rows: Float32Array, at: number, model: ReadonlyMat4, material: MeshMaterial): boolean {
  const c = material.color;
  // Rounded as the texture will hold them, so an unchanged slot compares equal.
  const r = Math.fround(c[0]);
  const g = Math.fround(c[1]);
  const b = Math.fround(c[2]);
  const metalRough = packMetalRough(material.metalness, material.roughness);
  let changed = rows[at + 3] !== r || rows[at + 7] !== g || rows[at + 11] !== b || rows[at + 15] !== metalRough;
  for (let column = 0; column < 4; column++) {
    for (let k = 0; k < 3; k++) {
      const value = Math.fround(model[column * 4 + k]);
      if (rows[at + column * 4 + k] === value) continue;
      rows[at + column * 4 + k] = value;
      changed = true;
    }
  }
  rows[at + 3] = r;
  rows[at + 7] = g;
  rows[at + 11] = b;
  rows[at + 15] = metalRough;
  return changed;
}
