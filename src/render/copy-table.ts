import { mat4, type ReadonlyMat4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { COPIES_PER_ROW, CopyTexture } from '../gl/copy-texture.js';
import type { MeshMaterial } from '../scene/material.js';
import { MeshObject } from '../scene/mesh-object.js';
import type { SceneObject } from '../scene/scene-object.js';
import { writeCopyRow } from './copy-material.js';
import type { MaterialClass, MaterialClasses } from './material-classes.js';

/** Whether a draw of `material` placed by `model` can be gathered (one copy of an instanced draw). */
export function gathers(material: MeshMaterial, model: ReadonlyMat4): boolean {
  if (material.alphaMode === 'blend' || (material.transmission ?? 0) > 0) return false;
  // The fourth row carries the copy's material: only an affine matrix leaves it free.
  if (model[3] !== 0 || model[7] !== 0 || model[11] !== 0 || model[15] !== 1) return false;
  // A mirroring matrix turns the winding: drawn alone (its copies would share one face state).
  return mat4.determinant(model) > 0;
}

/**
 * The scene's gatherable objects this frame, by their index in the scene (their slot): each
 * one's material class, and its matrix with its per-copy material in the fourth row
 * (copy-material.ts), kept on the GPU (gl/copy-texture.ts). A gathered draw then names its
 * copies by slot, 4 bytes each, instead of uploading 64 a copy every pass; a slot's row is
 * uploaded again only when it changed. Built once a frame ({@link update}): every pass reads it.
 */
export class CopyTable {
  /** 16 numbers a slot: the object's world matrix, its fourth row its colour, metalness and roughness. */
  private rows = new Float32Array(16 * COPIES_PER_ROW);
  /** Each slot's object this frame (whatever it is), and its class: null when it does not gather. */
  private readonly objects: (SceneObject | null)[] = [];
  private readonly classes: (MaterialClass | null)[] = [];
  /** Each gathered slot's material (null for the others). */
  private readonly materials: (MeshMaterial | null)[] = [];
  /**
   * Per slot, the last two geometries its object took holds for in gathered draws (a view and a
   * reflection may draw different levels; GatheredDraws writes them): forgotten when the slot's
   * object or class changes, so a match means the same object holds it still.
   */
  readonly held: (object | undefined)[] = [];
  readonly heldBefore: (object | undefined)[] = [];
  /** How many slots the last {@link update} filled. */
  private count = 0;
  /** The slots changed since the last upload (-1: none): uploaded when a gathered draw binds the table. */
  private dirtyFirst = -1;
  private dirtyLast = -1;
  private readonly texture: CopyTexture;

  constructor(device: GLDevice) {
    this.texture = new CopyTexture(device);
  }

  /**
   * Sorts the scene's objects for this frame: a visible MeshObject drawn by MeshObject's own
   * `draw`, whose material and matrix can be gathered (`enabled`: the instancing setting), gets
   * its class from `classes` and its row (uploaded when it changed); every other slot none.
   */
  update(objects: readonly SceneObject[], classes: MaterialClasses, enabled: boolean): void {
    const n = objects.length;
    this.grow(n);
    const rows = this.rows;
    let first = -1;
    let last = -1;
    for (let i = 0; i < n; i++) {
      const object = objects[i];
      let materialClass: MaterialClass | null = null;
      let gathered: MeshMaterial | null = null;
      if (enabled && object.visible && object instanceof MeshObject && object.draw === MeshObject.prototype.draw) {
        const material = object.material;
        const model = object.modelMatrix();
        if (gathers(material, model)) {
          materialClass = classes.classOf(material);
          gathered = material;
          if (writeCopyRow(rows, i * 16, model, material)) {
            if (first < 0) first = i;
            last = i;
          }
        }
      }
      if (this.objects[i] !== object || this.classes[i] !== materialClass) this.held[i] = this.heldBefore[i] = undefined;
      this.objects[i] = object;
      this.classes[i] = materialClass;
      this.materials[i] = gathered;
    }
    for (let i = n; i < this.count; i++) {
      this.objects[i] = null;
      this.classes[i] = null;
      this.materials[i] = null;
      this.held[i] = this.heldBefore[i] = undefined;
    }
    this.count = n;
    if (first >= 0) {
      this.dirtyFirst = this.dirtyFirst < 0 ? first : Math.min(this.dirtyFirst, first);
      this.dirtyLast = Math.max(this.dirtyLast, last);
    }
  }

  /** The class of `object`, the scene's `slot`-th, this frame; null when it is not gathered (or not the object the frame began with there). */
  classAt(slot: number, object: SceneObject): MaterialClass | null {
    return slot < this.count && this.objects[slot] === object ? this.classes[slot] : null;
  }

  /** The object of `slot` this frame. */
  object(slot: number): SceneObject {
    return this.objects[slot]!;
  }

  /** The material of `slot`'s object, gathered this frame. */
  material(slot: number): MeshMaterial {
    return this.materials[slot]!;
  }

  /** Copies `slot`'s world matrix into `out` (its fourth row put back to (0, 0, 0, 1)). */
  model(slot: number, out: mat4): mat4 {
    const rows = this.rows;
    for (let i = 0; i < 16; i++) out[i] = rows[slot * 16 + i];
    out[3] = out[7] = out[11] = 0;
    out[15] = 1;
    return out;
  }

  /**
   * Binds the rows for the COPIES variants' draws, uploading those that changed first: a scene
   * whose objects never share a draw makes no texture.
   */
  bind(): void {
    if (this.dirtyFirst >= 0) {
      this.texture.upload(this.rows, this.dirtyFirst, this.dirtyLast);
      this.dirtyFirst = this.dirtyLast = -1;
    }
    this.texture.bind();
  }

  /** Frees the texture; safe to call twice (a later {@link bind} makes it again, whole). */
  dispose(): void {
    this.texture.dispose();
    this.dirtyFirst = 0;
    this.dirtyLast = this.rows.length / 16 - 1;
  }

  private grow(n: number): void {
    const capacity = this.rows.length / 16;
    if (n <= capacity) return;
    const rowsNeeded = Math.ceil(n / COPIES_PER_ROW);
    const larger = new Float32Array(16 * COPIES_PER_ROW * Math.max(rowsNeeded, (2 * capacity) / COPIES_PER_ROW));
    larger.set(this.rows);
    this.rows = larger;
  }
}
