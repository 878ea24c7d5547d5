import { expect, test, type Page } from '@playwright/test';
import { HEIGHT, mountElement, openBlankPage, pixelAt, readPixels, ScreenProjector, WIDTH, type Pixels } from './helpers/element-page';

// The glTF material extensions (#27) on the built-in shapes: a clear coat's second highlight, a
// sheen's grazing light, IOR 1 without a dielectric highlight, and transmission through a slab
// (refracted by its thickness, tinted by its volume) in the view and in the floor mirror; the
// loader's refusal of an unread required extension and its one problem for unread used ones.

const lum = ([r, g, b]: [number, number, number]) => 0.2126 * r + 0.7152 * g + 0.0722 * b;

/** The luminance of each pixel at a distance from (cx, cy) between r0 and r1. */
function ring(p: Pixels, cx: number, cy: number, r0: number, r1: number): number[] {
  const values: number[] = [];
  for (let y = 0; y < p.height; y++) {
    for (let x = 0; x < p.width; x++) {
      const d = Math.hypot(x + 0.5 - cx, y + 0.5 - cy);
      if (d >= r0 && d <= r1) values.push(lum(pixelAt(p, x, y)));
    }
  }
  return values;
}
const mean = (values: number[]) => values.reduce((a, b) => a + b, 0) / values.length;

/**
 * Two spheres of radius 0.9 at x = -1 (`left`'s material) and x = 1 (`right`'s), seen from 4
 * units: the luminance of each one's disc (shrunk a little: perspective makes them ovals).
 */
async function spheres(page: Page, attributes: string, left: Record<string, unknown>, right: Record<string, unknown>): Promise<{ pixels: Pixels; centres: [number, number][]; radius: number }> {
  await mountElement(page, `paused preset="none" plane="0 1 0 5" disable-shadows camera-orbit="0 0 4" camera-target="0 0 0" ${attributes}`);
  await page.evaluate(([left, right]) => {
    const { Sphere } = window.planarMirror;
    const scene = document.querySelector('planar-mirror')!.scene;
    scene.add(new Sphere({ radius: 0.9, segments: 48, position: [-1, 0, 0], ...left }));
    scene.add(new Sphere({ radius: 0.9, segments: 48, position: [1, 0, 0], ...right }));
  }, [left, right] as const);
  const projector = new ScreenProjector([0, 0, 4], [0, 0, 0]);
  const centres = [projector.project([-1, 0, 0]), projector.project([1, 0, 0])];
  // 0.9 units at 4 under a 45° field of view, less 10% for the ovals' narrow side.
  const radius = ((0.9 / (4 * Math.tan(Math.PI / 8))) * HEIGHT * 0.5) * 0.9;
  return { pixels: await readPixels(page), centres, radius };
}
const SUN_ONLY = 'environment-intensity="0" sun-direction="0.3 0.4 1" sun-intensity="6"';

