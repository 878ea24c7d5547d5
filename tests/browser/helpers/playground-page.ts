import type { Page } from '@playwright/test';

/**
 * Opens the playground with its element made small (the software rasterizer is slow) and its
 * clock frozen at t = 1, after the first frame; returns the list that page errors and console
 * errors are recorded in.
 */
export async function openPlayground(page: Page, width: number, height: number): Promise<string[]> {
  const problems: string[] = [];
  page.on('pageerror', (error) => problems.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(message.text());
  });
  await page.setViewportSize({ width: 900, height: 700 });
  await page.goto('/');
  await page.evaluate(
    async ([width, height]) => {
      const element = document.querySelector('planar-mirror')!;
      element.style.width = `${width}px`;
      element.style.height = `${height}px`;
      element.setAttribute('paused', '');
      element.setAttribute('time', '1');
      if (!element.stats) await new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
    },
    [width, height] as const,
  );
  return problems;
}
