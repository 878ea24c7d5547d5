import { expect, test } from '@playwright/test';
import { countPixels, isWarm, mountElement, openBlankPage, readPixels } from './helpers/element-page';

// The element driven from script as a new user would: wrong types, strings, null, huge
// array-likes, bad mirror options, odd lifecycles inside a frame. Nothing is thrown into the
// page except PlanarMirrorError from the methods that document it; every refusal warns and
// fires `error`; nothing leaks.

test.describe('script API', () => {
  test.beforeEach(async ({ page }) => {
    const problems = await openBlankPage(page);
    (page as unknown as { problems: string[] }).problems = problems;
  });
  test.afterEach(async ({ page }) => {
    expect((page as unknown as { problems: string[] }).problems, 'page errors').toEqual([]);
  });

  test('1: property setters never throw; null/undefined restore the default; wrong types warn and keep the value', async ({ page }) => {
    await mountElement(page, 'paused camera-orbit="40 20 8" camera-target="1 1 1" plane="1 0 0 4" size="3 3" up="0 0 1" center="0 1 0"');
    const result = await page.evaluate(() => {
      const el = document.querySelector('planar-mirror')! as unknown as Record<string, unknown>;
      const warnings: string[] = [];
      console.warn = (...args: unknown[]) => warnings.push(args.map(String).join(' '));
      const events: { type: string; attribute?: string; value?: string }[] = [];
      (el as unknown as Element).addEventListener('error', (e) => events.push((e as unknown as CustomEvent).detail));
      const thrown: string[] = [];
      const set = (name: string, value: unknown) => {
        try {
          el[name] = value;
        } catch (error) {
          thrown.push(`${name}: ${String(error)}`);
        }
      };
      set('cameraOrbit', null);
      set('cameraTarget', undefined);
      set('plane', null);
      set('size', undefined);
      set('up', undefined);
      set('center', undefined);
      const restored = { orbit: el.cameraOrbit, target: el.cameraTarget, plane: el.plane, size: el.size, up: el.up, center: el.center };
      const quietAfterRestore = events.length;
      el.size = [3, 2];
      el.cameraOrbit = [10, 10, 10];
      const refused: [string, unknown][] = [
        ['size', { length: 2 ** 32 }],
        ['cameraOrbit', { length: 2 ** 32 }],
        ['plane', 5],
        ['cameraTarget', {}],
        ['alpha', true],
        ['time', {}],
        ['clipping', 7],
        ['alt', {}],
      ];
      const before = JSON.stringify([el.size, el.cameraOrbit, el.plane, el.cameraTarget, el.alpha, el.time, el.clipping, el.alt]);
      for (const [name, value] of refused) set(name, value);
      const after = JSON.stringify([el.size, el.cameraOrbit, el.plane, el.cameraTarget, el.alpha, el.time, el.clipping, el.alt]);
      return { thrown, restored, quietAfterRestore, kept: before === after, events: events.slice(quietAfterRestore), warnings: warnings.length };
    });
    expect(result.thrown).toEqual([]);
    expect(result.restored).toEqual({ orbit: [30, 25, 9], target: [0, 0.5, 0], plane: [0, 1, 0, 0], size: [8, 8], up: null, center: null });
    expect(result.quietAfterRestore, 'restoring a default is not an error').toBe(0);
    expect(result.kept).toBe(true);
    expect(result.events.map((e) => `${e.type}:${e.attribute}`)).toEqual([
      'attribute:size', 'attribute:camera-orbit', 'attribute:plane', 'attribute:camera-target', 'attribute:alpha', 'attribute:time', 'attribute:clipping', 'attribute:alt',
    ]);
    expect(result.events[0].value).toBe('an array-like of length 4294967296');
    expect(result.warnings).toBe(8);
    expect(countPixels(await readPixels(page), isWarm), "the teapot's gold").toBeGreaterThan(100);
  });

  test('9: boolean properties take true / false only; alt = null restores the default label', async ({ page }) => {
    await mountElement(page, 'paused alt="A custom label"');
    const result = await page.evaluate(async () => {
      const el = document.querySelector('planar-mirror')!;
      const errors: string[] = [];
      el.addEventListener('error', (e) => errors.push((e as unknown as CustomEvent).detail.attribute));
      console.warn = () => {};
      const any = el as unknown as Record<string, unknown>;
      // [property, value given, name of the reading]; disableShadows = 1 and paused = 'false'
      // are not booleans: refused (a string is never read as truthy or falsy), the value kept.
      const steps: [string, unknown, string][] = [
        ['disableShadows', true, 'shadowsOff'], ['disableShadows', false, 'shadowsOn'], ['paused', false, 'pausedFalse'],
        ['paused', true, 'pausedTrue'], ['fresnel', true, 'fresnelTrue'], ['cameraControls', null, 'controlsNull'],
        ['disableShadows', 1, 'shadowsAfterNumber'], ['paused', 'false', 'pausedAfterText'],
      ];
      const out: Record<string, unknown> = {};
      for (const [name, value, reading] of steps) {
        any[name] = value;
        out[reading] = any[name];
      }
      any.alt = null;
      await el.updateComplete;
      out.alt = el.alt;
      out.label = el.shadowRoot!.querySelector('canvas')!.getAttribute('aria-label');
      out.errors = errors;
      return out;
    });
    expect(result).toEqual({
      shadowsOff: true,
      shadowsOn: false,
      pausedFalse: false,
      pausedTrue: true,
      fresnelTrue: true,
      controlsNull: false,
      shadowsAfterNumber: false,
      pausedAfterText: true,
      alt: 'A 3D scene with a mirror',
      label: 'A 3D scene with a mirror',
      errors: ['disable-shadows', 'paused'],
    });
  });

  test('2: addMirror and Mirror.set take typed values and check every option; attribute text is refused', async ({ page }) => {
    await mountElement(page, 'paused time="1"');
    const result = await page.evaluate(() => {
      const el = document.querySelector('planar-mirror')!;
      const { PlanarMirrorError } = window.planarMirror;
      const wall = el.addMirror({ plane: [1, 0, 0, 4], size: [8, 4], center: [-4, 2, 0], up: [0, 1, 0], fresnel: false, alpha: 0.3, clipping: 'discard' });
      const accepted = { plane: Array.from(wall.plane), size: Array.from(wall.size), fresnel: wall.material.fresnel, alpha: Math.round(wall.alpha * 100) / 100, clipping: wall.clipping, center: Array.from(wall.center), up: Array.from(wall.up) };
      const count = el.mirrors.length;
      const refusals: Record<string, string> = {};
      const tries: [string, () => unknown][] = [
        ['alpha 7', () => el.addMirror({ alpha: 7 })],
        ['alpha NaN', () => el.addMirror({ alpha: NaN })],
        ['alpha -5', () => el.addMirror({ alpha: -5 })],
        ['clipping bogus', () => el.addMirror({ clipping: 'bogus' as never })],
        ['plane text', () => el.addMirror({ plane: '1 0 0 4' as never })],
        ['alpha text', () => el.addMirror({ alpha: '0.3' as never })],
        ['null', () => el.addMirror(null as never)],
        ['number', () => el.addMirror(5 as never)],
        ['set fresnel off', () => wall.set({ fresnel: 'off' as never })],
        ['set plane NaN', () => wall.set({ plane: [1, 0, 0, NaN] })],
      ];
      for (const [name, attempt] of tries) {
        try {
          attempt();
          refusals[name] = 'accepted';
        } catch (error) {
          refusals[name] = `${error instanceof PlanarMirrorError ? 'PlanarMirrorError' : 'other'}: ${(error as Error).message}`;
        }
      }
      return { accepted, added: count, after: el.mirrors.length, refusals, wallAfter: Array.from(wall.plane) };
    });
    expect(result.accepted).toEqual({ plane: [1, 0, 0, 4], size: [8, 4], fresnel: false, alpha: 0.3, clipping: 'discard', center: [-4, 2, 0], up: [0, 1, 0] });
    expect(result.after, 'no mirror added by a refused call').toBe(result.added);
    expect(result.wallAfter).toEqual([1, 0, 0, 4]);
    expect(result.refusals['alpha 7']).toBe('PlanarMirrorError: planar-mirror: addMirror: alpha 7 must be from 0 to 1');
    expect(result.refusals['alpha NaN']).toBe('PlanarMirrorError: planar-mirror: addMirror: alpha must be a finite number, got NaN');
    expect(result.refusals['alpha -5']).toBe('PlanarMirrorError: planar-mirror: addMirror: alpha -5 must be from 0 to 1');
    expect(result.refusals['clipping bogus']).toMatch(/^PlanarMirrorError: .*addMirror: clipping "bogus" is not one of "oblique", "discard", "none"/);
    expect(result.refusals['plane text']).toBe('PlanarMirrorError: planar-mirror: addMirror: plane must be 4 numbers, got "1 0 0 4"');
    expect(result.refusals['alpha text']).toBe('PlanarMirrorError: planar-mirror: addMirror: alpha must be a finite number, got "0.3"');
    expect(result.refusals.null).toMatch(/^PlanarMirrorError: .*addMirror: mirror options must be an object.*got null/);
    expect(result.refusals.number).toMatch(/^PlanarMirrorError: .*got 5/);
    expect(result.refusals['set fresnel off']).toBe('PlanarMirrorError: planar-mirror: Mirror.set: fresnel must be true or false, got "off"');
    expect(result.refusals['set plane NaN']).toBe('PlanarMirrorError: planar-mirror: Mirror.set: plane[3] is NaN, not a finite number');
  });

  test('3: a set that throws changes nothing: the quad and the reflection stay together', async ({ page }) => {
    await mountElement(page, 'paused time="1" alpha="1"');
    const result = await page.evaluate(() => {
      const el = document.querySelector('planar-mirror')!;
      const handle = el.addMirror({ plane: [0, 0, 1, 4], size: [4, 4], center: [0, 2, -4], up: [0, 1, 0] });
      const snapshot = () => JSON.stringify([Array.from(handle.size), Array.from(handle.corners), Array.from(handle.reflection), Array.from(handle.plane)]);
      const before = snapshot();
      let message = '';
      try {
        handle.set({ plane: [1, 0, 0, 4], size: [-1, 1] });
      } catch (error) {
        message = (error as Error).message;
      }
      const unchanged = snapshot() === before;
      handle.set({ plane: [0, 0, 1, 5] });
      // Every corner lies on the new plane z = -5, and R maps z = -5 to itself: quad and R agree.
      const corners = Array.from(handle.corners);
      const onPlane = [2, 5, 8, 11].every((i) => Math.abs(corners[i] + 5) < 1e-5);
      const width = Math.hypot(corners[3] - corners[0], corners[4] - corners[1], corners[5] - corners[2]);
      return { message, unchanged, onPlane, width, reflectionZ: handle.reflection[14], size: Array.from(handle.size) };
    });
    expect(result.message).toMatch(/Mirror.set: size \[-1, 1\]: width -1 must be a positive number/);
    expect(result.unchanged).toBe(true);
    expect(result.size).toEqual([4, 4]);
    expect(result.onPlane).toBe(true);
    expect(result.width).toBeCloseTo(4, 5);
    expect(result.reflectionZ).toBeCloseTo(-10, 5);
  });

  test("4: removeMirror of a <mirror-surface> child's mirror is refused; the child keeps drawing", async ({ page }) => {
    await mountElement(page, 'paused time="1" plane="0 1 0 0"', '<mirror-surface plane="0 0 1 4" size="8 4" center="0 2 -4" up="0 1 0"></mirror-surface>');
    const result = await page.evaluate(() => {
      const el = document.querySelector('planar-mirror')!;
      const events: { type: string; message: string }[] = [];
      el.addEventListener('error', (e) => events.push((e as unknown as CustomEvent).detail));
      const warnings: string[] = [];
      console.warn = (...args: unknown[]) => warnings.push(args.map(String).join(' '));
      el.toDataURL();
      const passesBefore = el.stats!.reflectionPasses;
      const child = el.mirrors[1];
      el.removeMirror(child);
      el.removeMirror(el.mirrors[0]);
      el.toDataURL();
      return { passesBefore, passesAfter: el.stats!.reflectionPasses, stillThere: el.mirrors.includes(child), count: el.mirrors.length, events, warnings: warnings.length };
    });
    expect(result.stillThere).toBe(true);
    expect(result.count).toBe(2);
    expect(result.passesBefore).toBeGreaterThanOrEqual(2);
    expect(result.passesAfter, 'the child still reflects').toBe(result.passesBefore);
    expect(result.events.map((e) => e.type)).toEqual(['scene', 'scene']);
    expect(result.events[0].message).toMatch(/<mirror-surface> child's mirror: remove the child element instead/);
    expect(result.events[1].message).toMatch(/the element's own mirror/);
    expect(result.warnings).toBe(2);
  });

  test('5: drawFrames with a NaN, infinite or negative step or count is refused; the clock is kept', async ({ page }) => {
    await mountElement(page, 'paused time="1"');
    const result = await page.evaluate(() => {
      const el = document.querySelector('planar-mirror')!;
      const messages: string[] = [];
      for (const [count, step] of [[1, NaN], [1, Infinity], [1, -1], [NaN, 0.1], [-1, 0.1], [1e12, 0.1], [2.5, 0.1]]) {
        try {
          el.paused = false;
          el.drawFrames(count, step);
          messages.push('drawn');
        } catch (error) {
          messages.push(`${(error as Error).name}: ${(error as Error).message}`);
        }
      }
      el.paused = true;
      return { messages, time: el.time };
    });
    expect(result.time).toBe(1);
    expect(result.messages).toHaveLength(7);
    for (const m of result.messages) expect(m).toMatch(/^PlanarMirrorError: planar-mirror: drawFrames: (count|step) /);
    expect(countPixels(await readPixels(page), isWarm), "the teapot's gold").toBeGreaterThan(100);
  });

  test('6: a throwing update() is reported like a throwing draw(), once while it repeats; the loop keeps going', async ({ page }) => {
    await mountElement(page, 'time="1"');
    const result = await page.evaluate(async () => {
      const el = document.querySelector('planar-mirror')!;
      const events: { type: string; message: string }[] = [];
      el.addEventListener('error', (e) => events.push((e as unknown as CustomEvent).detail));
      let warnings = 0;
      console.warn = () => warnings++;
      const state = { updateMessage: 'update broke' as string | null, drawMessage: null as string | null, updates: 0, draws: 0 };
      el.scene.add({
        visible: true,
        castsShadow: false,
        getBoundingSphere: () => false,
        update() {
          state.updates++;
          if (state.updateMessage) throw new Error(state.updateMessage);
          return false;
        },
        draw(context) {
          if (context.pass === 'shadow') return;
          state.draws++;
          if (state.drawMessage) throw new Error(state.drawMessage);
        },
      });
      const wait = (ms: number) => new Promise((resolve) => setTimeout(resolve, ms));
      const t0 = el.time;
      await wait(600);
      const phase1 = { events: events.length, warnings, updates: state.updates, clock: el.time - t0 };
      state.updateMessage = 'update broke differently';
      await wait(300);
      const phase2 = events.length;
      state.updateMessage = null; // recovers
      await wait(200);
      state.updateMessage = 'update broke differently'; // the same failure again, after a recovery: news
      await wait(200);
      const phase3 = events.length;
      state.updateMessage = null;
      state.drawMessage = 'draw broke';
      const drawsBefore = state.draws;
      await wait(600);
      return { phase1, phase2, phase3, phase4: events.length, drawsDuring: state.draws - drawsBefore, types: events.map((e) => `${e.type}: ${e.message}`), warnings };
    });
    expect(result.phase1.events, 'one report for a failure repeated every frame').toBe(1);
    expect(result.phase1.warnings).toBe(1);
    expect(result.phase1.updates, 'the animation loop kept calling update').toBeGreaterThan(5);
    expect(result.phase1.clock, 'the clock kept running').toBeGreaterThan(0.2);
    expect(result.phase2, 'a different message is reported').toBe(2);
    expect(result.phase3, 'the same failure after a recovery is reported').toBe(3);
    expect(result.phase4).toBe(4);
    expect(result.drawsDuring, 'a throwing draw() does not stop the loop').toBeGreaterThan(5);
    expect(result.types).toEqual([
      'scene: update broke',
      'scene: update broke differently',
      'scene: update broke differently',
      'render: draw broke',
    ]);
    expect(result.warnings).toBe(4);
  });

  test('7: removing the element from inside update() or draw() during drawFrames leaks no GPU objects', async ({ page }) => {
    await mountElement(page, 'paused time="1" shadow-map-size="256"', '<mirror-surface plane="0 0 1 4" size="8 4" center="0 2 -4" up="0 1 0"></mirror-surface>');
    const result = await page.evaluate(() => {
      const el = document.querySelector('planar-mirror')!;
      const debug = () => window.planarMirrorDebug()!;
      el.remove();
      const baseline = debug().live;
      const out: Record<string, number> = { baseline };
      for (const where of ['update', 'draw'] as const) {
        document.body.append(el);
        el.toDataURL();
        let armed = true;
        const remover = {
          visible: true,
          castsShadow: false,
          getBoundingSphere: () => false,
          update: () => {
            if (where === 'update' && armed) {
              armed = false;
              el.remove();
            }
            return false;
          },
          // Removed in the main pass, before the teapot and the mirrors are drawn.
          draw: (context: { pass: string }) => {
            if (where === 'draw' && armed && context.pass !== 'shadow') {
              armed = false;
              el.remove();
            }
          },
        };
        // The teapot after the remover, so that it is drawn after the removal.
        const teapot = el.scene.objects[0];
        el.scene.remove(teapot);
        el.scene.add(remover);
        el.scene.add(teapot);
        el.paused = false;
        el.drawFrames(3);
        el.paused = true;
        out[where] = debug().live;
        out[`${where}Elements`] = debug().elements;
        el.scene.remove(remover);
      }
      out.glError = debug().gl.getError();
      return out;
    });
    expect(result.update, 'live GPU objects after a removal inside update()').toBe(result.baseline);
    expect(result.draw, 'live GPU objects after a removal inside draw()').toBe(result.baseline);
    expect(result.updateElements).toBe(0);
    expect(result.drawElements).toBe(0);
    expect(result.glError).toBe(0);
  });

  test('8: Mesh indices out of range, NaN normals and positions, bad opacity and zero scale are refused', async ({ page }) => {
    await mountElement(page, 'paused time="1"');
    const result = await page.evaluate(() => {
      const { Mesh, Box, PlanarMirrorError } = window.planarMirror;
      const positions = [0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0];
      const attempts: [string, () => unknown][] = [
        ['index 65538', () => new Mesh({ positions, indices: [0, 1, 65538] })],
        ['index 2^32+5', () => new Mesh({ positions, indices: [0, 1, 2 ** 32 + 5] })],
        ['index 1.5', () => new Mesh({ positions, indices: [0, 1, 1.5] })],
        ['NaN normal', () => new Mesh({ positions, indices: [0, 1, 2], normals: [0, 0, 1, 0, 0, 1, 0, NaN, 1, 0, 0, 1] })],
        ['NaN position option', () => new Box({ position: [0, NaN, 0] })],
        ['opacity 5', () => new Box({ opacity: 5 })],
        ['zero scale', () => new Box({ scale: [1, 0, 1] })],
        ['good', () => new Mesh({ positions, indices: [0, 1, 2, 0, 2, 3] })],
      ];
      const out: Record<string, string> = {};
      for (const [name, attempt] of attempts) {
        try {
          attempt();
          out[name] = 'accepted';
        } catch (error) {
          out[name] = `${error instanceof PlanarMirrorError ? 'PlanarMirrorError' : 'other'}: ${(error as Error).message}`;
        }
      }
      return out;
    });
    expect(result['index 65538']).toMatch(/^PlanarMirrorError: .*Mesh index 65538 at 2 is not a vertex.* 0 to 3/);
    expect(result['index 2^32+5']).toMatch(/^PlanarMirrorError: .*Mesh index 4294967301 at 2/);
    expect(result['index 1.5']).toMatch(/^PlanarMirrorError: .*Mesh index 1.5/);
    expect(result['NaN normal']).toMatch(/^PlanarMirrorError: .*normal of vertex 2 is \(0, NaN, 1\)/);
    expect(result['NaN position option']).toMatch(/^PlanarMirrorError: .*position\[1\] is NaN/);
    expect(result['opacity 5']).toMatch(/^PlanarMirrorError: .*opacity must be a number from 0 to 1, got 5/);
    expect(result['zero scale']).toMatch(/^PlanarMirrorError: .*scale\[1\] is 0/);
    expect(result.good).toBe('accepted');
  });

  test('8: an object position made NaN at run time is reported once; the frame is kept until it is fixed', async ({ page }) => {
    await mountElement(page, 'paused time="1"');
    const result = await page.evaluate(() => {
      const el = document.querySelector('planar-mirror')!;
      const { Box } = window.planarMirror;
      const events: string[] = [];
      el.addEventListener('error', (e) => events.push(`${(e as unknown as CustomEvent).detail.type}: ${(e as unknown as CustomEvent).detail.message}`));
      console.warn = () => {};
      const box = new Box({ position: [2, 0.5, 0], color: '#ff0000' });
      el.scene.add(box);
      box.position[1] = NaN;
      el.drawFrames(5);
      box.position[1] = 0.5;
      el.drawFrames(1);
      return { events, glError: window.planarMirrorDebug()!.gl.getError() };
    });
    expect(result.events).toEqual(['render: a scene object\'s position (2, NaN, 0), rotation (0, 0, 0) or scale (1, 1, 1) is not finite']);
    expect(result.glError).toBe(0);
    expect(countPixels(await readPixels(page), isWarm), "the teapot's gold").toBeGreaterThan(100);
  });
});
