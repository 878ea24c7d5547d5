import type { Page } from '@playwright/test';

/** The in-page reader's name on `window` (see {@link installFrameReader}). */
declare global {
  interface Window {
    /** Draws the element's frame now (`toDataURL()`) and returns its RGBA pixels, rows top to bottom. */
    planarMirrorFrame?: (element: HTMLElementTagNameMap['planar-mirror']) => Promise<ImageData>;
  }
}

/**
 * The one pixel read-back of every browser test, run in the page: the element draws a frame
 * into a PNG data URL, which is decoded and read with a 2D canvas. Self-contained (Playwright
 * sends its source to the page), so it cannot call anything else of the test.
 */
async function frameOf(element: HTMLElementTagNameMap['planar-mirror']): Promise<ImageData> {
  // Simplified levels still being made would change a later frame: draw after them.
  await window.planarMirrorDetailSettled?.();
  const image = new Image();
  image.src = element.toDataURL();
  await image.decode();
  const canvas = document.createElement('canvas');
  canvas.width = image.width;
  canvas.height = image.height;
  const context = canvas.getContext('2d')!;
  context.drawImage(image, 0, 0);
  return context.getImageData(0, 0, image.width, image.height);
}

/**
 * Puts the reader on the current page as `window.planarMirrorFrame`, for in-page code that
 * summarises frames without sending them to the test. Safe to call again.
 */
export async function installFrameReader(page: Page): Promise<void> {
  await page.evaluate(`window.planarMirrorFrame ??= ${frameOf.toString()}`);
}
