import { expect, test, type Page } from '@playwright/test';
import {
  addShape,
  countPixels,
  differingPixels,
  frameStats,
  isRed,
  mountElement,
  openBlankPage,
  pixelAt,
  readPixels,
  ScreenProjector,
  type Pixels,
} from './helpers/element-page';

// Clipping at a mirror's plane in every pass of the mirrors seen inside it, the deepest
// recursion, and culling of mirrors that lie behind the mirror they are seen in.

/** Records every `error` event's detail on the page (they do not bubble: caught while capturing). */
async function recordErrorEvents(page: Page): Promise<void> {
  await page.evaluate(() => {
    const log: unknown[] = [];
    (window as unknown as { errorEvents: unknown[] }).errorEvents = log;
    document.addEventListener('error', (event) => log.push((event as unknown as CustomEvent).detail), true);
  });
}

async function errorEvents(page: Page): Promise<{ type: string; attribute?: string }[]> {
  return page.evaluate(() => (window as unknown as { errorEvents: { type: string; attribute?: string }[] }).errorEvents);
}

/** The frame drawn with every mirror's clipping set to `clipping` (CLIPPING in the markup). */
async function renderWith(page: Page, clipping: string, attributes: string, inner: string): Promise<Pixels> {
  await mountElement(page, attributes.replaceAll('CLIPPING', clipping), inner.replaceAll('CLIPPING', clipping));
  return readPixels(page);
}

