import { expect, test } from '@playwright/test';
import { countPixels, isWarm, mountElement, openBlankPage, readPixels } from './helpers/element-page';
import { servePolicyPages, type PolicyServer } from './helpers/policy-server';

// What the shared context keeps after its elements go, what an element added to a lost
// context is told, and the Trusted Types policy names a page must allow.

test.describe('resources', () => {
  test('15: a shadow map no element uses is freed (after a resize of the map, after the last element) and the shared canvas shrinks', async ({ page }) => {
    const problems = await openBlankPage(page);
    await mountElement(page, 'paused time="1" shadow-map-size="128"');
    const result = await page.evaluate(async () => {
      const el = document.querySelector('planar-mirror')!;
      const debug = () => window.planarMirrorDebug()!;
      const canvas = () => `${debug().gl.canvas.width}x${debug().gl.canvas.height}`;
      el.style.width = '320px';
      el.style.height = '240px';
      await new Promise((resolve) => setTimeout(resolve, 100));
      el.toDataURL();
      el.remove();
      // One size used: what stays when no element is left.
      const oneSize = { live: debug().live, shared: debug().sharedObjects, canvas: canvas() };
      document.body.append(el);
      for (const size of [256, 512, 1024, 2048]) {
        el.shadowMapSize = size;
        el.toDataURL();
      }
      const whileDrawing = { live: debug().live, shared: debug().sharedObjects, canvas: canvas() };
      // A second element: removing one of two keeps the maps (the other may use them).
      const other = document.createElement('planar-mirror');
      other.setAttribute('paused', '');
      other.style.cssText = 'display:block;width:80px;height:60px';
      const loaded = new Promise((resolve) => other.addEventListener('load', resolve, { once: true }));
      document.body.append(other);
      await loaded;
      other.remove();
      const oneOfTwoGone = debug().sharedObjects;
      el.remove();
      const allGone = { live: debug().live, shared: debug().sharedObjects, canvas: canvas(), elements: debug().elements };
      // And back: a new element draws (the canvas grows, a map is made again).
      document.body.append(el);
      el.toDataURL();
      return { oneSize, whileDrawing, oneOfTwoGone, allGone, back: { shared: debug().sharedObjects, canvas: canvas() } };
    });
    // Programs and the environment stay (5: lit, depth, panel, surface, the studio's cube); a map goes when no renderer uses its size, so of
    // the five sizes used one after another only the last is kept.
    expect(result.whileDrawing.shared, 'programs and the one shadow map in use').toBe(result.oneSize.shared + 1);
    expect(result.whileDrawing.canvas).toBe('320x240');
    expect(result.oneOfTwoGone, 'one element still drawing: the maps stay').toBe(result.whileDrawing.shared);
    expect(result.allGone).toEqual({ live: result.oneSize.live, shared: result.oneSize.shared, canvas: '1x1', elements: 0 });
    expect(result.oneSize.shared, 'only the programs and the environment').toBe(5);
    expect(result.back).toEqual({ shared: 6, canvas: '320x240' });
    expect(countPixels(await readPixels(page), isWarm), "the teapot's gold").toBeGreaterThan(100);
    expect(await page.evaluate(() => window.planarMirrorDebug()!.gl.getError())).toBe(0);
    expect(problems).toEqual([]);
  });

  test('16: an element added while the context is lost (and never restored) gets error context-lost', async ({ page }) => {
    const problems = await openBlankPage(page);
    await mountElement(page, 'paused');
    const result = await page.evaluate(async () => {
      const gl = window.planarMirrorDebug()!.gl;
      const extension = gl.getExtension('WEBGL_lose_context')!;
      extension.loseContext();
      await new Promise((resolve) => setTimeout(resolve, 100));
      console.warn = () => {};
      const late = document.createElement('planar-mirror');
      late.style.cssText = 'display:block;width:80px;height:60px';
      const seen: string[] = [];
      late.addEventListener('load', () => seen.push('load'));
      late.addEventListener('error', (e) => seen.push(`error:${(e as unknown as CustomEvent).detail.type}`));
      document.body.append(late);
      await new Promise((resolve) => setTimeout(resolve, 1500));
      return { lost: gl.isContextLost(), seen };
    });
    expect(result).toEqual({ lost: true, seen: ['error:context-lost'] });
    expect(problems).toEqual([]);
  });
});

test.describe('Trusted Types with a policy list', () => {
  let server: PolicyServer;
  const base = "default-src 'none'; script-src 'self'; img-src 'self' data:; require-trusted-types-for 'script'";
  // The page's own policy, as an app under such a CSP has; then the bundle.
  const script = `
    window.violations = [];
    document.addEventListener('securitypolicyviolation', (e) => window.violations.push(e.violatedDirective));
    window.trustedTypes.createPolicy('app', { createHTML: (text) => text.replace(/</g, '&lt;') });
    const element = document.querySelector('planar-mirror');
    window.outcome = new Promise((resolve) => {
      element.addEventListener('load', () => resolve('load'), { once: true });
      element.addEventListener('error', (e) => resolve('error:' + e.detail.type), { once: true });
    });
    try {
      await import('./planar-mirror.bundle.js');
      window.imported = 'imported';
    } catch (error) {
      window.imported = String(error);
    }
    window.planarMirrorReady = true;`;

  test.beforeAll(async () => {
    test.setTimeout(120_000);
    server = await servePolicyPages({
      allowed: { policy: `${base}; trusted-types app lit-html`, script },
      refused: { policy: `${base}; trusted-types app`, script },
    });
  });
  test.afterAll(async () => server?.close());

  test("17: 'trusted-types app lit-html' loads and renders; 'trusted-types app' refuses lit's policy", async ({ page }) => {
    const problems: string[] = [];
    page.on('pageerror', (error) => problems.push(error.message));
    await page.goto(`${server.origin}/allowed/`);
    await page.waitForFunction(() => (window as unknown as { planarMirrorReady?: boolean }).planarMirrorReady);
    const allowed = await page.evaluate(async () => ({
      imported: (window as unknown as { imported: string }).imported,
      outcome: await (window as unknown as { outcome: Promise<string> }).outcome,
      violations: (window as unknown as { violations: string[] }).violations,
    }));
    expect(allowed).toEqual({ imported: 'imported', outcome: 'load', violations: [] });
    expect(countPixels(await readPixels(page), isWarm), "the teapot's gold").toBeGreaterThan(100);
    expect(problems).toEqual([]);

    await page.goto(`${server.origin}/refused/`);
    await page.waitForFunction(() => (window as unknown as { planarMirrorReady?: boolean }).planarMirrorReady);
    const refused = await page.evaluate(async () => ({
      imported: (window as unknown as { imported: string }).imported,
      defined: customElements.get('planar-mirror') !== undefined,
      violations: (window as unknown as { violations: string[] }).violations,
      outcome: await Promise.race([(window as unknown as { outcome: Promise<string> }).outcome, new Promise((resolve) => setTimeout(() => resolve('nothing within 2 s'), 2000))]),
    }));
    expect(refused.imported).toMatch(/Policy "lit-html" disallowed/);
    expect(refused.defined).toBe(false);
    expect(refused.outcome).toBe('nothing within 2 s');
    expect(refused.violations).toEqual(['trusted-types']);
  });
});
