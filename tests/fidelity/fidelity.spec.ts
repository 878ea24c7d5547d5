import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
import { png } from '../../scripts/png.mjs';
import { compareImages, differenceImage, type Comparison } from './image-compare';
import type { FidelityCase, Frames } from './page';

// `npm run fidelity` (not part of `npm test`: about two minutes here): every case drawn by the
// element and by three.js (tests/fidelity/page.ts) in the same Chromium, compared on the pixels
// either covers (tests/fidelity/image-compare.ts); the table goes into docs/FIDELITY.md and the
// README, the pictures (element | three.js | difference x 4) into docs/fidelity/. The bar is the
// spread between two good renderers (#31): a mean absolute difference of at most 10/255 and an
// SSIM of at least 0.975 on each case.

const WIDTH = 200;
const HEIGHT = 150;
const MAX_DIFFERENCE = 10;
const MIN_SSIM = 0.975;

const SOFTBOX = '/environments/softbox.hdr';
const SUNSET = '/environments/sunset.hdr';
const MODELS = '/tests/fidelity/models';

const CASES: FidelityCase[] = [
  { name: 'metal-rough sweep, softbox', model: `${MODELS}/sweep.glb`, environment: SOFTBOX, orbit: [0, 5, 5.6], target: [0, 0.85, 0] },
  { name: 'metal-rough sweep, sunset', model: `${MODELS}/sweep.glb`, environment: SUNSET, orbit: [0, 5, 5.6], target: [0, 0.85, 0] },
  { name: 'visor, softbox', model: `${MODELS}/visor.glb`, environment: SOFTBOX, orbit: [20, 15, 3.2], target: [0, 0.5, 0] },
  { name: 'visor, sunset', model: `${MODELS}/visor.glb`, environment: SUNSET, orbit: [20, 15, 3.2], target: [0, 0.5, 0] },
  { name: 'visor, sunset turned 90°', model: `${MODELS}/visor.glb`, environment: SUNSET, orbit: [20, 15, 3.2], target: [0, 0.5, 0], rotation: 90 },
  { name: 'rough metals, softbox', model: `${MODELS}/rough-metals.glb`, environment: SOFTBOX, orbit: [0, 20, 4.6], target: [0, 0.45, 0] },
  { name: 'rough metals, sunset', model: `${MODELS}/rough-metals.glb`, environment: SUNSET, orbit: [0, 20, 4.6], target: [0, 0.45, 0] },
  { name: 'rough metals, softbox and a sun', model: `${MODELS}/rough-metals.glb`, environment: SOFTBOX, orbit: [0, 20, 4.6], target: [0, 0.45, 0], sun: { intensity: 3, direction: [3, 8, 4] } },
  { name: 'vase (every texture), softbox', model: '/models/vase.glb', environment: SOFTBOX, orbit: [30, 10, 2.7], target: [0, 0.8, 0] },
  { name: 'vase (every texture), sunset', model: '/models/vase.glb', environment: SUNSET, orbit: [30, 10, 2.7], target: [0, 0.8, 0] },
  // The same two with three.js's own tangent frame (per pixel, from screen derivatives; the file has no TANGENT):
  // the vase's ribs, four pixels wide, catch the light differently. Shown, not held to the bar (docs/FIDELITY.md).
  { name: 'vase, softbox, three.js\'s per-pixel tangents', model: '/models/vase.glb', environment: SOFTBOX, orbit: [30, 10, 2.7], target: [0, 0.8, 0], referenceTangents: 'pixel', held: false },
  { name: 'vase, sunset, three.js\'s per-pixel tangents', model: '/models/vase.glb', environment: SUNSET, orbit: [30, 10, 2.7], target: [0, 0.8, 0], referenceTangents: 'pixel', held: false },
  { name: 'textured box, softbox', model: '/models/textured-box.glb', environment: SOFTBOX, orbit: [35, 25, 2.6], target: [0, 0.5, 0] },
  { name: 'vertex colours, sunset', model: '/models/vertex-colors.glb', environment: SUNSET, orbit: [35, 25, 2.6], target: [0, 0.5, 0] },
  // The material extensions (#27) against three.js's MeshPhysicalMaterial (GLTFLoader reads them
  // all): a clear coat, a tinted glass (over the transparent background: both take what the
  // canvas does not cover as half white, half the page) and a velvet.
  { name: 'coat, glass and velvet (material extensions), softbox', model: '/models/materials.glb', environment: SOFTBOX, orbit: [0, 12, 4.2], target: [0, 0.4, 0] },
  { name: 'coat, glass and velvet (material extensions), sunset', model: '/models/materials.glb', environment: SUNSET, orbit: [0, 12, 4.2], target: [0, 0.4, 0] },
];

interface Row extends Comparison {
  readonly name: string;
  readonly held: boolean;
  readonly elementMs: number;
  readonly referenceMs: number;
}

