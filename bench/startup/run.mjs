// npm run bench:startup: how soon a page shows a model, and whether it stays responsive, for
// <planar-mirror> (the no-build bundle), <model-viewer> (when node_modules/@google/model-viewer
// is installed) and three.js (GLTFLoader + Reflector, no build), on the same page size, the same
// models and one static server, each load in a fresh browser, interleaved (A B C A B C ...).
// Per load: navigation → the model's request, → its last byte, → the first frame on screen (the
// animation frame after the element's `load`, after model-viewer's `load`, after three.js's first
// render read back: a frame drawn is painted before the next animation frame begins, and on a
// software compositor that paint waits for the GPU to finish it), the element's module run →
// the model's request, the longest main-thread task and the total of tasks over 50 ms (until the
// first frame: begun before `load`). --profile adds one profiled load of planar-mirror per model (--profile=pm,base:
// of the bundle before too), its main thread's
// time by phase (profile-phases.mjs).
// STARTUP_TRACE_OUT / STARTUP_PROFILE_OUT=<file>: with --profile, also write the raw trace / CPU
// profile of the last profiled load there.
// Options: --runs=N (default 3), --impls=pm,three,mv, --models=knot,textured, --profile, --json,
// --base=<folder>: also the bundle built in that folder (a dist/ from before a change), as "base".
import { existsSync, mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser } from '../bench-browser.mjs';
import { ensureTexturedModel } from './make-textured-model.mjs';
import { GL_TIMER, phasesOf, startCommitTrace, startProfile } from './profile-phases.mjs';
import { serveStatic } from './static-server.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '../..');
const args = Object.fromEntries(process.argv.slice(2).map((a) => {
  const [k, v] = a.replace(/^--/, '').split('=');
  return [k, v ?? 'true'];
}));
const PORT = Number(process.env.PLANAR_MIRROR_BENCH_PORT ?? 5303);
const RUNS = Number(args.runs ?? 3);
const MODELS = {
  knot: { url: '/bench/models/bench-knot.glb', label: 'bench model (bench-knot.glb: 100,800 triangles, one 512² PNG; 2.3 MB)' },
  textured: { url: '/bench/out/startup-textured.glb', label: 'large textured model (startup-textured.glb: 32,768 triangles, 2048² + 2 x 1024² PNG; 3.9 MB)' },
};
const MODEL_VIEWER = 'node_modules/@google/model-viewer/dist/model-viewer.min.js';
const IMPLS = {
  pm: { page: 'pm.html', label: '<planar-mirror> no-build bundle' },
  mv: { page: 'model-viewer.html', label: '<model-viewer> min.js' },
  three: { page: 'three.html', label: 'three.js GLTFLoader + Reflector (import map)' },
  base: { page: 'pm.html', query: '&bundle=/base/planar-mirror.bundle.js', label: '<planar-mirror> no-build bundle, before (--base)' },
};
const impls = (args.impls ?? `pm,${args.base ? 'base,' : ''}mv,three`).split(',').filter((id) => {
  if (id !== 'mv' || existsSync(join(root, MODEL_VIEWER))) return true;
  console.error(`model-viewer is not installed (${MODEL_VIEWER} is missing: npm install --no-save @google/model-viewer@4.4.0); measuring without it`);
  return false;
});
const models = (args.models ?? 'knot,textured').split(',');

// Before any script of the page: every long task (the Long Tasks API), kept for the read-out.
const PROBE = () => {
  window.__longTasks = [];
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries()) window.__longTasks.push({ start: entry.startTime, duration: entry.duration });
  }).observe({ type: 'longtask', buffered: true });
};

/** One load in a fresh browser; the figures in ms from navigation. */
async function load(impl, model, profile = false) {
  const browser = await launchBrowser();
  try {
    const page = await browser.newPage({ viewport: { width: 800, height: 450 }, deviceScaleFactor: 1 });
    await page.addInitScript(PROBE);
    // The machine is offline: a page that reaches for a CDN (a decoder, an environment) shows here.
    const failed = [];
    page.on('requestfailed', (request) => failed.push(request.url()));
    if (profile) await page.addInitScript(GL_TIMER);
    const stop = profile ? await startProfile(page) : null;
    const stopTrace = profile ? await startCommitTrace(browser, page) : null;
    const url = `http://127.0.0.1:${PORT}/bench/startup/${IMPLS[impl].page}?model=${encodeURIComponent(MODELS[model].url)}${IMPLS[impl].query ?? ''}`;
    await page.goto(url);
    await page.waitForFunction(() => window.__startupError || performance.getEntriesByName('first-frame').length > 0, null, { timeout: 300_000, polling: 100 });
    // The task that drew the first frame ends after the mark: let it end and be reported.
    await page.waitForTimeout(500);
    const result = await page.evaluate((modelUrl) => {
      const mark = (name) => performance.getEntriesByName(name)[0]?.startTime ?? NaN;
      const resources = performance.getEntriesByType('resource');
      const request = resources.find((r) => r.name.endsWith(modelUrl));
      const firstFrame = mark('first-frame');
      // Tasks begun before `load` (or three.js's read-back): the task of the animation frame
      // after it holds the mark and also the element's next frame, which is after the load.
      const loaded = mark('loaded');
      const tasks = window.__longTasks.filter((t) => t.start < loaded);
      const scripts = resources.filter((r) => /\.js$/.test(new URL(r.name).pathname));
      return {
        error: window.__startupError ?? null,
        moduleRan: mark('module-ran'),
        request: request?.startTime ?? NaN,
        bytesDone: request?.responseEnd ?? NaN,
        firstFrame,
        longest: Math.max(0, ...tasks.map((t) => t.duration)),
        longTotal: tasks.reduce((s, t) => s + t.duration, 0),
        longCount: tasks.length,
        glTimes: window.__glTimes ? [...window.__glTimes] : [],
        scripts: scripts.map((r) => ({ name: new URL(r.name).pathname, start: r.startTime, end: r.responseEnd, bytes: r.encodedBodySize })),
      };
    }, MODELS[model].url);
    if (stop) {
      const trace = await stopTrace();
      result.phases = phasesOf(await stop(), result.glTimes, trace.commitWait, root, trace.tasks, args.base ? { '/base/': resolve(args.base) } : {});
      result.traceTasks = trace.tasks;
    }
    delete result.glTimes;
    result.failedRequests = failed;
    if (failed.length) console.error(`${impl} ${model}: failed requests: ${failed.join(', ')}`);
    if (result.error) throw new Error(`${impl} ${model}: ${result.error}`);
    return result;
  } finally {
    await browser.close();
  }
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.max(0, Math.ceil(xs.length / 2) - 1)];
const range = (xs) => `${Math.min(...xs).toFixed(0)}-${Math.max(...xs).toFixed(0)}`;
const cell = (xs) => `${median(xs).toFixed(0)} (${range(xs)})`;

