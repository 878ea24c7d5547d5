import { expect, test, type Page } from '@playwright/test';
import { openBlankPage } from './helpers/element-page';

// Issue #12, finding 1: the element takes no touch or wheel input without camera-controls
// (the page scrolls over it as over a div); with them, vertical swipes still scroll the page
// (touch-action: pan-y) while horizontal ones orbit, the wheel zooms unless disable-zoom, and
// the controls stay within min-/max-camera-orbit.

test.use({ hasTouch: true });

/** A tall page with one 200 x 150 box near its top: a <planar-mirror> with `attributes`, or a plain div. */
async function tallPage(page: Page, box: string): Promise<void> {
  await page.evaluate(async (box) => {
    document.body.innerHTML = `<div style="height: 20px"></div>${box}<div style="height: 3000px"></div>`;
    const element = document.querySelector('planar-mirror');
    if (element) await new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
    window.scrollTo(0, 0);
  }, box);
}

/** A one-finger swipe by CDP touch events over (x, y), `dx`, `dy` px in 10 steps; returns how far the page scrolled. */
async function swipe(page: Page, x: number, y: number, dx: number, dy: number): Promise<number> {
  const cdp = await page.context().newCDPSession(page);
  const point = (i: number) => [{ x: x + (dx * i) / 10, y: y + (dy * i) / 10, id: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: point(0) });
  for (let i = 1; i <= 10; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: point(i) });
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await page.waitForTimeout(300);
  return page.evaluate(() => window.scrollY);
}

async function wheel(page: Page): Promise<{ scrolled: number; distance: number | undefined }> {
  await page.mouse.move(100, 90);
  await page.mouse.wheel(0, 200);
  await page.waitForTimeout(300);
  return page.evaluate(() => ({ scrolled: window.scrollY, distance: document.querySelector('planar-mirror')?.cameraOrbit[2] }));
}

test('a vertical swipe scrolls the page over the element, with or without controls, as over a div', async ({ page }) => {
  await openBlankPage(page);
  await tallPage(page, '<div style="width: 200px; height: 150px; background: #ccc"></div>');
  // A 150 px swipe scrolls at least 100 px (more with the fling after it, which depends on
  // the events' timing); before the fix, over the element, it scrolled 0.
  const overDiv = await swipe(page, 100, 100, 0, -150);
  expect(overDiv, 'a plain div: the page scrolls').toBeGreaterThan(100);

  await tallPage(page, '<planar-mirror paused style="width: 200px; height: 150px"></planar-mirror>');
  const touchAction = await page.evaluate(() => getComputedStyle(document.querySelector('planar-mirror')!.shadowRoot!.querySelector('canvas')!).touchAction);
  expect(touchAction).toBe('auto');
  expect(await swipe(page, 100, 100, 0, -150), 'no controls: the page scrolls').toBeGreaterThan(100);

  await tallPage(page, '<planar-mirror paused camera-controls interpolation-decay="0" style="width: 200px; height: 150px"></planar-mirror>');
  expect(await page.evaluate(() => getComputedStyle(document.querySelector('planar-mirror')!.shadowRoot!.querySelector('canvas')!).touchAction)).toBe('pan-y');
  expect(await swipe(page, 100, 100, 0, -150), 'controls: a vertical swipe still scrolls the page').toBeGreaterThan(100);
  // A horizontal swipe orbits and leaves the page where it is (once the last swipe's fling,
  // slower on a loaded machine, has ended).
  await page.waitForTimeout(500);
  await page.evaluate(() => window.scrollTo(0, 0));
  const before = await page.evaluate(() => document.querySelector('planar-mirror')!.cameraOrbit[0]);
  expect(await swipe(page, 150, 100, -100, 0), 'a horizontal swipe: no scroll').toBe(0);
  const after = await page.evaluate(() => document.querySelector('planar-mirror')!.cameraOrbit[0]);
  // 100 px at 0.4° per px, dragged to the left: the azimuth grows by 40°.
  expect(after - before).toBeCloseTo(40, 0);
});

test('the wheel: scrolls the page without controls, zooms with them (no scroll), scrolls again with disable-zoom', async ({ page }) => {
  await openBlankPage(page);
  await tallPage(page, '<planar-mirror paused style="width: 200px; height: 150px"></planar-mirror>');
  const plain = await wheel(page);
  expect(plain).toEqual({ scrolled: 200, distance: 9 });

  await tallPage(page, '<planar-mirror paused camera-controls style="width: 200px; height: 150px"></planar-mirror>');
  const zoomed = await wheel(page);
  expect(zoomed.scrolled).toBe(0);
  // One notch's delta is clamped to 100: exp(100 * 0.002) = 1.22 times further out.
  expect(zoomed.distance).toBeCloseTo(9 * Math.exp(0.2), 3);

  await tallPage(page, '<planar-mirror paused camera-controls disable-zoom style="width: 200px; height: 150px"></planar-mirror>');
  expect(await wheel(page)).toEqual({ scrolled: 200, distance: 9 });
  // disable-zoom: + and - do nothing either.
  await page.focus('planar-mirror');
  await page.keyboard.press('+');
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.cameraOrbit[2])).toBe(9);
});

test('min-camera-orbit / max-camera-orbit bound the controls; interpolation eases the drawn camera towards the goal', async ({ page }) => {
  await openBlankPage(page);
  await tallPage(page, '<planar-mirror paused camera-controls min-camera-orbit="20 10 5" max-camera-orbit="40 30 12" style="width: 200px; height: 150px"></planar-mirror>');
  await page.focus('planar-mirror');
  for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowLeft');
  for (let i = 0; i < 6; i++) await page.keyboard.press('ArrowDown');
  for (let i = 0; i < 20; i++) await page.keyboard.press('+');
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.cameraOrbit)).toEqual([20, 10, 5]);
  for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowRight');
  for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowUp');
  for (let i = 0; i < 20; i++) await page.keyboard.press('-');
  expect(await page.evaluate(() => document.querySelector('planar-mirror')!.cameraOrbit)).toEqual([40, 30, 12]);

  // Eased: one 16 ms frame after a 10° turn covers 1 - exp(-16 / 50) = 27% of it; later frames the rest.
  const eased = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    element.setAttribute('camera-orbit', '30 20 9');
    element.setAttribute('interpolation-decay', '50');
    const shown = () => {
      const view = element.toDataURL();
      return view;
    };
    const still = shown();
    element.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowRight' }));
    const goal = element.cameraOrbit[0];
    element.drawFrames(1, 0.016);
    const partway = shown();
    element.drawFrames(60, 0.016);
    const arrived = shown();
    element.setAttribute('interpolation-decay', '0');
    element.setAttribute('camera-orbit', '35 20 9');
    const jumped = shown();
    return { goal, moved: partway !== still, arrivedIsJump: arrived === jumped, partwayIsJump: partway === jumped };
  });
  expect(eased).toEqual({ goal: 35, moved: true, arrivedIsJump: true, partwayIsJump: false });
});