test.describe('clipping and recursion', () => {
  let problems: string[] = [];
  test.beforeEach(async ({ page }) => {
    problems = await openBlankPage(page);
  });
  test.afterEach(() => expect(problems).toEqual([]));

  // The corridor of two facing mirrors (mirrors.spec.ts): walls at x = +1 and x = -1, a red
  // sphere at (0, 0, 0.9), the camera at (-0.9, 0, 0) looking along +x. Its images lie at
  // x = 2, 4, 6, ... and level k sees one mirror, so the frame has one reflection pass per level.
  const corridor = (recursion: string) =>
    `paused preset="none" plane="-1 0 0 1" size="8 4" alpha="0.1" disable-shadows camera-target="0 0 0" camera-orbit="270 0 0.9" recursion="${recursion}"`;
  const farWall = '<mirror-surface plane="1 0 0 1" size="8 4" alpha="0.1"></mirror-surface>';

  for (const recursion of ['8', '12']) {
    test(`facing mirrors at recursion="${recursion}" (the maximum) draw every level, fire load, report no render error`, async ({ page }) => {
      await recordErrorEvents(page);
      // mountElement waits for load (before the fix every frame threw, and it never came).
      await mountElement(page, corridor(recursion), farWall);
      await addShape(page, 'Sphere', { position: [0, 0, 0.9], radius: 0.2, color: '#ff0000' });
      const frame = await frameStats(page);
      expect(frame.reflectionPasses, 'reflection passes (one per level)').toBe(8);
      // The fourth image (x = 8, three levels deeper than recursion 3 reaches) is drawn.
      const projector = new ScreenProjector([270, 0, 0.9], [0, 0, 0]);
      const [x, y] = projector.project([8, 0, 0.9 + 0.12]);
      const pixels = await readPixels(page);
      expect(isRed(pixelAt(pixels, x, y)), `fourth image at ${x.toFixed(0)}, ${y.toFixed(0)}: ${pixelAt(pixels, x, y)}`).toBe(true);
      const events = await errorEvents(page);
      expect(events.filter((event) => event.type !== 'attribute'), 'render errors').toEqual([]);
      // 12 is clamped to 8, with one warning; 8 is accepted silently.
      expect(events.filter((event) => event.attribute === 'recursion').length).toBe(recursion === '8' ? 0 : 1);
    });
  }

  // clipping="discard" must show what "oblique" shows (within antialiasing): every pass of a
  // mirror seen in a reflection (mask, depth reset, surface, panel) is cut at the discard plane.
  // Where a wall reaches under the floor, the floor seen in the wall sees the wall again, and
  // the part of it under the floor (now above it) must not show: before the fix, 586 to 981 of
  // these 19,200 pixels differed.
  const wallUnderFloor = '<mirror-surface plane="1 0 0 4" size="8 4" center="-4 1 0" up="0 1 0" alpha="0.2" clipping="CLIPPING"></mirror-surface>';
  const facingWalls =
    '<mirror-surface plane="1 0 0 4" size="8 4" up="0 1 0" alpha="0.2" clipping="CLIPPING"></mirror-surface>' +
    '<mirror-surface plane="-1 0 0 4" size="8 4" up="0 1 0" alpha="0.2" clipping="CLIPPING"></mirror-surface>';
  const cases: { name: string; attributes: string; inner: string }[] = [
    {
      name: 'a wall mirror reaching under a floor mirror, recursion 2',
      attributes: 'paused time="1" alpha="0.2" disable-shadows clipping="CLIPPING" recursion="2"',
      inner: wallUnderFloor,
    },
    {
      name: 'nested mirrors (a floor, facing walls reaching under it), recursion 2',
      attributes: 'paused time="1" alpha="0.2" disable-shadows clipping="CLIPPING" recursion="2" camera-orbit="30 25 12"',
      inner: facingWalls,
    },
    {
      name: 'nested mirrors (a floor, facing walls reaching under it), recursion 3',
      attributes: 'paused time="1" alpha="0.2" disable-shadows clipping="CLIPPING" recursion="3" camera-orbit="30 25 12"',
      inner: facingWalls,
    },
  ];
  for (const { name, attributes, inner } of cases) {
    test(`discard agrees with oblique: ${name}`, async ({ page }) => {
      const oblique = await renderWith(page, 'oblique', attributes, inner);
      const discard = await renderWith(page, 'discard', attributes, inner);
      // What remains is the one-pixel seam where a wall crosses the floor's plane: 0 to 21 px.
      expect(differingPixels(oblique, discard, 24), 'pixels differing by more than 24/255').toBeLessThanOrEqual(40);
    });
  }

  test('a wall mirror behind a small wall mirror shows nothing in it, in either mode (the issue\'s second case)', async ({ page }) => {
    // The small mirror stands at x = -2, the big one behind it at x = -4, both facing +x: in
    // the small mirror's reflection the big one lies on the clipped side (it used to show as a
    // grey panel with clipping="discard").
    const attributes = 'paused time="1" plane="1 0 0 2" size="3 3" center="-2 1.5 0" up="0 1 0" alpha="0" disable-shadows clipping="CLIPPING"';
    const behind = '<mirror-surface plane="1 0 0 4" size="8 4" center="-4 2 0" up="0 1 0" clipping="CLIPPING"></mirror-surface>';
    const projector = new ScreenProjector([30, 25, 9]);
    const small = [[-2, 0, 1.5], [-2, 0, -1.5], [-2, 3, -1.5], [-2, 3, 1.5]] as const;
    const inSmall = (x: number, y: number) => projector.insidePolygon(small, x, y, -1.5);
    const frames: Record<string, Pixels> = {};
    for (const clipping of ['oblique', 'discard']) {
      const alone = await renderWith(page, clipping, attributes, '');
      const both = await renderWith(page, clipping, attributes, behind);
      frames[clipping] = both;
      let changed = 0;
      let inside = 0;
      for (let y = 0; y < alone.height; y++) {
        for (let x = 0; x < alone.width; x++) {
          if (!inSmall(x, y)) continue;
          inside++;
          const a = pixelAt(alone, x, y);
          const b = pixelAt(both, x, y);
          if (Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2])) > 24) changed++;
        }
      }
      expect(inside, 'pixels inside the small mirror').toBeGreaterThan(500);
      expect(changed, `pixels inside the small mirror changed by the mirror behind it (${clipping})`).toBe(0);
    }
    expect(differingPixels(frames.oblique, frames.discard, 24), 'pixels differing between the modes').toBeLessThanOrEqual(40);
  });

  test('a mirror wholly behind the mirror it is seen in gets no reflection level', async ({ page }) => {
    // Under the floor, facing down: from the camera above it is seen from behind (a panel,
    // culled); in the floor's reflection it floats above the floor facing up, but it lies
    // wholly on the clipped side of the floor's plane, so it is culled there too (with
    // clipping="none" nothing is clipped, and it gets its pass: the artefact that mode shows).
    const counts: Record<string, [number, number]> = {};
    for (const clipping of ['oblique', 'discard', 'none']) {
      await mountElement(
        page,
        `paused time="1" disable-shadows recursion="2" clipping="${clipping}"`,
        `<mirror-surface plane="0 -1 0 -2" size="2 2" up="0 0 -1" clipping="${clipping}"></mirror-surface>`,
      );
      const frame = await frameStats(page);
      counts[clipping] = [frame.reflectionPasses, frame.mirrorsCulled];
    }
    // [reflection passes, mirrors culled]
    expect(counts.oblique).toEqual([1, 2]);
    expect(counts.discard).toEqual([1, 2]);
    expect(counts.none[0], 'reflection passes with clipping="none"').toBe(2);
  });

  test('settings.scissor = false: the same pixels, and no culling against the mirror\'s rectangle', async ({ page }) => {
    // A 3 x 3 floor mirror and a red sphere off to its side: its reflection (at 22, 82) is
    // outside the mirror's screen rectangle (x from 46 to 111), so the reflected pass culls it
    // while the scissor is on.
    await mountElement(page, 'paused time="1" size="3 3" disable-shadows camera-orbit="30 25 9"');
    await addShape(page, 'Sphere', { position: [-2.5, 0.5, 2.5], radius: 0.4, color: '#ff0000' });
    const scissored = await readPixels(page);
    const on = await frameStats(page);
    await page.evaluate(() => {
      window.planarMirrorRenderer(document.querySelector('planar-mirror')!)!.settings.scissor = false;
    });
    const unscissored = await readPixels(page);
    const off = await frameStats(page);
    expect(countPixels(scissored, isRed), 'red pixels (the real sphere)').toBeGreaterThan(30);
    expect(differingPixels(scissored, unscissored, 24), 'pixels changed by turning the scissor off').toBe(0);
    expect(on.objectsCulled - off.objectsCulled, 'objects culled only against the rectangle').toBeGreaterThan(0);
  });
});
