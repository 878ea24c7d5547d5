import { expect, test, type Page } from '@playwright/test';
import { readPixels, type Pixels } from './helpers/element-page';
import { openPlayground } from './helpers/playground-page';

// The playground's Material card edits the teapot's metallic-roughness material live, and the
// snippet says how to do the same from script.

/** Sets the inputs (by id) as a person would, each firing `input`. */
async function setInputs(page: Page, values: Record<string, string>): Promise<void> {
  await page.evaluate((values) => {
    for (const [id, value] of Object.entries(values)) {
      const input = document.getElementById(id) as HTMLInputElement;
      input.value = value;
      input.dispatchEvent(new Event('input'));
    }
  }, values);
}

function meanRGB(pixels: Pixels): number[] {
  const sum = [0, 0, 0];
  for (let i = 0; i < pixels.data.length; i += 4) for (let c = 0; c < 3; c++) sum[c] += pixels.data[i + c];
  return sum.map((v) => v / (pixels.data.length / 4));
}

test('the Material card turns the teapot into chrome, says so in the snippet, and Reset restores it', async ({ page }) => {
  const problems = await openPlayground(page, 200, 150);
  const glaze = meanRGB(await readPixels(page));
  await setInputs(page, { 'material-color': '#e0e0e0', 'material-metalness': '1', 'material-roughness': '0.1' });
  const chrome = meanRGB(await readPixels(page));
  const snippet = await page.locator('#snippet-code').textContent();
  // The warm glaze (red well above blue) becomes a neutral metal.
  expect(glaze[0] - glaze[2], `glaze mean ${glaze.map(Math.round)}`).toBeGreaterThan(8);
  expect(Math.abs(chrome[0] - chrome[2]), `chrome mean ${chrome.map(Math.round)}`).toBeLessThan(glaze[0] - glaze[2] - 4);
  expect(snippet).toContain("const object = element.scene.objects[0]; object.setColor('#e0e0e0'); object.material.metalness = 1; object.material.roughness = 0.1;");
  // Reset (which also restores the page's attributes, the running clock included) gives the
  // teapot its own material back.
  await page.locator('#demo-reset').click();
  const material = await page.evaluate(() => {
    const teapot = document.querySelector('planar-mirror')!.scene.objects[0] as unknown as { material: { metalness: number; roughness: number; color: ArrayLike<number> } };
    return { metalness: teapot.material.metalness, roughness: teapot.material.roughness, red: Math.round(teapot.material.color[0] * 1000) };
  });
  // #c8a060's red, 200/255, is 0.578 in linear light.
  expect(material).toEqual({ metalness: 0, roughness: 0.35, red: 578 });
  expect(await page.locator('#snippet-code').textContent()).not.toContain('metalness');
  expect(problems).toEqual([]);
});

