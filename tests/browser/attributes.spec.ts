import { expect, test } from '@playwright/test';
import { MAX_RECURSION } from '../../src/render/renderer';
import { mountElement, openBlankPage, readPixels } from './helpers/element-page';

// Every attribute: a good value reaches the typed property; bad values warn (naming the
// attribute and value), fire `error`, keep the last good value, and the element keeps rendering.

interface Case {
  attribute: string;
  property: string;
  good: string;
  expected: unknown;
  bad: string[];
}

const CASES: Case[] = [
  { attribute: 'plane', property: 'plane', good: '0, 2, 0, 0', expected: [0, 1, 0, 0], bad: ['0 0 0 1', '0 1 0', '0 1 0 0 5', 'a b c d', 'NaN 1 0 0', '0 Infinity 0 0', ''] },
  { attribute: 'alpha', property: 'alpha', good: '0.25', expected: 0.25, bad: ['-0.1', '1.5', 'half', '', 'NaN', '0.5 0.5'] },
  { attribute: 'clipping', property: 'clipping', good: 'discard', expected: 'discard', bad: ['obliq', '', 'true'] },
  { attribute: 'masking', property: 'masking', good: 'none', expected: 'none', bad: ['stencils', '1'] },
  { attribute: 'size', property: 'size', good: '6 3', expected: [6, 3], bad: ['0 3', '-1 2', '4', 'big', '1e400 1'] },
  { attribute: 'up', property: 'up', good: '0 0 1', expected: [0, 0, 1], bad: ['0 0 0', '1 2', 'up'] },
  { attribute: 'center', property: 'center', good: '-4, 2 0', expected: [-4, 2, 0], bad: ['1 2', '1 2 3 4', 'a b c', '1 NaN 1', '1e39 0 0', ''] },
  { attribute: 'shadow-map-size', property: 'shadowMapSize', good: '512', expected: 512, bad: ['500', '64', '8192', 'big'] },
  { attribute: 'recursion', property: 'recursion', good: '3', expected: 3, bad: ['0', '1.5', '-2', 'deep'] },
  { attribute: 'time', property: 'time', good: '2.5', expected: 2.5, bad: ['-1', 'noon', 'Infinity'] },
  { attribute: 'camera-orbit', property: 'cameraOrbit', good: '45 30 10', expected: [45, 30, 10], bad: ['45 95 10', '45 30 0', '45 30', 'x y z'] },
  { attribute: 'camera-target', property: 'cameraTarget', good: '1 2 3', expected: [1, 2, 3], bad: ['1 2', 'a 1 1', '1 NaN 1'] },
  { attribute: 'preset', property: 'preset', good: 'none', expected: 'none', bad: ['scene', ''] },
  { attribute: 'min-camera-orbit', property: 'minCameraOrbit', good: '-90 auto 2', expected: '-90 auto 2', bad: ['0 0', '0 95 1', '0 0 0', 'a b c'] },
  { attribute: 'interpolation-decay', property: 'interpolationDecay', good: '0', expected: 0, bad: ['-1', 'slow', '20000'] },
  { attribute: 'loading', property: 'loading', good: 'eager', expected: 'eager', bad: ['soon', ''] },
  { attribute: 'reveal', property: 'reveal', good: 'manual', expected: 'manual', bad: ['later'] },
];

/** HTML boolean attributes: present is on whatever the value, absent off. */
const BOOLEANS = [
  ['fresnel', 'fresnel'],
  ['disable-shadows', 'disableShadows'],
  ['paused', 'paused'],
  ['camera-controls', 'cameraControls'],
  ['disable-zoom', 'disableZoom'],
  ['auto-rotate', 'autoRotate'],
] as const;