test('a clear coat adds a second, sharper highlight over a rough base; a sheen brightens cloth at grazing angles; IOR 1 removes the dielectric highlight', async ({ page }) => {
  const problems = await openBlankPage(page);
  const base = { color: '#a01010', roughness: 0.8 };
  let shot = await spheres(page, SUN_ONLY, { ...base, clearcoat: 1, clearcoatRoughness: 0.05 }, base);
  const disc = (i: number, r0 = 0, r1 = 1) => ring(shot.pixels, shot.centres[i][0], shot.centres[i][1], shot.radius * r0, shot.radius * r1);
  const coated = disc(0);
  const plain = disc(1);
  const plainPeak = Math.max(...plain);
  const coatPeak = Math.max(...coated);
  const sharp = coated.filter((v) => v > plainPeak + 40).length;
  expect(coatPeak, `brightest pixel: coated ${coatPeak.toFixed(0)}, plain ${plainPeak.toFixed(0)}`).toBeGreaterThan(plainPeak + 80);
  // Sharp: a few pixels, not a broad lobe (each disc has about 2,800).
  expect(sharp, "pixels of the coat's highlight").toBeGreaterThan(2);
  expect(sharp).toBeLessThan(60);
  // Away from the highlight the coat takes a little from the base (its Fresnel): not brighter.
  expect(mean(coated.filter((v) => v < plainPeak))).toBeLessThan(mean(plain) * 1.1);

  const cloth = { color: '#303060', roughness: 1 };
  shot = await spheres(page, '', { ...cloth, sheenColor: '#ffffff', sheenRoughness: 0.4 }, cloth);
  const rimOverCentre = (i: number) => mean(disc(i, 0.8, 1)) / mean(disc(i, 0, 0.3));
  const velvet = rimOverCentre(0);
  const matte = rimOverCentre(1);
  expect(velvet, `rim / centre luminance: sheen ${velvet.toFixed(2)}, plain ${matte.toFixed(2)}`).toBeGreaterThan(matte * 1.4);

  const dark = { color: '#202020', roughness: 0.2 };
  shot = await spheres(page, SUN_ONLY, { ...dark, ior: 1 }, dark);
  const none = Math.max(...disc(0));
  const highlight = Math.max(...disc(1));
  expect(highlight, 'the dielectric highlight at IOR 1.5').toBeGreaterThan(150);
  expect(none, 'at IOR 1 (F0 = 0): only the dark diffuse').toBeLessThan(60);
  expect(problems).toEqual([]);
});

// A yellow and blue striped wall behind a slab standing on the floor mirror (alpha 0.2): a unit
// box scaled to 1.6 x 1.2 x 0.3, so its thickness is in its own units, times the model's scale.
const ORBIT: [number, number, number] = [0, 10, 5];
const TARGET: [number, number, number] = [0, 0.8, 0];
async function slab(page: Page, glass: Record<string, unknown>): Promise<Pixels> {
  await mountElement(page, `paused preset="none" alpha="0.2" disable-shadows camera-orbit="${ORBIT.join(' ')}" camera-target="${TARGET.join(' ')}"`);
  await page.evaluate((glass) => {
    const { Box } = window.planarMirror;
    const scene = document.querySelector('planar-mirror')!.scene;
    for (let i = 0; i < 7; i++) scene.add(new Box({ width: 0.4, height: 2, depth: 0.08, position: [-1.2 + i * 0.4, 1, -1.5], color: i % 2 ? '#2040ff' : '#ffe020', roughness: 1 }));
    scene.add(new Box({ scale: [1.6, 1.2, 0.3], position: [0, 0.8, 0], color: '#ffffff', roughness: 0, ...glass }));
  }, glass);
  return readPixels(page);
}

