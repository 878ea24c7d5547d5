import { expect, test } from '@playwright/test';
import { mountElement, openBlankPage } from './helpers/element-page';

// Issue #12: <mirror-surface> properties and :host display (finding 4), errors found while the
// element upgrades reach a listener added later (5), a block box (6), loading="lazy", poster
// and reveal (7), the accessible description and polite camera announcements (8), and the
// camera-change event's detail (2).

test('<mirror-surface> has typed properties and hides itself by its own style, not a style attribute', async ({ page }) => {
  await openBlankPage(page);
  await mountElement(page, 'paused', '<mirror-surface plane="1 0 0 4" size="8 4"></mirror-surface>');
  const result = await page.evaluate(() => {
    const surface = document.querySelector('mirror-surface')!;
    const errors: string[] = [];
    surface.addEventListener('error', (event) => errors.push(event.detail.attribute ?? ''));
    console.warn = () => {};
    const read = { plane: surface.plane, size: surface.size, alpha: surface.alpha };
    surface.plane = [-1, 0, 0, 4];
    surface.alpha = 0.25;
    surface.fresnel = true;
    surface.size = '3 2';
    surface.alpha = 5;
    return {
      read,
      after: { plane: surface.plane, size: surface.size, alpha: surface.alpha, fresnel: surface.fresnel },
      mirror: Array.from(surface.mirror.plane),
      errors,
      styleAttribute: surface.getAttribute('style'),
      display: getComputedStyle(surface).display,
    };
  });
  expect(result).toEqual({
    read: { plane: [1, 0, 0, 4], size: [8, 4], alpha: 0.4 },
    after: { plane: [-1, 0, 0, 4], size: [3, 2], alpha: 0.25, fresnel: true },
    mirror: [-1, 0, 0, 4],
    errors: ['alpha'],
    styleAttribute: null,
    display: 'none',
  });
});

test('errors found while the element upgrades reach a listener added after the markup, or after React-style props', async ({ page }) => {
  await openBlankPage(page);
  const result = await page.evaluate(async () => {
    console.warn = () => {};
    // The markup's bad attribute is found as the element upgrades (it is defined already).
    document.body.innerHTML = '<planar-mirror alpha="7" recursion="0" paused></planar-mirror>';
    const element = document.querySelector('planar-mirror')!;
    const markup: string[] = [];
    element.addEventListener('error', (event) => markup.push(`${event.detail.attribute}=${event.detail.value}`));
    // A second listener added in the same task hears them too (they come in a microtask).
    const second: string[] = [];
    element.addEventListener('error', (event) => second.push(event.detail.attribute ?? ''));
    await Promise.resolve();
    // React 19 sets props before it attaches onError: a wrong prop on a fresh element.
    const fresh = document.createElement('planar-mirror');
    fresh.cameraOrbit = [0, 120, 5];
    const props: string[] = [];
    fresh.addEventListener('error', (event) => props.push(event.detail.attribute ?? ''));
    await new Promise((resolve) => setTimeout(resolve, 0));
    // Heard once: a listener added later gets nothing more.
    const later: string[] = [];
    element.addEventListener('error', (event) => later.push(event.detail.attribute ?? ''));
    await new Promise((resolve) => setTimeout(resolve, 0));
    return { markup, second, props, later };
  });
  expect(result).toEqual({ markup: ['alpha=7', 'recursion=0'], second: ['alpha', 'recursion'], props: ['camera-orbit'], later: [] });
});

test('the element is a block box; camera-change carries its source', async ({ page }) => {
  await openBlankPage(page);
  await page.evaluate(() => document.head.querySelector('style')!.remove());
  await mountElement(page, 'paused camera-controls');
  const result = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    let source = '';
    element.addEventListener('camera-change', (event) => (source = event.detail.source));
    element.dispatchEvent(new KeyboardEvent('keydown', { key: 'ArrowLeft' }));
    return { display: getComputedStyle(element).display, source };
  });
  expect(result).toEqual({ display: 'block', source: 'user-interaction' });
});

