import { expect, test, type Page } from '@playwright/test';
import {
  addShape,
  mountElement,
  openBlankPage,
  pixelAt,
  readPixels,
  ScreenProjector,
  type Pixels,
} from './helpers/element-page';

// `center`: a wall mirror on x = -4 placed by the point it is centred on, not by the plane's
// point nearest the origin. Without it, the 4 x 2 quad below spans y -1..1; with
// center="-4 1 0" it stands on y = 0 and spans y 0..2.

const ORBIT: [number, number, number] = [70, 5, 7];
const TARGET: [number, number, number] = [-4, 0.5, 0];
const BACKGROUND: [number, number, number] = [0x20, 0x20, 0x20];

// The element's own mirror is moved far below and out of view: only the wall is drawn.
const ELEMENT = `background="#202020" paused preset="none" disable-shadows plane="0 1 0 100" size="1 1" camera-target="${TARGET.join(' ')}" camera-orbit="${ORBIT.join(' ')}"`;
const WALL = '<mirror-surface plane="1 0 0 4" size="4 2" center="-4 1 0" alpha="0.25"></mirror-surface>';

/** Whether the pixel where `point` projects differs from the clear colour (the mirror is there). */
function showsMirror(pixels: Pixels, projector: ScreenProjector, point: readonly [number, number, number]): boolean {
  const [x, y] = projector.project(point);
  const rgb = pixelAt(pixels, x, y);
  return rgb.some((value, i) => Math.abs(value - BACKGROUND[i]) > 8);
}

/** Sets one attribute on the `<mirror-surface>`, collecting the warnings and `error` events it causes. */
async function setWallAttribute(page: Page, name: string, value: string) {
  return page.evaluate(
    ([name, value]) => {
      const child = document.querySelector('mirror-surface')!;
      const warnings: string[] = [];
      const events: { type: string; attribute?: string; value?: string }[] = [];
      const originalWarn = console.warn;
      console.warn = (...args: unknown[]) => warnings.push(args.map(String).join(' '));
      const onError = (event: Event) => events.push((event as CustomEvent).detail);
      child.addEventListener('error', onError);
      child.setAttribute(name, value);
      child.removeEventListener('error', onError);
      console.warn = originalWarn;
      const m = child.mirror;
      return { warnings, events, hasCenter: m.hasCenter, center: Array.from(m.center), corners: Array.from(m.corners) };
    },
    [name, value] as const,
  );
}

test.describe('mirror center', () => {
  let problems: string[] = [];
  test.beforeEach(async ({ page }) => {
    problems = await openBlankPage(page);
  });
  test.afterEach(() => expect(problems).toEqual([]));

  test('a wall mirror stands where center puts it, moves live, and keeps its centre on a bad value', async ({ page }, info) => {
    const projector = new ScreenProjector(ORBIT, TARGET);
    await mountElement(page, ELEMENT, WALL);
    // A red ball in front of the wall: its image in the mirror proves the quad reflects.
    await addShape(page, 'Sphere', { position: [-3, 1, -1], radius: 0.3, color: '#ff0000' });
    const centred = await readPixels(page);
    await page.screenshot({ path: '/tmp/mirror-center-centred.png' });
    await info.attach('centred', { path: '/tmp/mirror-center-centred.png', contentType: 'image/png' });

    const upper: [number, number, number] = [-4, 1.6, 1]; // inside y 0..2 only
    const lower: [number, number, number] = [-4, -0.6, 1]; // inside the un-centred y -1..1 only
    expect(showsMirror(centred, projector, upper), 'the centred quad is drawn').toBe(true);
    expect(showsMirror(centred, projector, lower), 'nothing where the un-centred quad would be').toBe(false);
    const image = projector.project([-5, 1, -1]);
    const [r, g, b] = pixelAt(centred, image[0], image[1]);
    expect(r > 2 * g && r > 2 * b, `the ball's image in the mirror at ${image.map(Math.round)}: ${[r, g, b]}`).toBe(true);

    // Live: centred 1 below the floor, it takes the un-centred place (half under the floor).
    const moved = await setWallAttribute(page, 'center', '-4 -1 0');
    expect(moved.events).toEqual([]);
    const below = await readPixels(page);
    await page.screenshot({ path: '/tmp/mirror-center-moved.png' });
    expect(showsMirror(below, projector, upper), 'moved away from the upper probe').toBe(false);
    expect(showsMirror(below, projector, lower), 'moved onto the lower probe').toBe(true);

    // A point off the plane is projected onto it: x = -2 gives the same quad as x = -4.
    const offPlane = await setWallAttribute(page, 'center', '-2 1 0');
    const onPlane = await setWallAttribute(page, 'center', '-4 1 0');
    expect(offPlane.corners).toEqual(onPlane.corners);
    expect(onPlane.corners.filter((_, i) => i % 3 === 0)).toEqual([-4, -4, -4, -4]);

    // A bad value: a warning naming center and the value, an `error` event, the last good centre kept.
    const bad = await setWallAttribute(page, 'center', '1 2');
    expect(bad.events).toHaveLength(1);
    expect(bad.events[0]).toMatchObject({ type: 'attribute', attribute: 'center', value: '1 2' });
    expect(bad.warnings.some((w) => w.includes('center') && w.includes('"1 2"')), bad.warnings.join('\n')).toBe(true);
    expect(bad.hasCenter).toBe(true);
    expect(bad.center).toEqual([-4, 1, 0]);
    expect(bad.corners).toEqual(onPlane.corners);
    const after = await readPixels(page);
    expect(showsMirror(after, projector, upper)).toBe(true);
    expect(showsMirror(after, projector, lower)).toBe(false);

    // Removed: back to the plane's point nearest the origin (y -1..1).
    const removed = await page.evaluate(() => {
      const child = document.querySelector('mirror-surface')!;
      child.removeAttribute('center');
      return { hasCenter: child.mirror.hasCenter, ys: Array.from(child.mirror.corners).filter((_, i) => i % 3 === 1) };
    });
    expect(removed).toEqual({ hasCenter: false, ys: [-1, -1, 1, 1] });
  });

  test('the center property and addMirror({ center }) place the quad too', async ({ page }) => {
    await mountElement(page, 'paused preset="none" disable-shadows');
    const result = await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      const errors: string[] = [];
      element.addEventListener('error', (event) => errors.push((event as unknown as CustomEvent).detail.attribute));
      console.warn = () => {};
      element.plane = [1, 0, 0, 4];
      element.size = [8, 4];
      element.center = [-4, 2, 0];
      const first = Array.from(element.mirrors[0].corners);
      element.center = [1, 2] as unknown as [number, number, number];
      const kept = element.center;
      element.center = null;
      const cleared = element.center;
      const added = element.addMirror({ plane: [0, 0, 1, 4], size: [8, 4], center: [0, 2, -4] });
      return { first, kept, cleared, added: Array.from(added.corners), errors };
    });
    const ys = (corners: number[]) => corners.filter((_, i) => i % 3 === 1);
    expect(ys(result.first)).toEqual([0, 0, 4, 4]);
    expect(result.kept).toEqual([-4, 2, 0]);
    expect(result.cleared).toBeNull();
    expect(ys(result.added)).toEqual([0, 0, 4, 4]);
    expect(result.errors).toEqual(['center']);
  });
});
