// npm run bench: planar-mirror against three.js's Reflector on the scene of
// ../shared/BENCH-SCENE.md, interleaved, in headless Chromium with the test flags. The
// `<planar-mirror>` element's rows (what users run) come first, then the `Renderer`'s.
// Options: --runs=N (default 2), --only=pm|three, --variants=<row id>,<row id>, --skip-extras (no size/heap),
// --warm=N --frames=N (default 20 + 150 per page; fewer for a quick partial run),
// --screenshots (each page's last frame to bench/out/<impl>-<variant>.png, to look at),
// --heap-frames=N (default 1,000: the heap runs' frames, fewer for a quick check),
// --built-frames=N (default 5: the timed frames of the generated scenes' pages, more for steadier JS medians).
import { execFileSync, execSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { cpus } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser, startServer } from './bench-browser.mjs';
import { V } from './variants.mjs';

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
/** three.js's default three-mirror case is ~1 s a frame here: fewer frames for it alone (and its antialiased twin). */
const SLOW_WARM = Math.min(WARM, 5);
const SLOW_FRAMES = Math.min(FRAMES, 40);
const SLOW_THREE = new Set(['three3', 'three3AA', 'pbrThree3', 'pbrThree3AA', 'pbrThree3Ms0']);
/** The glTF model's frames are 0.7-1 s each here (300k triangles, antialiased), on both sides: at most this many. */
const MODEL_WARM = Math.min(WARM, 10);
const MODEL_FRAMES = Math.min(FRAMES, 50);
/**
 * The generated scenes of #26 and the still model: a few frames. The showroom's are 5-6 s each
 * here not antialiased, 23-26 s antialiased (both sides), and a page's set-up 12-50 s: 1 + 5
 * frames a page (1 + 3 antialiased) keep its not-antialiased row near 2 min a round, the
 * antialiased one near 4.
 */
const BUILT_WARM = Math.min(WARM, 1);
const BUILT_FRAMES = Number(args['built-frames'] ?? Math.min(FRAMES, 5));
const BUILT_AA_FRAMES = Math.min(FRAMES, 3);
const antialiased = (v) => v.antialias === true || (v.element === true && v.elementAntialias !== 'off');
const HEAP_FRAMES = Number(args['heap-frames'] ?? 1000);
/**
 * The showroom's heap row: its frames take 0.66-1.8 s each here even at 96 x 54 (the vertex
 * work of 2,000 meshes in their passes), so only 100 frames lead in before the baseline, not
 * 1,000 as the other heap runs: still 12-37 min for the row, the bench's longest.
 */
const BUILT_HEAP_LEAD = Math.min(HEAP_FRAMES, 100);
const frameCounts = (impl, v) =>
  v.built || v.still ? { warm: BUILT_WARM, frames: v.built && antialiased(v) ? BUILT_AA_FRAMES : BUILT_FRAMES } : v.model ? { warm: MODEL_WARM, frames: MODEL_FRAMES } : impl === 'three' && SLOW_THREE.has(v.id) ? { warm: SLOW_WARM, frames: SLOW_FRAMES } : {};

