// npm run bench: planar-mirror against three.js's Reflector on the scene of
// ../shared/BENCH-SCENE.md, interleaved, in headless Chromium with the test flags.
// Options: --runs=N (default 2), --only=pm|three, --variants=id,id, --skip-extras (no size/heap),
// --warm=N --frames=N (default 20 + 150 per page; fewer for a quick partial run),
// --screenshots (each page's last frame to bench/out/<impl>-<variant>.png, to look at).
import { execFileSync, execSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from '@playwright/test';
import { createServer } from 'vite';

const here = dirname(fileURLToPath(import.meta.url));
const root = resolve(here, '..');
const outDir = join(here, 'out');
const args = Object.fromEntries(
  process.argv.slice(2).map((a) => {
    const [k, v] = a.replace(/^--/, '').split('=');
    return [k, v ?? 'true'];
  }),
);
const RUNS = Number(args.runs ?? 2);
const PORT = Number(process.env.PLANAR_MIRROR_BENCH_PORT ?? 5301);
const WARM = Number(args.warm ?? 20);
const FRAMES = Number(args.frames ?? 150);
/** three.js's default three-mirror case is ~1 s a frame here: fewer frames for it alone. */
const SLOW_WARM = 5;
const SLOW_FRAMES = 40;
/** The glTF model's frames are 0.7-1 s each here (300k triangles, antialiased), on both sides: at most this many. */
const MODEL_WARM = Math.min(WARM, 10);
const MODEL_FRAMES = Math.min(FRAMES, 50);
const frameCounts = (v) => (v.model ? { warm: MODEL_WARM, frames: MODEL_FRAMES } : {});
const HEAP_FRAMES = 1000;

// Variants: planar-mirror (pm) and three.js cases; `vs` pairs a pm case with three cases.
const base = { teapots: 1, recursion: 1, multisample: 4, singleBounce: false };
const V = {
  none: { ...base, id: 'none', label: 'no mirror', mirrors: [] },
  floor: { ...base, id: 'floor', label: 'one floor mirror', mirrors: ['floor'] },
  floorMs0: { ...base, id: 'floorMs0', label: 'one floor mirror (Reflector multisample 0)', mirrors: ['floor'], multisample: 0 },
  three1: { ...base, id: 'three1', label: 'three mirrors, single bounce', mirrors: ['floor', 'wallX', 'wallZ'], singleBounce: true },
  three3: { ...base, id: 'three3', label: 'three mirrors, recursion 3 / three.js default', mirrors: ['floor', 'wallX', 'wallZ'], recursion: 3 },
  facing4: { ...base, id: 'facing4', label: 'two facing mirrors, recursion 4', mirrors: ['wallX', 'wallFar'], recursion: 4 },
  teapots20: { ...base, id: 'teapots20', label: '20 teapots, one floor mirror', mirrors: ['floor'], teapots: 20 },
  // The physically based teapot (bench/scene.ts PBR_TEAPOT) under an environment; three.js:
  // MeshStandardMaterial with RoomEnvironment through PMREM (bench/three.ts).
  pbrNone: { ...base, id: 'pbrNone', label: 'PBR teapot, no mirror', mirrors: [], pbr: true },
  pbrFloor: { ...base, id: 'pbrFloor', label: 'PBR teapot, one floor mirror', mirrors: ['floor'], pbr: true },
  // The glTF model (bench/models/bench-knot.glb, 100,800 triangles, textured) on the floor mirror,
  // both sides antialiased: planar-mirror's element at its defaults (and its Renderer beside it),
  // three.js GLTFLoader + Reflector (multisample 4) on an antialias: true canvas.
  gltfElement: { ...base, id: 'gltfElement', label: 'glTF model (100,800 triangles), one floor mirror, antialiased', mirrors: ['floor'], model: true, element: true, antialias: true },
  gltfRenderer: { ...base, id: 'gltfRenderer', label: 'glTF model, one floor mirror, antialiased, pm Renderer', mirrors: ['floor'], model: true, antialias: true },
  gltfNone: { ...base, id: 'gltfNone', label: 'glTF model, no mirror, antialiased, pm Renderer', mirrors: [], model: true, antialias: true },
  // Glossy mirrors (#15): the BENCH-SCENE floor through <planar-mirror>, sharp and roughness 0.5
  // (bench/pm-glossy.ts); three.js: Reflector + a two-pass Gaussian on its target (bench/three-blur.ts).
  glossSharp: { ...base, id: 'glossSharp', label: 'one floor mirror, element, roughness 0', mirrors: ['floor'], glossy: true, roughness: 0 },
  glossFloor: { ...base, id: 'glossFloor', label: 'one glossy floor mirror (roughness 0.5), element', mirrors: ['floor'], glossy: true, roughness: 0.5 },
  glossThree: { ...base, id: 'glossThree', label: 'one floor Reflector + two-pass Gaussian blur, antialiased', mirrors: ['floor'], blur: true, antialias: true },
  gltfThree: { ...base, id: 'gltfThree', label: 'glTF model (100,800 triangles), one floor mirror, antialiased', mirrors: ['floor'], model: true, antialias: true },
};
// Rows of the table: [row id, pm variant, three variant or null, label if not the three variant's].
const ROWS = [
  ['none', V.none, V.none],
  ['floor', V.floor, V.floor],
  ['floorMs0', V.floor, V.floorMs0],
  ['three1', V.three1, V.three1],
  ['three3', V.three3, V.three3],
  ['facing4', V.facing4, null],
  ['teapots20', V.teapots20, V.teapots20],
  ['pbrNone', V.pbrNone, V.pbrNone],
  ['pbrFloor', V.pbrFloor, V.pbrFloor],
  ['gltfFloor', V.gltfElement, V.gltfThree],
  ['gltfFloorRenderer', V.gltfRenderer, V.gltfThree, V.gltfRenderer.label],
  ['gltfNone', V.gltfNone, V.gltfNone],
  ['glossSharp', V.glossSharp, V.floor, V.glossSharp.label],
  ['glossFloor', V.glossFloor, V.glossThree],
];
const only = args.variants ? new Set(args.variants.split(',')) : null;
// --ab=id,id: also run those pm cases over bench/out/base/src (a snapshot of src/ before a change).
const AB = new Set(args.ab && existsSync(join(here, 'out', 'base', 'src')) ? args.ab.split(',') : []);
const rows = ROWS.filter(([id]) => !only || only.has(id));

function chromiumArgs() {
  // The same flags as the browser tests: read them from playwright.config.ts.
  const text = readFileSync(join(root, 'playwright.config.ts'), 'utf8');
  const block = /args:\s*\[([\s\S]*?)\]/.exec(text);
  const flags = block ? [...block[1].matchAll(/'([^']+)'/g)].map((m) => m[1]) : [];
  return [...flags, '--js-flags=--expose-gc', '--enable-precise-memory-info'];
}

function stats(times) {
  const sorted = [...times].sort((a, b) => a - b);
  const n = sorted.length;
  const rank = (q) => sorted[Math.max(0, Math.ceil(q * n) - 1)];
  return { median: rank(0.5), p90: rank(0.9), mean: times.reduce((s, x) => s + x, 0) / n, n };
}

const geomean = (xs) => Math.exp(xs.reduce((s, x) => s + Math.log(x), 0) / xs.length);
const avg = (xs) => xs.reduce((s, x) => s + x, 0) / xs.length;
const fmt = (x, d = 1) => (x === undefined || Number.isNaN(x) ? '-' : x.toFixed(d));

async function runPage(browser, impl, variant, { warm = WARM, frames = FRAMES, mode = 'time' } = {}) {
  const page = await browser.newPage({ viewport: { width: 960, height: 540 }, deviceScaleFactor: 1 });
  const q = new URLSearchParams({ impl, variant: JSON.stringify(variant), warm: String(warm), frames: String(frames), mode });
  await page.goto(`http://127.0.0.1:${PORT}/bench/index.html?${q}`);
  await page.waitForFunction(() => window.__bench !== undefined, null, { timeout: 600_000, polling: 500 });
  const result = await page.evaluate(() => window.__bench);
  if (!result.error && args.screenshots) await page.screenshot({ path: join(outDir, `${impl}-${variant.id}.png`) });
  await page.close();
  if (result.error) throw new Error(`${impl} ${variant.id}: ${result.error}`);
  return result;
}

/**
 * Sizes of the two no-build bundles, built in a child process: this one runs Vite's dev server,
 * which sets NODE_ENV=development, and a build in the same process would then resolve lit's
 * development build (bigger, with dev warnings) instead of what users get.
 */
function bundleSizes() {
  const out = execFileSync(process.execPath, [join(here, 'bundle-sizes.mjs'), outDir], {
    cwd: root,
    env: { ...process.env, NODE_ENV: 'production' },
    encoding: 'utf8',
  });
  return JSON.parse(out.trim().split('\n').pop());
}

function machine(browserVersion) {
  let cpu = cpus()[0]?.model ?? 'unknown';
  try {
    const m = /model name\s*:\s*(.*)/.exec(readFileSync('/proc/cpuinfo', 'utf8'));
    if (m) cpu = m[1].trim();
  } catch {}
  let nproc = cpus().length;
  try {
    nproc = Number(execSync('nproc').toString().trim());
  } catch {}
  return { nproc, cpu, browser: browserVersion, node: process.version, date: new Date().toISOString() };
}

async function main() {
  const began = Date.now();
  mkdirSync(outDir, { recursive: true });
  const server = await createServer({
    root,
    configFile: false,
    logLevel: 'warn',
    server: { host: '127.0.0.1', port: PORT, strictPort: true, hmr: false, watch: null },
    optimizeDeps: {
      entries: ['bench/index.html'],
      include: [
        'three',
        'three/examples/jsm/objects/Reflector.js',
        'three/examples/jsm/geometries/TeapotGeometry.js',
        'three/examples/jsm/environments/RoomEnvironment.js',
        'three/examples/jsm/loaders/GLTFLoader.js',
        'gl-matrix',
        'lit',
        '@gltf-transform/core',
        '@gltf-transform/extensions',
      ],
    },
  });
  await server.listen();
  const browser = await chromium.launch({
    executablePath: process.env.PLANAR_MIRROR_CHROMIUM ?? '/usr/bin/chromium',
    args: chromiumArgs(),
  });
  const log = (s) => console.log(`[${((Date.now() - began) / 1000).toFixed(0)}s] ${s}`);
  try {
    // One short throw-away load of each side, so the dev server's transforms are cached.
    await runPage(browser, 'pm', V.none, { warm: 1, frames: 1 });
    if (args.only !== 'pm') await runPage(browser, 'three', V.none, { warm: 1, frames: 1 });
    // The glTF pages load more modules (the element, glTF-Transform, GLTFLoader): theirs too, so
    // that their first timed load measures loading the model, not the dev server's transforms.
    for (const [, pmV, threeV] of rows.filter(([id]) => id.startsWith('gltf'))) {
      if (args.only !== 'three') await runPage(browser, 'pm', pmV, { warm: 1, frames: 1 });
      if (threeV && args.only !== 'pm') await runPage(browser, 'three', threeV, { warm: 1, frames: 1 });
    }

    const runs = {}; // key `${impl}:${variantId}` -> results[]
    const push = (key, r) => (runs[key] ??= []).push(r);
    for (let round = 0; round < RUNS; round++) {
      for (const [rowId, pmV, threeV] of rows) {
        const pmKey = `pm:${pmV.id}`;
        // A pm case shared by two rows (floor / floorMs0) runs once per round.
        if (args.only !== 'three' && (runs[pmKey]?.length ?? 0) <= round) {
          const r = await runPage(browser, 'pm', pmV, frameCounts(pmV));
          push(pmKey, r);
          log(`round ${round + 1} pm ${pmV.id}: median ${fmt(stats(r.times).median)} ms, ${r.drawCalls} draws`);
        }
        if (AB.has(pmV.id) && (runs[`pmbase:${pmV.id}`]?.length ?? 0) <= round) {
          const r = await runPage(browser, 'pmbase', pmV, frameCounts(pmV));
          push(`pmbase:${pmV.id}`, r);
          log(`round ${round + 1} pm (before) ${pmV.id}: median ${fmt(stats(r.times).median)} ms, ${r.drawCalls} draws`);
        }
        // A three.js case shared by two rows (gltfFloor / gltfFloorRenderer) runs once per round too.
        if (threeV && args.only !== 'pm' && (runs[`three:${threeV.id}`]?.length ?? 0) <= round) {
          const slow = threeV.id === 'three3';
          const r = await runPage(browser, 'three', threeV, slow ? { warm: SLOW_WARM, frames: SLOW_FRAMES } : frameCounts(threeV));
          push(`three:${threeV.id}`, r);
          log(`round ${round + 1} three ${threeV.id}: median ${fmt(stats(r.times).median)} ms, ${r.drawCalls} draws`);
        }
        void rowId;
      }
    }

    let heap = null;
    let sizes = null;
    if (!args['skip-extras']) {
      heap = {};
      for (const [impl, v] of [['pm', V.floor], ['pm', V.three3], ['three', V.floor]]) {
        if (args.only && args.only !== impl) continue;
        const r = await runPage(browser, impl, v, { frames: HEAP_FRAMES, mode: 'heap' });
        heap[`${impl}:${v.id}`] = r.heap;
        log(`heap ${impl} ${v.id}: ${JSON.stringify(r.heap)}`);
      }
      sizes = bundleSizes();
      log(`bundles: ${JSON.stringify(sizes)}`);
    }

    const summarize = (key) => {
      const list = runs[key];
      if (!list) return null;
      const s = list.map((r) => stats(r.times));
      return {
        runs: s.map((x) => ({ median: x.median, p90: x.p90, mean: x.mean, frames: x.n })),
        median: avg(s.map((x) => x.median)),
        p90: avg(s.map((x) => x.p90)),
        mean: avg(s.map((x) => x.mean)),
        drawCalls: list[0].drawCalls,
        triangles: list[0].triangles,
        setupToFirstFrame: avg(list.map((r) => r.setupToFirstFrame)),
        navigationToFirstFrame: avg(list.map((r) => r.navigationToFirstFrame)),
      };
    };
    const ratio = (pmKey, threeKey) => {
      const a = runs[pmKey];
      const b = runs[threeKey];
      if (!a || !b) return null;
      const n = Math.min(a.length, b.length);
      const per = [];
      for (let i = 0; i < n; i++) per.push(stats(a[i].times).median / stats(b[i].times).median);
      return geomean(per);
    };
    const table = rows.map(([id, pmV, threeV, label]) => ({
      id,
      label: label ?? (threeV ? threeV.label : pmV.label),
      pm: summarize(`pm:${pmV.id}`),
      three: threeV ? summarize(`three:${threeV.id}`) : null,
      ratio: threeV ? ratio(`pm:${pmV.id}`, `three:${threeV.id}`) : null,
    }));
    // The mirror's own cost: pm floor / pm none in the same round.
    const own = ratio('pm:floor', 'pm:none');
    const ownPbr = ratio('pm:pbrFloor', 'pm:pbrNone');
    const ownGltf = ratio('pm:gltfRenderer', 'pm:gltfNone');
    const before = [...AB].map((id) => ({ id, before: summarize(`pmbase:${id}`), after: summarize(`pm:${id}`), ratio: ratio(`pm:${id}`, `pmbase:${id}`) }));
    const browserVersion = browser.version();
    const result = {
      machine: machine(`Chromium ${browserVersion}`),
      config: { runs: RUNS, warm: WARM, frames: FRAMES, slowThreeDefault: { warm: SLOW_WARM, frames: SLOW_FRAMES }, model: { warm: MODEL_WARM, frames: MODEL_FRAMES }, heapFrames: HEAP_FRAMES },
      table,
      mirrorOwnCost: own,
      pbrMirrorOwnCost: ownPbr,
      gltfMirrorOwnCost: ownGltf,
      beforeAfter: before,
      heap,
      sizes,
      seconds: (Date.now() - began) / 1000,
    };
    result.targets = targets(result);
    const markdown = toMarkdown(result);
    if (!args.only && !args.variants) {
      writeFileSync(join(here, 'results.json'), `${JSON.stringify(result, null, 2)}\n`);
      writeFileSync(join(here, 'RESULTS.md'), markdown);
      writeFileSync(join(root, 'docs', 'BENCHMARKS.md'), `${DOC_HEAD}\n${markdown.replace(/^# .*\n/, '')}\n${DOC_NOTES}`);
    } else {
      writeFileSync(join(outDir, 'partial-results.json'), `${JSON.stringify(result, null, 2)}\n`);
    }
    console.log(`\n${markdown}`);
  } finally {
    await browser.close();
    await server.close();
  }
}

const DOC_HEAD = `# Benchmarks

\`npm run bench\` (bench/run.mjs) renders the scene of BENCH-SCENE.md with planar-mirror and with
three.js r187 (\`Reflector\`, \`TeapotGeometry(1, 8)\`) in the same headless Chromium, interleaved
(A B A B), each run on its own page, and writes bench/results.json and bench/RESULTS.md. The
figures below are the last full run (regenerated by the bench).
`;

const DOC_NOTES = `## How the scene is matched

- planar-mirror is driven through its programmatic API (\`Renderer\`, \`Scene\`, \`Mirror\`, \`Teapot\`,
  \`Quad\`), so the no-mirror case is an opaque 8x8 floor quad. Camera: \`OrbitCamera\` with azimuth
  \`a\` (in degrees), elevation atan(2.5 / 6), distance 6.5, target (0, 0.5, 0): exactly (6 sin a, 3, 6 cos a).
- Lights: three.js shades Phong as albedo / pi x (hemisphere + 2.5 N.L shadow); our shader computes
  albedo x (hemisphere + light N.L shadow), so \`settings.lighting\` is directional 2.5 / pi,
  hemisphere 1 / pi, sky white, ground #404040 (0.0513 linear). The specular lobes (three.js:
  normalised Blinn-Phong with Fresnel) and our mild tone curve differ.
- Both teapots self-shadow (three.js: \`receiveShadow = true\` on the teapot), because our lit
  shader always samples the shadow map. Shadows: ours a 3x3 PCF box (four hardware-filtered
  taps), three.js five Vogel-disk taps.
- Wall mirrors: placed with the mirror option \`center\` at (-4, 2, 0) and (0, 2, -4), standing on
  the floor. Wall mirrors keep planar-mirror's default surface (alpha 0.4, #9a9a9a); three.js's
  are bare Reflectors.
- Single bounce, three.js: each Reflector's \`onBeforeRender\` hides the other Reflectors, so a frame
  is 1 + 3 passes (planar-mirror, recursion 1, draws mirrors inside a reflection as opaque panels
  of their colour, lit and shadowed by a one-tap panel shader).
- Two facing mirrors (planar-mirror only): walls at x = -4 facing +x and x = 7 facing -x (8 x 4,
  centre height 2), an opaque floor, recursion 4.
- 20 teapots: scale 0.3 on a 5 x 4 grid (x = -3 ... 3 step 1.5, z = -2.25 ... 2.25 step 1.5, y = 0.3),
  teapot k turned by 0.8 t + k, one floor mirror (three.js: Reflector defaults).
- glTF model (rows \`gltfFloor\`, \`gltfFloorRenderer\`, \`gltfNone\`): bench/models/bench-knot.glb
  (scripts/make-bench-model.mjs: a bumpy torus knot, 100,800 triangles in two 16-bit-indexed
  primitives, uvs, a 512 x 512 PNG base colour, metalness 0, roughness 0.45; 2.27 MB, plain glTF)
  standing on the floor, turned by 0.8 t (it does not bob), so the shadow map is drawn every frame
  on both sides. \`gltfFloor\` is what users run: \`<planar-mirror src>\` (bench/pm-element.ts) at
  its defaults (antialiased, built-in studio environment, PBR Neutral, 1024 shadow map) but for
  BENCH-SCENE's camera (\`cameraOrbit\` set each frame, \`camera-target="0 0.5 0"\`), \`size="8 8"\`,
  \`alpha="0.4"\`, \`background="#202020"\` and \`sun-intensity="2.5"\`; each frame the model's
  \`rotation[1]\`, \`el.drawFrames(1, 0)\` and a one-pixel \`getImageData\` of the element's own
  canvas. \`gltfFloorRenderer\` and \`gltfNone\`: \`loadGLTF\` and \`Renderer\` (bench/pm.ts) on an
  \`antialias: true\` context. three.js: \`GLTFLoader\` and its \`MeshStandardMaterial\`s (cast and
  receive shadows), \`RoomEnvironment\` through \`PMREMGenerator\`, Neutral tone mapping, an
  \`antialias: true\` canvas and the Reflector's default multisample 4. Time to first frame:
  from the module's start (after imports; planar-mirror's glTF-Transform chunk is fetched after
  it) to the first frame read back, the element's being the one its \`load\` event announces.
- Draw calls: planar-mirror \`renderer.stats.drawCalls\`; three.js \`renderer.info.render.calls\` with
  \`info.autoReset = false\` and a reset before each frame, so shadow and Reflector passes count.
- Time to first frame: from the module's start (after imports) to the first frame read back; the
  dev server serves unminified modules, so the navigation figure is only indicative.
- Bundle sizes: bench/bundle-sizes.mjs builds planar-mirror's \`vite.bundle.config.ts\` into bench/out,
  and bench/three-entry.js with the same minifier in Vite library mode; gzip level 9. It runs in a
  child process with NODE_ENV=production: this process runs Vite's dev server, which sets
  NODE_ENV=development, and a build here resolved lit's development build (the 36.3 KB reported
  by the first runs of this bench were that, not the shipped bundle).
- \`--ab=floor,three3\` also runs those planar-mirror cases over bench/out/base/src (a snapshot of
  src/ from before a change; copy it there yourself) for before/after ratios within one run.

## What limits the figures here

SwiftShader rasterizes on the CPU, so a frame costs what its shaded fragments cost; JS, uniform
uploads and state changes are a few per cent at most. planar-mirror's passes are already scissored
to each mirror, culled when a mirror faces away or is off screen, and frustum-culled per object.
What is left:
- The lit shader's shading and shadow lookup (a 3x3 PCF box, four hardware-filtered taps;
  three.js: five Vogel taps) run on every lit fragment: the floor, the mirror surfaces and the
  reflected teapot alike.
- Each mirror adds a mask and a depth-reset pass over its pixels, at every level.
- Per pass, the teapot's 4,032 triangles go through vertex shading, clipping and setup even when
  its image is small: with recursion 3 it is drawn in about 20 passes. Not drawing it at depth 2
  and deeper (an experiment, not a fix) cut that case's frame by 20-25%; the coarse teapot
  (992 triangles below 50 px of radius) rarely applies at 960x540.
- The shadow map is drawn every frame here, as BENCH-SCENE asks (the teapot moves every frame);
  the renderer keeps it when neither the light nor a caster moved, which this bench never sees.

## Optimizations measured with this bench (2026-12-15)

Before/after in one run (pm median, after / before, over src/ as it was before): no mirror 0.57,
one floor mirror 0.64, three mirrors recursion 3 0.61.
- The lit shader no longer contains \`discard\` unless a pass has a discard plane
  (clipping="discard" gets its own program variant): a shader that can discard makes the
  rasterizer test depth and stencil after shading, so reflected passes shaded fragments that the
  stencil mask then threw away.
- The 3x3 PCF box is taken in four hardware-filtered taps instead of nine (same weights), and
  not at all on faces turned from the light, whose lighting it cannot change.
- The light rig is a renderer setting (\`settings.lighting\`), uploaded only when it changes.

## Optimizations measured with this bench (2026-12-15, later)

The before/after table above compares with src/ at commit 92d9e4a (\`--ab=three1,three3\`; an
earlier run gave 0.78 for three mirrors single bounce and 0.99 for recursion 3).
- Mirrors past the recursion limit, inside a reflection, are drawn by a small panel shader: the
  diffuse and hemisphere light of a plane are constant across it (computed once on the CPU), so
  the shader adds one hardware-filtered shadow tap and the tone curve. It keeps the teapot's
  shadow on a reflected floor, which a flat colour (tried: 0.67-0.74) loses.
- Each reflection pass culls objects against its frustum narrowed to the mirror's screen
  rectangle, not the whole view.
- The built-in teapot draws a 992-triangle mesh where its image is under 50 px in radius.
- Tried and reverted: skipping the shadow taps outside the part of the map that casters cover
  (exact, but SwiftShader runs both sides of a branch that differs between pixels, so it saved
  nothing here and cost a little on the floor).

Remaining: recursion 3 (0.13 against 0.1) pays per pass for the teapot's vertices, the mask and
depth-reset passes and the lit surfaces of the nested mirrors.
`;

function targets(r) {
  const row = (id) => r.table.find((x) => x.id === id);
  const t = [];
  const add = (name, value, limit, unit = 'x') => t.push({ name, value, limit, unit, pass: value == null ? null : value <= limit });
  add('one floor mirror vs three.js defaults', row('floor')?.ratio, 0.5);
  add('one floor mirror vs three.js multisample 0', row('floorMs0')?.ratio, 0.85);
  add('three mirrors single bounce vs three.js single bounce', row('three1')?.ratio, 0.35);
  add('three mirrors recursion 3 vs three.js default', row('three3')?.ratio, 0.1);
  add("a mirror's own cost (pm floor / pm none)", r.mirrorOwnCost, 1.4);
  add('PBR: one floor mirror vs three.js MeshStandardMaterial + RoomEnvironment', row('pbrFloor')?.ratio, 0.5);
  add("PBR: a mirror's own cost (pm pbrFloor / pm pbrNone)", r.pbrMirrorOwnCost, 1.5);
  add('glTF model (100,800 triangles), one floor mirror: element vs three.js GLTFLoader + Reflector, both antialiased', row('gltfFloor')?.ratio, 0.5);
  if (r.heap?.['pm:floor']) {
    const h = r.heap['pm:floor'];
    // "Heap flat": what is still there after a second forced GC (young garbage is listed apart).
    add('heap retained over 1,000 frames, GC before and after (pm floor)', (h.afterGC - h.before) / 1024, 16, 'KB');
  }
  if (r.sizes) add('no-build bundle, min+gzip', r.sizes.planarMirror.gzip / 1024, 35, 'KB');
  return t;
}

function toMarkdown(r) {
  const m = r.machine;
  const lines = [];
  lines.push(`# planar-mirror vs three.js Reflector (BENCH-SCENE.md)`);
  lines.push('');
  lines.push(`${m.date.slice(0, 10)} · ${m.cpu}, ${m.nproc} cores · ${m.browser} (SwiftShader software WebGL2) · Node ${m.node} · three r187`);
  lines.push(`${r.config.runs} interleaved runs per case, ${r.config.warm} warm-up + ${r.config.frames} timed frames each at 960x540;`);
  lines.push(`three.js's default three-mirror case only: ${r.config.slowThreeDefault.warm} warm-up + ${r.config.slowThreeDefault.frames} timed frames (about 1 s a frame here); the glTF cases, both sides: ${r.config.model.warm} + ${r.config.model.frames}.`);
  lines.push('Times in ms per frame (median of ranks ceil(n/2), p90, mean; each averaged over runs). Ratio: pm median / three.js median in the same round, geometric mean over rounds. Only ratios count: this machine drifts.');
  lines.push('');
  lines.push('| case | pm median | pm p90 | pm mean | pm draws | three median | three p90 | three mean | three draws | ratio |');
  lines.push('|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|');
  for (const x of r.table) {
    const p = x.pm ?? {};
    const t = x.three ?? {};
    lines.push(`| ${x.label} | ${fmt(p.median)} | ${fmt(p.p90)} | ${fmt(p.mean)} | ${p.drawCalls ?? '-'} | ${fmt(t.median)} | ${fmt(t.p90)} | ${fmt(t.mean)} | ${t.drawCalls ?? '-'} | ${x.ratio == null ? '-' : fmt(x.ratio, 2)} |`);
  }
  lines.push('');
  const none = r.table.find((x) => x.id === 'none');
  const tri = none?.pm?.triangles;
  const triThree = none?.three?.triangles;
  if (tri !== undefined) lines.push(`Triangles per frame, no-mirror case: pm ${tri}, three.js ${triThree ?? '-'} (teapot 4,032 + floor 2, plus the shadow pass).`);
  const first = r.table.find((x) => x.id === 'floor');
  if (first?.pm && first?.three) {
    lines.push(`Time to first frame (one floor mirror; context, shaders, geometry, first frame read back): pm ${fmt(first.pm.setupToFirstFrame)} ms, three.js ${fmt(first.three.setupToFirstFrame)} ms ` +
      `(from navigation, dev server: pm ${fmt(first.pm.navigationToFirstFrame, 0)} ms, three.js ${fmt(first.three.navigationToFirstFrame, 0)} ms).`);
  }
  const gltf = r.table.find((x) => x.id === 'gltfFloor');
  if (gltf?.pm && gltf?.three) {
    lines.push(`Triangles per frame, glTF model on the floor mirror (model 100,800 in the shadow, reflected and main passes, less what each side culls): pm ${gltf.pm.triangles}, three.js ${gltf.three.triangles}.`);
    lines.push(`Time to first frame (glTF model on the floor mirror; from the module's start: fetch, parse, upload, shaders, first frame read back): pm element ${fmt(gltf.pm.setupToFirstFrame)} ms (its \`load\` event), three.js ${fmt(gltf.three.setupToFirstFrame)} ms ` +
      `(from navigation, dev server: pm ${fmt(gltf.pm.navigationToFirstFrame, 0)} ms, three.js ${fmt(gltf.three.navigationToFirstFrame, 0)} ms).`);
  }
  const gltfRenderer = r.table.find((x) => x.id === 'gltfFloorRenderer');
  if (gltfRenderer?.pm) {
    lines.push(`Time to first frame, glTF model, pm Renderer: ${fmt(gltfRenderer.pm.setupToFirstFrame)} ms (from navigation ${fmt(gltfRenderer.pm.navigationToFirstFrame, 0)} ms).`);
  }
  if (r.sizes) {
    lines.push(`Bundle, minified + gzipped: planar-mirror no-build bundle ${fmt(r.sizes.planarMirror.gzip / 1024)} KB (lit and gl-matrix included), three.js + Reflector + TeapotGeometry ${fmt(r.sizes.three.gzip / 1024)} KB.`);
  }
  if (r.heap) {
    const parts = Object.entries(r.heap).map(([k, h]) => `${k} ${fmt((h.afterFrames - h.before) / 1024)} KB without GC, ${fmt((h.afterGC - h.before) / 1024)} KB after GC`);
    lines.push(`JS heap growth over ${r.config.heapFrames} frames, after as many warm-up frames and a forced GC (96x54 canvas, same JS path): ${parts.join('; ')}.`);
  }
  if (r.mirrorOwnCost != null) lines.push(`A mirror's own cost (pm floor / pm no mirror, same round): ${fmt(r.mirrorOwnCost, 2)} x.`);
  if (r.gltfMirrorOwnCost != null) lines.push(`A mirror's own cost, glTF model (pm Renderer gltfFloorRenderer / gltfNone, same round): ${fmt(r.gltfMirrorOwnCost, 2)} x.`);
  if (r.pbrMirrorOwnCost != null) lines.push(`A mirror's own cost, PBR teapot (pm pbrFloor / pm pbrNone, same round): ${fmt(r.pbrMirrorOwnCost, 2)} x.`);
  lines.push('');
  if (r.beforeAfter?.length) {
    lines.push('Optimizations, before/after in the same run (pm median ms; ratio after / before, geometric mean over rounds):');
    lines.push('');
    lines.push('| case | before | after | after / before |');
    lines.push('|---|---:|---:|---:|');
    for (const x of r.beforeAfter) lines.push(`| ${x.id} | ${fmt(x.before?.median)} | ${fmt(x.after?.median)} | ${x.ratio == null ? '-' : fmt(x.ratio, 2)} |`);
    lines.push('');
  }
  lines.push('| target | value | limit | pass |');
  lines.push('|---|---:|---:|---|');
  for (const t of r.targets) lines.push(`| ${t.name} | ${t.value == null ? '-' : fmt(t.value, 2)} ${t.unit} | ${t.limit} ${t.unit} | ${t.pass == null ? '-' : t.pass ? 'pass' : 'FAIL'} |`);
  lines.push('');
  lines.push(`Bench wall time: ${fmt(r.seconds / 60)} min.`);
  return `${lines.join('\n')}\n`;
}

main().catch((error) => {
  console.error(error);
  process.exit(1);
});
void readdirSync;
