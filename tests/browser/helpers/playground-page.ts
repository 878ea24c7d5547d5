import type { Page } from '@playwright/test';

/**
 * Opens the playground with its element made small (the software rasterizer is slow) and its
 * clock frozen at t = 1, after the first frame; returns the list that page errors and console
 * errors are recorded in.
 *
 * The playground opens on a model (index.html's `src="models/vase.glb"`). With `scene` 'teapot'
 * (the default, for the tests of the stages, the Material card and the controls, all told with
 * the teapot) the page is opened as if its markup had no `src`: the attribute is taken off before
 * the playground's script runs (deferred module scripts run after readyState 'interactive'), so
 * no test waits for a model it does not look at.
 */
export async function openPlayground(page: Page, width: number, height: number, scene: 'teapot' | 'model' = 'teapot'): Promise<string[]> {
  const problems: string[] = [];
  page.on('pageerror', (error) => problems.push(error.message));
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(message.text());
  });
  await page.setViewportSize({ width: 900, height: 700 });
  if (scene === 'teapot') {
    await page.addInitScript(() => {
      document.addEventListener('readystatechange', () => {
        if (document.readyState === 'interactive') document.querySelector('planar-mirror')?.removeAttribute('src');
      });
    });
  }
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
