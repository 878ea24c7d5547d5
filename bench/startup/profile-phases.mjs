// Where the main thread's time went during a load, by phase: a V8 CPU profile of the page (taken
// through the DevTools protocol), each sample charged to the innermost frame whose source (read
// through the bundle's source maps) one of PHASES names. Unwrapped, the profile puts the time
// spent inside WebGL calls under "(program)", with no caller: so every WebGL call is wrapped in a
// JS function (GL_TIMER), which charges it to its caller's phase and also times it (the "of which
// WebGL calls" column). GPU work on SwiftShader runs in the GPU process; the main thread pays for
// it where it waits: in a call that needs an answer (a compile status, a read-back), or, outside
// JS, when the compositor's commit reads the canvas back (software compositing) and waits for
// every command before it: that wait is taken from a trace (commitWait) and shown on its own.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { sourceMapLookup } from './source-map.mjs';

export const PHASES = [
  ['shader compile and link', /src\/gl\/program\.ts/],
  ['BRDF table', /src\/math\/(brdf|multiple-scattering)\.ts/],
  ['environment prefilter', /src\/gl\/environment-maps\.ts|src\/math\/environment-/],
  ['glTF parse and convert', /@gltf-transform|src\/loaders\/gltf\/|meshoptimizer|draco/],
  ['texture decode and upload', /src\/gl\/gpu-texture|src\/scene\/texture|src\/loaders\/(image|load-texture)/],
  ['geometry build and upload', /src\/gl\/gpu-(mesh|morph)|src\/geometry\//],
  ['drawing frames', /src\/(render|programs)\/|src\/gl\//],
  ['element (lit, attributes, frame loop)', /lit-html|@lit|node_modules\/lit|src\/element\//],
  ['other planar-mirror code', /src\//],
];

/** An init script: times every WebGL2 call and `getContext`, by call site (`window.__glTimes`). */
export const GL_TIMER = () => {
  const times = new Map();
  window.__glTimes = times;
  const wrap = (proto, name) => {
    const original = proto[name];
    proto[name] = function (...args) {
      const start = performance.now();
      try {
        return original.apply(this, args);
      } finally {
        const spent = performance.now() - start;
        if (spent > 0.05) {
          const key = `${name}\n${new Error().stack.split('\n').slice(2, 12).join('\n')}`;
          times.set(key, (times.get(key) ?? 0) + spent);
        }
      }
    };
  };
  for (const name of Object.getOwnPropertyNames(WebGL2RenderingContext.prototype)) {
    const value = Object.getOwnPropertyDescriptor(WebGL2RenderingContext.prototype, name).value;
    if (typeof value === 'function' && name !== 'constructor') wrap(WebGL2RenderingContext.prototype, name);
  }
  wrap(HTMLCanvasElement.prototype, 'getContext');
};

/** Starts a sampling profile on `page` (call before navigating). */
export async function startProfile(page) {
  const session = await page.context().newCDPSession(page);
  await session.send('Profiler.enable');
  await session.send('Profiler.setSamplingInterval', { interval: 500 });
  await session.send('Profiler.start');
  return async () => {
    const { profile } = await session.send('Profiler.stop');
    if (process.env.STARTUP_PROFILE_OUT) (await import('node:fs')).writeFileSync(process.env.STARTUP_PROFILE_OUT, JSON.stringify(profile));
    return profile;
  };
}

// Trace events that only wrap others (a task, a script run, a frame, a command-buffer wait).
const WRAPPERS = /RunTask|AsyncTask Run|ScriptRunner|PendingScript|HTMLParserScriptRunner|HTMLDocumentParser|BeginMainFrame|Blink\.Animate|PageAnimator|FrameRequestCallback|FireAnimationFrame|WaitForCmd|CommandBufferHelper|CommandBufferProxyImpl|DoUpdateLayers|MicrotaskCheckpoint/;

/**
 * Starts a trace of `page`'s browser; resolves to the ms its main thread spent reading WebGL
 * pixels back (the compositor's commit of a drawn canvas, and any readPixels of the page's own).
 */
export async function startCommitTrace(browser, page) {
  await browser.startTracing(page, { categories: ['devtools.timeline', 'blink', 'toplevel', 'cc', 'gpu'] });
  return async () => {
    const { traceEvents } = JSON.parse((await browser.stopTracing()).toString());
    // The page's renderer: not the browser's own WebUI renderer, which also has a CrRendererMain.
    const pages = new Set(traceEvents.filter((e) => e.name === 'process_name' && e.args?.name === 'Renderer').map((e) => e.pid));
    const main = new Set(traceEvents.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain' && pages.has(e.pid)).map((e) => `${e.pid}:${e.tid}`));
    if (process.env.STARTUP_TRACE_OUT) (await import('node:fs')).writeFileSync(process.env.STARTUP_TRACE_OUT, JSON.stringify(traceEvents));
    const onMain = traceEvents.filter((e) => e.ph === 'X' && main.has(`${e.pid}:${e.tid}`));
    const commitWait = onMain.filter((e) => e.name === 'GLES2::ReadPixels').reduce((s, e) => s + e.dur / 1000, 0);
    // Each main-thread task over 200 ms, with the longest events inside it (nested events are
    // each counted: a diagnostic of what the task was, not a partition of its time).
    const tasks = onMain.filter((e) => (e.name === 'RunTask' || e.name === 'ThreadControllerImpl::RunTask') && e.dur > 200_000).map((task) => {
      const inside = new Map();
      for (const e of onMain) {
        if (e === task || e.ts < task.ts || e.ts + e.dur > task.ts + task.dur || WRAPPERS.test(e.name)) continue;
        const what = e.args?.data?.functionName || e.args?.data?.url?.split('/').pop() || e.args?.data?.type;
        const key = what ? `${e.name} ${what}` : e.name;
        inside.set(key, (inside.get(key) ?? 0) + e.dur / 1000);
      }
      const top = [...inside].sort((a, b) => b[1] - a[1]).slice(0, 5).map(([k, ms]) => `${k} ${ms.toFixed(0)}`);
      return { ts: task.ts, ms: task.dur / 1000, top };
    });
    const first = Math.min(...onMain.map((e) => e.ts));
    for (const task of tasks) task.at = (task.ts - first) / 1000;
    return { commitWait, tasks };
  };
}

/**
 * Rows [phase, ms, of which in WebGL calls] of `profile`, with the WebGL calls `glTimes` timed
 * ([key, ms] pairs from GL_TIMER) and `commitWait` (ms in the compositor's commit) taken out of
 * the browser's own time; `root` is where the served files are (for their .map), `mounts` the
 * folders served under other prefixes (`/base/`: --base).
 */
export function phasesOf(profile, glTimes, commitWait, root, tasks = [], mounts = {}) {
  const maps = new Map();
  const sourceOf = (frame) => {
    if (!frame.url || !/\/(dist|base)\/.+\.js$/.test(frame.url)) return frame.url;
    const file = new URL(frame.url).pathname;
    if (!maps.has(file)) {
      try {
        const mount = Object.keys(mounts).find((prefix) => file.startsWith(prefix));
        const path = mount ? join(mounts[mount], file.slice(mount.length)) : join(root, file);
        maps.set(file, sourceMapLookup(JSON.parse(readFileSync(`${path}.map`, 'utf8'))));
      } catch {
        maps.set(file, null);
      }
    }
    const map = maps.get(file);
    if (!map) return frame.url;
    return map(frame.lineNumber, Math.max(0, frame.columnNumber)) ?? frame.url;
  };
  const nodes = new Map(profile.nodes.map((node) => [node.id, node]));
  const parent = new Map();
  for (const node of profile.nodes) for (const child of node.children ?? []) parent.set(child, node.id);
  const phaseOfNode = new Map();
  const phaseOf = (id) => {
    if (phaseOfNode.has(id)) return phaseOfNode.get(id);
    const leaf = nodes.get(id).callFrame.functionName;
    let phase = null;
    if (leaf === '(idle)') phase = 'idle';
    else if (leaf === '(garbage collector)') phase = 'garbage collection';
    else if (leaf === '(program)') phase = 'browser (HTML, style, layout, script compile, GPU waits outside JS)';
    for (let at = id; phase === null && at !== undefined; at = parent.get(at)) {
      const source = sourceOf(nodes.get(at).callFrame);
      if (!source) continue;
      const hit = PHASES.find(([, pattern]) => pattern.test(source));
      if (hit) phase = hit[0];
    }
    phase ??= 'other JS (three.js, model-viewer, the page)';
    phaseOfNode.set(id, phase);
    return phase;
  };
  const totals = {};
  // The profile's clock is the trace's (both in µs of the same monotonic clock): each long
  // task gets its own phases, from the samples inside it.
  const byTask = tasks.map(() => ({}));
  let at = profile.startTime;
  for (let i = 0; i < profile.samples.length; i++) {
    at += profile.timeDeltas[i] ?? 0;
    const phase = phaseOf(profile.samples[i]);
    const ms = (profile.timeDeltas[i + 1] ?? 0) / 1000;
    totals[phase] = (totals[phase] ?? 0) + ms;
    for (let t = 0; t < tasks.length; t++) {
      if (at >= tasks[t].ts && at < tasks[t].ts + tasks[t].ms * 1000) byTask[t][phase] = (byTask[t][phase] ?? 0) + ms;
    }
  }
  for (let t = 0; t < tasks.length; t++) {
    tasks[t].phases = Object.entries(byTask[t]).filter(([p]) => p !== 'idle').sort((a, b) => b[1] - a[1]).slice(0, 4).map(([p, ms]) => `${p.split(' (')[0]} ${ms.toFixed(0)}`);
  }
  delete totals.idle;
  const gl = {};
  // The WebGL calls: each charged by the frames of its stack ("at f (url:line:col)").
  for (const [key, ms] of glTimes) {
    const [, ...frames] = key.split('\n');
    let phase = null;
    for (const frame of frames) {
      const match = /(https?:\/\/[^\s)]+):(\d+):(\d+)\)?$/.exec(frame.trim());
      if (!match) continue;
      const source = sourceOf({ url: match[1], lineNumber: Number(match[2]) - 1, columnNumber: Number(match[3]) - 1 });
      const hit = source && PHASES.find(([, pattern]) => pattern.test(source));
      if (hit) {
        phase = hit[0];
        break;
      }
    }
    phase ??= 'other JS (three.js, model-viewer, the page)';
    gl[phase] = (gl[phase] ?? 0) + ms;
  }
  const browser = 'browser (HTML, style, layout, script compile, GPU waits outside JS)';
  const commit = 'waiting for the GPU in the compositor\'s commit (the canvas read back)';
  // The page's own readPixels calls are JS's (GL_TIMER timed them); the rest are the commit's.
  const ownReads = glTimes.filter(([key]) => key.startsWith('readPixels\n')).reduce((sum, [, ms]) => sum + ms, 0);
  if (totals[browser] !== undefined) {
    totals[commit] = Math.min(Math.max(0, commitWait - ownReads), totals[browser]);
    totals[browser] -= totals[commit];
  }
  return Object.entries(totals).sort((a, b) => b[1] - a[1]).map(([phase, ms]) => [phase, ms, gl[phase] ?? 0]);
}