async function main() {
  if (!existsSync(join(root, 'dist/planar-mirror.bundle.js'))) throw new Error('no dist/planar-mirror.bundle.js: npm run build:bundle first');
  await ensureTexturedModel();
  const server = await serveStatic(root, PORT, args.base ? { '/base/': resolve(args.base) } : {});
  const results = {};
  try {
    for (let run = 0; run < RUNS; run++) {
      for (const model of models) {
        for (const impl of impls) {
          const r = await load(impl, model);
          (results[`${impl}:${model}`] ??= []).push(r);
          console.error(`run ${run + 1} ${impl} ${model}: request ${r.request.toFixed(0)}, bytes ${r.bytesDone.toFixed(0)}, first frame ${r.firstFrame.toFixed(0)} ms; longest task ${r.longest.toFixed(0)} ms`);
        }
      }
    }
    const profiles = {};
    // --profile: planar-mirror's bundle; --profile=pm,base: also the bundle before, interleaved.
    const profiled = args.profile === 'true' ? ['pm'] : (args.profile ?? '').split(',').filter(Boolean);
    for (const model of models) for (const impl of profiled) profiles[`${impl}:${model}`] = await load(impl, model, true);
    const lines = [];
    lines.push(`${RUNS} interleaved loads each, a fresh browser each; ms from navigation, median (range).`, '');
    lines.push('| model | page | → model request | → bytes done | → first frame | module run → request | longest task | tasks > 50 ms: total (count) |');
    lines.push('|---|---|---:|---:|---:|---:|---:|---:|');
    for (const model of models) {
      for (const impl of impls) {
        const list = results[`${impl}:${model}`];
        if (!list) continue;
        const get = (key) => list.map((r) => r[key]);
        lines.push(`| ${model} | ${IMPLS[impl].label} | ${cell(get('request'))} | ${cell(get('bytesDone'))} | ${cell(get('firstFrame'))} | ${cell(list.map((r) => r.request - r.moduleRan))} | ${cell(get('longest'))} | ${median(get('longTotal')).toFixed(0)} (${median(get('longCount'))}) |`);
      }
    }
    // Same run, same model, same round: planar-mirror's first frame over each other page's.
    const others = impls.filter((id) => id !== 'pm');
    if (RUNS > 0 && impls.includes('pm') && others.length) {
      lines.push('', `| model | ${others.map((id) => `first frame: planar-mirror / ${IMPLS[id].label}`).join(' | ')} |`, `|---|${others.map(() => '---:').join('|')}|`);
      for (const model of models) {
        const ratio = (id) => median(results[`pm:${model}`].map((r, i) => r.firstFrame / results[`${id}:${model}`][i].firstFrame)).toFixed(2);
        lines.push(`| ${model} | ${others.map(ratio).join(' | ')} |`);
      }
    }
    for (const [key, r] of Object.entries(profiles)) {
      const [impl, model] = key.split(':');
      const bundle = r.scripts.find((s) => s.name.endsWith('planar-mirror.bundle.js'));
      lines.push('', `Main thread by phase, ${IMPLS[impl].label}, ${MODELS[model].label}, one profiled load (first frame at ${r.firstFrame.toFixed(0)} ms; module ran at ${r.moduleRan.toFixed(0)} ms, its script's last byte at ${bundle?.end.toFixed(0)} ms):`, '');
      lines.push('| phase | ms | of which in WebGL calls |', '|---|---:|---:|');
      for (const [phase, ms, gl] of r.phases) lines.push(`| ${phase} | ${ms.toFixed(0)} | ${gl ? gl.toFixed(0) : '-'} |`);
      lines.push('', 'Its tasks over 200 ms (ms from the trace\'s first event; the longest events inside each):', '');
      for (const t of r.traceTasks) lines.push(`- ${t.at.toFixed(0)}: ${t.ms.toFixed(0)} ms: ${t.phases.join(', ') || '(no JS samples)'}; trace: ${t.top.join(', ')}`);
      lines.push('', `Scripts: ${r.scripts.map((s) => `${s.name.split('/').pop()} ${s.start.toFixed(0)}-${s.end.toFixed(0)} ms`).join(', ')}.`);
    }
    console.log(lines.join('\n'));
    mkdirSync(join(root, 'bench/out'), { recursive: true });
    writeFileSync(join(root, 'bench/out/startup.json'), JSON.stringify({ results, profiles }, null, 2));
    if (args.json) console.log(JSON.stringify({ results, profiles }, null, 2));
  } finally {
    server.close();
  }
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
