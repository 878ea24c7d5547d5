import { execFile } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, writeFileSync, copyFileSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { createRequire } from 'node:module';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, extname, join, normalize, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { expect, test, type Page } from '@playwright/test';
import { MIRROR_ATTRIBUTE_SPECS, PLANAR_MIRROR_ATTRIBUTE_SPECS } from '../../src/element/attribute-table';
import { UNSUPPORTED_NAMES } from '../../src/element/unsupported-attributes';
import { readPixels } from './helpers/element-page';

// The published package as a user gets it: `npm pack` (prepack builds dist/ and the manifest),
// installed into a fresh project outside the repository, then used from Node, TypeScript, a
// bundler and a plain HTML page with the no-build bundle.

const run = promisify(execFile);
const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');
const tsc = join(root, 'node_modules/.bin/tsc');
const vite = join(root, 'node_modules/.bin/vite');

// The element's attribute table is the list.
const MIRROR_ATTRIBUTES = MIRROR_ATTRIBUTE_SPECS.map((spec) => spec.name);
// The table's attributes, and model-viewer's that the element names to warn that it does not support them.
const ELEMENT_ATTRIBUTES = [...PLANAR_MIRROR_ATTRIBUTE_SPECS.map((spec) => spec.name), ...UNSUPPORTED_NAMES];

let work = '';
let consumer = '';
let tarball = '';
let installed = '';

/**
 * Runs a command; on failure the error carries its output. With `timeout` (ms) a command that
 * hangs is killed (SIGKILL: a process stuck in native threads may not act on SIGTERM) and fails
 * with what it printed, rather than the test timing out in silence.
 */
async function sh(file: string, args: string[], cwd: string, timeout = 0): Promise<{ stdout: string; stderr: string }> {
  try {
    return await run(file, args, { cwd, encoding: 'utf8', maxBuffer: 16 << 20, timeout, killSignal: 'SIGKILL' });
  } catch (error) {
    const e = error as { message: string; stdout?: string; stderr?: string; killed?: boolean };
    const stopped = e.killed ? ` (stopped after ${timeout} ms)` : '';
    throw new Error(`${e.message}${stopped}\n${e.stdout ?? ''}\n${e.stderr ?? ''}`);
  }
}

/**
 * `vite build` in `cwd`, tried twice: Vite 8's bundler (rolldown) is known to stall now and then
 * on 2-core machines with its output already written and the process never exiting (rolldown
 * issues #10102 and #10606, vite #21784). Each try is killed after `timeout` ms (a build takes
 * 0.5-2 s here); two stalls fail with their output.
 */
async function viteBuild(args: string[], cwd: string, timeout: number): Promise<{ stdout: string; stderr: string }> {
  // Raced with a timer too: a killed process whose pipes something else still holds never "closes".
  const bounded = () => Promise.race([
    sh(vite, args, cwd, timeout),
    new Promise<never>((_, reject) => setTimeout(() => reject(new Error(`vite build: no result (stopped after ${timeout + 5000} ms)`)), timeout + 5000)),
  ]);
  try {
    return await bounded();
  } catch (error) {
    if (!(error instanceof Error) || !error.message.includes('(stopped after')) throw error;
    console.warn(`vite build stalled and was killed after ${timeout} ms; trying once more`);
    return bounded();
  }
}

/** Like sh, but a failure is a result (for the check that must not type-check). */
async function shStatus(file: string, args: string[], cwd: string): Promise<{ code: number; output: string }> {
  try {
    const { stdout, stderr } = await run(file, args, { cwd, encoding: 'utf8' });
    return { code: 0, output: stdout + stderr };
  } catch (error) {
    const e = error as { code?: number; stdout?: string; stderr?: string };
    return { code: typeof e.code === 'number' ? e.code : 1, output: `${e.stdout ?? ''}${e.stderr ?? ''}` };
  }
}

function writeJSON(path: string, value: unknown): void {
  writeFileSync(path, `${JSON.stringify(value, null, 2)}\n`);
}

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.obj': 'text/plain; charset=utf-8',
  '.glb': 'model/gltf-binary',
  // As servers send it: the Basis transcoder compiles its wasm while it streams in, which
  // browsers allow only for this type (it falls back, with a console error, for another).
  '.wasm': 'application/wasm',
};

