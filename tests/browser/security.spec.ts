import { execFile } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { tmpdir } from 'node:os';
import { dirname, extname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { promisify } from 'node:util';
import { expect, test, type Page } from '@playwright/test';
import { countPixels, isWarm, mountElement, openBlankPage, readPixels } from './helpers/element-page';

// Attributes are text, never markup; the no-build bundle runs under a strict Content-Security-
// Policy; the OBJ loader refuses malformed and oversized files with a clear error.

const root = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

test('alt is text: markup in it is not parsed or run, and becomes the label as written', async ({ page }) => {
  const problems = await openBlankPage(page);
  const attack = '<img src=x onerror="window.__attacked = true">';
  await mountElement(page, 'paused');
  const result = await page.evaluate(async (attack) => {
    const element = document.querySelector('planar-mirror')!;
    element.setAttribute('alt', attack);
    element.alt = `${attack}<script>window.__attacked = true</script>`;
    element.setAttribute('alt', attack);
    await element.updateComplete;
    await new Promise((resolve) => setTimeout(resolve, 200));
    const canvas = element.shadowRoot!.querySelector('canvas')!;
    return {
      attacked: (window as unknown as { __attacked?: boolean }).__attacked ?? false,
      label: canvas.getAttribute('aria-label'),
      role: canvas.getAttribute('role'),
      images: element.shadowRoot!.querySelectorAll('img, script').length + document.querySelectorAll('img, script:not([type])').length,
    };
  }, attack);
  expect(result).toEqual({ attacked: false, label: attack, role: 'img', images: 0 });
  await expect(page.getByRole('img', { name: attack })).toBeVisible();
  expect(problems).toEqual([]);
});

test.describe('strict Content-Security-Policy', () => {
  let server: Server;
  let origin = '';
  let out = '';
  const CSP = "default-src 'none'; script-src 'self'; style-src 'self'; img-src 'self' data:; connect-src 'self'; base-uri 'none'; object-src 'none'; form-action 'none'";
  /** What the README says a compressed model needs: WebAssembly may be compiled, and nothing else. */
  const WASM_CSP = CSP.replace("script-src 'self'", "script-src 'self' 'wasm-unsafe-eval'");

  test.beforeAll(async () => {
    test.setTimeout(120_000);
    // The no-build bundle (what a plain page would load), built into a folder of its own.
    out = mkdtempSync(join(tmpdir(), 'planar-mirror-csp-'));
    // Two tries, each killed after 45 s: Vite 8's bundler now and then stalls on 2-core machines
    // with its output written (rolldown #10102, #10606; see package.spec.ts's viteBuild).
    const build = () => promisify(execFile)(join(root, 'node_modules/.bin/vite'), ['build', '-c', 'vite.bundle.config.ts', '--outDir', out, '--logLevel', 'warn'], { cwd: root, timeout: 45_000, killSignal: 'SIGKILL' });
    await build().catch((error: { killed?: boolean }) => {
      if (!error.killed) throw error;
      return build();
    });
    const files: Record<string, [string, string]> = {
      '/': ['text/html', '<!doctype html><html><head><meta charset="utf-8"><link rel="stylesheet" href="/page.css"><script type="module" src="/page.js"></script></head><body><planar-mirror paused time="1" alt="A teapot">No WebGL2</planar-mirror></body></html>'],
      '/page.css': ['text/css', 'body { margin: 0 } planar-mirror { display: block; width: 160px; height: 120px }'],
      '/page.js': ['text/javascript', `
        window.violations = [];
        document.addEventListener('securitypolicyviolation', (e) => window.violations.push(e.violatedDirective + ' ' + e.blockedURI));
        const element = document.querySelector('planar-mirror');
        window.loaded = new Promise((resolve) => element.addEventListener('load', () => resolve(true), { once: true }));
        window.failed = new Promise((resolve) => element.addEventListener('error', (e) => resolve(e.detail.type), { once: true }));
        await import('/planar-mirror.bundle.js');
        window.planarMirrorReady = true;`],
      '/favicon.ico': ['image/x-icon', ''],
      '/planar-mirror.bundle.js': ['text/javascript', readFileSync(join(out, 'planar-mirror.bundle.js'), 'utf8')],
    };
    // A page with a model: the policy it is served under is named in its query (?policy=wasm).
    files['/model'] = ['text/html', files['/'][1].replace('<planar-mirror paused', '<planar-mirror paused preset="none" disable-shadows')];
    const types: Record<string, string> = { '.js': 'text/javascript', '.wasm': 'application/wasm', '.glb': 'model/gltf-binary' };
    server = createServer((request, response) => {
      const url = new URL(request.url ?? '/', 'http://x');
      const policy = url.searchParams.get('policy') === 'wasm' ? WASM_CSP : CSP;
      // The bundle's chunks and the Draco wasm beside it, as a site copying dist/ would serve them; the fixtures.
      const path = url.pathname;
      const built = /^\/[\w.-]+\.(js|wasm)$/.test(path) && existsSync(join(out, path)) ? join(out, path) : null;
      const model = /^\/models\/[\w-]+\.glb$/.test(path) ? join(root, 'public', path) : null;
      const file = files[path] ?? (built ?? model ? [types[extname(path)], readFileSync((built ?? model)!)] as const : undefined);
      if (!file) {
        response.writeHead(404).end();
        return;
      }
      response.writeHead(200, { 'content-type': file[0], 'content-security-policy': policy }).end(file[1]);
    });
    await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
    origin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
  });

  /** Opens /model under `policy`, sets `src`, and says what came: load (with the model's pixels) or the error's message; and the violations. */
  async function loadModel(page: Page, policy: 'strict' | 'wasm', src: string | 'blob'): Promise<{ outcome: string; violations: string[] }> {
    await page.goto(`${origin}/model${policy === 'wasm' ? '?policy=wasm' : ''}`);
    await page.waitForFunction(() => (window as unknown as { planarMirrorReady?: boolean }).planarMirrorReady);
    await page.evaluate(() => (window as unknown as { loaded: Promise<boolean> }).loaded);
    const outcome = await page.evaluate(async (src) => {
      const element = document.querySelector('planar-mirror')!;
      const url = src === 'blob' ? URL.createObjectURL(new Blob([await (await fetch('/models/textured-box.glb')).arrayBuffer()])) : src;
      const result = new Promise<string>((resolve) => {
        element.addEventListener('load', () => resolve('load'), { once: true });
        element.addEventListener('error', (e) => resolve(`error: ${e.detail.message}`), { once: true });
        setTimeout(() => resolve('neither load nor error within 15 s'), 15_000);
      });
      element.setAttribute('src', url);
      return result;
    }, src);
    const violations = await page.evaluate(() => (window as unknown as { violations: string[] }).violations);
    return { outcome, violations };
  }

  test("a Draco and a meshopt model load under script-src 'self' 'wasm-unsafe-eval'; connect-src 'self': the wasm is a file beside the bundle", async ({ page }) => {
    for (const model of ['textured-box-draco', 'textured-box-meshopt']) {
      const { outcome, violations } = await loadModel(page, 'wasm', `/models/${model}.glb`);
      expect(outcome, model).toBe('load');
      expect(violations, model).toEqual([]);
      const pixels = await readPixels(page);
      expect(countPixels(pixels, ([r, g, b]) => Math.max(r, g, b) > 40), `${model}: the box is drawn`).toBeGreaterThan(300);
    }
  });

  test("without 'wasm-unsafe-eval' a compressed model fails with an error, not a hang; a blob: model needs connect-src blob:", async ({ page }) => {
    const draco = await loadModel(page, 'strict', '/models/textured-box-draco.glb');
    expect(draco.outcome).toMatch(/^error: src "\/models\/textured-box-draco.glb" was not loaded, the scene before it stays: .*WebAssembly/);
    const meshopt = await loadModel(page, 'strict', '/models/textured-box-meshopt.glb');
    expect(meshopt.outcome).toMatch(/^error: src "\/models\/textured-box-meshopt.glb" was not loaded.*WebAssembly/);
    const blob = await loadModel(page, 'wasm', 'blob');
    expect(blob.outcome).toMatch(/^error: src "blob:http:\/\/127\.0\.0\.1:\d+\/[\w-]+" was not loaded, the scene before it stays: glTF "blob:.*": could not fetch it/);
    expect(blob.violations).toEqual([expect.stringMatching(/^connect-src blob/)]);
  });

  test.afterAll(async () => {
    await new Promise((resolve) => server?.close(resolve));
    if (out) rmSync(out, { recursive: true, force: true });
  });

  test('the bundle renders with no unsafe-eval and no unsafe-inline', async ({ page }) => {
    const problems: string[] = [];
    page.on('pageerror', (error) => problems.push(error.message));
    page.on('console', (message) => {
      if (message.type() === 'error') problems.push(message.text());
    });
    const response = await page.goto(`${origin}/`);
    expect(response?.headers()['content-security-policy']).toBe(CSP);
    await page.waitForFunction(() => (window as unknown as { planarMirrorReady?: boolean }).planarMirrorReady);
    const loaded = await page.evaluate(() => Promise.race([(window as unknown as { loaded: Promise<boolean> }).loaded, (window as unknown as { failed: Promise<string> }).failed]));
    expect(loaded).toBe(true);
    const pixels = await readPixels(page);
    expect(countPixels(pixels, isWarm), "the teapot's gold").toBeGreaterThan(100);
    // An inline script is refused on this page (the policy is in force), and nothing of ours was.
    await page.evaluate(() => {
      const script = document.createElement('script');
      script.textContent = 'window.inlineRan = true';
      document.head.append(script);
    });
    await expect.poll(() => page.evaluate(() => (window as unknown as { violations: string[] }).violations.length)).toBe(1);
    const state = await page.evaluate(() => ({
      inlineRan: (window as unknown as { inlineRan?: boolean }).inlineRan ?? false,
      violations: (window as unknown as { violations: string[] }).violations,
    }));
    expect(state.inlineRan).toBe(false);
    expect(state.violations).toEqual(['script-src-elem inline']);
    expect(problems.filter((p) => !p.includes('Content Security Policy'))).toEqual([]);
  });
});

test('loadOBJ rejects malformed, oversized and over-the-vertex-limit files, naming the problem', async ({ page }) => {
  await openBlankPage(page);
  const messages = await page.evaluate(async () => {
    const { loadOBJ, PlanarMirrorError } = window.planarMirror;
    const url = (text: string) => URL.createObjectURL(new Blob([text], { type: 'text/plain' }));
    const triangle = 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n';
    const attempts: [string, Promise<unknown>][] = [
      ['malformed', loadOBJ(url('v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n'))],
      ['bad index', loadOBJ(url('v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n'))],
      ['oversized', loadOBJ(url(triangle), { maxBytes: 16 })],
      ['too many vertices', loadOBJ(url(`${triangle}v 1 1 1\nf 2 3 4\n`), { maxVertices: 3 })],
      ['fine', loadOBJ(url(triangle))],
    ];
    const out: Record<string, string> = {};
    for (const [name, attempt] of attempts) {
      try {
        await attempt;
        out[name] = 'loaded';
      } catch (error) {
        out[name] = `${error instanceof PlanarMirrorError ? 'PlanarMirrorError' : 'other'}: ${(error as Error).message}`;
      }
    }
    return out;
  });
  expect(messages.malformed).toMatch(/^PlanarMirrorError: planar-mirror: OBJ "blob:.*line 2.*zero/);
  expect(messages['bad index']).toMatch(/^PlanarMirrorError: .*line 4/);
  expect(messages.oversized).toMatch(/^PlanarMirrorError: .*(maxBytes|byte)/);
  expect(messages['too many vertices']).toMatch(/^PlanarMirrorError: .*(maxVertices|vertices)/);
  expect(messages.fine).toBe('loaded');
});
