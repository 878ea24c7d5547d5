import { expect, test } from '@playwright/test';
import { mountElement, openBlankPage, readPixels, type Pixels } from './helpers/element-page';

// Mirror surfaces are drawn by the surface program (src/programs/surface-program.ts) where it
// applies, in place of the lit program, for speed: the two must draw the same pixels. The same
// frame is drawn twice, once as shipped and once with the surface program's draw routed to the
// lit program, and compared: a floor and two walls at recursion 3 (surfaces in reflected levels,
// winding flipped), the teapot's shadow on the floor, a fresnel wall and a nearly opaque one.

test('mirror surfaces: the surface program draws what the lit program draws', async ({ page }) => {
  const problems = await openBlankPage(page);
  await mountElement(
    page,
    'paused time="1" recursion="3" camera-orbit="35 25 11"',
    '<mirror-surface plane="1 0 0 4" size="8 4" up="0 1 0" alpha="0.3" fresnel></mirror-surface>' +
      '<mirror-surface plane="0 0 1 4" size="8 4" up="0 1 0" alpha="0.7"></mirror-surface>',
  );
  await page.evaluate(async () => {
    const { SurfaceProgram } = await import('/src/programs/surface-program.ts' as string);
    const { LitProgram } = await import('/src/programs/lit-program.ts' as string);
    const proto = SurfaceProgram.prototype;
    const original = proto.draw;
    const calls = { surface: 0, lit: 0 };
    const identity = new Float32Array([1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
    const w = window as unknown as Record<string, unknown>;
    w.surfaceCalls = calls;
    w.useLit = (on: boolean) => {
      proto.draw = on
        ? function (this: { device: { cache: { shared(type: unknown): never } } }, mesh: { draw(): void }, pass: unknown, _plane: unknown, material: unknown, opacity: number, fresnel: boolean) {
            calls.lit++;
            // What Renderer.drawSurface does where the surface program does not apply.
            const lit = this.device.cache.shared(LitProgram) as { bindPass(p: unknown): void; setDraw(m: unknown, mat: unknown, s: string, maps: null, colors: boolean, opacity: number): void };
            lit.bindPass(pass);
            lit.setDraw(identity, material, fresnel ? 'fresnel' : 'film', null, false, opacity);
            mesh.draw();
          }
        : function (this: unknown, ...args: unknown[]) {
            calls.surface++;
            return original.apply(this, args);
          };
    };
    (w.useLit as (on: boolean) => void)(false);
  });
  const surface = await readPixels(page);
  await page.evaluate(() => (window as unknown as { useLit(on: boolean): void }).useLit(true));
  const lit = await readPixels(page);
  const calls = await page.evaluate(() => (window as unknown as { surfaceCalls: { surface: number; lit: number } }).surfaceCalls);
  // Three mirrors in view, and their images in one another: many surfaces each way.
  expect(calls.surface, 'surface draws by the surface program').toBeGreaterThanOrEqual(6);
  expect(calls.lit, 'the same draws by the lit program').toBe(calls.surface);
  const { max, over } = compare(surface, lit);
  expect(max, 'largest channel difference (8-bit)').toBeLessThanOrEqual(2);
  expect(over, 'pixels off by more than 1').toBeLessThanOrEqual(surface.width * surface.height * 0.001);
  // Not a flat frame compared with itself: the teapot, its images and the shaded walls.
  expect(distinctColors(surface), 'distinct colours in the frame').toBeGreaterThan(300);
  expect(await page.evaluate(() => window.planarMirrorDebug()!.gl.getError())).toBe(0);
  expect(problems).toEqual([]);
});

function compare(a: Pixels, b: Pixels): { max: number; over: number } {
  let max = 0;
  let over = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    let d = 0;
    for (let c = 0; c < 3; c++) d = Math.max(d, Math.abs(a.data[i + c] - b.data[i + c]));
    max = Math.max(max, d);
    if (d > 1) over++;
  }
  return { max, over };
}

function distinctColors(p: Pixels): number {
  const seen = new Set<number>();
  for (let i = 0; i < p.data.length; i += 4) seen.add((p.data[i] << 16) | (p.data[i + 1] << 8) | p.data[i + 2]);
  return seen.size;
}
