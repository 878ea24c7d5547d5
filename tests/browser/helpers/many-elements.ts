import type { Page } from '@playwright/test';
import { installFrameReader } from './frame-reader';

/** What the page reports about one element's current frame (computed in the page: small). */
export interface FrameSummary {
  width: number;
  height: number;
  /** Pixels of the teapot's gold (the same test as element-page's isWarm). */
  warm: number;
  /** Mean luminance over an 8 x 6 grid of cells, row by row. */
  cells: number[];
}

/**
 * Mounts `count` elements (each `width` x `height` CSS px, with `attributes(i)`) in one page and
 * waits for every `load` event.
 */
export async function mountMany(
  page: Page,
  count: number,
  width: number,
  height: number,
  attributes: (i: number) => string,
): Promise<void> {
  const markup = Array.from({ length: count }, (_, i) => `<planar-mirror style="display:inline-block;width:${width}px;height:${height}px" ${attributes(i)}></planar-mirror>`);
  await page.evaluate(async (markup) => {
    document.body.innerHTML = markup.join('');
    const elements = [...document.querySelectorAll('planar-mirror')];
    const loads = elements.map((element) => new Promise<void>((resolve) => element.addEventListener('load', () => resolve(), { once: true })));
    let timer = 0;
    const timeout = new Promise<never>((_, reject) => {
      timer = window.setTimeout(() => reject(new Error(`not every element fired load within 30 s`)), 30_000);
    });
    await Promise.race([Promise.all(loads), timeout]);
    clearTimeout(timer);
  }, markup);
}

/** Draws each selected element's frame now (toDataURL) and summarises it. */
export async function summarise(page: Page, selector = 'planar-mirror'): Promise<FrameSummary[]> {
  await installFrameReader(page);
  return page.evaluate(async (selector) => {
    const out: FrameSummary[] = [];
    for (const element of [...document.querySelectorAll(selector)] as HTMLElementTagNameMap['planar-mirror'][]) {
      const image = await window.planarMirrorFrame!(element);
      const data = image.data;
      let warm = 0;
      const sums = new Array<number>(48).fill(0);
      const counts = new Array<number>(48).fill(0);
      for (let y = 0; y < image.height; y++) {
        for (let x = 0; x < image.width; x++) {
          const i = (y * image.width + x) * 4;
          const r = data[i], g = data[i + 1], b = data[i + 2];
          if (r > 60 && r - b > 35 && g - b > 10) warm++;
          const cell = Math.floor((y * 6) / image.height) * 8 + Math.floor((x * 8) / image.width);
          sums[cell] += 0.2126 * r + 0.7152 * g + 0.0722 * b;
          counts[cell]++;
        }
      }
      out.push({ width: image.width, height: image.height, warm, cells: sums.map((s, i) => s / Math.max(1, counts[i])) });
    }
    return out;
  }, selector);
}

/** Mean absolute difference of two summaries' cells (luminance levels, 0..255). */
export function cellDifference(a: FrameSummary, b: FrameSummary): number {
  let total = 0;
  for (let i = 0; i < a.cells.length; i++) total += Math.abs(a.cells[i] - b.cells[i]);
  return total / a.cells.length;
}

/** The shared context's GPU object counts, via the element's debug surface. */
export async function gpuObjects(page: Page): Promise<{ created: number; deleted: number; live: number; meshes: number; elements: number } | null> {
  return page.evaluate(() => {
    const info = window.planarMirrorDebug();
    return info && { created: info.created, deleted: info.deleted, live: info.live, meshes: info.meshes, elements: info.elements };
  });
}
