import { describe, expect, it } from 'vitest';
import { detailLevels, detailLevelsSettled } from '../../src/scene/detail-library';
import { createBoxGeometry } from '../../src/geometry/box';
import { createSphereGeometry } from '../../src/geometry/sphere';
import { Scene } from '../../src/scene/scene';
import { Sphere } from '../../src/scene/shapes';

describe('detailLevels', () => {
  it('answers with no levels while they are made, then with the same levels each time', async () => {
    const sphere = createSphereGeometry(0.5, 32, 16);
    expect(detailLevels(sphere)).toEqual([]);
    await detailLevelsSettled();
    const levels = detailLevels(sphere);
    expect(levels.length).toBeGreaterThan(2);
    expect(detailLevels(sphere)).toBe(levels);
    expect(levels[0].mesh.indices.length).toBeLessThan(sphere.indices.length);
  });

  it('gives a mesh too small for levels none, at once and for good', async () => {
    const box = createBoxGeometry(1, 1, 1);
    expect(detailLevels(box)).toEqual([]);
    await detailLevelsSettled();
    expect(detailLevels(box)).toEqual([]);
  });

  it('starts on a MeshObject joining a scene, before any draw asks', async () => {
    const sphere = new Sphere({ segments: 20 });
    new Scene().add(sphere);
    await detailLevelsSettled();
    // Had the add not asked, this first ask would start the work and answer with none.
    expect(detailLevels(sphere.geometry).length).toBeGreaterThan(0);
  });
});
