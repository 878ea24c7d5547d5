import type { MeshData } from '../geometry/mesh-data.js';
import type { MaterialClass } from './material-classes.js';

/** Draws of one geometry in one class of equal materials, gathered in one pass: one instanced draw. */
export class CopyGroup {
  /** How many draws were gathered. */
  count = 0;
  /** The slot of each draw's object (render/copy-table.ts): its matrix and per-copy material are the table's. */
  slots = new Uint32Array(8);

  constructor(
    readonly data: MeshData,
    readonly materialClass: MaterialClass,
    /** The groups of its class (CopyGroups lists it there when it gets its first draw of a pass). */
    readonly siblings: ClassGroups,
  ) {}

  /** Gathers the draw of the object in `slot`. */
  add(slot: number): void {
    if (this.count === this.slots.length) {
      const larger = new Uint32Array(this.slots.length * 2);
      larger.set(this.slots);
      this.slots = larger;
    }
    this.slots[this.count++] = slot;
  }
}

/** The groups of one material class, and those of them with draws this pass. */
export interface ClassGroups {
  readonly byGeometry: Map<MeshData, CopyGroup>;
  readonly gathered: CopyGroup[];
  length: number;
}

/**
 * The draws a pass has gathered so far, by material class and geometry. {@link pack} lists the
 * groups class by class (classes in the order first met), so that draws of one material follow
 * each other and share its uniforms. Groups are kept from pass to pass, and each slot remembers
 * the group it last went to (a slot draws the same geometry in the same class pass after pass),
 * so a steady scene gathers without allocating or looking anything up.
 */
export class CopyGroups {
  private readonly byClass = new WeakMap<MaterialClass, ClassGroups>();
  private readonly classes: ClassGroups[] = [];
  private classCount = 0;
  private readonly ordered: CopyGroup[] = [];
  /** Per slot, the group it was last gathered into. */
  private readonly lastGroup: (CopyGroup | undefined)[] = [];
  /** How many draws were gathered since the last {@link clear}. */
  pending = 0;
  /** How many groups {@link pack} listed. */
  length = 0;
  /** The slots of the groups of more than one draw, in group order ({@link pack}). */
  packed = new Uint32Array(256);

  /** Gathers the draw of `data` by the object in `slot`, of `materialClass`. */
  add(slot: number, data: MeshData, materialClass: MaterialClass): void {
    let group = this.lastGroup[slot];
    if (group === undefined || group.data !== data || group.materialClass !== materialClass) {
      group = this.groupOf(data, materialClass);
      this.lastGroup[slot] = group;
    }
    if (group.count === 0) {
      const groups = group.siblings;
      if (groups.length === 0) this.classes[this.classCount++] = groups;
      groups.gathered[groups.length++] = group;
    }
    group.add(slot);
    this.pending++;
  }

  /** The i-th group {@link pack} listed. */
  group(i: number): CopyGroup {
    return this.ordered[i];
  }

  /**
   * Lists the groups class by class (then {@link group} and {@link length} read them) and writes
   * the slots of every group of more than one draw, in that order, into {@link packed}; how many.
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
    if (this.packed.length < copies) this.packed = new Uint32Array(Math.max(copies, this.packed.length * 2));
    const packed = this.packed;
    let at = 0;
    for (let i = 0; i < length; i++) {
      const group = this.ordered[i];
      if (group.count < 2) continue;
      const slots = group.slots;
      for (let k = 0; k < group.count; k++) packed[at + k] = slots[k];
      at += group.count;
    }
    return at;
  }

  /** Empties every group (after they were drawn). */
  clear(): void {
    for (let c = 0; c < this.classCount; c++) {
      const groups = this.classes[c];
      for (let i = 0; i < groups.length; i++) groups.gathered[i].count = 0;
      groups.length = 0;
    }
    this.classCount = 0;
    this.length = 0;
    this.pending = 0;
  }

  private groupOf(data: MeshData, materialClass: MaterialClass): CopyGroup {
    let groups = this.byClass.get(materialClass);
    if (groups === undefined) {
      groups = { byGeometry: new Map(), gathered: [], length: 0 };
      this.byClass.set(materialClass, groups);
    }
    let group = groups.byGeometry.get(data);
    if (group === undefined) {
      group = new CopyGroup(data, materialClass, groups);
      groups.byGeometry.set(data, group);
    }
    return group;
  }
}
