import { describe, expect, it } from 'vitest';
import { FRAMING_MARGIN, MAX_FRAMED_DISTANCE, stageModel } from '../../src/element/model-stage.js';
import { MAX_CAMERA_DISTANCE, MAX_MIRROR_SIZE } from '../../src/limits.js';

const DEG = Math.PI / 180;

describe('stageModel', () => {
  const bounds = { min: [1, -2, 3] as [number, number, number], max: [3, 2, 7] as [number, number, number] };

  it('stands the model on the floor, centred on the origin in x and z', () => {
    const stage = stageModel(bounds, 0, 45 * DEG, 4 / 3);
    expect(stage.position).toEqual([-2, 2, -5]);
    const floor = stageModel(bounds, -1.5, 45 * DEG, 4 / 3);
    // Its lowest point (y = -2 in its own space) lands on y = -1.5.
    expect(floor.position[1] + bounds.min[1]).toBe(-1.5);
  });

  it('frames the model and its mirror image: target on the floor, the sphere touching the view cone', () => {
    const stage = stageModel(bounds, 0, 45 * DEG, 4 / 3);
    expect(stage.target).toEqual([0, 0, 0]);
    // Model and image: 2 x 8 x 4 (y from -4 to 4), half diagonal sqrt(1 + 16 + 4).
    const radius = Math.sqrt(21);
    expect(stage.distance).toBeCloseTo((FRAMING_MARGIN * radius) / Math.sin(22.5 * DEG), 10);
    expect(stage.mirrorSize).toBe(12);
  });

  it('with nothing under it to reflect it (floor="none", no mirror), frames the model alone', () => {
    const stage = stageModel(bounds, 0, 45 * DEG, 4 / 3, false);
    // The model alone: 2 x 4 x 4 from the floor up, centred at half its height.
    expect(stage.target).toEqual([0, 2, 0]);
    expect(stage.distance).toBeCloseTo((FRAMING_MARGIN * Math.sqrt(1 + 4 + 4)) / Math.sin(22.5 * DEG), 10);
  });

  it('fits the narrower field on a portrait canvas', () => {
    const wide = stageModel(bounds, 0, 45 * DEG, 2);
    const tall = stageModel(bounds, 0, 45 * DEG, 0.5);
    expect(wide.distance).toBeCloseTo(stageModel(bounds, 0, 45 * DEG, 1).distance, 10);
    const horizontal = 2 * Math.atan(Math.tan(22.5 * DEG) * 0.5);
    expect(tall.distance).toBeCloseTo((FRAMING_MARGIN * Math.sqrt(21)) / Math.sin(horizontal / 2), 10);
    expect(tall.distance).toBeGreaterThan(wide.distance * 1.8);
  });

  it('refuses a model without extent: every vertex at one point', () => {
    expect(() => stageModel({ min: [1, 2, 3], max: [1, 2, 3] }, 0, 45 * DEG, 1)).toThrow('the model has no extent (every vertex at [1,2,3]): there is nothing to frame or to show');
    expect(() => stageModel({ min: [0, 0, 0], max: [Infinity, 0, 0] }, 0, 45 * DEG, 1)).toThrow('has no extent');
  });

  it('keeps a model at its own size while it is framed from MAX_FRAMED_DISTANCE or nearer', () => {
    const stage = stageModel(bounds, 0, 45 * DEG, 4 / 3);
    expect(stage.scale).toBe(1);
    expect(MAX_FRAMED_DISTANCE).toBe(MAX_CAMERA_DISTANCE / 4);
  });

  it('scales a model 1e6 units wide down until it is framed from MAX_FRAMED_DISTANCE, its floor within the mirror limit', () => {
    const huge = { min: [-5e5, 0, -10] as [number, number, number], max: [5e5, 10, 10] as [number, number, number] };
    const stage = stageModel(huge, 0, 45 * DEG, 4 / 3);
    expect(stage.distance).toBeCloseTo(MAX_FRAMED_DISTANCE, 9);
    const own = stageModel({ min: [-0.5, 0, -1e-5], max: [0.5, 1e-5, 1e-5] }, 0, 45 * DEG, 4 / 3);
    // Framing is linear in size: the same shape framed at scale s is framed from s times the distance.
    expect(stage.scale).toBeCloseTo(MAX_FRAMED_DISTANCE / (own.distance * 1e6), 12);
    expect(stage.mirrorSize).toBeCloseTo(3 * 1e6 * stage.scale, 6);
    expect(stage.mirrorSize).toBeLessThan(MAX_MIRROR_SIZE);
    // Its lowest point on the floor, its footprint centred, at the scale.
    expect(stage.position[1]).toBe(0);
    expect(stage.target[1]).toBeCloseTo(0, 9);
  });
});
