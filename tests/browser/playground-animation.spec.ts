import { expect, test } from '@playwright/test';
import { openPlayground } from './helpers/playground-page';

// The playground's Animation card (#24): the walking figure plays, Pause holds it, the slider
// scrubs, the picker switches the animation, and the snippet says so.

test('the Animation card plays the walking figure, pauses, scrubs and switches its animation', async ({ page }) => {
  test.setTimeout(90_000);
  const problems = await openPlayground(page, 200, 150);
  await page.click('#animation-walker');
  await page.waitForFunction(() => document.querySelector('planar-mirror')!.availableAnimations.length === 2);
  await expect(page.locator('#animation-name option')).toHaveText(['Walk', 'Idle']);
  // The click scrolled the card into view; the clock runs while the element is on screen.
  await page.locator('planar-mirror').scrollIntoViewIfNeeded();
  // It plays: the clip's time moves on and the button offers to pause.
  await page.waitForFunction(() => document.querySelector('planar-mirror')!.currentTime > 0.05);
  await expect(page.locator('#animation-play')).toHaveText('Pause');
  await page.locator('planar-mirror').screenshot({ path: 'test-results/playground-walker.png' });
  await page.click('#animation-play');
  await expect(page.locator('#animation-play')).toHaveText('Play');
  await page.locator('planar-mirror').scrollIntoViewIfNeeded();
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.paused)).toBe(true);
  // Scrub to 0.5 s.
  await page.locator('#animation-time').fill('0.5');
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.currentTime)).toBeCloseTo(0.5, 6);
  await expect(page.locator('#animation-clock')).toHaveText('0.50 s of 1.00 s');
  // The other animation: the attribute, the duration, the snippet.
  await page.selectOption('#animation-name', 'Idle');
  expect(await page.locator('planar-mirror').getAttribute('animation-name')).toBe('Idle');
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.duration)).toBe(2);
  await expect(page.locator('#snippet-code')).toContainText('animation-name="Idle"');
  await expect(page.locator('#snippet-code')).toContainText('autoplay');
  expect(problems).toEqual([]);
});