/** A static server for `site` on a free port. */
async function serve(site: string): Promise<{ origin: string; server: Server }> {
  const server = createServer((request, response) => {
    const path = normalize(decodeURIComponent(new URL(request.url ?? '/', 'http://x').pathname));
    const file = join(site, path === '/' ? 'index.html' : path);
    if (!file.startsWith(site)) return void response.writeHead(403).end();
    try {
      const body = readFileSync(file);
      response.writeHead(200, { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream' }).end(body);
    } catch {
      response.writeHead(404).end();
    }
  });
  await new Promise<void>((done) => server.listen(0, '127.0.0.1', done));
  return { origin: `http://127.0.0.1:${(server.address() as AddressInfo).port}`, server };
}

/** Console errors and warnings, and uncaught exceptions, from here on. */
function listen(page: Page): { errors: string[]; warnings: string[] } {
  const log = { errors: [] as string[], warnings: [] as string[] };
  page.on('console', (message) => {
    if (message.type() === 'error') log.errors.push(message.text());
    if (message.type() === 'warning') log.warnings.push(message.text());
  });
  page.on('pageerror', (error) => log.errors.push(String(error)));
  return log;
}

test.describe.configure({ mode: 'serial' });

test.beforeAll(async () => {
  test.setTimeout(150_000);
  work = mkdtempSync(join(tmpdir(), 'planar-mirror-package-'));
  await sh('npm', ['pack', '--pack-destination', work, '--silent'], root);
  const packed = readdirSync(work).filter((name) => name.endsWith('.tgz'));
  expect(packed).toHaveLength(1);
  tarball = join(work, packed[0]);

  consumer = join(work, 'consumer');
  mkdirSync(consumer);
  writeJSON(join(consumer, 'package.json'), { name: 'consumer', version: '0.0.0', private: true, type: 'module' });
  // lit and gl-matrix come from npm's cache where it has them (the repository installed them).
  await sh(
    'npm',
    ['install', tarball, '--prefer-offline', '--no-audit', '--no-fund', '--ignore-scripts', '--no-package-lock'],
    consumer,
  );
  installed = join(consumer, 'node_modules/planar-mirror');
});

test.afterAll(() => {
  if (work) rmSync(work, { recursive: true, force: true });
});

test('the tarball holds dist/, the manifest and the licence, and no tests', async () => {
  const { stdout } = await sh('tar', ['-tzf', tarball], work);
  const files = stdout.split('\n').filter(Boolean);
  for (const file of [
    'package/package.json',
    'package/LICENSE',
    'package/custom-elements.json',
    'package/dist/index.js',
    'package/dist/index.d.ts',
    'package/dist/core.js',
    'package/dist/core.d.ts',
    'package/dist/index.js.map',
    'package/dist/define.js',
    'package/dist/planar-mirror.bundle.js',
    // Framework types and editor data, generated from the manifest (issue #12, finding 3).
    'package/dist/types/react.d.ts',
    'package/dist/types/solid.d.ts',
    'package/dist/types/vue.d.ts',
    'package/dist/types/svelte.d.ts',
    'package/dist/types/vscode.html-custom-data.json',
    'package/dist/types/web-types.json',
  ]) {
    expect(files, file).toContain(file);
  }
  expect(files.filter((f) => /^package\/(tests|playground|node_modules)\//.test(f))).toEqual([]);
  // Emitted ES modules name their imports with extensions (Node and browsers need them).
  const index = readFileSync(join(installed, 'dist/index.js'), 'utf8');
  expect(index).toContain("from './define.js'");
  expect(index).not.toMatch(/from '\.\.?\/[^']*(?<!\.js)'/);
});

test('Node imports the package without a DOM (server-side rendering)', async () => {
  const script = `
    const m = await import('planar-mirror');
    const core = await import('planar-mirror/core');
    await import('planar-mirror/define');
    // The no-build bundle imports in Node too (lit's Node builds inside it; issue #12, finding 9).
    const bundled = await import('planar-mirror/bundle');
    const manifest = await import('planar-mirror/custom-elements.json', { with: { type: 'json' } });
    // Draco in Node: package.json's "#draco-decoder" gives Node draco3dgltf's own script (the
    // browser half that dist/ carries has no fs to read its wasm with).
    const { readFileSync } = await import('node:fs');
    const draco = await core.loadGLTF(new Uint8Array(readFileSync(${JSON.stringify(join(root, 'public/models/textured-box-draco.glb'))})));
    console.log(JSON.stringify({
      element: typeof m.PlanarMirrorElement,
      surface: typeof m.MirrorSurfaceElement,
      plane: Array.from(core.normalizePlane(new Float32Array(4), [0, 2, 0, 0])),
      renderer: typeof core.Renderer,
      // The main entry is what a page needs; the engine and the math are on the subpath.
      mainHasMath: 'normalizePlane' in m || 'Renderer' in m,
      coreDefines: 'PlanarMirrorElement' in core,
      manifest: manifest.default.schemaVersion,
      bundle: import.meta.resolve('planar-mirror/bundle').endsWith('/dist/planar-mirror.bundle.js'),
      bundleElement: typeof bundled.PlanarMirrorElement,
      bundleLoaders: typeof bundled.loadGLTF,
      dracoTriangles: draco.parts[0].mesh.indices.length / 3,
    }));`;
  const { stdout, stderr } = await sh('node', ['--input-type=module', '-e', script], consumer);
  const result = JSON.parse(stdout.trim().split('\n').pop() ?? '');
  expect(result).toEqual({
    element: 'function',
    surface: 'function',
    plane: [0, 1, 0, 0],
    renderer: 'function',
    mainHasMath: false,
    coreDefines: false,
    manifest: expect.any(String),
    bundle: true,
    bundleElement: 'function',
    bundleLoaders: 'function',
    dracoTriangles: 12,
  });
  expect(stderr).not.toMatch(/Error/);
});

test('TypeScript consumers get typed elements, and a wrong type fails', async () => {
  const compilerOptions = {
    target: 'ES2022',
    module: 'NodeNext',
    moduleResolution: 'NodeNext',
    lib: ['ES2022', 'DOM', 'DOM.Iterable'],
    strict: true,
    noEmit: true,
    skipLibCheck: false,
    types: [],
  };
  writeFileSync(
    join(consumer, 'good.ts'),
    `import 'planar-mirror';
import { PlanarMirrorElement, type ClippingMode, type PlanarMirrorErrorDetail } from 'planar-mirror';

const el = document.createElement('planar-mirror');
el.alpha = 0.3;
el.plane = [0, 1, 0, 0];
el.clipping = 'discard' satisfies ClippingMode;
el.shadowMapSize = 2048;
const typed: PlanarMirrorElement = el;
const surface = document.createElement('mirror-surface');
surface.mirror.set({ alpha: 0.5 });
el.addEventListener('error', (event) => {
  const detail = (event as unknown as CustomEvent<PlanarMirrorErrorDetail>).detail;
  console.log(detail.message);
});
const alpha: number = typed.alpha;
console.log(alpha, surface.mirror.alpha);
`,
  );
  writeFileSync(
    join(consumer, 'bad.ts'),
    `import 'planar-mirror';

const el = document.createElement('planar-mirror');
el.alpha = 'x';
`,
  );
  writeJSON(join(consumer, 'tsconfig.json'), { compilerOptions, files: ['good.ts'] });
  writeJSON(join(consumer, 'tsconfig.bundler.json'), {
    compilerOptions: { ...compilerOptions, module: 'ESNext', moduleResolution: 'Bundler' },
    files: ['good.ts'],
  });
  writeJSON(join(consumer, 'tsconfig.bad.json'), { compilerOptions, files: ['bad.ts'] });

  const [good, bundler, bad] = await Promise.all([
    shStatus(tsc, ['-p', 'tsconfig.json'], consumer),
    shStatus(tsc, ['-p', 'tsconfig.bundler.json'], consumer),
    shStatus(tsc, ['-p', 'tsconfig.bad.json'], consumer),
  ]);
  expect(good.output).toBe('');
  expect(good.code).toBe(0);
  expect(bundler.output).toBe('');
  expect(bundler.code).toBe(0);
  expect(bad.code).not.toBe(0);
  expect(bad.output).toMatch(/bad\.ts\(4,1\): error TS2322: Type 'string' is not assignable to type 'number'/);
});

test('a Vite app keeps the element definitions of a bare import, builds without a warning, and loads glTF', async ({ page }) => {
  // A build and a page with two decoders: about 20 s alone, more on a loaded machine; two tries
  // of the build at most 80 s, the models at most 40 s.
  test.setTimeout(150_000);
  // The app as a user writes it: the element, and the loader from the core entry.
  writeFileSync(
    join(consumer, 'entry.js'),
    "import 'planar-mirror';\nimport { loadGLTF } from 'planar-mirror/core';\nwindow.loadGLTF = loadGLTF;\n",
  );
  writeFileSync(join(consumer, 'index.html'), '<link rel="icon" href="data:,"><script type="module" src="./entry.js"></script>\n');
  // At Vite's default log level: glTF-Transform's NodeIO (`node:fs`, `node:path`) and the Node
  // branches of the Draco and Basis scripts (`fs`, `path`) made it warn "Module … has been
  // externalized for browser compatibility" (issue #29); a user's build prints nothing now.
  const { stdout, stderr } = await test.step('vite build the app', () => viteBuild(['build', '--logLevel', 'warn', '--outDir', 'site', '--emptyOutDir'], consumer, 40_000));
  expect(`${stdout}${stderr}`).not.toMatch(/externalized|node:/);
  expect(`${stdout}${stderr}`.trim()).toBe('');
  const site = join(consumer, 'site');
  const assets = join(site, 'assets');
  const code = readdirSync(assets)
    .filter((name) => name.endsWith('.js'))
    .map((name) => readFileSync(join(assets, name), 'utf8'))
    .join('\n');
  expect(code).toContain('planar-mirror');
  expect(code).toContain('already defined');
  // The build's copies work in a browser: glTF-Transform's, and Draco's browser half.
  for (const model of ['textured-box-draco.glb', 'textured-box-ktx2.glb']) copyFileSync(join(root, 'public', 'models', model), join(site, model));
  const { origin, server } = await serve(site);
  try {
    const log = listen(page);
    await test.step('open the built app', () => page.goto(`${origin}/index.html`, { timeout: 20_000 }));
    const parts = await test.step('load a Draco and a KTX2 model in the built app', () => page.evaluate(async () => {
      const load = (window as unknown as { loadGLTF: (url: string) => Promise<{ parts: { mesh: { indices: ArrayLike<number> } }[]; problems: string[] }> }).loadGLTF;
      // Each within 20 s, or the step fails naming the file (not the test's timeout, in silence).
      const within = <T,>(url: string, promise: Promise<T>) => Promise.race([promise, new Promise<never>((_, reject) => setTimeout(() => reject(new Error(`${url} did not load within 20 s`)), 20_000))]);
      const draco = await within('textured-box-draco.glb', load('./textured-box-draco.glb'));
      const ktx2 = await within('textured-box-ktx2.glb', load('./textured-box-ktx2.glb'));
      return [draco.parts.length, draco.parts[0].mesh.indices.length / 3, ktx2.problems.length];
    }));
    expect(parts).toEqual([1, 12, 0]);
    expect(log.errors).toEqual([]);
  } finally {
    // Not waiting on the page's keep-alive connections.
    server.closeAllConnections();
    await new Promise((done) => server.close(done));
  }
});

test.describe('the no-build bundle in a plain HTML page', () => {
  let server: Server;
  let origin = '';
  let manifestAttributes: Record<string, string[]> = {};

  test.beforeAll(async () => {
    const site = join(work, 'site');
    mkdirSync(site);
    const bundle = createRequire(join(consumer, 'package.json')).resolve('planar-mirror/bundle');
    copyFileSync(bundle, join(site, 'planar-mirror.bundle.js'));
    // The chunks the bundle loads on demand (the OBJ parser, the glTF parser and its decoders,
    // the Basis transcoder, the environment image loader) lie beside it, named with their
    // content hashes, and the Draco decoder's and Basis transcoder's wasm under their own names.
    for (const chunk of readdirSync(dirname(bundle)).filter((name) => /^[\w.-]+-[\w-]{8}\.js$|^[\w.-]+\.wasm$/.test(name))) {
      copyFileSync(join(dirname(bundle), chunk), join(site, chunk));
    }
    writeFileSync(join(site, 'triangle.obj'), 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n');
    for (const model of ['textured-box.glb', 'textured-box-draco.glb', 'textured-box-ktx2.glb']) copyFileSync(join(root, 'public', 'models', model), join(site, model));
    const page = (scripts: string) => `<!doctype html>
<html lang="en">
  <head><meta charset="utf-8"><link rel="icon" href="data:,"><title>bundle</title></head>
  <body style="margin:0">
    ${scripts}
    <planar-mirror paused time="1" background="#202020" style="width:160px;height:120px"></planar-mirror>
    <script>
      // Before the module scripts run: the element's first load event is not missed.
      document.querySelector('planar-mirror').addEventListener('load', () => { window.planarMirrorLoaded = true; });
    </script>
  </body>
</html>
`;
    writeFileSync(join(site, 'index.html'), page('<script type="module" src="./planar-mirror.bundle.js"></script>'));
    writeFileSync(
      join(site, 'twice.html'),
      page(
        '<script type="module" src="./planar-mirror.bundle.js?copy=1"></script>\n    <script type="module" src="./planar-mirror.bundle.js?copy=2"></script>',
      ),
    );

    ({ origin, server } = await serve(site));

    const manifest = JSON.parse(readFileSync(join(installed, 'custom-elements.json'), 'utf8'));
    for (const mod of manifest.modules) {
      for (const declaration of mod.declarations ?? []) {
        if (declaration.tagName) manifestAttributes[declaration.tagName] = declaration.attributes.map((a: { name: string }) => a.name);
      }
    }
  });

  test.afterAll(async () => {
    await new Promise((done) => server?.close(done));
  });

  /** Pixels of the element's frame that are not the #202020 background (per channel tolerance 8). */
  async function foregroundShare(page: Page): Promise<{ width: number; height: number; share: number }> {
    const { width, height, data } = await readPixels(page);
    let foreground = 0;
    for (let i = 0; i < data.length; i += 4) {
      if (Math.abs(data[i] - 0x20) > 8 || Math.abs(data[i + 1] - 0x20) > 8 || Math.abs(data[i + 2] - 0x20) > 8) foreground++;
    }
    return { width, height, share: foreground / (data.length / 4) };
  }

  test('renders the teapot scene with no console errors', async ({ page }) => {
    const log = listen(page);
    await page.goto(`${origin}/index.html`);
    await page.waitForFunction(() => (window as unknown as { planarMirrorLoaded?: boolean }).planarMirrorLoaded === true);
    const frame = await foregroundShare(page);
    expect(frame.width).toBe(160);
    expect(frame.height).toBe(120);
    // The teapot, the mirror floor and its reflection cover a good part of the frame.
    expect(frame.share).toBeGreaterThan(0.1);
    // The manifest documents every attribute the element observes.
    const observed = await page.evaluate(() => ({
      'planar-mirror': [...(customElements.get('planar-mirror') as unknown as { observedAttributes: string[] }).observedAttributes],
      'mirror-surface': [...(customElements.get('mirror-surface') as unknown as { observedAttributes: string[] }).observedAttributes],
    }));
    expect([...manifestAttributes['planar-mirror']].sort()).toEqual([...observed['planar-mirror']].sort());
    expect([...manifestAttributes['mirror-surface']].sort()).toEqual([...observed['mirror-surface']].sort());
    expect([...manifestAttributes['planar-mirror']].sort()).toEqual([...ELEMENT_ATTRIBUTES].sort());
    expect([...manifestAttributes['mirror-surface']].sort()).toEqual([...MIRROR_ATTRIBUTES].sort());
    expect(log.errors).toEqual([]);
  });

  test('loadOBJ from the bundle fetches its parser chunk from beside it, on first use only', async ({ page }) => {
    const log = listen(page);
    const requested: string[] = [];
    page.on('request', (request) => requested.push(new URL(request.url()).pathname));
    await page.goto(`${origin}/index.html`);
    await page.waitForFunction(() => (window as unknown as { planarMirrorLoaded?: boolean }).planarMirrorLoaded === true);
    expect(requested.filter((path) => path.includes('obj-response'))).toEqual([]);
    const triangles = await page.evaluate(async () => {
      const { loadOBJ } = await import(`${location.origin}/planar-mirror.bundle.js`);
      const object = await loadOBJ('./triangle.obj');
      return object.geometry.indices.length / 3;
    });
    expect(triangles).toBe(1);
    expect(requested.filter((path) => path.includes('obj-response'))).toHaveLength(1);
    expect(log.errors).toEqual([]);
  });

  test('a glTF model from the bundle: the parser chunk (and Draco for a Draco file) fetched from beside it on first use', async ({ page }) => {
    const log = listen(page);
    const requested: string[] = [];
    page.on('request', (request) => requested.push(new URL(request.url()).pathname));
    await page.goto(`${origin}/index.html`);
    await page.waitForFunction(() => (window as unknown as { planarMirrorLoaded?: boolean }).planarMirrorLoaded === true);
    const chunks = () => requested.filter((path) => path.startsWith('/gltf-pipeline') || path.includes('draco')).map((path) => path.replace(/-[\w-]{8}\.js$/, ''));
    expect(chunks()).toEqual([]);
    const parts = await page.evaluate(async () => {
      const { loadGLTF } = await import(`${location.origin}/planar-mirror.bundle.js`);
      const plain = await loadGLTF('./textured-box.glb');
      const draco = await loadGLTF('./textured-box-draco.glb');
      // KHR_texture_basisu: the transcoder's chunk and wasm from beside the bundle too.
      const ktx2 = await loadGLTF('./textured-box-ktx2.glb');
      return [plain.parts.length, draco.parts.length, draco.parts[0].mesh.indices.length / 3, ktx2.problems.length, ktx2.parts[0].material.map?.width];
    });
    expect(parts).toEqual([1, 1, 12, 0, 8]);
    expect(requested.filter((path) => path.includes('basis')).map((path) => path.replace(/-[\w-]{8}\.js$/, ''))).toEqual(expect.arrayContaining(['/basis-transcoder', '/basis_transcoder.wasm']));
    expect(chunks()).toContain('/gltf-pipeline');
    expect(chunks().some((path) => path.includes('draco'))).toBe(true);
    // The element takes the model too, and announces its first frame.
    await page.evaluate(async () => {
      const element = document.querySelector('planar-mirror')!;
      const loaded = new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
      element.setAttribute('src', './textured-box.glb');
      await loaded;
    });
    expect((await foregroundShare(page)).share).toBeGreaterThan(0.1);
    // The KTX2 box drawn: its upload comes with the parser's chunk (extension-code.ts), 7 blocks
    // of 16 bytes in a block format or 85 RGBA8 texels on the GPU.
    const textureBytes = await page.evaluate(async () => {
      const element = document.querySelector('planar-mirror')!;
      const loaded = new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
      element.setAttribute('src', './textured-box-ktx2.glb');
      await loaded;
      return element.stats!.textureBytes;
    });
    expect([7 * 16, 85 * 4]).toContain(textureBytes);
    expect(log.errors).toEqual([]);
  });

  test('two copies of the bundle on one page warn and keep the first definition', async ({ page }) => {
    const log = listen(page);
    await page.goto(`${origin}/twice.html`);
    await page.waitForFunction(() => (window as unknown as { planarMirrorLoaded?: boolean }).planarMirrorLoaded === true);
    await expect.poll(() => log.warnings.filter((text) => text.includes('already defined')).length).toBe(2);
    expect((await foregroundShare(page)).share).toBeGreaterThan(0.1);
    expect(log.errors).toEqual([]);
  });
});