// Rows of the tables. `subject`: the planar-mirror case measured; `against`: what it is compared
// with ([impl, variant]; null: nothing), `vs` says so in the table. `per`: the against side's time
// is multiplied by it (8 elements against 8 x one). `mode`: the page's (default 'time'; 'heap':
// 1,000 frames' heap growth). group 'element': `<planar-mirror>` (led
// with); 'idle': an element's draw calls while nothing changes; 'static': the shadow passes of a scene
// where nothing moves; 'js': the JS time of a frame's draw call; 'heap': the heap over 1,000
// frames; 'renderer': the `Renderer`.
const three = (v) => ['three', v];
const pm = (v) => ['pm', v];
const THREE_AA = 'three.js MeshStandardMaterial + RoomEnvironment, antialias: true (Reflector multisample 4)';
const THREE_DEFAULT = 'three.js MeshStandardMaterial + RoomEnvironment, canvas not antialiased (Reflector multisample 4: its default)';
const THREE_NO_AA = 'three.js MeshStandardMaterial + RoomEnvironment, no antialiasing anywhere (canvas not antialiased, Reflector multisample 0)';
const ROWS = [
  { id: 'elFloor', group: 'element', subject: pm(V.elFloor), against: three(V.pbrFloorAA), vs: THREE_AA },
  { id: 'elFloorOff', group: 'element', subject: pm(V.elFloorOff), against: three(V.pbrFloorMs0), vs: THREE_NO_AA },
  { id: 'elFloorOffDefault', group: 'element', subject: pm(V.elFloorOff), against: three(V.pbrFloor), vs: THREE_DEFAULT },
  { id: 'elVsRenderer', group: 'element', subject: pm(V.elFloorOff), against: pm(V.floor), vs: 'pm `Renderer`, context not antialiased (bench/pm.ts)' },
  { id: 'elThree1', group: 'element', subject: pm(V.elThree1), against: three(V.pbrThree1AA), vs: `${THREE_AA}, single bounce (1 + 3 passes)` },
  { id: 'elThree1Off', group: 'element', subject: pm(V.elThree1Off), against: three(V.pbrThree1Ms0), vs: `${THREE_NO_AA}, single bounce (1 + 3 passes)` },
  { id: 'elThree1OffDefault', group: 'element', subject: pm(V.elThree1Off), against: three(V.pbrThree1), vs: `${THREE_DEFAULT}, single bounce (1 + 3 passes)` },
  { id: 'elThree3', group: 'element', subject: pm(V.elThree3), against: three(V.pbrThree3AA), vs: `${THREE_AA}, mirrors see each other (1 + 15 passes)` },
  { id: 'elThree3Off', group: 'element', subject: pm(V.elThree3Off), against: three(V.pbrThree3Ms0), vs: `${THREE_NO_AA}, mirrors see each other (1 + 15 passes)` },
  { id: 'elThree3OffDefault', group: 'element', subject: pm(V.elThree3Off), against: three(V.pbrThree3), vs: `${THREE_DEFAULT}, mirrors see each other (1 + 15 passes)` },
  { id: 'elNoneOff', group: 'element', subject: pm(V.elNoneOff), against: three(V.pbrNone), vs: 'three.js MeshStandardMaterial + RoomEnvironment, canvas not antialiased' },
  { id: 'many8', group: 'element', subject: pm(V.many8), against: pm(V.many1), per: 8, vs: '8 x the same page with 1 element' },
  { id: 'gltfFloor', group: 'element', subject: pm(V.gltfElement), against: three(V.gltfThree), vs: 'three.js GLTFLoader + Reflector, antialias: true' },
  { id: 'walkFloor', group: 'element', subject: pm(V.walkElement), against: three(V.walkThree), vs: 'three.js GLTFLoader + AnimationMixer + Reflector, antialias: true' },
  { id: 'glossSharp', group: 'element', subject: pm(V.glossSharp), against: three(V.pbrFloorAA), vs: THREE_AA },
  { id: 'glossFloor', group: 'element', subject: pm(V.glossFloor), against: three(V.glossThree), vs: 'three.js Reflector + two-pass Gaussian blur, antialias: true' },
  // Issue #26's scenes (bench/built-scenes.ts): the showroom at both antialiasing pairs, and what
  // its element runs say about static shadows, JS time and the heap.
  { id: 'showroomOff', group: 'element', subject: pm(V.showroomOff), against: three(V.showroomThreeMs0), vs: `${THREE_NO_AA}, a Reflector per mirror, single bounce (1 + 3 passes)` },
  { id: 'showroom', group: 'element', subject: pm(V.showroomEl), against: three(V.showroomThreeAA), vs: `${THREE_AA}, a Reflector per mirror, single bounce (1 + 3 passes)` },
  // The same showroom with its meshes in one StaticBatch (merged by material, pieces culled): the page author's static batching.
  { id: 'showroomBatchOff', group: 'element', subject: pm(V.showroomBatchOff), against: three(V.showroomThreeMs0), vs: `${THREE_NO_AA}, a Reflector per mirror, single bounce (1 + 3 passes)` },
  { id: 'showroomBatch', group: 'element', subject: pm(V.showroomBatchEl), against: three(V.showroomThreeAA), vs: `${THREE_AA}, a Reflector per mirror, single bounce (1 + 3 passes)` },
  // A diagnosis: both sides on a 96 x 54 canvas (a hundredth of the pixels, the same vertices), against the full-size rows.
  { id: 'showroomOffSmall', group: 'element', subject: pm(V.showroomOffSmall), against: three(V.showroomThreeMs0Small), vs: `${THREE_NO_AA}, a Reflector per mirror, single bounce, 96 x 54 canvas` },
  // A diagnosis: pieces of up to 4,096 triangles (more draws, the same triangles) against the default 16,384.
  { id: 'showroomBatch4k', group: 'element', subject: pm(V.showroomBatch4k), against: pm(V.showroomBatchOff), vs: 'the same page, pieces of up to 16,384 triangles (the default)' },
  // What the simplified levels save: the same page with every mesh drawn whole (levelOfDetail: false).
  { id: 'showroomGathered', group: 'element', subject: pm(V.showroomOff), against: pm(V.showroomAlone), vs: 'the same element page, each mesh drawn alone (instancing off)' },
  { id: 'showroomAloneJs', group: 'js', subject: pm(V.showroomAlone), against: three(V.showroomThreeMs0), label: 'showroom, each mesh drawn alone (instancing off), not antialiased: element `drawFrames(1, 0)` / three.js `render()`' },
  { id: 'showroomFullDetail', group: 'element', subject: pm(V.showroomFullDetail), against: pm(V.showroomOff), vs: 'the same element page, levels of detail on (the default)' },
  { id: 'showroomFullDetailJs', group: 'js', subject: pm(V.showroomFullDetail), against: three(V.showroomThreeMs0), label: 'showroom, every mesh drawn whole, not antialiased: element `drawFrames(1, 0)` / three.js `render()`' },
  // A diagnosis: the same element page with its meshes in the scene nearest the camera first.
  { id: 'showroomNearFirst', group: 'element', subject: pm(V.showroomNearFirst), against: pm(V.showroomOff), vs: 'the same element page, meshes in grid order' },
  // The pebbles: 10,000 instances on the floor mirror, the element's InstancedMesh against three.js's.
  { id: 'pebblesOff', group: 'element', subject: pm(V.pebblesOff), against: three(V.pebblesThreeMs0), vs: `${THREE_NO_AA}, one InstancedMesh` },
  { id: 'pebbles', group: 'element', subject: pm(V.pebblesEl), against: three(V.pebblesThreeAA), vs: `${THREE_AA}, one InstancedMesh` },
  { id: 'showroomStatic', group: 'static', subject: pm(V.showroomOff), against: null },
  { id: 'gltfStatic', group: 'static', subject: pm(V.gltfStill), against: null },
  { id: 'showroomJs', group: 'js', subject: pm(V.showroomOff), against: three(V.showroomThreeMs0), label: 'showroom, not antialiased: element `drawFrames(1, 0)` / three.js `render()`' },
  { id: 'showroomBatchJs', group: 'js', subject: pm(V.showroomBatchOff), against: three(V.showroomThreeMs0), label: 'showroom in one StaticBatch, not antialiased: element `drawFrames(1, 0)` / three.js `render()`' },
  { id: 'showroomBatch64kJs', group: 'js', subject: pm(V.showroomBatch64k), against: three(V.showroomThreeMs0), label: 'showroom in one StaticBatch of 65,536-triangle pieces, not antialiased: element `drawFrames(1, 0)` / three.js `render()`' },
  { id: 'showroomBatch4kJs', group: 'js', subject: pm(V.showroomBatch4k), against: three(V.showroomThreeMs0), label: 'showroom in one StaticBatch of 4,096-triangle pieces, not antialiased: element `drawFrames(1, 0)` / three.js `render()`' },
  { id: 'showroomHeap', group: 'heap', subject: pm(V.showroomHeap), against: null, mode: 'heap' },
  { id: 'idlePaused', group: 'idle', subject: pm(V.idlePaused), against: null },
  { id: 'idleOffscreen', group: 'idle', subject: pm(V.idleOffscreen), against: null },
  { id: 'none', group: 'renderer', subject: pm(V.none), against: three(V.none) },
  { id: 'floor', group: 'renderer', subject: pm(V.floor), against: three(V.floor) },
  { id: 'floorAA', group: 'renderer', subject: pm(V.floorAA), against: three(V.floorAA), label: 'one floor mirror, antialias: true (pm: the context\'s own multisampling)' },
  { id: 'floorMs0', group: 'renderer', subject: pm(V.floor), against: three(V.floorMs0) },
  { id: 'three1', group: 'renderer', subject: pm(V.three1), against: three(V.three1) },
  { id: 'three3', group: 'renderer', subject: pm(V.three3), against: three(V.three3) },
  { id: 'facing4', group: 'renderer', subject: pm(V.facing4), against: null },
  { id: 'teapots20', group: 'renderer', subject: pm(V.teapots20), against: three(V.teapots20) },
  { id: 'pbrNone', group: 'renderer', subject: pm(V.pbrNone), against: three(V.pbrNone) },
  { id: 'pbrFloor', group: 'renderer', subject: pm(V.pbrFloor), against: three(V.pbrFloor) },
  { id: 'gltfFloorRenderer', group: 'renderer', subject: pm(V.gltfRenderer), against: three(V.gltfThree), label: V.gltfRenderer.label },
  { id: 'gltfNone', group: 'renderer', subject: pm(V.gltfNone), against: three(V.gltfNone) },
  { id: 'physFloor', group: 'renderer', subject: pm(V.physFloor), against: three(V.physFloor), vs: 'three.js MeshPhysicalMaterial (clearcoat, transmission) + RoomEnvironment + Reflector, antialias: true' },
  { id: 'physOpaque', group: 'renderer', subject: pm(V.physOpaque), against: three(V.physOpaque), vs: 'three.js MeshPhysicalMaterial (clearcoat; sphere transmission 0) + RoomEnvironment + Reflector, antialias: true' },
];
const only = args.variants ? new Set(args.variants.split(',')) : null;
// --ab=id,id: also run those pm cases over bench/out/base/src (a snapshot of src/ before a change).
const AB = new Set(args.ab && existsSync(join(here, 'out', 'base', 'src')) ? args.ab.split(',') : []);
const rows = ROWS.filter((row) => !only || only.has(row.id));
const sides = (row) => [row.subject, row.against].filter((side) => side && (!args.only || args.only === side[0]));