test('loading="lazy": no context and no model download until the element nears the viewport', async ({ page }) => {
  await openBlankPage(page);
  const requests: string[] = [];
  page.on('request', (request) => requests.push(new URL(request.url()).pathname));
  await page.evaluate(() => {
    document.body.innerHTML = '<div style="height: 2000px"></div><planar-mirror loading="lazy" src="/models/textured-box.glb" paused style="width: 160px; height: 120px"></planar-mirror>';
  });
  await page.waitForTimeout(1500);
  const far = await page.evaluate(() => ({ elements: window.planarMirrorDebug()?.elements ?? 0, stats: document.querySelector('planar-mirror')!.stats }));
  expect(far).toEqual({ elements: 0, stats: null });
  expect(requests.filter((path) => path.endsWith('.glb'))).toEqual([]);
  const loaded = page.evaluate(() => new Promise<boolean>((resolve) => document.querySelector('planar-mirror')!.addEventListener('load', () => resolve(true), { once: true })));
  // Playwright may report the request after the page's answer under load: wait for both.
  const fetched = page.waitForRequest((request) => request.url().endsWith('.glb'));
  await page.evaluate(() => document.querySelector('planar-mirror')!.scrollIntoView());
  expect(await loaded).toBe(true);
  await fetched;
  expect(requests.filter((path) => path.endsWith('.glb'))).toEqual(['/models/textured-box.glb']);
  expect(await page.evaluate(() => window.planarMirrorDebug()!.elements)).toBe(1);
});

test('a poster is shown until the first frame, then replaced; reveal="manual" keeps it until dismissPoster()', async ({ page }) => {
  await openBlankPage(page);
  const poster = 'data:image/svg+xml,' + encodeURIComponent('<svg xmlns="http://www.w3.org/2000/svg" width="16" height="12"><rect width="16" height="12" fill="red"/></svg>');
  const result = await page.evaluate(async (poster) => {
    const shown = (element: Element) => {
      const box = element.shadowRoot!.querySelector<HTMLElement>('.poster')!;
      return !box.hidden && getComputedStyle(box).display !== 'none' && !!box.querySelector('img');
    };
    document.body.innerHTML = `<planar-mirror loading="lazy" poster="${poster}" paused></planar-mirror><div style="height: 2000px"></div><planar-mirror id="far" loading="lazy" poster="${poster}" reveal="manual" paused></planar-mirror>`;
    const [near, far] = Array.from(document.querySelectorAll('planar-mirror'));
    await near.updateComplete;
    const before = shown(far);
    await new Promise((resolve) => near.addEventListener('load', resolve, { once: true }));
    await near.updateComplete;
    const afterLoad = shown(near);
    far.scrollIntoView();
    await new Promise((resolve) => far.addEventListener('load', resolve, { once: true }));
    await far.updateComplete;
    const manualAfterLoad = shown(far);
    far.dismissPoster();
    await far.updateComplete;
    return { before, afterLoad, manualAfterLoad, dismissed: shown(far) };
  }, poster);
  expect(result).toEqual({ before: true, afterLoad: false, manualAfterLoad: true, dismissed: false });
});

test('the accessibility tree: the image has its alt as name and the controls as description; camera moves are announced politely', async ({ page }) => {
  await openBlankPage(page);
  await mountElement(page, 'paused camera-controls alt="A teapot over a mirror"');
  const cdp = await page.context().newCDPSession(page);
  const tree = async () => {
    const { nodes } = (await cdp.send('Accessibility.getFullAXTree')) as { nodes: { role?: { value: string }; name?: { value: string }; description?: { value: string }; properties?: { name: string; value: { value: unknown } }[] }[] };
    return nodes;
  };
  const image = (await tree()).find((node) => node.role?.value === 'image');
  expect(image?.name?.value).toBe('A teapot over a mirror');
  expect(image?.description?.value).toBe('Drag, swipe sideways or use the arrow keys to turn the camera; scroll, pinch or press + and − to zoom.');
  await page.focus('planar-mirror');
  // From 30° two steps of 5° to the left: 20°, nearest the front; 25° up is about eye level.
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowLeft');
  await expect
    .poll(async () => {
      const status = (await tree()).find((node) => node.role?.value === 'status');
      const live = status?.properties?.find((p) => p.name === 'live')?.value.value;
      return `${live}: ${(await page.evaluate(() => document.querySelector('planar-mirror')!.shadowRoot!.querySelector('[role=status]')!.textContent))}`;
    })
    .toBe('polite: View from the front, at eye level, 9.0 units away');
  // Without controls: no description.
  await page.evaluate(() => document.querySelector('planar-mirror')!.removeAttribute('camera-controls'));
  await expect.poll(async () => (await tree()).find((node) => node.role?.value === 'image')?.description?.value ?? '').toBe('');
});
