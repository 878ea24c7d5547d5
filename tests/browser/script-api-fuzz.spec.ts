import fc from 'fast-check';
import { expect, test } from '@playwright/test';
import { countPixels, isWarm, mountElement, openBlankPage, readPixels } from './helpers/element-page';

// Random script calls (seeded: the same every run) on a live element: addMirror and
// Mirror.set with random option objects, random values for every typed property, removeMirror
// of random handles. Only addMirror / set may throw, and only a PlanarMirrorError; no NaN
// reaches a mirror's matrices or the camera's; the frame is never blank; GL reports no error.

const PROPERTIES = [
  'plane', 'size', 'alpha', 'clipping', 'up', 'center', 'fresnel', 'masking', 'recursion', 'disableShadows', 'shadowMapSize',
  'paused', 'time', 'cameraOrbit', 'cameraTarget', 'cameraControls', 'disableZoom', 'autoRotate', 'minCameraOrbit',
  'maxCameraOrbit', 'interpolationDecay', 'preset', 'alt',
];
const OPTIONS = ['plane', 'size', 'alpha', 'clipping', 'up', 'center', 'fresnel', 'color'];
const OPERATIONS = 240;
const CHECK_EVERY = 20;

/** A value as it crosses into the page: plain JSON, with tags for what JSON cannot carry. */
type Wire = number | string | boolean | null | { $: 'undefined' | 'NaN' | 'Infinity' | '-Infinity' } | { $f32: number[] } | { $length: number } | Wire[] | { [key: string]: Wire };

const special = fc.constantFrom<Wire>({ $: 'NaN' }, { $: 'Infinity' }, { $: '-Infinity' }, { $: 'undefined' }, null, { $length: 2 ** 32 }, { $length: 4 }, {});
const number = fc.oneof(fc.double({ noNaN: true, noDefaultInfinity: true }), fc.integer({ min: -10, max: 10 }), fc.constantFrom(0, 0.5, 1, 4, 1e39, 3e38, -1e-300, 2 ** 32 + 5));
const numberOrSpecial: fc.Arbitrary<Wire> = fc.oneof({ weight: 4, arbitrary: number }, { weight: 1, arbitrary: special });
const text = fc.oneof(
  fc.string({ maxLength: 10 }),
  fc.constantFrom('', 'off', 'on', 'false', 'true', 'bogus', 'none', 'stencil', 'oblique', 'discard', 'teapot', '1 0 0 4', '0 1 0 0', '6 3', '0 0 1', '-4 2 0', '45 30 10', '0.3', '512', '2', '#ff0000', 'NaN', '1e400'),
);
const list = fc.oneof(
  fc.array(numberOrSpecial, { minLength: 0, maxLength: 5 }),
  fc.array(fc.integer({ min: -5, max: 5 }), { minLength: 2, maxLength: 4 }),
  fc.array(fc.integer({ min: -5, max: 5 }), { minLength: 2, maxLength: 4 }).map((values): Wire => ({ $f32: values })),
);
const value: fc.Arbitrary<Wire> = fc.oneof(numberOrSpecial, text, list, fc.boolean());

const operation = fc.oneof(
  { weight: 3, arbitrary: fc.record({ kind: fc.constant('property'), name: fc.constantFrom(...PROPERTIES), value }) },
  { weight: 2, arbitrary: fc.record({ kind: fc.constant('add'), options: fc.oneof({ weight: 9, arbitrary: fc.dictionary(fc.constantFrom(...OPTIONS, 'bogus'), value, { maxKeys: 4 }) }, { weight: 1, arbitrary: value }) }) },
  { weight: 2, arbitrary: fc.record({ kind: fc.constant('set'), target: fc.nat(20), options: fc.dictionary(fc.constantFrom(...OPTIONS), value, { maxKeys: 3 }) }) },
  { weight: 1, arbitrary: fc.record({ kind: fc.constant('remove'), target: fc.nat(20) }) },
);

