// npm run bench:profile: where planar-mirror's frame goes, pass by pass (src/render/pass-profile.ts),
// for the element cases of the benchmark: each page times its frames as `npm run bench` does, then
// draws them again with the profile on (gl.finish() at each change of pass kind, the time since
// charged to the kind that ran; on SwiftShader that is the rasterizer's work), and reports ms and
// scissored megapixels and thousands of triangles a frame per kind, beside the mirrors' own screen area.
// Options: --variants=<id>,<id> (default: the element cases below), --runs=N (default 2),
// --warm=N --frames=N (default 10 + 40; the generated scenes of #26 and the still model 2 + 5), --json (print the raw results).
import { launchBrowser, startServer } from './bench-browser.mjs';
import { V } from './variants.mjs';

const args = Object.fromEntries(process.argv.slice(2).map((a) => {
  const [k, v] = a.replace(/^--/, '').split('=');
  return [k, v ?? 'true'];
}));
const PORT = Number(process.env.PLANAR_MIRROR_BENCH_PORT ?? 5302);
const RUNS = Number(args.runs ?? 2);
const WARM = Number(args.warm ?? 10);
const FRAMES = Number(args.frames ?? 40);
const DEFAULT = ['elNoneOff', 'elFloorOff', 'elFloor', 'elThree1Off', 'elThree3Off', 'gltfElementNone', 'gltfElement'];
const ids = args.variants ? args.variants.split(',') : DEFAULT;
const KINDS = ['shadow', 'clear', 'main', 'mask', 'reset', 'reflection', 'sky', 'gloss', 'surface', 'panel', 'resolve'];

/**
 * The generated scenes of #26 (variant.built) and the still model take seconds a frame here:
 * 2 + 5 frames of theirs unless --warm / --frames say otherwise.
 */
const counts = (variant) =>
  variant.built || variant.still ? { warm: args.warm ? WARM : 2, frames: args.frames ? FRAMES : 5 } : { warm: WARM, frames: FRAMES };

async function runPage(browser, variant) {
  const page = await browser.newPage({ viewport: { width: 960, height: 540 }, deviceScaleFactor: 1 });
  const { warm, frames } = counts(variant);
  const q = new URLSearchParams({ impl: 'pm', variant: JSON.stringify(variant), warm: String(warm), frames: String(frames), mode: 'profile' });
  await page.goto(`http://127.0.0.1:${PORT}/bench/index.html?${q}`);
  await page.waitForFunction(() => window.__bench !== undefined, null, { timeout: 600_000, polling: 500 });
  const result = await page.evaluate(() => window.__bench);
  await page.close();
  if (result.error) throw new Error(`${variant.id}: ${result.error}`);
  return result;
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.max(0, Math.ceil(xs.length / 2) - 1)];
const avg = (xs) => xs.reduce((s, x) => s + x, 0) / xs.length;

async function main() {
  const server = await startServer(PORT, { entries: ['bench/index.html'], include: ['gl-matrix', 'lit', '@gltf-transform/core', '@gltf-transform/extensions'] });
  const browser = await launchBrowser();
  try {
    await runPage(browser, { ...V.elFloorOff, id: 'warm-up' });
    const results = {};
    for (let round = 0; round < RUNS; round++) {
      for (const id of ids) {
        const variant = V[id];
        if (!variant) throw new Error(`no variant ${id}`);
        const r = await runPage(browser, variant);
        (results[id] ??= []).push(r);
        console.error(`round ${round + 1} ${id}: median ${median(r.times).toFixed(1)} ms`);
      }
    }
    if (args.json) console.log(JSON.stringify(results, null, 2));
    const lines = [];
    lines.push(`| case | frame ms (timed) | profiled total | ${KINDS.join(' | ')} |`);
    lines.push(`|---|---:|---:|${KINDS.map(() => '---:').join('|')}|`);
    for (const id of ids) {
      const list = results[id];
      const ms = (kind) => avg(list.map((r) => r.profile.milliseconds[kind] ?? 0));
      const px = (kind) => avg(list.map((r) => r.profile.pixels[kind] ?? 0)) / 1e6;
      const total = KINDS.reduce((s, k) => s + ms(k), 0);
      const tri = (kind) => avg(list.map((r) => r.profile.triangles?.[kind] ?? 0)) / 1e3;
      const cell = (kind) => (ms(kind) === 0 && px(kind) === 0 ? '-' : `${ms(kind).toFixed(1)} (${px(kind).toFixed(2)} Mpx${tri(kind) > 0 ? `, ${tri(kind).toFixed(0)} k tri` : ''})`);
      lines.push(`| ${V[id].label} | ${avg(list.map((r) => median(r.times))).toFixed(1)} | ${total.toFixed(1)} | ${KINDS.map(cell).join(' | ')} |`);
    }
    console.log(lines.join('\n'));
  } finally {
    await browser.close();
    await server.close();
  }
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
