import type { Page } from '@playwright/test';
import { frameStats, pixelAt, type Pixels } from './element-page';

// What the levels-of-detail tests share: waiting for the levels, and counting what they change.

/**
 * Pixels of `after` that differ from `before` by more than `tolerance` and take no colour of
 * `before`'s 3 x 3 neighbourhood either: changes that are not an edge moving by under a pixel.
 */
export function changesBeyondEdges(before: Pixels, after: Pixels, tolerance: number): number {
  const near = (p: number[], q: number[]) => Math.max(Math.abs(p[0] - q[0]), Math.abs(p[1] - q[1]), Math.abs(p[2] - q[2])) <= tolerance;
  let count = 0;
  for (let y = 0; y < after.height; y++) {
    for (let x = 0; x < after.width; x++) {
      const p = pixelAt(after, x, y);
      let found = false;
      for (let dy = -1; dy <= 1 && !found; dy++) {
        for (let dx = -1; dx <= 1 && !found; dx++) {
          const qx = x + dx, qy = y + dy;
          if (qx >= 0 && qy >= 0 && qx < after.width && qy < after.height && near(p, pixelAt(before, qx, qy))) found = true;
        }
      }
      if (!found) count++;
    }
  }
  return count;
}

/** Draws until the triangle count stops falling (levels, and bakes, are made between frames). */
export async function settledTriangles(page: Page, rounds = 60, waitMs = 150): Promise<number> {
  let last = Infinity;
  for (let round = 0; round < rounds; round++) {
    const triangles = (await frameStats(page)).triangles;
    if (triangles === last) return triangles;
    last = triangles;
    await page.waitForTimeout(waitMs);
  }
  throw new Error(`the triangle count was still changing after ${rounds} frames (${last})`);
}
