import { expect, test, type Page } from '@playwright/test';
import {
  addShape,
  countPixels,
  frameStats,
  isRed,
  isWarm,
  luminance,
  mountElement,
  openBlankPage,
  pixelAt,
  readPixels,
  ScreenProjector,
  setAttributes,
  type Pixels,
} from './helpers/element-page';
import { openPlayground } from './helpers/playground-page';

// Mirrors of any outline (shape="ellipse" / "polygon", a script mesh) and a stage without its
// own mirror (plane="none"). Each reflection must stop at the outline, not at its bounding
// rectangle, which culling and scissoring still use.

type Point3 = readonly [number, number, number];

/** Screen-space outline tests for any simple polygon (the helper's insidePolygon is for convex ones). */
class ProjectedOutline {
  private readonly points: [number, number][];

  constructor(projector: ScreenProjector, corners: readonly Point3[]) {
    this.points = corners.map((c) => projector.project(c));
  }

  /** Distance in pixels from (x, y) to the outline, negative inside. */
  signedDistance(x: number, y: number): number {
    let inside = false;
    let nearest = Infinity;
    const p = this.points;
    for (let i = 0, j = p.length - 1; i < p.length; j = i++) {
      const [xi, yi] = p[i];
      const [xj, yj] = p[j];
      if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
      const dx = xj - xi;
      const dy = yj - yi;
      const t = Math.max(0, Math.min(1, ((x - xi) * dx + (y - yi) * dy) / (dx * dx + dy * dy)));
      nearest = Math.min(nearest, Math.hypot(x - xi - t * dx, y - yi - t * dy));
    }
    return inside ? -nearest : nearest;
  }

  /** Inside by more than `margin` pixels. */
  inside(x: number, y: number, margin = 1.5): boolean {
    return this.signedDistance(x, y) < -margin;
  }

  /** Outside by more than `margin` pixels. */
  outside(x: number, y: number, margin = 1.5): boolean {
    return this.signedDistance(x, y) > margin;
  }
}

/** `count` points of the ellipse about `center` with semi-axes `a` along `right`, `b` along `up`. */
function ellipsePoints(center: Point3, right: Point3, up: Point3, a: number, b: number, count = 128): Point3[] {
  const out: Point3[] = [];
  for (let i = 0; i < count; i++) {
    const t = (2 * Math.PI * i) / count;
    const [c, s] = [a * Math.cos(t), b * Math.sin(t)];
    out.push([center[0] + c * right[0] + s * up[0], center[1] + c * right[1] + s * up[1], center[2] + c * right[2] + s * up[2]]);
  }
  return out;
}

/** Points in the mirror frame (x right, y up) placed about `center`. */
function framePoints(center: Point3, right: Point3, up: Point3, xy: readonly (readonly [number, number])[]): Point3[] {
  return xy.map(([x, y]) => [center[0] + x * right[0] + y * up[0], center[1] + x * right[1] + y * up[1], center[2] + x * right[2] + y * up[2]] as const);
}

const isBackground = (rgb: [number, number, number]) => luminance(rgb) < 36;

/**
 * Expects the red reflection exactly inside `outline` (past a 1.5 px margin) and the background
 * between it and its bounding rectangle `bounds`; returns how many pixels lie between.
 */
function expectRedOnlyInside(pixels: Pixels, outline: ProjectedOutline, bounds: ProjectedOutline, least: { inside: number; between: number }, name: string): number {
  const inside = (x: number, y: number) => outline.inside(x, y);
  const between = (x: number, y: number) => bounds.inside(x, y) && outline.outside(x, y);
  const insideCount = countPixels(pixels, () => true, inside);
  const betweenCount = countPixels(pixels, () => true, between);
  expect(insideCount, `pixels well inside the ${name}`).toBeGreaterThan(least.inside);
  expect(betweenCount, `pixels between the ${name} and its bounding rectangle`).toBeGreaterThan(least.between);
  expect(countPixels(pixels, isRed, inside), `red pixels inside the ${name}`).toBe(insideCount);
  expect(countPixels(pixels, isRed, between), `red pixels outside the ${name}, inside its bounds`).toBe(0);
  expect(countPixels(pixels, isBackground, between), `background pixels outside the ${name}, inside its bounds`).toBe(betweenCount);
  return betweenCount;
}

