import { materialKey } from '../scene/material-key.js';
import type { MeshMaterial } from '../scene/material.js';
import { isPerCopyField, PER_COPY_FIELDS } from './copy-material.js';

/** Past this many classes the registry starts again (a colour animated every frame makes one a frame). */
const MAX_CLASSES = 1024;

/**
 * Materials equal in every field (numbers, colours element by element, textures by identity)
 * but those each copy of a gathered draw carries itself (PER_COPY_FIELDS: colour, metalness,
 * roughness), whichever objects hold them: draws of one geometry in one class can be one
 * instanced draw.
 * `snapshot` is a copy of the fields when the class was made, so editing a material in place
 * moves it out of its class rather than changing the class.
 */
export interface MaterialClass {
  readonly snapshot: Readonly<Record<string, unknown>>;
  /** How many fields `snapshot` holds (a material with one more is not equal). */
  readonly fieldCount: number;
}

interface ClassEntry {
  materialClass: MaterialClass;
  /** The frame this material was last compared with its class's snapshot. */
  checkedFrame: number;
}

function isArrayLike(value: unknown): value is ArrayLike<number> {
  return typeof value === 'object' && value !== null && 'length' in value;
}

/** Whether `material` has the same fields with the same values as `materialClass`'s snapshot, PER_COPY_FIELDS aside. */
export function inClass(material: MeshMaterial, materialClass: MaterialClass): boolean {
  const record = material as unknown as Record<string, unknown>;
  const snapshot = materialClass.snapshot;
  let count = 0;
  // for...in allocates nothing; own enumerable fields only (a material is a plain object).
  for (const name in record) {
    const value = record[name];
    if (value === undefined || isPerCopyField(name)) continue;
    count++;
    const held = snapshot[name];
    if (value === held) continue;
    if (!isArrayLike(value) || !isArrayLike(held) || value.length !== held.length) return false;
    for (let i = 0; i < value.length; i++) if (value[i] !== held[i]) return false;
  }
  return count === materialClass.fieldCount;
}

function snapshotOf(material: MeshMaterial): Record<string, unknown> {
  const record = material as unknown as Record<string, unknown>;
  const snapshot: Record<string, unknown> = {};
  for (const name in record) {
    const value = record[name];
    if (value === undefined || isPerCopyField(name)) continue;
    // Colours are copied (they are edited in place); textures and scalars are kept as they are.
    snapshot[name] = isArrayLike(value) ? Array.from(value) : value;
  }
  return snapshot;
}

/**
 * Sorts materials into classes of equal ones, once a frame each: a material keeps its class
 * while a comparison with the class's snapshot says it is unchanged (no string is built then),
 * and is looked up by its {@link materialKey} (PER_COPY_FIELDS left out) when new or edited.
 */
export class MaterialClasses {
  private readonly byKey = new Map<string, MaterialClass>();
  private readonly entries = new WeakMap<MeshMaterial, ClassEntry>();
  private frame = 0;

  /** Starts a frame: each material is compared with its class again, in case it was edited. */
  beginFrame(): void {
    this.frame++;
  }

  /** The class of `material` this frame. */
  classOf(material: MeshMaterial): MaterialClass {
    const entry = this.entries.get(material);
    if (entry !== undefined) {
      if (entry.checkedFrame === this.frame) return entry.materialClass;
      if (inClass(material, entry.materialClass)) {
        entry.checkedFrame = this.frame;
        return entry.materialClass;
      }
    }
    const key = materialKey(material, PER_COPY_FIELDS);
    let materialClass = this.byKey.get(key);
    if (materialClass === undefined) {
      if (this.byKey.size >= MAX_CLASSES) this.byKey.clear();
      const snapshot = snapshotOf(material);
      materialClass = { snapshot, fieldCount: Object.keys(snapshot).length };
      this.byKey.set(key, materialClass);
    }
    if (entry !== undefined) {
      entry.materialClass = materialClass;
      entry.checkedFrame = this.frame;
    } else {
      this.entries.set(material, { materialClass, checkedFrame: this.frame });
    }
    return materialClass;
  }
}
