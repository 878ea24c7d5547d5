import { describe, expect, it } from 'vitest';
import { FRAMING_MARGIN, stageModel } from '../../src/element/model-stage.js';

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

  it('fits the narrower field on a portrait canvas', () => {
    const wide = stageModel(bounds, 0, 45 * DEG, 2);
    const tall = stageModel(bounds, 0, 45 * DEG, 0.5);
    expect(wide.distance).toBeCloseTo(stageModel(bounds, 0, 45 * DEG, 1).distance, 10);
    const horizontal = 2 * Math.atan(Math.tan(22.5 * DEG) * 0.5);
    expect(tall.distance).toBeCloseTo((FRAMING_MARGIN * Math.sqrt(21)) / Math.sin(horizontal / 2), 10);
    expect(tall.distance).toBeGreaterThan(wide.distance * 1.8);
  });

  it('gives a point-sized model a camera outside it and a floor of some size', () => {
    const point = stageModel({ min: [0, 0, 0], max: [0, 0, 0] }, 0, 45 * DEG, 1);
    expect(point.distance).toBeGreaterThan(0);
    expect(point.mirrorSize).toBeGreaterThan(0);
    expect(Number.isFinite(point.distance)).toBe(true);
  });
});