function stats(times) {
  const sorted = [...times].sort((a, b) => a - b);
  const n = sorted.length;
  const rank = (q) => sorted[Math.max(0, Math.ceil(q * n) - 1)];
  return { median: rank(0.5), p90: rank(0.9), mean: times.reduce((s, x) => s + x, 0) / n, n };
}

const geomean = (xs) => Math.exp(xs.reduce((s, x) => s + Math.log(x), 0) / xs.length);
const avg = (xs) => xs.reduce((s, x) => s + x, 0) / xs.length;
const fmt = (x, d = 1) => (x === undefined || Number.isNaN(x) ? '-' : x.toFixed(d));

/** The many-elements pages: 8 elements of 320 x 240 in 4 x 2, all on screen (bench/many-elements.ts). */
const MANY_VIEWPORT = { width: 1280, height: 480 };

async function runPage(browser, impl, variant, { warm = WARM, frames = FRAMES, mode = 'time', lead = frames } = {}) {
  const viewport = variant.many ? MANY_VIEWPORT : { width: 960, height: 540 };
  const page = await browser.newPage({ viewport, deviceScaleFactor: 1 });
  const q = new URLSearchParams({ impl, variant: JSON.stringify(variant), warm: String(warm), frames: String(frames), mode, lead: String(lead) });
  await page.goto(`http://127.0.0.1:${PORT}/bench/index.html?${q}`);
  // A heap page draws 1,100-2,000 frames: the showroom's take ~13 min here.
  await page.waitForFunction(() => window.__bench !== undefined, null, { timeout: mode === 'heap' ? 3_600_000 : 600_000, polling: 500 });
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
  const server = await startServer(PORT, {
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
  });
  const browser = await launchBrowser(['--js-flags=--expose-gc', '--enable-precise-memory-info']);
  const log = (s) => console.log(`[${((Date.now() - began) / 1000).toFixed(0)}s] ${s}`);
  try {
    // One short throw-away load of each side, so the dev server's transforms are cached.
    await runPage(browser, 'pm', V.none, { warm: 1, frames: 1 });
    if (args.only !== 'pm') await runPage(browser, 'three', V.none, { warm: 1, frames: 1 });
    // The element's and the glTF pages load more modules (the element, glTF-Transform,
    // GLTFLoader): theirs too, so that their first timed load measures loading the model (or the
    // element's first frame), not the dev server's transforms.
    if (args.only !== 'three' && rows.some((row) => row.subject[1].element)) await runPage(browser, 'pm', V.elFloorOff, { warm: 1, frames: 1 });
    for (const row of rows.filter((x) => x.id.startsWith('gltf') || x.id.startsWith('walk'))) {
      for (const [impl, v] of sides(row)) await runPage(browser, impl, v, { warm: 1, frames: 1 });
    }

    const runs = {}; // key `${impl}:${variantId}` -> results[]
    const push = (key, r) => (runs[key] ??= []).push(r);
    const measured = (r) =>
      r.heap
        ? `heap ${JSON.stringify(r.heap)}`
        : r.idle
        ? `${r.idle.drawCalls} draws and ${r.idle.frames} frames in ${fmt(r.idle.seconds, 2)} s`
        : `median ${fmt(stats(r.times).median)} ms, ${r.drawCalls} draws`;
    for (let round = 0; round < RUNS; round++) {
      for (const row of rows) {
        // A case shared by two rows (pm floor in floor / floorMs0, elFloorOff in two) runs once per round.
        for (const [impl, v] of sides(row)) {
          const key = `${impl}:${v.id}`;
          if ((runs[key]?.length ?? 0) <= round) {
            const r = await runPage(browser, impl, v, row.mode === 'heap' ? { warm: BUILT_WARM, frames: HEAP_FRAMES, lead: BUILT_HEAP_LEAD, mode: 'heap' } : frameCounts(impl, v));
            push(key, r);
            log(`round ${round + 1} ${impl} ${v.id}: ${measured(r)}`);
          }
          if (impl === 'pm' && AB.has(v.id) && (runs[`pmbase:${v.id}`]?.length ?? 0) <= round) {
            const r = await runPage(browser, 'pmbase', v, frameCounts(impl, v));
            push(`pmbase:${v.id}`, r);
            log(`round ${round + 1} pm (before) ${v.id}: ${measured(r)}`);
          }
        }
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
      if (list[0].idle) {
        // The worst round: the target is none at all.
        const worst = (f) => Math.max(...list.map((r) => f(r.idle)));
        return { runs: list.map((r) => r.idle), framesPerSecond: worst((x) => x.framesPerSecond), drawCalls: worst((x) => x.drawCalls), frames: worst((x) => x.frames), seconds: avg(list.map((r) => r.idle.seconds)) };
      }
      if (list[0].heap) return { heap: list.map((r) => r.heap), retainedKB: avg(list.map((r) => (r.heap.afterGC - r.heap.before) / 1024)), grownKB: avg(list.map((r) => (r.heap.afterFrames - r.heap.before) / 1024)), frames: list[0].heap.frames, frameMs: avg(list.map((r) => r.heap.frameMs)) };
      const s = list.map((r) => stats(r.times));
      const js = list[0].jsTimes ? list.map((r) => stats(r.jsTimes)) : null;
      const shadows = list[0].shadowPasses ? list.map((r) => r.shadowPasses) : null;
      return {
        ...(js ? { jsMedian: avg(js.map((x) => x.median)), jsP90: avg(js.map((x) => x.p90)) } : {}),
        ...(shadows ? { shadowPasses: shadows.reduce((n, x) => n + x.passes, 0), shadowFrames: shadows.reduce((n, x) => n + x.frames, 0), shadowPassesPerFrame: shadows.reduce((n, x) => n + x.passes, 0) / shadows.reduce((n, x) => n + x.frames, 0) } : {}),
        runs: s.map((x) => ({ median: x.median, p90: x.p90, mean: x.mean, frames: x.n })),
        median: avg(s.map((x) => x.median)),
        p90: avg(s.map((x) => x.p90)),
        mean: avg(s.map((x) => x.mean)),
        drawCalls: list[0].drawCalls,
        triangles: list[0].triangles,
        setupToFirstFrame: avg(list.map((r) => r.setupToFirstFrame)),
        navigationToFirstFrame: avg(list.map((r) => r.navigationToFirstFrame)),
        ...(list[0].animationMs !== undefined ? { animationMs: avg(list.map((r) => r.animationMs)) } : {}),
      };
    };
    /** Median of `aKey` / (`per` x median of `bKey`) in the same round, geometric mean over rounds. */
    const ratio = (aKey, bKey, per = 1) => {
      const a = runs[aKey];
      const b = runs[bKey];
      if (!a || !b) return null;
      const n = Math.min(a.length, b.length);
      const each = [];
      for (let i = 0; i < n; i++) each.push(stats(a[i].times).median / (per * stats(b[i].times).median));
      return geomean(each);
    };
    const key = (side) => (side ? `${side[0]}:${side[1].id}` : null);
    const table = rows.map((row) => ({
      id: row.id,
      group: row.group,
      label: row.label ?? (row.group === 'renderer' && row.against ? row.against[1].label : row.subject[1].label),
      vs: row.vs ?? null,
      subject: summarize(key(row.subject)),
      against: row.against ? summarize(key(row.against)) : null,
      ratio: row.against ? ratio(key(row.subject), key(row.against), row.per) : null,
    }));
    // The mirror's own cost: pm floor / pm none in the same round.
    const own = ratio('pm:floor', 'pm:none');
    const ownElement = ratio('pm:elFloorOff', 'pm:elNoneOff');
    const ownPbr = ratio('pm:pbrFloor', 'pm:pbrNone');
    const ownGltf = ratio('pm:gltfRenderer', 'pm:gltfNone');
    const before = [...AB].map((id) => ({ id, before: summarize(`pmbase:${id}`), after: summarize(`pm:${id}`), ratio: ratio(`pm:${id}`, `pmbase:${id}`) }));
    const browserVersion = browser.version();
    const result = {
      machine: machine(`Chromium ${browserVersion}`),
      config: { runs: RUNS, warm: WARM, frames: FRAMES, slowThreeDefault: { warm: SLOW_WARM, frames: SLOW_FRAMES }, model: { warm: MODEL_WARM, frames: MODEL_FRAMES }, built: { warm: BUILT_WARM, frames: BUILT_FRAMES, antialiasedFrames: BUILT_AA_FRAMES }, builtHeapLead: BUILT_HEAP_LEAD, heapFrames: HEAP_FRAMES },
      table,
      mirrorOwnCost: own,
      elementMirrorOwnCost: ownElement,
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

The first table is what a page gets: \`<planar-mirror>\` itself, driven through its public API,
against three.js at equal quality: physically based shading under an environment on both sides
(three.js's \`MeshStandardMaterial\` with \`RoomEnvironment\` through PMREM and Neutral tone mapping,
as the element's GGX shading, built-in studio and PBR Neutral) and equal antialiasing (the
element's \`antialias="4"\` against three.js's \`antialias: true\`, \`antialias="off"\` against
three.js's defaults), beside the element's own
overheads (against the \`Renderer\`, 8 elements on a page, what an idle element draws). The
\`Renderer\` table after it drives the library's programmatic API on its own canvas, without the
element: it is what the element's overhead is measured against, not what users run.
On this machine (SwiftShader) the element's default, \`antialias="auto"\`, is no multisampling:
the \`antialias="off"\` rows are the element at its defaults here; on a GPU its default is 4 samples.
`;

const DOC_NOTES = `## What each row drives

- Element rows (bench/pm-element.ts, pm-element-scene.ts, element-mount.ts): a \`<planar-mirror>\`
  of 960 x 540 CSS px in the page, \`paused\` with its teapot preset (src/scene/teapot-preset.ts:
  BENCH-SCENE's teapot, y = 1 + 0.5 sin t, turned by 0.8 t, on the element's clock), its own
  mirror the floor mirror (\`plane="0 1 0 0" size="8 8" alpha="0.4"\`; \`plane="none"\` without a
  mirror: the preset's opaque floor), the walls \`<mirror-surface plane="1 0 0 4" size="8 4"
  center="-4 2 0" up="0 1 0">\` and \`plane="0 0 1 4" ... center="0 2 -4"\`, \`recursion\`,
  \`antialias\` as the row says, BENCH-SCENE's camera (\`camera-target="0 0.5 0"\`), clear colour
  and sun (\`sun-intensity="2.5"\`); otherwise the element's defaults (built-in studio environment,
  PBR Neutral, 1024 shadow map). Each frame: \`cameraOrbit\` (azimuth a in degrees, elevation
  atan(2.5 / 6), distance 6.5), \`time = t\`, \`drawFrames(1, 0)\`, then one pixel of what the element
  shows: \`readPixels\` on the shared WebGL context when its canvas is in the element's shadow root
  (one visible element draws straight into it), else \`getImageData\` on the element's own 2D
  canvas (the frame copied there). Draw calls: \`element.stats\`.
- Element path / \`Renderer\` path: the element with \`antialias="off"\` against bench/pm.ts on a
  context without antialiasing, same scene, same round.
- 8 elements (bench/many-elements.ts): eight elements of 320 x 240 CSS px, 4 x 2 in a 1280 x 480
  viewport (all on screen), one floor mirror each, \`antialias="4"\`, \`paused\` at \`time="0"\`,
  drawn by the element's own animation frames (no \`drawFrames\`). Each frame sets every
  element's \`cameraOrbit\`; a \`requestAnimationFrame\` callback registered before the sets takes
  t0, one registered after them reads one pixel of each element and takes t1 (the callbacks of a
  frame run in registration order), so t1 - t0 is the page's whole pass. The figure is that
  median / (8 x the median of the same page with one element), the two pages interleaved.
- Idle (bench/idle-element.ts): \`WebGL2RenderingContext.prototype\`'s draw calls and
  \`requestAnimationFrame\` wrapped with counters before the element mounts, then counted for 2 s
  after \`load\`: a \`paused\` element whose camera and scene do not change, and an element that
  is not paused (its clock would run) scrolled out of view, counted from when the page's own
  \`IntersectionObserver\` says it is out. A frame drawn is an animation frame with a draw call.

## How the scene is matched

- The \`Renderer\` rows drive planar-mirror's programmatic API (\`Renderer\`, \`Scene\`, \`Mirror\`, \`Teapot\`,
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
  on both sides. \`gltfFloor\` is what users run: \`<planar-mirror src>\` (bench/pm-element.ts) with
  \`antialias="4"\`, otherwise at its defaults (built-in studio environment, PBR Neutral, 1024 shadow map) but for
  BENCH-SCENE's camera (\`cameraOrbit\` set each frame, \`camera-target="0 0.5 0"\`), \`size="8 8"\`,
  \`alpha="0.4"\`, \`background="#202020"\` and \`sun-intensity="2.5"\`; each frame the model's
  \`rotation[1]\`, \`el.drawFrames(1, 0)\` and the one-pixel read-back of the element rows. \`gltfFloorRenderer\` and \`gltfNone\`: \`loadGLTF\` and \`Renderer\` (bench/pm.ts) on an
  \`antialias: true\` context. three.js: \`GLTFLoader\` and its \`MeshStandardMaterial\`s (cast and
  receive shadows), \`RoomEnvironment\` through \`PMREMGenerator\`, Neutral tone mapping, an
  \`antialias: true\` canvas and the Reflector's default multisample 4. Time to first frame:
  from the module's start (after imports; planar-mirror's glTF-Transform chunk is fetched after
  it) to the first frame read back, the element's being the one its \`load\` event announces.
- The showroom (rows \`showroomOff\`, \`showroom\`, \`showroomStatic\`, \`showroomJs\`,
  \`showroomHeap\`; bench/built-scenes.ts, issue #26): 2,000 separate meshes on a jittered 50 x 40
  grid over a 30 x 30 floor mirror, 10 low-poly shapes (lathed vases, columns, cones, bottles,
  pawns, UV spheres, tori) of 224-1,840 triangles, mostly the small ones (840,000 triangles in
  all), 32 materials (a quarter metals), each turned about y and scaled 0.3-0.5; wall mirrors
  30 x 4 at x = -15 facing +x and z = -15 facing +z; the camera inside, 7 from the centre and 14
  degrees up, looking at (0, 0.6, 0), at BENCH-SCENE's azimuth. Nothing moves. The element:
  \`preset="none"\`, \`paused\`, its own mirror the floor (\`plane="0 1 0 0" size="30 30"
  alpha="0.4"\`), the walls \`<mirror-surface>\` children, recursion 1, BENCH-SCENE's look; the
  page adds \`new MeshObject(shape, { position, rotation, scale, color, metalness, roughness })\`
  to \`element.scene\` before the element is in the page (one MeshData per shape, shared).
  three.js: the same arrays as one \`BufferGeometry\` per shape, one \`MeshStandardMaterial\` per
  material, \`RoomEnvironment\` through PMREM, Neutral tone mapping, a \`Reflector\` per mirror
  (960 x 540, clip bias 0.003), each mirror's pass without the others (single bounce, as the
  element's recursion 1), frustum culling on (its default), a transparent floor at opacity 0.4
  over the floor Reflector, the shadow camera around the whole room (+-21.5, the sun 30 away in
  BENCH-SCENE's direction), as a page sets it for a static scene (the element's sun frustum grows to
  hold every caster by itself). Antialiasing: \`antialias="off"\` against a canvas not antialiased and
  Reflector multisample 0; \`antialias="4"\` against \`antialias: true\` and multisample 4.
  1 warm-up + 5 timed frames a page, 1 + 3 antialiased (5-26 s a frame here).
- The showroom in one \`StaticBatch\` (rows \`showroomBatchOff\`, \`showroomBatch\`,
  \`showroomBatchJs\`; \`showroomBatch4k\`, \`showroomBatch4kJs\` and \`showroomBatch64kJs\` diagnoses):
  the same 2,000 \`MeshObject\`s given to \`new StaticBatch(objects)\` (pieces of at most 16,384
  triangles of one material, the default; 4,096 and 65,536 for the diagnoses), the batch added to
  \`element.scene\` instead of the objects; three.js's page unchanged.
- Levels of detail: the element's \`MeshObject\`s draw simplified levels where their image is small
  (within half a pixel of the full surface; made once per shape, off the frame, during the
  warm-up frames), at their defaults; three.js draws every mesh whole (it has \`LOD\` objects a page
  builds by hand, with meshes of its own; the bench's page, like most, has none).
  \`showroomFullDetail\` and \`showroomFullDetailJs\`: the same element page with every
  \`MeshObject\` made with \`levelOfDetail: false\` (the element before levels of detail).
- \`showroomOffSmall\`: the showroom on a 96 x 54 canvas on both sides (three.js's Reflector
  targets too): the same vertices, a hundredth of the pixels, against the full-size rows.
- Static scenes (\`showroomStatic\`, \`gltfStatic\`): the element's \`stats.shadowPasses\` after each
  frame, summed over the frames after its \`load\` frame (warm-up and timed), the clock paused,
  only \`cameraOrbit\` changing; the glTF model (bench/models/bench-knot.glb) standing still.
- JS time (\`showroomJs\`): \`performance.now()\` around the synchronous draw call alone, the
  element's \`drawFrames(1, 0)\` (culling, uniforms, the GL calls issued; the GPU's work is
  not waited for) and three.js's \`renderer.render()\`, in the timed frames of the
  not-antialiased pair.
- Heap (\`showroomHeap\`): the heap mode's page at 96 x 54, 100 frames, a forced GC, the baseline,
  1,000 frames, the heap, a forced GC, the heap again.
- The pebbles (rows \`pebblesOff\`, \`pebbles\`): 10,000 instances of one 36-triangle flattened
  sphere on a jittered 100 x 100 grid over the 8 x 8 floor mirror (360,000 triangles), each
  turned about y and scaled 0.7-1.3, BENCH-SCENE's camera. The element: \`preset="none"\`, its own
  floor mirror (\`plane="0 1 0 0" size="8 8" alpha="0.4"\`), one \`new InstancedMesh(mesh,
  matrices, { color, metalness, roughness })\` in \`element.scene\`; three.js: one
  \`InstancedMesh\` of the same matrices (its bounding sphere computed: culled as a group), the
  floor Reflector and the transparent floor as the teapot scene's, BENCH-SCENE's shadow frustum.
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
- Each mirror adds a mask and a depth-reset pass over its pixels, at every level (the reset
  measured at about nothing: removing it, a probe, saved 0-3%).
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

Remaining then: recursion 3 (0.13 against 0.1) paid per pass for the teapot's vertices, the
mask and depth-reset passes and the lit surfaces of the nested mirrors (figures from before the
physically based shader, against three.js's Phong).

## The element path (2026-12-20, issue #14)

- One element on screen draws straight into the page's shared WebGL canvas, shown in its box: the
  copy into the element's own canvas is gone for the common page. Several on screen copy with
  \`drawImage\`; the shared buffer is kept at the size of the largest frame on screen, since a
  copy reads back the whole buffer whatever its rectangle. One \`requestAnimationFrame\` for the
  page. A paused, unchanged element and an element off screen draw nothing (the idle table).
- Which copy (bench/COPY-METHODS.md, \`npm run bench:copy\`): \`transferToImageBitmap\` into a
  \`bitmaprenderer\` canvas cost 0.44-0.69 of \`drawImage\` for eight 320 x 240 frames of one
  size, about the same (0.96-0.99) for frames of alternating sizes (the buffer is reallocated),
  and the copy is 5-10% of a real frame either way. It needs the context on an OffscreenCanvas,
  which cannot be shown in an element: the direct path, which copies nothing, was preferred.
- Antialiasing is the element's choice (\`antialias\`); the shared context has none of its own and
  each renderer resolves its own multisampled target. Its cost here is the ratio of the
  \`antialias="4"\` and \`antialias="off"\` rows; \`auto\` is off on a software rasterizer.
- Mirror surfaces are drawn by a surface shader: a mirror's surface is a diffuse film whose sun
  and environment light are constant across its plane, so that is computed once per draw; per
  pixel only the lit shader's four-tap shadow and the fresnel opacity remain (the same pixels:
  0 differ in the bench frame; the lit shader still draws surfaces in passes with a discard
  plane, and unlit ones). Before/after in one run: one floor mirror 0.65, three mirrors
  recursion 3 0.67 (wall time, 3 rounds; 0.69 and 0.62 in the browser's CPU time, 4 rounds).
- Tried and not kept: merging the mask and depth-reset passes (removing the reset altogether, a
  probe with a wrong image, saved 0-3%; a merged pass cannot keep the mask's depth test, which
  stops objects in front of the mirror from being tagged); culling objects against each mirror's
  outline (exact, culled nothing in this scene); not drawing the teapot at depth 3 and deeper
  (saved 2%; at depth 2 and deeper 11%, with a wrong image). Uniform buffers were not tried: the
  profile puts JS and uniform uploads at a few per cent, the time goes to shading pixels.
- What is left in recursion 3 is mostly the teapot's own physically based shading at levels 0-2
  (about a fifth of the frame) and the panels past the last bounce.
## Where the mirror frame goes (npm run bench:profile, issue #33)

\`npm run bench:profile\` (bench/profile.mjs; src/render/pass-profile.ts, off by default) draws
each element case again with a one-pixel read-back at every change of pass kind and charges the
time since to the kind that ran (on SwiftShader that is the rasterizer's work), with the pixels
each pass's scissor covered. 960 x 540, element \`antialias="off"\`, ms a frame (scissored Mpx).
The floor mirror covers about 0.35 Mpx of the 0.52 Mpx view.

Before (2026-12-23, 9a2667f):

| case | frame | shadow | main | mask | reset | reflection | surface | panel |
|---|---:|---:|---:|---:|---:|---:|---:|---:|
| one floor mirror | 68.6 | 2.7 | 18.7 | 1.5 | 1.3 | 20.2 | 27.4 | - |
| three mirrors, single bounce | 139.8 | 2.7 | 19.7 | 3.6 | 3.6 | 38.7 | 49.4 | 30.4 |
| three mirrors, recursion 3 | 273.5 | 2.7 | 19 | 11.6 | 10.7 | 110.9 | 107.9 | 29.0 |

After (2026-12-24, before the tone-curve variants; the floor row again after them):

| case | frame | shadow | main | mask | reset | reflection | surface | panel |
|---|---:|---:|---:|---:|---:|---:|---:|---:|
| no mirror (\`plane="none"\`: the opaque floor, lit) | 102.8 → 79.2 after the tone-curve variants | 2.1 | 100.1 → 77.8 | - | - | - | - | - |
| one floor mirror | 60.6 → 56.6 | 1.9 | 21.9 → 20.5 | 1.4 | 1.3 | 19.3 → 17.9 | 14.3 | - |
| three mirrors, single bounce | 128.3 | 2.2 | 23.7 | 2.9 | 2.9 | 42.5 (0.65 Mpx) | 40.0 | 13.6 (1.31 Mpx) |
| three mirrors, recursion 3 | 201.9 | 2.1 | 22.1 | 8.6 (1.48 Mpx) | 7.7 | 97.6 (1.48 Mpx) | 51.1 | 12.3 (1.04 Mpx) |

What changed, each kept because it measured faster and changed no image (the reference images,
the method invariants and the surface-program comparison pass unchanged):
- The mirror surface's emission and environment irradiance are the same at every pixel of a
  plane: looked up once a vertex (flat) instead of once a pixel (a cube-map read per pixel on
  SwiftShader): the floor's surface pass 27.4 → 11.1 ms. The limit panels likewise: 30.4 →
  13.6 ms in the single-bounce scene.
- The tone curve is compiled into the lit program's variants: \`tone-mapping\`'s four curves behind a
  uniform \`if\` ran for every pixel here (a software rasterizer runs every branch): 25% of the
  no-mirror frame, 11% of the floor mirror's (the surface, panel and sky programs still branch:
  3.6 ms of the floor mirror's surface pass).
- The stencil already rejects hidden fragments early: the reflected scene's shaders neither
  discard nor write depth (the discard variant only with \`clipping="discard"\`), the reflection pass
  is scissored to the mirror's rectangle and culls objects (and now a glTF model's parts) against
  the frustum narrowed to it and cut by its plane; the reflection pass's cost is the reflected
  teapot's own shading (17.9 ms, as the main pass's teapot).

Why the targets are missed (0.59, 0.73, 0.58 of three.js at no multisampling, 0.58 for one floor
mirror with 4 samples; 0.5, 0.6, 0.5 asked): the lit shader's per-pixel cost. With no mirror the
element's frame is 1.22 of three.js's (1.38 before the tone-curve variants) (its floor is lit by the full physically based shader with the energy compensation of
#31; three.js's \`MeshStandardMaterial\` floor is cheaper per pixel here), and the same shading runs
again in each reflection. The mirror itself costs little: mask and reset 2.7 ms, the surface 14.3
ms, and a mirror is cheaper than the opaque floor it replaces (0.68).
`;

function targets(r) {
  const row = (id) => r.table.find((x) => x.id === id);
  const t = [];
  const add = (name, value, limit, unit = 'x') => t.push({ name, value, limit, unit, pass: value == null ? null : value <= limit });
  // What users run: the element, at equal antialiasing (issue #14).
  add('element antialias="4", one floor mirror / three.js antialias: true', row('elFloor')?.ratio, 0.3);
  // Equal antialiasing, none anywhere (issue #33): the element's antialias="off" against three.js's
  // canvas without antialiasing and its Reflector with multisample 0.
  add('element antialias="off", one floor mirror / three.js, no antialiasing anywhere', row('elFloorOff')?.ratio, 0.5);
  add('element antialias="off", one floor mirror / three.js defaults (Reflector multisample 4)', row('elFloorOffDefault')?.ratio, 0.4);
  // A mirror's own cost through the element (#33): ≤ 1 + its share of the pixels + 0.15; the
  // limit here takes the share as 0, so a pass holds whatever the share is.
  add('element: one floor mirror / plane="none" (the opaque floor), antialias="off"', r.elementMirrorOwnCost, 1.15);
  add('element path / Renderer path, one floor mirror, both not antialiased', row('elVsRenderer')?.ratio, 1.1);
  add('element antialias="4", three mirrors single bounce / three.js single bounce, antialias: true', row('elThree1')?.ratio, 0.25);
  add('element antialias="off", three mirrors single bounce / three.js single bounce, no antialiasing anywhere', row('elThree1Off')?.ratio, 0.6);
  add('element antialias="off", three mirrors single bounce / three.js single bounce, defaults', row('elThree1OffDefault')?.ratio, 0.25);
  add('element antialias="4", recursion 3 / three.js default three mirrors, antialias: true', row('elThree3')?.ratio, 0.1);
  add('element antialias="off", recursion 3 / three.js three mirrors, no antialiasing anywhere', row('elThree3Off')?.ratio, 0.5);
  add('element antialias="off", recursion 3 / three.js default three mirrors, defaults', row('elThree3OffDefault')?.ratio, 0.1);
  add('8 elements of 320x240 on one page: frame of all / 8 x one alone', row('many8')?.ratio, 1.2);
  add('a paused, unchanged element: frames drawn per second (worst round)', row('idlePaused')?.subject?.framesPerSecond, 0, 'frames/s');
  add('an element scrolled off screen, not paused: frames drawn per second (worst round)', row('idleOffscreen')?.subject?.framesPerSecond, 0, 'frames/s');
  add('glTF model (100,800 triangles), one floor mirror: element vs three.js GLTFLoader + Reflector, both antialiased', row('gltfFloor')?.ratio, 0.5);
  add('walking figure, one floor mirror: element vs three.js GLTFLoader + AnimationMixer + Reflector, both antialiased', row('walkFloor')?.ratio, 0.6);
  add('walking figure: animation CPU a frame, sampling + joint matrices (pm)', row('walkFloor')?.subject?.animationMs, 0.5, 'ms');
  // The Renderer (programmatic API, no element), not antialiased.
  add('Renderer: one floor mirror vs three.js defaults', row('floor')?.ratio, 0.5);
  add('Renderer: one floor mirror vs three.js multisample 0', row('floorMs0')?.ratio, 0.85);
  add('Renderer: three mirrors single bounce vs three.js single bounce', row('three1')?.ratio, 0.35);
  add('Renderer: three mirrors recursion 3 vs three.js default', row('three3')?.ratio, 0.1);
  add("Renderer: a mirror's own cost (pm floor / pm none)", r.mirrorOwnCost, 1.4);
  add('Renderer, PBR: one floor mirror vs three.js MeshStandardMaterial + RoomEnvironment', row('pbrFloor')?.ratio, 0.5);
  add("Renderer, PBR: a mirror's own cost (pm pbrFloor / pm pbrNone)", r.pbrMirrorOwnCost, 1.5);
  // Issue #26: the large scene, the static shadow map, the frame's JS time, the heap.
  add('showroom (2,000 meshes, floor + 2 wall mirrors), element antialias="off" / three.js no antialiasing, single bounce', row('showroomOff')?.ratio, 0.5);
  add('showroom, element antialias="4" / three.js antialias: true, single bounce', row('showroom')?.ratio, 0.5);
  add('pebbles (10,000 instances, one floor mirror), element antialias="off" / three.js InstancedMesh, no antialiasing', row('pebblesOff')?.ratio, 0.7);
  add('pebbles, element antialias="4" / three.js InstancedMesh, antialias: true', row('pebbles')?.ratio, 0.7);
  add('static showroom, camera orbiting: shadow passes a frame after the first (element stats)', row('showroomStatic')?.subject?.shadowPassesPerFrame, 0, 'passes');
  add('static glTF model, camera orbiting: shadow passes a frame after the first (element stats)', row('gltfStatic')?.subject?.shadowPassesPerFrame, 0, 'passes');
  add('showroom: JS time a frame, drawFrames(1, 0), median', row('showroomJs')?.subject?.jsMedian, 2, 'ms');
  add('showroom, meshes in one StaticBatch, element antialias="off" / three.js no antialiasing, single bounce', row('showroomBatchOff')?.ratio, 0.5);
  add('showroom, meshes in one StaticBatch, element antialias="4" / three.js antialias: true, single bounce', row('showroomBatch')?.ratio, 0.5);
  add('showroom in one StaticBatch: JS time a frame, drawFrames(1, 0), median', row('showroomBatchJs')?.subject?.jsMedian, 2, 'ms');
  add('showroom: heap retained over 1,000 frames, GC before and after', row('showroomHeap')?.subject?.retainedKB, 16, 'KB');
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
  const group = (name) => r.table.filter((x) => x.group === name);
  const timeCells = (s) => (s ? `${fmt(s.median)} | ${fmt(s.p90)} | ${fmt(s.mean)} | ${s.drawCalls ?? '-'}` : '- | - | - | -');
  lines.push(`# planar-mirror vs three.js Reflector (BENCH-SCENE.md)`);
  lines.push('');
  lines.push(`${m.date.slice(0, 10)} · ${m.cpu}, ${m.nproc} cores · ${m.browser} (SwiftShader software WebGL2) · Node ${m.node} · three r187`);
  lines.push(`${r.config.runs} interleaved runs per case, ${r.config.warm} warm-up + ${r.config.frames} timed frames each at 960x540;`);
  lines.push(`three.js's default three-mirror cases only: ${r.config.slowThreeDefault.warm} warm-up + ${r.config.slowThreeDefault.frames} timed frames (about 1 s a frame here); the glTF cases, both sides: ${r.config.model.warm} + ${r.config.model.frames}.`);
  lines.push('Times in ms per frame (median of ranks ceil(n/2), p90, mean; each averaged over runs). Ratio: planar-mirror median / the other side\'s median in the same round, geometric mean over rounds. Only ratios count: this machine drifts.');
  lines.push('');
  const element = group('element');
  if (element.length) {
    lines.push('## What users run: `<planar-mirror>`');
    lines.push('');
    lines.push('Left: the element through its public API (attributes, `<mirror-surface>` children, `cameraOrbit`, `time`, `drawFrames(1, 0)`, a one-pixel read-back of what it shows), with its `antialias` attribute as the case says. Right: what it is compared with, at equal antialiasing. The 8-element row is a page\'s animation frame (no `drawFrames`): all eight / 8 x one alone.');
    lines.push('');
    lines.push('| case | element median | p90 | mean | draws | compared with | median | p90 | mean | draws | ratio |');
    lines.push('|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|');
    for (const x of element) lines.push(`| ${x.label} | ${timeCells(x.subject)} | ${x.vs} | ${timeCells(x.against)} | ${x.ratio == null ? '-' : fmt(x.ratio, 2)} |`);
    lines.push('');
  }
  const idle = group('idle');
  if (idle.length) {
    lines.push('Nothing drawn twice: draw calls on every WebGL2 context of the page, counted for 2 s after `load` (the off-screen element: from when it is out of view), and the animation frames with a draw call in them; worst round.');
    lines.push('');
    lines.push('| element | draw calls | frames drawn | seconds | frames per second |');
    lines.push('|---|---:|---:|---:|---:|');
    for (const x of idle) {
      const s = x.subject;
      lines.push(`| ${x.label} | ${s?.drawCalls ?? '-'} | ${s?.frames ?? '-'} | ${fmt(s?.seconds, 2)} | ${fmt(s?.framesPerSecond, 2)} |`);
    }
    lines.push('');
  }
  const still = group('static');
  const js = group('js');
  const heapRows = group('heap');
  if (still.length || js.length || heapRows.length) {
    lines.push('## Large and static scenes (issue #26)');
    lines.push('');
    lines.push(`The generated scenes (bench/built-scenes.ts): ${r.config.built.warm} warm-up + ${r.config.built.frames} timed frames a page (the still glTF model too; the antialiased showroom pages ${r.config.built.warm} + ${r.config.built.antialiasedFrames}). Nothing moves in them; the camera orbits.`);
    lines.push('');
  }
  if (still.length) {
    lines.push('Shadow-map passes a frame after the first (the element\'s `stats.shadowPasses`, summed over the warm-up and timed frames after its `load` frame), clock paused:');
    lines.push('');
    lines.push('| case | frames | shadow passes | per frame | frame median ms |');
    lines.push('|---|---:|---:|---:|---:|');
    for (const x of still) lines.push(`| ${x.label} | ${x.subject?.shadowFrames ?? '-'} | ${x.subject?.shadowPasses ?? '-'} | ${fmt(x.subject?.shadowPassesPerFrame, 2)} | ${fmt(x.subject?.median)} |`);
    lines.push('');
  }
  if (js.length) {
    lines.push('JS time a frame: `performance.now()` around the synchronous draw call alone (the element\'s `drawFrames(1, 0)`, three.js\'s `renderer.render()`), no read-back; median and p90 of the timed frames.');
    lines.push('');
    lines.push('| case | element JS median | p90 | three.js JS median | p90 | element frame median | three.js frame median |');
    lines.push('|---|---:|---:|---:|---:|---:|---:|');
    for (const x of js) lines.push(`| ${x.label} | ${fmt(x.subject?.jsMedian, 2)} | ${fmt(x.subject?.jsP90, 2)} | ${fmt(x.against?.jsMedian, 2)} | ${fmt(x.against?.jsP90, 2)} | ${fmt(x.subject?.median)} | ${fmt(x.against?.median)} |`);
    lines.push('');
  }
  if (heapRows.length) {
    lines.push(`JS heap (\`performance.memory.usedJSHeapSize\`) over ${r.config.heapFrames} frames on a 96 x 54 canvas, after ${r.config.builtHeapLead} frames and a forced GC: without GC, and after a second forced GC.`);
    lines.push('');
    lines.push('| case | frames | ms a frame | grown, no GC (KB) | retained after GC (KB) |');
    lines.push('|---|---:|---:|---:|---:|');
    for (const x of heapRows) lines.push(`| ${x.label} | ${x.subject?.frames ?? '-'} | ${fmt(x.subject?.frameMs)} | ${fmt(x.subject?.grownKB)} | ${fmt(x.subject?.retainedKB)} |`);
    lines.push('');
  }
  const renderer = group('renderer');
  if (renderer.length) {
    lines.push('## The `Renderer` (programmatic API, no element)');
    lines.push('');
    lines.push('Left: planar-mirror\'s `Renderer` on its own canvas (bench/pm.ts; not antialiased unless the case says so), what the element\'s overhead is measured against. Right: three.js at its defaults (canvas not antialiased) unless the case says otherwise.');
    lines.push('');
    lines.push('| case | pm median | pm p90 | pm mean | pm draws | three median | three p90 | three mean | three draws | ratio |');
    lines.push('|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|');
    for (const x of renderer) lines.push(`| ${x.label} | ${timeCells(x.subject)} | ${timeCells(x.against)} | ${x.ratio == null ? '-' : fmt(x.ratio, 2)} |`);
    lines.push('');
  }
  const none = r.table.find((x) => x.id === 'none');
  const tri = none?.subject?.triangles;
  const triThree = none?.against?.triangles;
  if (tri !== undefined) lines.push(`Triangles per frame, no-mirror case: pm ${tri}, three.js ${triThree ?? '-'} (teapot 4,032 + floor 2, plus the shadow pass).`);
  const elementFirst = r.table.find((x) => x.id === 'elFloor');
  const first = r.table.find((x) => x.id === 'floor');
  if (elementFirst?.subject && elementFirst?.against) {
    lines.push(`Time to first frame (one floor mirror; context, shaders, geometry, first frame read back): element ${fmt(elementFirst.subject.setupToFirstFrame)} ms (its \`load\` event), three.js antialias: true ${fmt(elementFirst.against.setupToFirstFrame)} ms ` +
      `(from navigation, dev server: element ${fmt(elementFirst.subject.navigationToFirstFrame, 0)} ms, three.js ${fmt(elementFirst.against.navigationToFirstFrame, 0)} ms).`);
  }
  if (first?.subject && first?.against) {
    lines.push(`Time to first frame, \`Renderer\` (one floor mirror): pm ${fmt(first.subject.setupToFirstFrame)} ms, three.js ${fmt(first.against.setupToFirstFrame)} ms ` +
      `(from navigation, dev server: pm ${fmt(first.subject.navigationToFirstFrame, 0)} ms, three.js ${fmt(first.against.navigationToFirstFrame, 0)} ms).`);
  }
  const gltf = r.table.find((x) => x.id === 'gltfFloor');
  if (gltf?.subject && gltf?.against) {
    lines.push(`Triangles per frame, glTF model on the floor mirror (model 100,800 in the shadow, reflected and main passes, less what each side culls): pm ${gltf.subject.triangles}, three.js ${gltf.against.triangles}.`);
    lines.push(`Time to first frame (glTF model on the floor mirror; from the module's start: fetch, parse, upload, shaders, first frame read back): pm element ${fmt(gltf.subject.setupToFirstFrame)} ms (its \`load\` event), three.js ${fmt(gltf.against.setupToFirstFrame)} ms ` +
      `(from navigation, dev server: pm ${fmt(gltf.subject.navigationToFirstFrame, 0)} ms, three.js ${fmt(gltf.against.navigationToFirstFrame, 0)} ms).`);
  }
  const walk = r.table.find((x) => x.id === 'walkFloor');
  if (walk?.subject?.animationMs !== undefined) {
    lines.push(`Animation CPU a frame, walking figure (sampling "Walk" and the 20 joint matrices, 2,000 frames after 200 to warm up): pm ${fmt(walk.subject.animationMs, 4)} ms, three.js (AnimationMixer.setTime, updateMatrixWorld, Skeleton.update) ${fmt(walk.against?.animationMs, 4)} ms.`);
  }
  const gltfRenderer = r.table.find((x) => x.id === 'gltfFloorRenderer');
  if (gltfRenderer?.subject) {
    lines.push(`Time to first frame, glTF model, pm Renderer: ${fmt(gltfRenderer.subject.setupToFirstFrame)} ms (from navigation ${fmt(gltfRenderer.subject.navigationToFirstFrame, 0)} ms).`);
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