async function screenshot(page: Page, name: string): Promise<void> {
  await page.locator('planar-mirror').screenshot({ path: `/tmp/mirror-shapes-${name}.png` });
}

// The wall x = 3 faces -x (up +Y, right = up × n = +Z); the camera at (-6, 1, 0) looks at it
// along +x. A red slab behind the camera (x = -10) fills every reflection the wall can show,
// and nothing stands behind the wall: outside its outline the frame is the background.
const WALL_ORBIT: [number, number, number] = [270, 0, 6];
const WALL_TARGET: [number, number, number] = [0, 1, 0];
const WALL_CENTER: Point3 = [3, 1, 0];
const RIGHT: Point3 = [0, 0, 1];
const UP: Point3 = [0, 1, 0];
const WALL = `paused preset="none" plane="-1 0 0 3" center="3 1 0" size="4 3" alpha="0" disable-shadows camera-target="0 1 0" camera-orbit="${WALL_ORBIT.join(' ')}"`;

async function addRedSlab(page: Page): Promise<void> {
  await addShape(page, 'Box', { position: [-10, 1, 0], scale: [1, 30, 30], color: '#ff0000' });
}

test.describe('mirror shapes', () => {
  let problems: string[] = [];
  test.beforeEach(async ({ page }) => {
    problems = await openBlankPage(page);
  });
  test.afterEach(() => expect(problems).toEqual([]));

  test('a round mirror shows the red reflection only inside its ellipse; its bounding corners show what is behind it', async ({ page }) => {
    const projector = new ScreenProjector(WALL_ORBIT, WALL_TARGET);
    const ellipse = new ProjectedOutline(projector, ellipsePoints(WALL_CENTER, RIGHT, UP, 2, 1.5));
    const box = new ProjectedOutline(projector, framePoints(WALL_CENTER, RIGHT, UP, [[-2, -1.5], [2, -1.5], [2, 1.5], [-2, 1.5]]));
    await mountElement(page, `${WALL} shape="ellipse"`);
    await addRedSlab(page);
    const round = await readPixels(page);
    await screenshot(page, 'ellipse');
    const cornerPixels = expectRedOnlyInside(round, ellipse, box, { inside: 1500, between: 200 }, 'ellipse');
    expect((await frameStats(page)).reflectionPasses).toBe(1);
    // Clipped in the shader instead of by the oblique near plane: the same outline.
    await setAttributes(page, { clipping: 'discard' });
    expect(expectRedOnlyInside(await readPixels(page), ellipse, box, { inside: 1500, between: 200 }, 'ellipse (discard)')).toBe(cornerPixels);

    // The same wall as a rectangle reflects red into the corners too: what the ellipse removed.
    await setAttributes(page, { shape: 'rectangle' });
    const square = await readPixels(page);
    const inCorners = (x: number, y: number) => box.inside(x, y) && ellipse.outside(x, y);
    expect(countPixels(square, isRed, inCorners), 'red corner pixels of the rectangle').toBe(cornerPixels);
  });

  test('a polygon mirror (a five-pointed star, concave) stops its reflection at its edges', async ({ page }) => {
    const star: [number, number][] = [];
    for (let i = 0; i < 10; i++) {
      const r = i % 2 === 0 ? 1.5 : 0.6;
      const angle = Math.PI / 2 + (Math.PI * i) / 5;
      star.push([r * Math.cos(angle), r * Math.sin(angle)]);
    }
    const projector = new ScreenProjector(WALL_ORBIT, WALL_TARGET);
    const outline = new ProjectedOutline(projector, framePoints(WALL_CENTER, RIGHT, UP, star));
    const xs = star.map(([x]) => x);
    const ys = star.map(([, y]) => y);
    const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
    const bounds = new ProjectedOutline(projector, framePoints(WALL_CENTER, RIGHT, UP, [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]));
    await mountElement(page, `${WALL} shape="polygon" points="${star.map(([x, y]) => `${x} ${y}`).join(', ')}"`);
    await addRedSlab(page);
    const pixels = await readPixels(page);
    await screenshot(page, 'star');
    expectRedOnlyInside(pixels, outline, bounds, { inside: 250, between: 250 }, 'star');
  });

  test('a script mesh mirror (a flat hexagon) reflects inside the hexagon only; a bent one is refused with its tolerance', async ({ page }) => {
    const hexagon: Point3[] = [];
    for (let i = 0; i < 6; i++) hexagon.push([3, 1 + 1.4 * Math.sin((Math.PI * i) / 3), 1.4 * Math.cos((Math.PI * i) / 3)]);
    const projector = new ScreenProjector(WALL_ORBIT, WALL_TARGET);
    const outline = new ProjectedOutline(projector, hexagon);
    const bounds = new ProjectedOutline(projector, framePoints(WALL_CENTER, RIGHT, UP, [[-1.4, -1.22], [1.4, -1.22], [1.4, 1.22], [-1.4, 1.22]]));
    await mountElement(page, `${WALL.replace('plane="-1 0 0 3"', 'plane="none"')}`);
    await addRedSlab(page);
    const result = await page.evaluate((hexagon) => {
      const element = document.querySelector('planar-mirror')!;
      // Counter-clockwise seen from -x (the camera's side): a fan about vertex 0, wound so.
      const positions = hexagon.flat();
      const indices = [0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 5];
      const mirror = element.addMirror({ mesh: { positions, indices }, alpha: 0 });
      const bent = positions.slice();
      bent[3 * 2] += 0.05;
      let message = '';
      try {
        element.addMirror({ mesh: { positions: bent, indices } });
      } catch (error) {
        message = `${(error as Error).name}: ${(error as Error).message}`;
      }
      return { message, count: element.mirrors.length, shape: mirror.shape, plane: Array.from(mirror.plane) };
    }, hexagon);
    expect(result.message).toMatch(
      /^PlanarMirrorError: planar-mirror: addMirror: mesh: vertex \d \(.*\) is 0\.0\d+ off the plane of the mesh; a mirror mesh must be flat, every vertex within 0\.000\d+ of one plane \(0\.0001 of its extent/,
    );
    expect(result.count, 'mirrors after the refused mesh').toBe(1);
    expect(result.shape).toBe('mesh');
    expect(result.plane.map((v) => Math.round(v * 1e5) / 1e5)).toEqual([-1, 0, 0, 3]);
    const pixels = await readPixels(page);
    await screenshot(page, 'mesh');
    expectRedOnlyInside(pixels, outline, bounds, { inside: 800, between: 100 }, 'hexagon');
  });

  test('recursion between two round mirrors: every nested image is round', async ({ page }) => {
    // Discs on the walls x = +1 (A, radius 0.5, facing -x) and x = -1 (B, radius 0.6, facing +x);
    // the camera at (-0.9, 0, 0) looks along +x at A. Seen in A: B's image, a disc at x = 3;
    // inside it, at recursion 2, A's image at x = 5, drawn as an opaque panel past the last
    // bounce. Each image's bounding square fits inside the disc it is seen through.
    const orbit: [number, number, number] = [270, 0, 0.9];
    const projector = new ScreenProjector(orbit, [0, 0, 0]);
    const disc = (x: number, r: number) => new ProjectedOutline(projector, ellipsePoints([x, 0, 0], RIGHT, UP, r, r));
    const square = (x: number, r: number) => new ProjectedOutline(projector, framePoints([x, 0, 0], RIGHT, UP, [[-r, -r], [r, -r], [r, r], [-r, r]]));
    const [a, b, deep] = [disc(1, 0.5), disc(3, 0.6), disc(5, 0.5)];
    const [squareA, squareB, squareDeep] = [square(1, 0.5), square(3, 0.6), square(5, 0.5)];
    await mountElement(
      page,
      `background="#202020" paused preset="none" plane="-1 0 0 1" size="1 1" shape="ellipse" alpha="0.3" disable-shadows camera-target="0 0 0" camera-orbit="${orbit.join(' ')}" recursion="2"`,
      '<mirror-surface plane="1 0 0 1" size="1.2 1.2" shape="ellipse" alpha="0.3"></mirror-surface>',
    );
    const pixels = await readPixels(page);
    await screenshot(page, 'recursion');
    expect((await frameStats(page)).reflectionPasses, 'reflection passes (A, then B inside it)').toBe(2);
    const lum = (x: number, y: number) => luminance(pixelAt(pixels, x, y));
    const values = (where: (x: number, y: number) => boolean) => {
      const out: number[] = [];
      for (let y = 0; y < pixels.height; y++) for (let x = 0; x < pixels.width; x++) if (where(x, y)) out.push(lum(x, y));
      return out;
    };
    const range = (v: number[]) => [Math.min(...v), Math.max(...v)];
    // Level 0: A's bounding corners are the background.
    const cornersA = values((x, y) => squareA.inside(x, y) && a.outside(x, y));
    // Level 1: inside A, B's image tints twice (B's surface under A's); its bounding corners once.
    const ringA = values((x, y) => a.inside(x, y) && squareB.outside(x, y));
    const cornersB = values((x, y) => squareB.inside(x, y) && b.outside(x, y) && a.inside(x, y));
    // Level 2: the panel of A's image is opaque; its bounding corners show B's tint, not the panel.
    const ringB = values((x, y) => b.inside(x, y) && squareDeep.outside(x, y));
    const cornersDeep = values((x, y) => squareDeep.inside(x, y, 0.5) && deep.outside(x, y, 1) && b.inside(x, y));
    const panel = values((x, y) => deep.inside(x, y, 2));
    for (const [name, v] of Object.entries({ cornersA, ringA, cornersB, ringB, cornersDeep, panel })) {
      expect(v.length, `pixels in ${name}`).toBeGreaterThan(name.startsWith('corners') ? 8 : 20);
    }
    const [ringALow, ringAHigh] = range(ringA);
    const [ringBLow, ringBHigh] = range(ringB);
    const [panelLow] = range(panel);
    expect(ringALow, 'A tints the background').toBeGreaterThan(40);
    expect(ringBLow, "B's image is brighter than A alone").toBeGreaterThan(ringAHigh + 3);
    expect(panelLow, 'the deepest image (a panel) is brighter still').toBeGreaterThan(ringBHigh + 3);
    expect(range(cornersA)[1], "A's corners: background").toBeLessThan(36);
    expect(Math.max(...cornersB), "B's image's corners: no brighter than A's ring").toBeLessThanOrEqual(ringAHigh + 1);
    expect(Math.min(...cornersB)).toBeGreaterThanOrEqual(ringALow - 1);
    expect(Math.max(...cornersDeep), "the deep image's corners: no brighter than B's ring").toBeLessThanOrEqual(ringBHigh + 1);
    expect(Math.min(...cornersDeep)).toBeGreaterThanOrEqual(ringBLow - 1);
  });

  test('plane="none": the teapot stands on an opaque floor, with no reflection pass; a child mirror still reflects', async ({ page }) => {
    const orbit: [number, number, number] = [30, 25, 9];
    const projector = new ScreenProjector(orbit);
    const floor = new ProjectedOutline(projector, [[-4, 0, 4], [4, 0, 4], [4, 0, -4], [-4, 0, -4]]);
    await mountElement(page, 'paused time="1" disable-shadows');
    const mirrored = await readPixels(page);
    // The default floor mirror shows the teapot's image below it; the opaque floor must not.
    await setAttributes(page, { plane: 'none' });
    const opaque = await readPixels(page);
    await screenshot(page, 'plane-none');
    const state = await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      return { plane: element.plane, mirrors: element.mirrors.length, objects: element.scene.objects.length };
    });
    expect(state).toEqual({ plane: null, mirrors: 0, objects: 2 });
    expect((await frameStats(page)).reflectionPasses, 'reflection passes with plane="none"').toBe(0);
    const onFloor = (x: number, y: number) => floor.inside(x, y) && !isWarm(pixelAt(opaque, x, y));
    const floorPixels = countPixels(opaque, () => true, onFloor);
    expect(floorPixels).toBeGreaterThan(3000);
    expect(countPixels(opaque, isBackground, onFloor), 'background pixels on the opaque floor').toBe(0);
    // Where the mirror showed the teapot's image, the opaque floor shows floor.
    const image = (x: number, y: number) => floor.inside(x, y) && isWarm(pixelAt(mirrored, x, y)) && !isWarm(pixelAt(opaque, x, y));
    expect(countPixels(mirrored, () => true, image), "pixels of the teapot's reflection, gone").toBeGreaterThan(100);
    // There the opaque floor looks like the rest of the floor: its median luminance.
    const floorLum: number[] = [];
    const imageLum: number[] = [];
    for (let y = 0; y < opaque.height; y++) {
      for (let x = 0; x < opaque.width; x++) {
        if (onFloor(x, y)) floorLum.push(luminance(pixelAt(opaque, x, y)));
        if (image(x, y)) imageLum.push(luminance(pixelAt(opaque, x, y)));
      }
    }
    const median = (v: number[]) => v.sort((p, q) => p - q)[v.length >> 1];
    expect(Math.abs(median(imageLum) - median(floorLum)), "floor luminance where the reflection was, against the floor's").toBeLessThan(10);

    // A round wall mirror child over the opaque floor: one reflection pass, the floor stays.
    await page.evaluate(() => {
      const element = document.querySelector('planar-mirror')!;
      element.insertAdjacentHTML('beforeend', '<mirror-surface plane="1 0 0 4" size="3 3" center="-4 1.5 0" shape="ellipse"></mirror-surface>');
    });
    await expect.poll(async () => (await frameStats(page)).reflectionPasses).toBe(1);
    await screenshot(page, 'plane-none-child');
    // Back to a floor mirror: the opaque floor leaves the scene.
    await setAttributes(page, { plane: '0 1 0 0' });
    expect(await page.evaluate(() => document.querySelector('planar-mirror')!.scene.objects.length)).toBe(1);
    expect((await frameStats(page)).reflectionPasses).toBe(2);
  });
});

