import type { vec4 } from 'gl-matrix';
import type { SceneObject } from '../scene/scene-object.js';

/**
 * Each visible scene object's world bounding sphere, asked once a frame: the depth fit, the
 * shadow frustum, the shadow pass and every colour pass read it here instead of asking each
 * object again (2,000 objects in five passes were 10,000 calls, each rebuilding a sphere from a
 * model matrix). Objects do not move while a frame is drawn. Storage grows with the scene and is
 * reused: nothing is allocated per frame.
 */
export class FrameBounds {
  private spheres = new Float32Array(4 * 64);
  /** 1 where the object is visible and has bounds (its sphere is stored), else 0. */
  private bounded = new Uint8Array(64);
  /** How many objects the last {@link update} read. */
  count = 0;

  /** Asks every visible object of `objects` for its sphere (`scratch` receives each first). */
  update(objects: readonly SceneObject[], scratch: vec4): void {
    const n = objects.length;
    if (this.bounded.length < n) {
      this.bounded = new Uint8Array(Math.max(n, this.bounded.length * 2));
      this.spheres = new Float32Array(4 * this.bounded.length);
    }
    const spheres = this.spheres;
    for (let i = 0; i < n; i++) {
      const object = objects[i];
      const has = object.visible && object.getBoundingSphere(scratch);
      this.bounded[i] = has ? 1 : 0;
      if (!has) continue;
      spheres[4 * i] = scratch[0];
      spheres[4 * i + 1] = scratch[1];
      spheres[4 * i + 2] = scratch[2];
      spheres[4 * i + 3] = scratch[3];
    }
    this.count = n;
  }

  /**
   * Copies the sphere of `object`, the scene's `i`-th, into `out`; false when it has none (or
   * was not visible when the frame began). An object past what the frame read (added while
   * drawing) is asked itself.
   */
  sphere(i: number, object: SceneObject, out: vec4): boolean {
    if (i >= this.count) return object.getBoundingSphere(out);
    if (this.bounded[i] === 0) return false;
    const spheres = this.spheres;
    out[0] = spheres[4 * i];
    out[1] = spheres[4 * i + 1];
    out[2] = spheres[4 * i + 2];
    out[3] = spheres[4 * i + 3];
    return true;
  }
}
