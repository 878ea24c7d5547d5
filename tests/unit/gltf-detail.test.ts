import { readFileSync } from 'node:fs';
import { vec4, type ReadonlyVec3 } from 'gl-matrix';
import { boundingSphere } from '../../src/geometry/bounding-sphere';
import { describe, expect, it } from 'vitest';
import type { MeshData } from '../../src/geometry/mesh-data';
import { loadGLTF } from '../../src/loaders/gltf/load-gltf';
import { detailLevels, detailLevelsSettled } from '../../src/scene/detail-library';
import type { DrawContext, PassKind } from '../../src/scene/draw-context';
import { Scene } from '../../src/scene/scene';

// A glTF model's rigid primitives draw simplified levels where their image is small, chosen per
// primitive by its own projected radius (DrawContext.sphereRadiusInPixels).

const root = new URL('../../', import.meta.url);
const vase = () => loadGLTF(new File([readFileSync(new URL('public/models/vase.glb', root)) as BlobPart], 'vase.glb'));

/** What a model's draw needs of a context: records the meshes drawn, answers every sphere with `pixels`. */
class RadiusContext {
  pass: PassKind = 'color';
  levelOfDetail = true;
  shadowTexelsPerUnit = 0;
  pixels = 1e6;
  asked: number[] = [];
  drawn: MeshData[] = [];
  sphereVisible(): boolean {
    return true;
  }
  sphereRadiusInPixels(_center: ReadonlyVec3, radius: number): number {
    this.asked.push(radius);
    return this.pass === 'shadow' ? Infinity : this.pixels;
  }
  drawMesh(mesh: MeshData): void {
    this.drawn.push(mesh);
  }
}

function drawnTriangles(model: { draw(context: DrawContext): void }, context: RadiusContext): number {
  context.drawn = [];
  model.draw(context as unknown as DrawContext);
  return context.drawn.reduce((sum, mesh) => sum + mesh.indices.length / 3, 0);
}

describe('GLTFModel levels of detail', () => {
  it('start when the model joins a scene, and draw fewer triangles the smaller a primitive shows', async () => {
    const model = await vase();
    const full = model.parts[0].mesh.indices.length / 3;
    expect(full).toBe(6144);
    new Scene().add(model);
    await detailLevelsSettled();
    // Had the add not asked, this first ask would start the work and answer with none.
    expect(detailLevels(model.parts[0].mesh).length).toBeGreaterThan(2);
    const context = new RadiusContext();
    expect(drawnTriangles(model, context)).toBe(full);
    context.pixels = 40;
    const at40 = drawnTriangles(model, context);
    context.pixels = 10;
    const at10 = drawnTriangles(model, context);
    expect(at40).toBeLessThan(full);
    expect(at10).toBeLessThan(at40);
    // The sphere asked about is the part's own, in the world (under the model's scale).
    model.scale[0] = model.scale[1] = model.scale[2] = 2;
    model.modelMatrix(); // as the renderer's culling does before a draw: the transform sees the change
    model.draw(context as unknown as DrawContext);
    expect(context.asked.at(-1)).toBeCloseTo(2 * boundingSphere(vec4.create(), model.parts[0].mesh.positions)[3], 5);
  });

  it('cast the level within half a shadow-map texel, and every primitive whole with the model\'s or the renderer\'s switch off', async () => {
    const model = await vase();
    new Scene().add(model);
    await detailLevelsSettled();
    const full = model.parts[0].mesh.indices.length / 3;
    const levels = detailLevels(model.parts[0].mesh);
    const context = new RadiusContext();
    context.pixels = 10;
    expect(drawnTriangles(model, context)).toBeLessThan(full);
    // The shadow pass answers spheres with Infinity: its texels decide instead.
    context.pass = 'shadow';
    expect(drawnTriangles(model, context), 'no texels known').toBe(full);
    context.shadowTexelsPerUnit = 0.5 / levels[0].error / 1.01;
    expect(drawnTriangles(model, context), 'the first level within half a texel').toBe(levels[0].mesh.indices.length / 3);
    context.shadowTexelsPerUnit = 0.5 / levels[0].error * 1.01;
    expect(drawnTriangles(model, context), 'the first level half a texel out').toBe(full);
    context.shadowTexelsPerUnit = 1;
    expect(drawnTriangles(model, context)).toBe(levels.at(-1)!.mesh.indices.length / 3);
    // Under the model's scale of 2, a texel is half as much of the mesh.
    model.scale[0] = model.scale[1] = model.scale[2] = 2;
    model.modelMatrix();
    context.shadowTexelsPerUnit = 0.5 / levels[0].error / 1.01;
    expect(drawnTriangles(model, context)).toBe(full);
    context.levelOfDetail = false;
    context.shadowTexelsPerUnit = 1;
    expect(drawnTriangles(model, context), 'the renderer\'s switch off').toBe(full);
    context.pass = 'color';
    expect(drawnTriangles(model, context)).toBe(full);
    context.levelOfDetail = true;
    model.levelOfDetail = false;
    expect(drawnTriangles(model, context)).toBe(full);
    context.pass = 'shadow';
    expect(drawnTriangles(model, context), 'the model\'s switch off').toBe(full);
  });
});
