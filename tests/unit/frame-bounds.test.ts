import { vec4 } from 'gl-matrix';
import { describe, expect, it } from 'vitest';
import { casterSphere } from '../../src/render/caster-bounds';
import { FrameBounds } from '../../src/render/frame-bounds';
import type { SceneObject } from '../../src/scene/scene-object';

/** An object with a fixed sphere (or none) that counts how often it is asked. */
function counted(sphere: [number, number, number, number] | null, visible = true): SceneObject & { asked: number } {
  return {
    visible,
    castsShadow: true,
    asked: 0,
    getBoundingSphere(out: vec4): boolean {
      this.asked++;
      if (sphere === null) return false;
      vec4.set(out, ...sphere);
      return true;
    },
    draw() {},
  };
}

describe('frame bounds', () => {
  it('asks each visible object once a frame, and answers every later read from what it stored', () => {
    const objects = [counted([1, 2, 3, 4]), counted(null), counted([5, 6, 7, 8], false), counted([-1, 0, 0, 0.5])];
    const bounds = new FrameBounds();
    const scratch = vec4.create();
    bounds.update(objects, scratch);
    const out = vec4.create();
    for (let pass = 0; pass < 5; pass++) {
      expect(bounds.sphere(0, objects[0], out)).toBe(true);
      expect(Array.from(out)).toEqual([1, 2, 3, 4]);
      expect(bounds.sphere(1, objects[1], out)).toBe(false);
      // Invisible when the frame began: no sphere (and not asked).
      expect(bounds.sphere(2, objects[2], out)).toBe(false);
      expect(bounds.sphere(3, objects[3], out)).toBe(true);
      expect(Array.from(out)).toEqual([-1, 0, 0, 0.5]);
    }
    expect(objects.map((object) => object.asked)).toEqual([1, 1, 0, 1]);
    // An object past what the frame read is asked itself.
    const late = counted([9, 9, 9, 1]);
    expect(bounds.sphere(4, late, out)).toBe(true);
    expect(late.asked).toBe(1);
    // The shadow frustum's caster sphere from the stored spheres: the box of [1, 2, 3] r 4 and [-1, 0, 0] r 0.5.
    const fromBounds = casterSphere(vec4.create(), objects, bounds)!;
    const asked = casterSphere(vec4.create(), objects)!;
    expect(Array.from(fromBounds)).toEqual(Array.from(asked));
    expect(objects[0].asked).toBe(2);
  });

  it('grows with the scene and reads a new frame\'s spheres', () => {
    const bounds = new FrameBounds();
    const scratch = vec4.create();
    const many = Array.from({ length: 200 }, (_, i) => counted([i, 0, 0, 1]));
    bounds.update(many, scratch);
    const out = vec4.create();
    expect(bounds.sphere(199, many[199], out)).toBe(true);
    expect(out[0]).toBe(199);
    bounds.update([counted([7, 7, 7, 7])], scratch);
    expect(bounds.count).toBe(1);
    expect(bounds.sphere(0, many[0], out)).toBe(true);
    expect(out[0]).toBe(7);
  });
});
