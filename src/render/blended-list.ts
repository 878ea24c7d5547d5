import type { SceneObject } from '../scene/scene-object.js';

/**
 * The see-through objects (alphaMode 'blend') of the level being drawn, each with its squared
 * distance to the eye and its on-screen radius, to be drawn after the opaque ones and far to
 * near. The storage grows (doubling) until it holds the most any level had, and is then
 * reused: nothing is allocated per frame.
 */
export class BlendedList {
  private readonly objects: SceneObject[] = [];
  private distance: Float64Array = new Float64Array(16);
  private radius: Float64Array = new Float64Array(16);

  get length(): number {
    return this.objects.length;
  }

  /** The `i`th object (in the order of the last {@link sortFarthestFirst}). */
  object(i: number): SceneObject {
    return this.objects[i];
  }

  /** The on-screen radius in pixels of the `i`th object. */
  pixelRadius(i: number): number {
    return this.radius[i];
  }

  /** Adds `object`, `distance` (squared) from the eye, `pixelRadius` pixels wide on screen. */
  add(object: SceneObject, distance: number, pixelRadius: number): void {
    const n = this.objects.length;
    if (n >= this.distance.length) {
      this.distance = grown(this.distance);
      this.radius = grown(this.radius);
    }
    this.objects.push(object);
    this.distance[n] = distance;
    this.radius[n] = pixelRadius;
  }

  /**
   * Sorts by distance, largest first, the radii carried along: an insertion sort, in place (no
   * allocation; the lists are short, and nearly sorted from frame to frame). Stable: objects at
   * one distance keep the scene's order.
   */
  sortFarthestFirst(): void {
    const objects = this.objects;
    const distance = this.distance;
    const radius = this.radius;
    for (let i = 1; i < objects.length; i++) {
      const object = objects[i];
      const d = distance[i];
      const r = radius[i];
      let j = i - 1;
      while (j >= 0 && distance[j] < d) {
        objects[j + 1] = objects[j];
        distance[j + 1] = distance[j];
        radius[j + 1] = radius[j];
        j--;
      }
      objects[j + 1] = object;
      distance[j + 1] = d;
      radius[j + 1] = r;
    }
  }

  /** Empties the list (the storage stays; the objects are let go of). */
  clear(): void {
    this.objects.length = 0;
  }
}

/** Twice the length, the values kept. */
function grown(values: Float64Array): Float64Array {
  const out = new Float64Array(values.length * 2);
  out.set(values);
  return out;
}