test("a user's .hdr dropped onto the viewer becomes the environment, listed as their file", async ({ page }) => {
  const problems = await openPlayground(page, 200, 150);
  const before = meanRGB(await readPixels(page));
  const hdr = await page.request.get('/environments/sunset.hdr');
  const bytes = Array.from(await hdr.body());
  await page.evaluate(async (bytes) => {
    const element = document.querySelector('planar-mirror')!;
    const transfer = new DataTransfer();
    transfer.items.add(new File([new Uint8Array(bytes)], 'my-sky.hdr'));
    element.parentElement!.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, bytes);
  // The element names the image once it lights the scene.
  await page.waitForFunction(() => {
    const element = document.querySelector('planar-mirror')!;
    return element.environmentImage !== null && element.environmentImage === element.getAttribute('environment-image');
  });
  const after = meanRGB(await readPixels(page));
  const attribute = await page.locator('planar-mirror').getAttribute('environment-image');
  expect(attribute).toMatch(/^blob:/);
  const select = page.locator('#ctl-environment-image');
  expect(await select.inputValue()).toBe(attribute);
  expect(await select.locator('option:checked').textContent()).toBe('your file');
  // The sunset lights the teapot and floor far less than the studio does (its sky is dim but for the sun).
  const sum = (rgb: number[]) => rgb[0] + rgb[1] + rgb[2];
  expect(sum(before) - sum(after), `mean before ${before.map(Math.round)}, after ${after.map(Math.round)}`).toBeGreaterThan(20);
  expect(await page.locator('#status').textContent()).toContain('my-sky.hdr');
  expect(problems).toEqual([]);
});

test("the src picker shows a bundled model on the mirror; a user's .glb dropped onto the viewer replaces it", async ({ page }) => {
  const problems = await openPlayground(page, 200, 150);
  const shown = () => page.waitForFunction(() => document.querySelector('planar-mirror')!.model !== null);
  await page.selectOption('#ctl-src', 'models/vase.glb');
  await shown();
  const vase = await page.evaluate(() => document.querySelector('planar-mirror')!.model!.parts[0].mesh.indices.length / 3);
  expect(vase).toBe(6144);
  // The status follows the element's load event, which comes with the model's first frame on screen.
  await expect(page.locator('#status')).toContainText('Model shown');
  const glb = Array.from(await (await page.request.get('/models/textured-box.glb')).body());
  await page.evaluate((bytes) => {
    const transfer = new DataTransfer();
    transfer.items.add(new File([new Uint8Array(bytes)], 'my-box.glb'));
    document.querySelector('planar-mirror')!.parentElement!.dispatchEvent(new DragEvent('drop', { dataTransfer: transfer, bubbles: true, cancelable: true }));
  }, glb);
  await page.waitForFunction(() => document.querySelector('planar-mirror')!.model?.parts[0].mesh.indices.length === 36);
  expect(await page.locator('planar-mirror').getAttribute('src')).toMatch(/^blob:/);
  expect(await page.locator('#ctl-src option:checked').textContent()).toBe('your file');
  expect(problems).toEqual([]);
});

test("the Material card's extension inputs make the teapot glass, in the snippet too; the src picker has the materials sample", async ({ page }) => {
  const problems = await openPlayground(page, 200, 150);
  const before = await readPixels(page);
  await setInputs(page, { 'material-transmission': '1', 'material-thickness': '0.5', 'material-attenuationColor': '#4080ff', 'material-clearcoat': '1' });
  const glass = await readPixels(page);
  const material = await page.evaluate(() => {
    const teapot = document.querySelector('planar-mirror')!.scene.objects[0] as unknown as { material: { transmission: number; thickness: number; clearcoat: number; attenuationColor: ArrayLike<number>; attenuationDistance: number } };
    const m = teapot.material;
    return { transmission: m.transmission, thickness: m.thickness, clearcoat: m.clearcoat, blue: Math.round(m.attenuationColor[2] * 1000), distance: m.attenuationDistance };
  });
  // The slider's top is Infinity: no absorption until it is moved down.
  expect(material).toEqual({ transmission: 1, thickness: 0.5, clearcoat: 1, blue: 1000, distance: Infinity });
  let changed = 0;
  for (let i = 0; i < before.data.length; i += 4) if (Math.abs(before.data[i] - glass.data[i]) + Math.abs(before.data[i + 2] - glass.data[i + 2]) > 30) changed++;
  expect(changed, 'pixels changed by the glass teapot').toBeGreaterThan(300);
  const snippet = await page.locator('#snippet-code').textContent();
  expect(snippet).toContain('object.material.clearcoat = 1; object.material.transmission = 1; object.material.thickness = 0.5; object.material.attenuationColor.set([0.051, 0.216, 1]);');
  await page.selectOption('#ctl-src', 'models/materials.glb');
  await page.waitForFunction(() => document.querySelector('planar-mirror')!.model !== null);
  const parts = await page.evaluate(() => document.querySelector('planar-mirror')!.model!.parts.map((part) => [part.material.clearcoat ?? 0, part.material.transmission ?? 0, part.material.sheenRoughness ?? 0]));
  expect(parts).toEqual([[1, 0, 0], [0, 1, 0], [0, 0, expect.closeTo(0.35, 5)]]);
  expect(problems).toEqual([]);
});
