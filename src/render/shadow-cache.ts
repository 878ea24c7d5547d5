import type { ReadonlyMat4 } from 'gl-matrix';
import { MeshObject } from '../scene/mesh-object.js';
import type { SceneObject } from '../scene/scene-object.js';

/**
 * What the shadow map was last drawn from: the light's matrix and, for each caster, its
 * identity and model matrix (a MeshObject) or its {@link SceneObject.drawVersion} (a glTF model,
 * whose version counts its moves and poses). When none of it changed (a paused scene while the
 * camera orbits), the frame can keep the map and skip the shadow pass. A caster it cannot see
 * into (a custom SceneObject without `drawVersion`: its draw may change without its transform)
 * makes every frame draw the map.
 * Storage grows with the number of casters and is then reused: nothing is allocated per frame.
 */
export class ShadowCache {
  private casters: SceneObject[] = [];
  private values = new Float64Array(64);
  private count = 0;
  private valid = false;
  private changed = false;

  /**
   * Records this frame's inputs and says whether the map must be drawn: true when they differ
   * from the last recorded ones, when a caster is opaque to the cache, or after
   * {@link invalidate}.
   */
  record(lightViewProjection: ReadonlyMat4, objects: readonly SceneObject[]): boolean {
    this.changed = !this.valid;
    let n = 0;
    for (let i = 0; i < 16; i++) this.write(n++, lightViewProjection[i]);
    let casters = 0;
    let opaque = false;
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i];
      if (!object.visible || !object.castsShadow) continue;
      const mesh = object instanceof MeshObject;
      if (!mesh && !object.drawVersion) {
        opaque = true;
        continue;
      }
      if (this.casters[casters] !== object) {
        this.casters[casters] = object;
        this.changed = true;
      }
      casters++;
      if (mesh) {
        const model = object.modelMatrix();
        for (let k = 0; k < 16; k++) this.write(n++, model[k]);
      }
      // An instanced mesh's copies, a glTF model's pose.
      const versioned = object as SceneObject;
      if (versioned.drawVersion) this.write(n++, versioned.drawVersion());
    }
    if (this.casters.length !== casters) {
      this.casters.length = casters;
      this.changed = true;
    }
    if (this.count !== n) {
      this.count = n;
      this.changed = true;
    }
    this.valid = !opaque;
    return this.changed || opaque;
  }

  /** Forgets the recorded inputs: the next {@link record} says "draw". */
  invalidate(): void {
    this.valid = false;
  }

  private write(index: number, value: number): void {
    if (index >= this.values.length) {
      const grown = new Float64Array(this.values.length * 2);
      grown.set(this.values);
      this.values = grown;
      this.changed = true;
    }
    if (this.values[index] !== value) {
      this.values[index] = value;
      this.changed = true;
    }
  }
}
