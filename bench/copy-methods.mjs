// npm run bench:copy: the copy-method micro-benchmark of issue #14 (bench/copy-methods.ts,
// bench/COPY-METHODS.md) in headless Chromium with the test flags, on its own Vite dev server
// (127.0.0.1:$PLANAR_MIRROR_BENCH_PORT). Prints a Markdown table; the raw figures go to
// bench/out/copy-methods.json, a screenshot of the last frame to bench/out/copy-methods.png.
// Options (passed to the page): --rounds=3 --warm=5 --frames=30 --heavyWarm=2 --heavyFrames=8 --paced=30
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromiumArgs, launchBrowser, startServer } from './bench-browser.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const outDir = join(here, 'out');
const PORT = Number(process.env.PLANAR_MIRROR_BENCH_PORT ?? 5301);
const PAGE_PARAMS = ['rounds', 'warm', 'frames', 'heavyWarm', 'heavyFrames', 'paced'];
const query = new URLSearchParams(
  process.argv
    .slice(2)
    .map((a) => a.replace(/^--/, '').split('='))
    .filter(([k, v]) => PAGE_PARAMS.includes(k) && v !== undefined),
);

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.max(0, Math.ceil(xs.length / 2) - 1)];
const geomean = (xs) => Math.exp(xs.reduce((s, x) => s + Math.log(x), 0) / xs.length);
const fmt = (x, d = 1) => (Number.isFinite(x) ? x.toFixed(d) : '-');

/** Rows grouped by layout and workload; ratios to A: per round, geometric mean over rounds. */
function toMarkdown(bench, browserVersion) {
  const lines = [
    `Chromium ${browserVersion}, ${chromiumArgs().join(' ')}; ${bench.params.rounds} interleaved rounds;`,
    `timed: ${bench.params.warm} + ${bench.params.frames} frames a case a round (heavy: ${bench.params.heavyWarm} + ${bench.params.heavyFrames}),`,
    `paced: ${bench.params.paced} requestAnimationFrame frames (heavy: ${bench.params.heavyFrames}).`,
    '',
    '| layout | workload | method | timed median ms | / A | paced ms per frame | / A | mismatches |',
    '|---|---|---|---:|---:|---:|---:|---:|',
  ];
  for (const c of bench.cases) {
    const a = bench.cases.find((x) => x.layout === c.layout && x.workload === c.workload && x.method === 'A');
    const timedRatio = geomean(c.times.map((t, r) => median(t) / median(a.times[r])));
    const pacedRatio = geomean(c.paced.map((p, r) => p / a.paced[r]));
    const pooled = median(c.times.flat());
    lines.push(
      `| ${c.layout} | ${c.workload} | ${c.method} | ${fmt(pooled)} | ${fmt(timedRatio, 2)} | ${fmt(median(c.paced))} | ${fmt(pacedRatio, 2)} | ${c.mismatches} |`,
    );
  }
  lines.push('', ...Object.entries(bench.methods).map(([id, label]) => `- ${id}: ${label}`));
  lines.push(...Object.entries(bench.layouts).map(([id, label]) => `- ${id}: ${label}`));
  lines.push(...Object.entries(bench.workloads).map(([id, label]) => `- ${id}: ${label}`));
  return lines.join('\n');
}

async function main() {
  mkdirSync(outDir, { recursive: true });
  const server = await startServer(PORT, { noDiscovery: true, include: [] });
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({ viewport: { width: 1280, height: 1280 }, deviceScaleFactor: 1 });
    const failed = new Promise((_, reject) => page.on('pageerror', (error) => reject(error)));
    await page.goto(`http://127.0.0.1:${PORT}/bench/copy-methods.html?${query}`);
    const done = page.waitForFunction(() => window.__copyBench !== undefined, null, { timeout: 1_800_000, polling: 1000 });
    await Promise.race([done, failed]);
    const bench = await page.evaluate(() => window.__copyBench);
    if (bench.error) throw new Error(bench.error);
    await page.screenshot({ path: join(outDir, 'copy-methods.png') });
    writeFileSync(join(outDir, 'copy-methods.json'), `${JSON.stringify({ browser: browser.version(), date: new Date().toISOString(), ...bench }, null, 2)}\n`);
    console.log(toMarkdown(bench, browser.version()));
    const bad = bench.cases.filter((c) => c.mismatches > 0);
    if (bad.length > 0) {
      console.error(`wrong pixels shown: ${bad.map((c) => `${c.layout} ${c.workload} ${c.method}: ${c.mismatches}`).join(', ')}`);
      process.exitCode = 1;
    }
  } finally {
    await browser.close();
    await server.close();
  }
}

await main();