test.describe('attributes', () => {
  test.beforeEach(async ({ page }) => {
    await openBlankPage(page);
    await mountElement(page, 'paused');
  });

  for (const c of CASES) {
    test(`${c.attribute}: good and bad values`, async ({ page }) => {
      const result = await page.evaluate(
        ({ attribute, property, good, bad }) => {
          const element = document.querySelector('planar-mirror')!;
          const read = () => JSON.parse(JSON.stringify((element as unknown as Record<string, unknown>)[property]));
          const warnings: string[] = [];
          const originalWarn = console.warn;
          console.warn = (...args: unknown[]) => warnings.push(args.join(' '));
          const events: { type: string; attribute?: string; value?: string; message: string }[] = [];
          element.addEventListener('error', (event) => events.push((event as unknown as CustomEvent).detail));
          element.setAttribute(attribute, good);
          const afterGood = read();
          const rejected: { value: string; kept: boolean; event: boolean; warned: boolean }[] = [];
          for (const value of bad) {
            const before = JSON.stringify(read());
            const eventsBefore = events.length;
            const warningsBefore = warnings.length;
            element.setAttribute(attribute, value);
            const event = events[eventsBefore];
            rejected.push({
              value,
              kept: JSON.stringify(read()) === before,
              event: !!event && event.type === 'attribute' && event.attribute === attribute && event.value === value,
              warned: warnings.length > warningsBefore && warnings[warningsBefore].includes(attribute) && warnings[warningsBefore].includes(JSON.stringify(value)),
            });
          }
          console.warn = originalWarn;
          return { afterGood, rejected, goodEvents: events.length - rejected.length };
        },
        c,
      );
      expect(result.afterGood).toEqual(c.expected);
      expect(result.goodEvents).toBe(0);
      for (const r of result.rejected) expect(r, `bad value ${JSON.stringify(r.value)}`).toEqual({ value: r.value, kept: true, event: true, warned: true });
      // Still rendering: a frame reads back with the scene's pixels (not a blank canvas).
      const pixels = await readPixels(page);
      expect(pixels.data.some((v, i) => i % 4 !== 3 && v > 40)).toBe(true);
    });
  }

  test('boolean attributes: present is on (an "off" value warns that it is on), absent off; properties take true / false only', async ({ page }) => {
    const result = await page.evaluate((booleans) => {
      const element = document.querySelector('planar-mirror')! as unknown as Record<string, unknown> & HTMLElement;
      const warnings: string[] = [];
      console.warn = (...args: unknown[]) => warnings.push(args.join(' '));
      const rows: Record<string, unknown[]> = {};
      for (const [attribute, property] of booleans) {
        const row: unknown[] = [];
        element.setAttribute(attribute, '');
        row.push(element[property]);
        element.removeAttribute(attribute);
        row.push(element[property]);
        const before = warnings.length;
        element.setAttribute(attribute, 'off');
        row.push(element[property], warnings.length - before, warnings[before]?.includes('is a boolean attribute') ?? false);
        element.removeAttribute(attribute);
        element[property] = true;
        row.push(element[property]);
        element[property] = 'false';
        row.push(element[property]);
        element[property] = false;
        row.push(element[property]);
        rows[attribute] = row;
      }
      return rows;
    }, BOOLEANS);
    for (const [attribute] of BOOLEANS) {
      // present, absent, "off" (on, one warning), property true, 'false' (refused: stays true), false
      expect(result[attribute], attribute).toEqual([true, false, true, 1, true, true, true, false]);
    }
  });

  test('properties are typed and validated like attributes', async ({ page }) => {
    const result = await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      const errors: string[] = [];
      element.addEventListener('error', (event) => errors.push((event as unknown as CustomEvent).detail.attribute));
      console.warn = () => {};
      element.alpha = 0.7;
      element.plane = [1, 0, 0, 2];
      element.recursion = 2;
      element.alpha = 7;
      element.plane = [0, 0, 0, 0];
      return { alpha: element.alpha, plane: element.plane, recursion: element.recursion, errors };
    });
    expect(result).toEqual({ alpha: 0.7, plane: [1, 0, 0, 2], recursion: 2, errors: ['alpha', 'plane'] });
  });

  test('recursion above the maximum is clamped with a warning', async ({ page }) => {
    const result = await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      const details: string[] = [];
      element.addEventListener('error', (event) => details.push((event as unknown as CustomEvent).detail.message));
      console.warn = () => {};
      element.setAttribute('recursion', '40');
      return { recursion: element.recursion, details };
    });
    expect(result.recursion).toBe(MAX_RECURSION);
    expect(result.details[0]).toContain('clamped');
  });

  test('removing an attribute restores its default', async ({ page }) => {
    const result = await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      element.setAttribute('alpha', '0.9');
      element.setAttribute('camera-orbit', '10 10 5');
      element.removeAttribute('alpha');
      element.removeAttribute('camera-orbit');
      return { alpha: element.alpha, orbit: element.cameraOrbit };
    });
    expect(result).toEqual({ alpha: 0.4, orbit: [30, 25, 9] });
  });

  test('alt labels the canvas as an image', async ({ page }) => {
    await page.evaluate(() => document.querySelector('planar-mirror')!.setAttribute('alt', 'A teapot over a mirror'));
    // The element's own canvas: the first (the page's shared canvas may lie over it, aria-hidden).
    const canvas = page.locator('planar-mirror canvas').first();
    await expect(canvas).toHaveAttribute('role', 'img');
    await expect(canvas).toHaveAttribute('aria-label', 'A teapot over a mirror');
  });
});
