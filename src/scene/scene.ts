import { PlanarMirrorError } from '../errors.js';
import { prepareDetailLevels } from './mesh-object.js';
import type { SceneObject } from './scene-object.js';

/** Told of every add (`removed` null) and remove (the object that left). */
export type SceneListener = (removed: SceneObject | null) => void;

/**
 * The objects the renderer draws. `element.scene` is one: add and remove objects from script;
 * the element re-renders on every change, and what a removed object had on the GPU is freed.
 */
export class Scene {
  private readonly list: SceneObject[] = [];
  private readonly listeners = new Set<SceneListener>();

  /**
   * Calls `listener` after every add or remove (the element schedules a frame; its renderer
   * frees what a removed object used). Returns the function that stops it.
   */
  subscribe(listener: SceneListener): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  /** The objects, in drawing order. */
  get objects(): readonly SceneObject[] {
    return this.list;
  }

  add(object: SceneObject): this {
    if (!object || typeof object.draw !== 'function' || typeof object.getBoundingSphere !== 'function') {
      throw new PlanarMirrorError('scene.add() takes a SceneObject (with draw() and getBoundingSphere())');
    }
    if (!this.list.includes(object)) {
      this.list.push(object);
      prepareDetailLevels(object);
      this.notify(null);
    }
    return this;
  }

  remove(object: SceneObject): this {
    const index = this.list.indexOf(object);
    if (index >= 0) {
      this.list.splice(index, 1);
      this.notify(object);
    }
    return this;
  }

  clear(): this {
    while (this.list.length) this.remove(this.list[this.list.length - 1]);
    return this;
  }

  /**
   * Advances every animated object to `time`; true when anything changed. An object whose
   * `update()` throws does not stop the others: each is updated, then the first error is
   * thrown (the element reports it and draws the frame anyway).
   */
  update(time: number): boolean {
    let changed = false;
    let failure: unknown = null;
    let failed = false;
    for (let i = 0; i < this.list.length; i++) {
      const object = this.list[i];
      try {
        if (object.update && object.update(time)) changed = true;
      } catch (error) {
        if (!failed) failure = error;
        failed = true;
      }
    }
    if (failed) throw failure;
    return changed;
  }

  private notify(removed: SceneObject | null): void {
    for (const listener of this.listeners) listener(removed);
  }
}