test('a transmissive slab shows the stripes behind it, shifted by its thickness, tinted by its volume, and its image in the floor mirror does the same', async ({ page }) => {
  const problems = await openBlankPage(page);
  const projector = new ScreenProjector(ORBIT, TARGET);
  // The middle of the slab's face, and of its mirror image (below the floor, y < 0).
  const face = (x: number, y: number) => projector.insidePolygon([[-0.5, 0.45, 0.15], [0.5, 0.45, 0.15], [0.5, 1.15, 0.15], [-0.5, 1.15, 0.15]], x + 0.5, y + 0.5);
  const image = (x: number, y: number) => projector.insidePolygon([[-0.5, -0.35, 0.15], [0.5, -0.35, 0.15], [0.5, -0.75, 0.15], [-0.5, -0.75, 0.15]], x + 0.5, y + 0.5);
  const stats = (p: Pixels, where: (x: number, y: number) => boolean) => {
    let n = 0, yellow = 0, blue = 0, r = 0, b = 0;
    for (let y = 0; y < p.height; y++) {
      for (let x = 0; x < p.width; x++) {
        if (!where(x, y)) continue;
        const [pr, pg, pb] = pixelAt(p, x, y);
        n++;
        r += pr;
        b += pb;
        if (pr > 120 && pg > 100 && pb < pr * 0.6) yellow++;
        if (pb > 100 && pr < pb * 0.6) blue++;
      }
    }
    return { n, yellow: yellow / n, blue: blue / n, red: r / n, bluish: b / n };
  };
  const opaque = await slab(page, { roughness: 1 });
  const clear = await slab(page, { transmission: 1, thickness: 0.3 });
  for (const [name, where] of [['view', face], ['mirror', image]] as const) {
    const o = stats(opaque, where);
    const t = stats(clear, where);
    expect(o.n, `${name}: pixels in the region`).toBeGreaterThan(150);
    expect(o.yellow + o.blue, `${name}: stripes through the opaque slab`).toBeLessThan(0.02);
    expect(t.yellow, `${name}: yellow stripe pixels through the glass`).toBeGreaterThan(0.2);
    expect(t.blue, `${name}: blue stripe pixels through the glass`).toBeGreaterThan(0.2);
  }
  // Thickness refracts: turned 0.6 rad about y, a 1-unit-thick slab shows the stripes shifted
  // against the same slab as a thin wall (the geometry is the same: only the refraction differs).
  const turnedThin = await slab(page, { transmission: 1, rotation: [0, 0.6, 0] });
  const turnedThick = await slab(page, { transmission: 1, thickness: 1, rotation: [0, 0.6, 0] });
  let shifted = 0, outside = 0, area = 0;
  for (let y = 0; y < HEIGHT; y++) {
    for (let x = 0; x < WIDTH; x++) {
      const a = pixelAt(turnedThin, x, y);
      const b = pixelAt(turnedThick, x, y);
      const differs = Math.max(Math.abs(a[0] - b[0]), Math.abs(a[1] - b[1]), Math.abs(a[2] - b[2])) > 40;
      if (face(x, y)) {
        area++;
        if (differs) shifted++;
      } else if (differs && !image(x, y) && (x < WIDTH * 0.2 || x > WIDTH * 0.8)) outside++;
    }
  }
  expect(shifted / area, 'share of the face whose stripes moved').toBeGreaterThan(0.5);
  expect(outside, 'changed pixels at the sides, away from the slab').toBe(0);
  // A blue-tinted volume: red is absorbed, blue passes, in the view and in the mirror alike.
  const tinted = await slab(page, { transmission: 1, thickness: 0.3, attenuationColor: '#4080ff', attenuationDistance: 0.3 });
  for (const [name, where] of [['view', face], ['mirror', image]] as const) {
    const c = stats(clear, where);
    const t = stats(tinted, where);
    expect(t.red / c.red, `${name}: red through the tinted glass / the clear one`).toBeLessThan(0.75);
    expect(t.bluish / c.bluish, `${name}: blue through the tinted glass / the clear one`).toBeGreaterThan(0.85);
  }
  expect(problems).toEqual([]);
});

test('a model requiring an unread extension gets a model error naming it; unread used ones are named once and the model drawn', async ({ page }) => {
  const problems = await openBlankPage(page);
  const result = await page.evaluate(async () => {
    document.body.innerHTML = '<planar-mirror style="width:160px;height:120px" paused></planar-mirror>';
    const element = document.querySelector('planar-mirror')!;
    const errors: { type: string; message: string }[] = [];
    element.addEventListener('error', (event) => errors.push({ type: event.detail.type, message: event.detail.message }));
    await new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
    element.setAttribute('src', '/tests/fixtures/gltf/required-anisotropy.gltf');
    await new Promise((resolve) => element.addEventListener('error', resolve, { once: true }));
    const refused = errors.splice(0);
    element.setAttribute('src', '/tests/fixtures/gltf/unread-extensions.gltf');
    await new Promise((resolve) => element.addEventListener('load', resolve, { once: true }));
    return { refused, unread: errors };
  });
  expect(result.refused.map((e) => e.type)).toEqual(['model']);
  expect(result.refused[0].message).toMatch(/requires the extension "KHR_materials_anisotropy", which is not supported/);
  expect(result.unread.map((e) => e.type)).toEqual(['model']);
  expect(result.unread[0].message).toMatch(/uses KHR_materials_anisotropy, KHR_materials_iridescence, which are not read: drawn without them/);
  expect(problems.filter((problem) => !problem.startsWith('console.error'))).toEqual([]);
});
