import type { ReadonlyMat4 } from 'gl-matrix';
import type { MeshData } from '../geometry/mesh-data.js';
import type { MeshMaterial } from '../scene/material.js';
import type { SceneObject } from '../scene/scene-object.js';
import type { MaterialClass } from './material-classes.js';
import { writeCopyMaterial } from './copy-material.js';

/** Draws of one geometry in one class of equal materials, gathered in one pass: one instanced draw. */
export class CopyGroup {
  /** How many draws were gathered. */
  count = 0;
  /** Their model matrices, 16 numbers each, copied when gathered (a caller may reuse its matrix). */
  matrices = new Float32Array(16 * 8);
  /** The object of each draw: each holds the GPU mesh and textures it drew with (render/gpu-uses.ts). */
  readonly objects: (SceneObject | null)[] = [];
  /** Each draw's material (equal but for PER_COPY_FIELDS). */
  readonly materials: (MeshMaterial | null)[] = [];
  /** The first draw's material this pass (the others equal it but for PER_COPY_FIELDS). */
  get material(): MeshMaterial {
    return this.materials[0]!;
  }

  constructor(
    readonly data: MeshData,
    readonly materialClass: MaterialClass,
  ) {}

  /**
   * Gathers one draw; with `perCopy` (a colour pass) its material's PER_COPY_FIELDS are written
   * into its matrix's fourth row (copy-material.ts).
   */
  add(object: SceneObject, material: MeshMaterial, model: ReadonlyMat4, perCopy: boolean): void {
    const at = this.count * 16;
    if (at + 16 > this.matrices.length) {
      const larger = new Float32Array(this.matrices.length * 2);
      larger.set(this.matrices);
      this.matrices = larger;
    }
    const matrices = this.matrices;
    for (let i = 0; i < 16; i++) matrices[at + i] = model[i];
    if (perCopy) writeCopyMaterial(matrices, at, material);
    this.objects[this.count] = object;
    this.materials[this.count] = material;
    this.count++;
  }
}

/** The groups of one material class, and those of them with draws this pass. */
interface ClassGroups {
  readonly byGeometry: Map<MeshData, CopyGroup>;
  readonly gathered: CopyGroup[];
  length: number;
}

/**
 * The draws a pass has gathered so far, by material class and geometry. {@link pack} lists the
 * groups class by class (classes in the order first met), so that draws of one material follow
 * each other and share its uniforms. Groups are kept from pass to pass (their arrays with them),
 * so a steady scene gathers without allocating.
 */
export class CopyGroups {
  private readonly byClass = new WeakMap<MaterialClass, ClassGroups>();
  private readonly classes: ClassGroups[] = [];
  private classCount = 0;
  private readonly ordered: CopyGroup[] = [];
  /** How many draws were gathered since the last {@link clear}. */
  pending = 0;
  /** How many groups {@link pack} listed. */
  length = 0;
  /** The matrices of the groups of more than one draw, in group order ({@link pack}). */
  packed = new Float32Array(16 * 256);

  /** Gathers one draw. */
  add(object: SceneObject, data: MeshData, material: MeshMaterial, materialClass: MaterialClass, model: ReadonlyMat4, perCopy: boolean): void {
    let groups = this.byClass.get(materialClass);
    if (groups === undefined) {
      groups = { byGeometry: new Map(), gathered: [], length: 0 };
      this.byClass.set(materialClass, groups);
    }
    let group = groups.byGeometry.get(data);
    if (group === undefined) {
      group = new CopyGroup(data, materialClass);
      groups.byGeometry.set(data, group);
    }
    if (group.count === 0) {
      if (groups.length === 0) this.classes[this.classCount++] = groups;
      groups.gathered[groups.length++] = group;
    }
    group.add(object, material, model, perCopy);
    this.pending++;
  }

  /** The i-th group {@link pack} listed. */
  group(i: number): CopyGroup {
    return this.ordered[i];
  }

  /**
   * Lists the groups class by class (then {@link group} and {@link length} read them) and writes
   * the matrices of every group of more than one draw, in that order, into {@link packed}; how
   * many numbers.
   */
  pack(): number {
    let length = 0;
    let copies = 0;
    for (let c = 0; c < this.classCount; c++) {
      const groups = this.classes[c];
      for (let i = 0; i < groups.length; i++) {
        const group = groups.gathered[i];
        this.ordered[length++] = group;
        if (group.count > 1) copies += group.count;
      }
    }
    this.length = length;
    if (this.packed.length < copies * 16) this.packed = new Float32Array(Math.max(copies * 16, this.packed.length * 2));
    const packed = this.packed;
    let at = 0;
    for (let i = 0; i < length; i++) {
      const group = this.ordered[i];
      if (group.count < 2) continue;
      const source = group.matrices;
      const count = group.count * 16;
      for (let k = 0; k < count; k++) packed[at + k] = source[k];
      at += count;
    }
    return at;
  }

  /** Empties every group (after they were drawn); lets go of the objects they named. */
  clear(): void {
    for (let c = 0; c < this.classCount; c++) {
      const groups = this.classes[c];
      for (let i = 0; i < groups.length; i++) {
        const group = groups.gathered[i];
        // Nulled rather than truncated: the arrays keep their storage for the next pass.
        group.objects.fill(null, 0, group.count);
        group.materials.fill(null, 0, group.count);
        group.count = 0;
      }
      groups.length = 0;
    }
    this.classCount = 0;
    this.length = 0;
    this.pending = 0;
  }
}
