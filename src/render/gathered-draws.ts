import { mat4, type ReadonlyMat4 } from 'gl-matrix';
import type { MeshData } from '../geometry/mesh-data.js';
import { CopyBuffer } from '../gl/copy-buffer.js';
import type { FrameStats, GLDevice } from '../gl/gl-device.js';
import type { GpuMesh } from '../gl/gpu-mesh.js';
import { MATERIAL_MAPS, type MeshMaterial } from '../scene/material.js';
import type { SceneObject } from '../scene/scene-object.js';
import { CopyGroups, type CopyGroup } from './copy-groups.js';
import { CopyTable } from './copy-table.js';
import type { GpuUses } from './gpu-uses.js';
import { MaterialClasses, type MaterialClass } from './material-classes.js';

const identity = mat4.create();
const copyModel = mat4.create();

/** What the gathered draws need of the frame context: a draw set up but for its call. */
export interface DrawPreparer {
  /**
   * Binds the program and sets the uniforms and textures of `object`'s draw of `data` (as
   * `copies` of a gathered draw, placed by the copy table, or alone by `model`); null while its
   * program compiles in a frame that waits for none.
   */
  prepareGathered(object: SceneObject, data: MeshData, model: ReadonlyMat4, material: MeshMaterial, copies: boolean): GpuMesh | null;
}

/** Whether a mesh drawn after `before` in the same material takes the same program (the same vertex inputs). */
function sameInputs(mesh: GpuMesh, before: GpuMesh): boolean {
  return mesh.hasColors === before.hasColors && mesh.hasUvs === before.hasUvs && mesh.hasUvs1 === before.hasUvs1;
}

/**
 * Draws of one geometry in equal materials, gathered over a pass and drawn as one instanced draw
 * per group (RendererSettings.instancing): the draw queue gathers the plain MeshObjects that
 * the frame's {@link CopyTable} admits, by their slot, and has them drawn before anything it
 * did not gather.
 */
export class GatheredDraws {
  private readonly groups = new CopyGroups();
  private readonly classes = new MaterialClasses();
  readonly table: CopyTable;
  /** The slots of a pass's gathered draws, uploaded once a {@link draw}. */
  private readonly buffer: CopyBuffer;
  private readonly stats: FrameStats;
  /** GpuUses.releases when the table's holds were last known good (holdForCopies). */
  private releases = 0;

  constructor(
    device: GLDevice,
    private readonly uses: GpuUses,
  ) {
    this.buffer = new CopyBuffer(device);
    this.table = new CopyTable(device);
    this.stats = device.stats;
  }

  /** How many draws wait to be drawn. */
  get pending(): number {
    return this.groups.pending;
  }

  /**
   * Starts a frame: materials are sorted into classes again (a page may have edited one), and
   * the copy table is built for `objects` (nothing gathers unless `enabled`).
   */
  beginFrame(objects: readonly SceneObject[], enabled: boolean): void {
    this.classes.beginFrame();
    this.table.update(objects, this.classes, enabled);
    // An object let go of since may have taken a hold with it: every slot holds again.
    if (this.uses.releases !== this.releases) {
      this.releases = this.uses.releases;
      this.table.held.fill(undefined);
      this.table.heldBefore.fill(undefined);
    }
  }

  /** Gathers the draw of `data` by the object in `slot`, admitted in `materialClass` (the table's CopyTable.classAt). */
  add(slot: number, data: MeshData, materialClass: MaterialClass): void {
    this.groups.add(slot, data, materialClass);
  }

  /**
   * Draws what was gathered, in the pass state applied now: every slot uploaded in one buffer
   * first, each group of two or more in one instanced draw, class by class (a group in the class
   * and with the vertex inputs of the one before keeps its program and material uniforms), then
   * each group of one as a plain draw. While the instanced variant compiles (a frame that waits
   * for none), a group's copies are drawn one by one instead, so no copy is left out for it.
   */
  draw(preparer: DrawPreparer): void {
    const groups = this.groups;
    if (groups.pending === 0) return;
    try {
      const length = groups.pack();
      const buffer = length > 0 ? this.buffer.upload(groups.packed, length) : null;
      const table = this.table;
      let first = 0;
      let before: CopyGroup | null = null;
      let beforeMesh: GpuMesh | null = null;
      for (let i = 0; i < groups.length; i++) {
        const group = groups.group(i);
        if (group.count < 2) continue;
        const leader = table.object(group.slots[0]);
        const material = table.material(group.slots[0]);
        let mesh: GpuMesh | null = null;
        // Set up by the group before (its program, uniforms and textures): the first object holds nothing yet.
        let unheld = 0;
        if (before !== null && before.materialClass === group.materialClass && !material.normalMap && !material.clearcoatNormalMap) {
          mesh = this.uses.mesh(leader, group.data);
          if (sameInputs(mesh, beforeMesh!)) unheld = 1;
          else mesh = null;
        }
        mesh ??= preparer.prepareGathered(leader, group.data, identity, material, true);
        if (mesh === null) {
          for (let k = 0; k < group.count; k++) this.drawOne(preparer, group, k);
          before = beforeMesh = null;
        } else {
          mesh.drawCopies(buffer!, first, group.count);
          this.holdForCopies(group, material, 1 - unheld);
          this.stats.gatheredDraws += group.count;
          before = group;
          beforeMesh = mesh;
        }
        first += group.count;
      }
      for (let i = 0; i < groups.length; i++) {
        const group = groups.group(i);
        if (group.count === 1) this.drawOne(preparer, group, 0);
      }
    } finally {
      groups.clear();
    }
  }

  /** Frees the buffer of slots and the copy table's texture; safe to call twice. */
  dispose(): void {
    this.buffer.dispose();
    this.table.dispose();
  }

  /** Draws copy `k` of `group` on its own, by its own matrix and material. */
  private drawOne(preparer: DrawPreparer, group: CopyGroup, k: number): void {
    const slot = group.slots[k];
    const table = this.table;
    preparer.prepareGathered(table.object(slot), group.data, table.model(slot, copyModel), table.material(slot), false)?.draw();
  }

  /**
   * Every object of the group holds the mesh and textures the group's draw used, as it would
   * have by drawing alone: the first object leaving the scene must not free what the rest draw.
   * A slot whose object holds this geometry for a gathered draw already (CopyTable.held and
   * heldBefore, its last two: kept while the slot's object and class stay and no object is let
   * go of, GpuUses.releases) holds its textures too (they are its class's): two array reads
   * instead of the holds' lookups.
   * `from`: the first copy to hold (1 when the group's draw set up the first one's).
   */
  private holdForCopies(group: CopyGroup, material: MeshMaterial, from: number): void {
    const table = this.table;
    const held = table.held;
    const heldBefore = table.heldBefore;
    const data = group.data;
    const slots = group.slots;
    for (let k = from; k < group.count; k++) {
      const slot = slots[k];
      if (held[slot] === data || heldBefore[slot] === data) continue;
      const object = table.object(slot);
      this.uses.mesh(object, data);
      let holdsAll = true;
      for (let i = 0; i < MATERIAL_MAPS.length; i++) {
        const texture = material[MATERIAL_MAPS[i]];
        // A texture left for a later frame's upload budget is held when it is asked for again.
        if (texture && this.uses.texture(object, texture) === null) holdsAll = false;
      }
      if (!holdsAll) continue;
      heldBefore[slot] = held[slot];
      held[slot] = data;
    }
  }
}