const rows: Row[] = [];
const pictures = new URL('../../docs/fidelity/', import.meta.url);

for (const spec of CASES) {
  test(spec.name, async ({ page }) => {
    const problems: string[] = [];
    page.on('pageerror', (error) => problems.push(error.message));
    await page.goto(`/tests/fidelity/page.html#${process.env.FLIP ?? ''}`);
    await page.waitForFunction(() => window.fidelity !== undefined);
    const frames: Frames = await page.evaluate(([spec, width, height]) => window.fidelity.draw(spec, width, height), [spec, WIDTH, HEIGHT] as const);
    const element = { width: WIDTH, height: HEIGHT, data: frames.element };
    const reference = { width: WIDTH, height: HEIGHT, data: frames.reference };
    const comparison = compareImages(element, reference);
    // FIDELITY_FRAMES=<folder>: both frames as JSON too, to look into a difference by hand.
    if (process.env.FIDELITY_FRAMES) writeFileSync(`${process.env.FIDELITY_FRAMES}/${slug(spec.name)}.json`, JSON.stringify(frames));
    rows.push({ name: spec.name, held: spec.held !== false, ...comparison, elementMs: frames.elementMs, referenceMs: frames.referenceMs });
    console.log(JSON.stringify({ ...rows[rows.length - 1], pmrem: frames.referencePmremMs, frame: frames.referenceFrameMs }));
    mkdirSync(pictures, { recursive: true });
    const panels = [frames.element, frames.reference, differenceImage(element, reference, 4)];
    const strip = png(3 * WIDTH, HEIGHT, (x: number, y: number) => {
      const i = 4 * (y * WIDTH + (x % WIDTH));
      const source = panels[Math.floor(x / WIDTH)];
      // Over the docs' light grey, so that the silhouettes show.
      const alpha = source[i + 3] / 255;
      return [0, 1, 2].map((c) => Math.round(source[i + c] * alpha + 236 * (1 - alpha))).concat(255);
    });
    writeFileSync(new URL(`${slug(spec.name)}.png`, pictures), strip);
    expect(problems).toEqual([]);
    expect(comparison.covered, 'pixels covered').toBeGreaterThan(1000);
    if (spec.held === false) return;
    expect(comparison.meanAbsoluteDifference, `${spec.name}: mean absolute difference /255`).toBeLessThanOrEqual(MAX_DIFFERENCE);
    expect(comparison.ssim, `${spec.name}: SSIM`).toBeGreaterThanOrEqual(MIN_SSIM);
  });
}

test.afterAll(() => {
  if (rows.length !== CASES.length) return;
  const table = [
    '| scene | mean abs. difference (/255) | SSIM | silhouette overlap | pixels compared |',
    '| --- | ---: | ---: | ---: | ---: |',
    ...rows.map((r) => `| [${r.name}](fidelity/${slug(r.name)}.png)${r.held ? '' : ' (shown, not held to the bar)'} | ${r.meanAbsoluteDifference.toFixed(1)} | ${r.ssim.toFixed(3)} | ${r.overlap.toFixed(3)} | ${r.covered} |`),
  ].join('\n');
  const held = rows.filter((r) => r.held);
  const worst = { difference: Math.max(...held.map((r) => r.meanAbsoluteDifference)), ssim: Math.min(...held.map((r) => r.ssim)) };
  replaceBetween('docs/FIDELITY.md', 'fidelity-table', table);
  replaceBetween('README.md', 'fidelity-summary',
    `On ${held.length} scenes of 6 models (a metal-rough sweep from roughness 0 to 1 among them) under two HDRs, against three.js ${threeVersion()}'s \`MeshStandardMaterial\` lit through its PMREM in the same Chromium: mean absolute difference at most ${worst.difference.toFixed(1)}/255, SSIM at least ${worst.ssim.toFixed(3)} on each (the bar: 10/255 and 0.975; the table and pictures in [docs/FIDELITY.md](docs/FIDELITY.md), made by \`npm run fidelity\`).`);
});

function slug(name: string): string {
  return name.toLowerCase().replace(/[^a-z0-9]+/g, '-').replace(/^-|-$/g, '');
}

function threeVersion(): string {
  return (JSON.parse(readFileSync('node_modules/three/package.json', 'utf8')) as { version: string }).version;
}

/** Replaces what lies between `<!-- name -->` and `<!-- /name -->` in `file`. */
function replaceBetween(file: string, name: string, text: string): void {
  const content = readFileSync(file, 'utf8');
  const start = `<!-- ${name}: written by npm run fidelity -->`;
  const end = `<!-- /${name} -->`;
  const a = content.indexOf(start);
  const b = content.indexOf(end);
  if (a < 0 || b < a) throw new Error(`${file} has no ${start} ... ${end}`);
  writeFileSync(file, `${content.slice(0, a + start.length)}\n${text}\n${content.slice(b)}`);
}
