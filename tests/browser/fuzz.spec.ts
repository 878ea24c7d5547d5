import fc from 'fast-check';
import { expect, test } from '@playwright/test';
import { countPixels, isWarm, mountElement, openBlankPage, readPixels } from './helpers/element-page';

// A few hundred random attribute values (seeded: the same every run) thrown at a live element
// and at a <mirror-surface> child. Each rejected value warns naming the attribute and value,
// fires `error`, and keeps the last good value; nothing is thrown; the element still renders.

const ELEMENT_ATTRIBUTES: Record<string, string> = {
  plane: 'plane', size: 'size', alpha: 'alpha', clipping: 'clipping', up: 'up', center: 'center', fresnel: 'fresnel',
  shape: 'shape', points: 'points',
  masking: 'masking', recursion: 'recursion', 'disable-shadows': 'disableShadows', 'shadow-map-size': 'shadowMapSize',
  paused: 'paused', time: 'time', 'camera-orbit': 'cameraOrbit', 'camera-target': 'cameraTarget',
  'camera-controls': 'cameraControls', preset: 'preset', alt: 'alt',
  background: 'background', exposure: 'exposure', 'environment-intensity': 'environmentIntensity',
  'sun-intensity': 'sunIntensity', 'sun-color': 'sunColor', 'sun-direction': 'sunDirection',
  'shadow-intensity': 'shadowIntensity', 'disable-zoom': 'disableZoom', 'auto-rotate': 'autoRotate',
  'min-camera-orbit': 'minCameraOrbit', 'max-camera-orbit': 'maxCameraOrbit', 'interpolation-decay': 'interpolationDecay',
  loading: 'loading', reveal: 'reveal',
};
const MIRROR_ATTRIBUTES = ['plane', 'size', 'alpha', 'clipping', 'up', 'center', 'fresnel', 'shape', 'points'];
const PER_ATTRIBUTE = 18;

const number = fc.oneof(fc.double(), fc.integer({ min: -5000, max: 5000 }), fc.constantFrom(0, -0, 1e308, 5e-324, 2 ** 53));
const garbage: fc.Arbitrary<string> = fc.oneof(
  fc.string({ maxLength: 12 }),
  fc.constantFrom('', ' ', 'NaN', 'Infinity', '-Infinity', '1e400', '0 0 0', '0 0 0 0', '0 0 0 5', '1,,2', 'on', 'off', 'none', '<b>x</b>', '1 2 3 4 5 6 7'),
  number.map(String),
  fc.array(number, { minLength: 0, maxLength: 5 }).map((values) => values.join(' ')),
);

function valuesFor(attribute: string, seed: number): string[] {
  return fc.sample(garbage, { numRuns: PER_ATTRIBUTE, seed: seed + attribute.length * 7919 + attribute.charCodeAt(0) });
}

interface Outcome {
  tried: number;
  rejected: number;
  problems: string[];
}

test('random attribute values on a live element and a <mirror-surface> child', async ({ page }) => {
  test.setTimeout(60_000);
  const pageProblems = await openBlankPage(page);
  await mountElement(page, 'paused time="1"', '<mirror-surface plane="1 0 0 3" size="4 3"></mirror-surface>');
  const elementCases = Object.keys(ELEMENT_ATTRIBUTES).map((a, i) => [a, ELEMENT_ATTRIBUTES[a], valuesFor(a, 1000 + i)] as const);
  const childCases = MIRROR_ATTRIBUTES.map((a, i) => [a, a, valuesFor(a, 2000 + i)] as const);
  const outcome: Outcome = await page.evaluate(
    ({ elementCases, childCases }) => {
      const host = document.querySelector('planar-mirror')!;
      const child = host.querySelector('mirror-surface')!;
      const warnings: string[] = [];
      const originalWarn = console.warn;
      console.warn = (...args: unknown[]) => warnings.push(args.map(String).join(' '));
      const problems: string[] = [];
      let tried = 0;
      let rejected = 0;
      const run = (target: Element, read: (property: string) => string, cases: (readonly [string, string, string[]])[]) => {
        const events: { attribute?: string; value?: string; message: string }[] = [];
        target.addEventListener('error', (event) => events.push((event as CustomEvent).detail));
        for (const [attribute, property, values] of cases) {
          for (const value of values) {
            tried++;
            const before = read(property);
            const eventCount = events.length;
            const warningCount = warnings.length;
            try {
              target.setAttribute(attribute, value);
            } catch (error) {
              problems.push(`${attribute}=${JSON.stringify(value)} threw ${String(error)}`);
              continue;
            }
            const event = events[eventCount];
            if (!event) continue;
            rejected++;
            const where = `${target.localName} ${attribute}=${JSON.stringify(value)}`;
            if (event.attribute !== attribute || event.value !== value) problems.push(`${where}: event names ${event.attribute}=${event.value}`);
            const warning = warnings[warningCount] ?? '';
            if (!warning.includes(`${attribute}=${JSON.stringify(value)}`)) problems.push(`${where}: warning ${JSON.stringify(warning)}`);
            // Taken and reported: recursion above the limit (clamped), and a boolean attribute
            // whose value says "off" (present is on, as HTML reads it; the warning says so).
            const clamped = (attribute === 'recursion' && event.message.includes('clamped')) || event.message.includes('is a boolean attribute');
            if (!clamped && read(property) !== before) problems.push(`${where}: value changed from ${before} to ${read(property)}`);
          }
        }
      };
      const hostRecord = host as unknown as Record<string, unknown>;
      run(host, (p) => JSON.stringify(hostRecord[p]), elementCases as unknown as (readonly [string, string, string[]])[]);
      const mirror = child.mirror as unknown as Record<string, unknown>;
      const readMirror = (p: string) =>
        JSON.stringify(p === 'fresnel' ? (mirror.material as { fresnel: boolean }).fresnel : p === 'up' ? [mirror.hasUpHint, Array.from(mirror.up as Float32Array)] : p === 'center' ? [mirror.hasCenter, Array.from(mirror.center as Float32Array)] : ArrayBuffer.isView(mirror[p]) ? Array.from(mirror[p] as Float32Array) : mirror[p]);
      run(child, readMirror, childCases as unknown as (readonly [string, string, string[]])[]);
      console.warn = originalWarn;
      return { tried, rejected, problems };
    },
    { elementCases, childCases },
  );
  test.info().annotations.push({ type: 'fuzz', description: `${outcome.tried} values tried, ${outcome.rejected} rejected` });
  expect(outcome.problems).toEqual([]);
  expect(outcome.tried).toBe((Object.keys(ELEMENT_ATTRIBUTES).length + MIRROR_ATTRIBUTES.length) * PER_ATTRIBUTE);
  expect(outcome.rejected).toBeGreaterThan(outcome.tried / 3);

  // Still rendering: back to a known view, the teapot is drawn and GL reports no error.
  await page.evaluate(() => {
    const host = document.querySelector('planar-mirror')!;
    for (const name of [...host.getAttributeNames()]) if (name !== 'style') host.removeAttribute(name);
    for (const [name, value] of [['paused', ''], ['time', '1'], ['alpha', '1'], ['camera-orbit', '30 25 9']]) host.setAttribute(name, value);
    host.querySelector('mirror-surface')!.remove();
  });
  const pixels = await readPixels(page);
  expect(countPixels(pixels, isWarm), "the teapot's gold").toBeGreaterThan(100);
  expect(await page.evaluate(() => window.planarMirrorDebug()!.gl.getError())).toBe(0);
  expect(pageProblems).toEqual([]);
});
