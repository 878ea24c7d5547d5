import { expect, test } from '@playwright/test';
import { mountElement, openBlankPage } from './helpers/element-page';

// A committed reference image per stage of TECHNIQUE.md (looked at when they were made:
// tests/browser/__screenshots__). Compared with a tolerance, since a newer Chromium or
// SwiftShader may round differently.
const STAGES: [string, string][] = [
  ['1-reflected-teapot', 'alpha="0" masking="none" clipping="none" disable-shadows'],
  ['2-blended-floor', 'alpha="0.4" masking="none" clipping="none" disable-shadows'],
  ['3-stencil-mask', 'alpha="0.4" masking="stencil" clipping="none" disable-shadows size="4 4"'],
  ['4-oblique-clipping', 'alpha="0.4" masking="stencil" clipping="oblique" disable-shadows size="4 4"'],
  ['5-shadows', 'alpha="0.4" masking="stencil" clipping="oblique" size="4 4"'],
];

for (const [name, attributes] of STAGES) {
  test(`reference image: ${name}`, async ({ page }) => {
    await openBlankPage(page);
    // t = 4.4: the teapot is low, its base below the floor, so clipping has something to remove.
    // On the seed's dark background, where the mirror's 40% grey surface and edges show.
    await mountElement(page, `paused time="4.4" camera-orbit="30 14 8" background="#202020" ${attributes}`);
    await expect(page.locator('planar-mirror')).toHaveScreenshot(`${name}.png`, {
      maxDiffPixelRatio: 0.02,
      threshold: 0.25,
      animations: 'disabled',
    });
  });
}
