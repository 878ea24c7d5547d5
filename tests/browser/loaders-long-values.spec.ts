import { expect, test } from '@playwright/test';
import { mountElement, openBlankPage } from './helpers/element-page';

// The number scanner the OBJ loader and the attribute parsers share, seen from the page: a long
// bad number in an attribute is refused at once, and the warning and the `error` event quote
// 200 characters of it with its length, not the whole value (before: 2.3 s per setAttribute of
// 40,000 characters, and a 3 MB warning, markup included, for a 1 MB value).

test('a 40,000-character or 1 MB attribute value is refused in milliseconds, its warning and event short', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(page, 'paused');
  const results = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    const warnings: string[] = [];
    const warn = console.warn;
    console.warn = (...args: unknown[]) => warnings.push(args.map(String).join(' '));
    const details: { value?: string; message: string }[] = [];
    element.addEventListener('error', (event) => details.push((event as unknown as CustomEvent).detail));
    const values: [string, string][] = [
      ['plane', `${'1'.repeat(40_000)}x 0 0 0`],
      ['camera-orbit', `${'2'.repeat(40_000)}x 10 5`],
      ['center', `<img src=x onerror="window.attacked = 1">${'9'.repeat(1_000_000)}`],
      ['clipping', `<b>${'x'.repeat(1_000_000)}</b>`],
    ];
    const out = values.map(([attribute, value]) => {
      const start = performance.now();
      element.setAttribute(attribute, value);
      const ms = performance.now() - start;
      return {
        attribute, ms, length: value.length, warning: warnings.at(-1) ?? '', value: details.at(-1)?.value ?? '',
        message: details.at(-1)?.message ?? '',
      };
    });
    console.warn = warn;
    return { out, warnings: warnings.length, events: details.length, plane: Array.from(element.plane!) };
  });
  expect(results.warnings).toBe(4);
  expect(results.events).toBe(4);
  for (const result of results.out) {
    expect(result.ms, result.attribute).toBeLessThan(50);
    // The value is cut to a short excerpt; the rest is the attribute's expected form (camera-orbit's
    // names both its forms, ours and model-viewer's).
    expect(result.warning.length, result.attribute).toBeLessThan(1000);
    expect(result.warning, result.attribute).toContain(`(${result.length} characters)`);
    expect(result.value.length, result.attribute).toBeLessThan(230);
    expect(result.value, result.attribute).toMatch(new RegExp(`… \\(${result.length} characters\\)$`));
    expect(result.message.length, result.attribute).toBeLessThan(700);
  }
  expect(results.plane).toEqual([0, 1, 0, 0]); // the last good value is kept (the default)
  expect(problems).toEqual([]);
});