test('random addMirror / set options and property values from script', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = await openBlankPage(page);
  await mountElement(page, 'paused time="1"', '<mirror-surface plane="1 0 0 4" size="8 4" center="-4 2 0" up="0 1 0"></mirror-surface>');
  const operations = JSON.parse(JSON.stringify(fc.sample(operation, { numRuns: OPERATIONS, seed: 1717 }))) as unknown[];
  const outcome = await page.evaluate(
    ({ operations, checkEvery }) => {
      const el = document.querySelector('planar-mirror')!;
      const { PlanarMirrorError } = window.planarMirror;
      const decode = (w: unknown): unknown => {
        if (Array.isArray(w)) return w.map(decode);
        if (w && typeof w === 'object') {
          const o = w as Record<string, unknown>;
          if ('$' in o) return { undefined, NaN, Infinity, '-Infinity': -Infinity }[o.$ as string];
          if ('$f32' in o) return new Float32Array(o.$f32 as number[]);
          if ('$length' in o) return { length: o.$length };
          return Object.fromEntries(Object.entries(o).map(([k, v]) => [k, decode(v)]));
        }
        return w;
      };
      console.warn = () => {};
      const escaped: string[] = [];
      const nonFinite: string[] = [];
      const blank: number[] = [];
      let refused = 0;
      let accepted = 0;
      const handles: ReturnType<typeof el.addMirror>[] = [];
      const finite = (values: ArrayLike<number>) => Array.from(values).every(Number.isFinite);
      const check = (step: number) => {
        // A frame from the default view and one bounce (deep recursion over dozens of random
        // mirrors is exponential work); the rest of the random state stays.
        const view = [el.cameraOrbit, el.cameraTarget, el.preset, el.recursion] as const;
        el.cameraOrbit = null;
        el.cameraTarget = null;
        el.preset = null;
        el.recursion = null;
        const url = el.toDataURL();
        const camera = window.planarMirrorRenderer(el)!.camera;
        if (!finite(camera.view) || !finite(camera.projection)) nonFinite.push(`${step}: camera`);
        el.mirrors.forEach((m, i) => {
          if (!finite(m.reflection) || !finite(m.corners) || !finite(m.plane)) nonFinite.push(`${step}: mirror ${i}`);
        });
        if (url.length < 2000) blank.push(step); // a uniform PNG of 160 x 120 compresses to a few hundred bytes
        [el.cameraOrbit, el.cameraTarget, el.preset, el.recursion] = view;
      };
      operations.forEach((op, step) => {
        const o = op as { kind: string; name?: string; value?: unknown; options?: unknown; target?: number };
        try {
          if (o.kind === 'property') {
            (el as unknown as Record<string, unknown>)[o.name!] = decode(o.value);
          } else if (o.kind === 'remove') {
            const all = [...el.mirrors];
            el.removeMirror(all[o.target! % all.length]);
          } else {
            try {
              if (o.kind === 'add') handles.push(el.addMirror(decode(o.options) as never));
              else {
                const all = el.mirrors;
                all[o.target! % all.length].set(decode(o.options) as never);
              }
              accepted++;
            } catch (error) {
              if (!(error instanceof PlanarMirrorError)) throw error;
              refused++;
            }
          }
        } catch (error) {
          escaped.push(`${step} ${JSON.stringify(op)}: ${String(error)}`);
        }
        if (step % checkEvery === checkEvery - 1) check(step);
      });
      check(operations.length);
      // Back to a known scene: no script mirrors, every property at its default, the floor opaque.
      for (const m of [...el.mirrors]) el.removeMirror(m);
      for (const name of ['plane', 'size', 'alpha', 'clipping', 'up', 'center', 'fresnel', 'masking', 'recursion', 'disableShadows', 'shadowMapSize', 'time', 'cameraOrbit', 'cameraTarget', 'cameraControls', 'disableZoom', 'autoRotate', 'minCameraOrbit', 'maxCameraOrbit', 'interpolationDecay', 'preset', 'alt']) {
        (el as unknown as Record<string, unknown>)[name] = null;
      }
      el.paused = true;
      el.time = 1;
      el.alpha = 1;
      return { escaped, nonFinite, blank, refused, accepted, handles: handles.length, glError: window.planarMirrorDebug()!.gl.getError() };
    },
    { operations, checkEvery: CHECK_EVERY },
  );
  test.info().annotations.push({ type: 'fuzz', description: `${OPERATIONS} operations: ${outcome.accepted} options accepted, ${outcome.refused} refused, ${outcome.handles} mirrors added` });
  expect(outcome.escaped).toEqual([]);
  expect(outcome.nonFinite).toEqual([]);
  expect(outcome.blank).toEqual([]);
  expect(outcome.glError).toBe(0);
  expect(outcome.accepted, 'some options were valid').toBeGreaterThan(10);
  expect(outcome.refused, 'some were not').toBeGreaterThan(10);
  const pixels = await readPixels(page);
  expect(countPixels(pixels, isWarm), "the teapot's gold").toBeGreaterThan(100);
  expect(problems).toEqual([]);
});
