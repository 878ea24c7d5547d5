import { expect, test, type Page } from '@playwright/test';
import {
  addShape,
  countPixels,
  isRed,
  isWarm,
  mountElement,
  openBlankPage,
  pixelAt,
  readPixels,
  ScreenProjector,
  setAttributes,
} from './helpers/element-page';

// Several mirrors, walls, recursion, custom scene objects and OBJ files.

async function stats(page: Page) {
  return page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    element.toDataURL();
    return element.stats!;
  });
}

test.describe('mirrors', () => {
  let problems: string[] = [];
  test.beforeEach(async ({ page }) => {
    problems = await openBlankPage(page);
  });
  test.afterEach(() => expect(problems).toEqual([]));

  test('a wall mirror reflects the teapot, and not what stands behind the wall', async ({ page }) => {
    // The element's own mirror becomes a wall at x = 3 facing -x; the camera looks at it from -x.
    const orbit: [number, number, number] = [235, 10, 8];
    const projector = new ScreenProjector(orbit);
    const wall = [[3, -2, 4], [3, -2, -4], [3, 2, -4], [3, 2, 4]] as const;
    const inWall = (x: number, y: number) => projector.insidePolygon(wall, x, y, -1.5);
    await mountElement(page, `paused time="1" plane="-1 0 0 3" size="8 4" alpha="1" disable-shadows camera-orbit="${orbit.join(' ')}"`);
    const opaque = await readPixels(page);
    await setAttributes(page, { alpha: '0' });
    const mirror = await readPixels(page);
    const reflected = countPixels(mirror, isWarm, (x, y) => inWall(x, y) && !isWarm(pixelAt(opaque, x, y)));
    expect(reflected, 'teapot pixels reflected in the wall').toBeGreaterThan(60);

    // A red box behind the wall (x = 4.5) is cut by the oblique plane, and shows without it.
    await addShape(page, 'Box', { position: [4.5, 0.5, 0], color: '#ff0000' });
    const behind = countPixels(await readPixels(page), isRed, inWall);
    await setAttributes(page, { clipping: 'none' });
    const unclipped = countPixels(await readPixels(page), isRed, inWall);
    expect(behind, 'red pixels in the wall with oblique clipping').toBe(0);
    expect(unclipped, 'red pixels in the wall without clipping').toBeGreaterThan(30);
  });

  test('two facing mirrors: recursion 1 shows one image, recursion 3 three nested ones', async ({ page }) => {
    // Walls at x = +1 (the element's mirror) and x = -1 (a child); a red sphere at (0, 0, 0.9).
    // The camera at (-0.9, 0, 0) looks along +x. Images: x = 2, 4 (via the far wall), 6, 8...
    const orbit: [number, number, number] = [270, 0, 0.9];
    const target: [number, number, number] = [0, 0, 0];
    const projector = new ScreenProjector(orbit, target);
    const z = 0.9;
    const radius = 0.2;
    const centers = [2, 4, 6, 8].map((x) => projector.project([x, 0, z]));
    // Probe the outer half of each image, away from the next (smaller) one; the fourth,
    // which must be absent, on its inner half, away from the third.
    const probes = [2, 4, 6, 8].map((x, i) => projector.project([x, 0, z + (i < 3 ? 0.6 : -0.6) * radius]));
    await mountElement(
      page,
      `paused preset="none" plane="-1 0 0 1" size="8 4" alpha="0.1" disable-shadows camera-target="0 0 0" camera-orbit="${orbit.join(' ')}" recursion="1"`,
      '<mirror-surface plane="1 0 0 1" size="8 4" alpha="0.1"></mirror-surface>',
    );
    await addShape(page, 'Sphere', { position: [0, 0, 0.9], radius: 0.2, color: '#ff0000' });
    const redAt = (pixels: Awaited<ReturnType<typeof readPixels>>) => probes.map(([x, y]) => isRed(pixelAt(pixels, x, y)));
    const one = redAt(await readPixels(page));
    await setAttributes(page, { recursion: '3' });
    const three = redAt(await readPixels(page));
    const passes = (await stats(page)).reflectionPasses;
    expect(centers[0][0]).toBeGreaterThan(centers[3][0]);
    expect(one, 'images at recursion 1').toEqual([true, false, false, false]);
    expect(three, 'images at recursion 3').toEqual([true, true, true, false]);
    // Level 1 sees the far wall, which sees the near wall: one pass per level.
    expect(passes).toBe(3);
  });

  test('a room of mirrors: the floor and two walls each show their reflection', async ({ page }) => {
    const orbit: [number, number, number] = [30, 20, 12];
    const projector = new ScreenProjector(orbit);
    await mountElement(
      page,
      `paused preset="none" alpha="0" disable-shadows camera-orbit="${orbit.join(' ')}"`,
      '<mirror-surface plane="1 0 0 4" size="8 4" up="0 1 0" alpha="0"></mirror-surface>' +
        '<mirror-surface plane="0 0 1 4" size="8 4" up="0 1 0" alpha="0"></mirror-surface>',
    );
    await addShape(page, 'Sphere', { position: [-2, 1, -2], radius: 0.6, color: '#ff0000' });
    const pixels = await readPixels(page);
    const images: Record<string, [number, number, number]> = {
      real: [-2, 1, -2],
      floor: [-2, -1, -2],
      'wall x = -4': [-6, 1, -2],
      'wall z = -4': [-2, 1, -6],
    };
    for (const [name, point] of Object.entries(images)) {
      const [x, y] = projector.project(point);
      expect(isRed(pixelAt(pixels, x, y)), `${name} at ${x.toFixed(0)}, ${y.toFixed(0)}: ${pixelAt(pixels, x, y)}`).toBe(true);
    }
    expect((await stats(page)).reflectionPasses).toBe(3);
  });

  test('mirror-surface children update the scene live', async ({ page }) => {
    await mountElement(page, 'paused camera-orbit="30 25 12"');
    expect((await stats(page)).reflectionPasses).toBe(1);
    await page.evaluate(() => {
      const child = document.createElement('mirror-surface');
      child.setAttribute('plane', '0 0 1 4');
      child.setAttribute('size', '8 4');
      document.querySelector('planar-mirror')!.append(child);
    });
    await page.waitForTimeout(50);
    expect((await stats(page)).reflectionPasses).toBe(2);
    // Turned to face away (-z, the camera is at +z): it costs no reflection pass.
    await page.evaluate(() => document.querySelector('mirror-surface')!.setAttribute('plane', '0 0 -1 -4'));
    const away = await stats(page);
    expect(away.reflectionPasses).toBe(1);
    // Examined and skipped twice: in the main view and in the floor's reflection.
    expect(away.mirrorsCulled).toBe(2);
    await page.evaluate(() => document.querySelector('mirror-surface')!.remove());
    await page.waitForTimeout(50);
    const removed = await stats(page);
    expect(removed.reflectionPasses).toBe(1);
    expect(removed.mirrorsCulled).toBe(0);
  });

  test('a mirror facing away or off screen costs no reflected pass', async ({ page }) => {
    await mountElement(page, 'paused');
    const facing = await stats(page);
    await setAttributes(page, { plane: '0 -1 0 0' });
    const away = await stats(page);
    expect(facing.reflectionPasses).toBe(1);
    expect(away.reflectionPasses).toBe(0);
    expect(away.drawCalls).toBeLessThan(facing.drawCalls);
    await setAttributes(page, { plane: '0 1 0 0' });
    const handle = await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      const mirror = element.addMirror({ plane: [1, 0, 0, 60], size: [4, 4] });
      element.toDataURL();
      const offScreen = { ...element.stats! };
      element.removeMirror(mirror);
      return { offScreen, count: element.mirrors.length };
    });
    expect(handle.offScreen.reflectionPasses).toBe(1);
    expect(handle.offScreen.mirrorsCulled).toBe(2);
    expect(handle.count).toBe(1);
  });

  test('a custom SceneObject is drawn in the main view and in its reflection', async ({ page }) => {
    await mountElement(page, 'paused preset="none" alpha="0" disable-shadows camera-orbit="0 30 8"');
    await page.evaluate(() => {
      // A flat green triangle with its own program: it only uses what the DrawContext gives it
      // (raw gl and the pass matrices), with no access to the renderer's state cache.
      const vertex = `#version 300 es
        layout(location = 0) in vec3 position;
        uniform mat4 uViewProjection; uniform mat4 uReflection;
        void main() { gl_Position = uViewProjection * uReflection * vec4(position, 1.0); }`;
      const fragment = `#version 300 es
        precision mediump float; out vec4 color;
        void main() { color = vec4(0.0, 1.0, 0.0, 1.0); }`;
      let program: WebGLProgram | null = null;
      let vao: WebGLVertexArrayObject | null = null;
      const object = {
        visible: true,
        castsShadow: false,
        getBoundingSphere: () => false,
        draw(context: import('../../src/index').DrawContext) {
          if (context.pass !== 'color') return;
          const gl = context.gl;
          if (!program) {
            program = gl.createProgram()!;
            for (const [type, source] of [[gl.VERTEX_SHADER, vertex], [gl.FRAGMENT_SHADER, fragment]] as const) {
              const shader = gl.createShader(type)!;
              gl.shaderSource(shader, source);
              gl.compileShader(shader);
              gl.attachShader(program, shader);
            }
            gl.linkProgram(program);
            vao = gl.createVertexArray();
            gl.bindVertexArray(vao);
            const buffer = gl.createBuffer();
            gl.bindBuffer(gl.ARRAY_BUFFER, buffer);
            gl.bufferData(gl.ARRAY_BUFFER, new Float32Array([-1, 0.5, 0, 1, 0.5, 0, 0, 2, 0]), gl.STATIC_DRAW);
            gl.enableVertexAttribArray(0);
            gl.vertexAttribPointer(0, 3, gl.FLOAT, false, 0, 0);
          }
          gl.useProgram(program);
          gl.bindVertexArray(vao);
          gl.uniformMatrix4fv(gl.getUniformLocation(program, 'uViewProjection'), false, context.viewProjection);
          gl.uniformMatrix4fv(gl.getUniformLocation(program, 'uReflection'), false, context.reflection);
          gl.drawArrays(gl.TRIANGLES, 0, 3);
        },
      };
      document.querySelector('planar-mirror')!.scene.add(object);
    });
    const projector = new ScreenProjector([0, 30, 8]);
    const [mx, my] = projector.project([0, 1, 0]);
    const [rx, ry] = projector.project([0, -1, 0]);
    const pixels = await readPixels(page);
    const isGreen = ([r, g, b]: [number, number, number]) => g > 150 && r < 90 && b < 90;
    expect(isGreen(pixelAt(pixels, mx, my)), `main view pixel ${pixelAt(pixels, mx, my)}`).toBe(true);
    expect(isGreen(pixelAt(pixels, rx, ry)), `reflected pixel ${pixelAt(pixels, rx, ry)}`).toBe(true);
  });

  test('an OBJ file from public/ loads and is reflected', async ({ page }) => {
    await mountElement(page, 'paused preset="none" alpha="0" disable-shadows camera-orbit="0 30 8"');
    const loaded = await page.evaluate(async () => {
      const { loadOBJ } = window.planarMirror;
      const model = await loadOBJ('/models/pyramid.obj', { position: [0, 0.5, 0], color: '#ff0000' });
      document.querySelector('planar-mirror')!.scene.add(model);
      let failure = '';
      await loadOBJ('/models/missing.obj').catch((error: Error) => (failure = error.message));
      return { failure };
    });
    expect(loaded.failure).toMatch(/missing\.obj.*(404|HTML)/);
    const projector = new ScreenProjector([0, 30, 8]);
    const pixels = await readPixels(page);
    const [x, y] = projector.project([0, 0.6, 0]);
    const [rx, ry] = projector.project([0, -0.6, 0]);
    expect(isRed(pixelAt(pixels, x, y)), `model pixel ${pixelAt(pixels, x, y)}`).toBe(true);
    expect(isRed(pixelAt(pixels, rx, ry)), `reflected model pixel ${pixelAt(pixels, rx, ry)}`).toBe(true);
  });
});