test('the playground: the shapes demo, and dragging a polygon corner in the view writes points', async ({ page }) => {
  test.setTimeout(120_000);
  const problems = await openPlayground(page, 240, 150);
  await page.click('#demo-shapes');
  const demo = await page.evaluate(() => {
    const element = document.querySelector('planar-mirror')!;
    return { plane: element.plane, shapes: element.mirrors.map((m) => m.shape), objects: element.scene.objects.length };
  });
  expect(demo).toEqual({ plane: null, shapes: ['ellipse', 'polygon'], objects: 2 });
  await expect.poll(async () => (await frameStats(page)).reflectionPasses).toBeGreaterThanOrEqual(2);
  await page.locator('planar-mirror').screenshot({ path: '/tmp/mirror-shapes-playground-demo.png' });

  // Back to the floor mirror, as an arched polygon; drag its first corner (bottom-left) left.
  await page.click('#demo-reset');
  await page.click('#polygon-arch');
  const handles = page.locator('.polygon-handle');
  await expect(handles).toHaveCount(27);
  const before = await page.evaluate(() => document.querySelector('planar-mirror')!.points![0]);
  await page.locator('planar-mirror').scrollIntoViewIfNeeded();
  const box = (await handles.first().boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x - 15, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  const after = await page.evaluate(() => document.querySelector('planar-mirror')!.points![0]);
  // The floor's frame: x right along +X, so dragging left on screen moves the corner to smaller x.
  expect(after[0], 'the dragged corner moved').toBeLessThan(before[0] - 0.1);
  await expect(page.locator('#ctl-points')).toHaveValue(/^-?\d/);
  await expect(page.locator('#snippet-code')).toContainText('shape="polygon"');
  await page.locator('.viewer').screenshot({ path: '/tmp/mirror-shapes-playground-editor.png' });
  expect(problems).toEqual([]);
});
