import { expect, test } from '@playwright/test';

test('a WebGL2 context with an 8-bit stencil buffer masks drawing', async ({ page }) => {
  await page.goto('/tests/browser/pages/stencil.html');
  const result = await page.waitForFunction(() => (window as unknown as { harnessResult?: unknown }).harnessResult);
  const value = (await result.jsonValue()) as Record<string, unknown>;
  expect(value.webgl2).toBe(true);
  expect(value.contextStencil).toBe(true);
  expect(value.stencilBits).toBe(8);
  // The mask is the left 32 columns of a 64x64 canvas: 2048 pixels, and none outside.
  expect(value.redInside).toBe(32 * 64);
  expect(value.redOutside).toBe(0);
  expect(value.glError).toBe(0);
});
