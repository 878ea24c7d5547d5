import { mat4, type ReadonlyMat4 } from 'gl-matrix';
import type { MeshData } from '../geometry/mesh-data.js';
import { CopyBuffer } from '../gl/copy-buffer.js';
import type { FrameStats, GLDevice } from '../gl/gl-device.js';
import type { GpuMesh } from '../gl/gpu-mesh.js';
import { MATERIAL_MAPS, type MeshMaterial } from '../scene/material.js';
import type { SceneObject } from '../scene/scene-object.js';
import { CopyGroups, type CopyGroup } from './copy-groups.js';
import type { GpuUses } from './gpu-uses.js';
import { MaterialClasses, type MaterialClass } from './material-classes.js';

const identity = mat4.create();
const copyModel = mat4.create();

/** What the gathered draws need of the frame context: a draw set up but for its call. */
export interface DrawPreparer {
  /**
   * Binds the program and sets the uniforms and textures of `object`'s draw of `data` (as
   * `copies` of a gathered draw, placed by their own matrices, or alone by `model`); null
   * while its program compiles in a frame that waits for none.
   */
  prepareGathered(object: SceneObject, data: MeshData, model: ReadonlyMat4, material: MeshMaterial, copies: boolean): GpuMesh | null;
}

/** Whether a mesh drawn after `before` in the same material takes the same program (the same vertex inputs). */
function sameInputs(mesh: GpuMesh, before: GpuMesh): boolean {
  return mesh.hasColors === before.hasColors && mesh.hasUvs === before.hasUvs && mesh.hasUvs1 === before.hasUvs1;
}

/**
 * Draws of one geometry in equal materials, gathered over a pass and drawn as one instanced draw
 * per group (RendererSettings.instancing): the frame context gathers the draws of MeshObjects
 * that draw nothing else, and draws them before anything it was not allowed to gather.
 */
export class GatheredDraws {
  private readonly groups = new CopyGroups();
  private readonly classes = new MaterialClasses();
  /** The gathered draws' matrices, uploaded once a {@link draw}. */
  private readonly buffer: CopyBuffer;
  private readonly stats: FrameStats;
  /** What each object last held for a gathered draw (holdForCopies). */
  private readonly held = new WeakMap<SceneObject, { data: MeshData; materialClass: MaterialClass; releases: number }>();

  constructor(
    device: GLDevice,
    private readonly uses: GpuUses,
  ) {
    this.buffer = new CopyBuffer(device);
    this.stats = device.stats;
  }

  /** How many draws wait to be drawn. */
  get pending(): number {
    return this.groups.pending;
  }

  /** Starts a frame: materials are sorted into classes again (a page may have edited one). */
  beginFrame(): void {
    this.classes.beginFrame();
  }

  /** Whether a draw of `material` placed by `model` can be gathered. */
  gathers(material: MeshMaterial, model: ReadonlyMat4): boolean {
    if (material.alphaMode === 'blend' || (material.transmission ?? 0) > 0) return false;
    // The fourth row carries the copy's material: only an affine matrix leaves it free.
    if (model[3] !== 0 || model[7] !== 0 || model[11] !== 0 || model[15] !== 1) return false;
    // A mirroring matrix turns the winding: drawn alone (its copies would share one face state).
    return mat4.determinant(model) > 0;
  }

  /**
   * Gathers `object`'s draw of `data` (its matrix copied: a caller may reuse it); `colour`: a
   * colour pass, whose copies carry their own colour, metalness and roughness.
   */
  add(object: SceneObject, data: MeshData, material: MeshMaterial, model: ReadonlyMat4, colour: boolean): void {
    this.groups.add(object, data, material, this.classes.classOf(material), model, colour);
  }

  /**
   * Draws what was gathered, in the pass state applied now: every matrix uploaded in one buffer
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
      let first = 0;
      let before: CopyGroup | null = null;
      let beforeMesh: GpuMesh | null = null;
      for (let i = 0; i < groups.length; i++) {
        const group = groups.group(i);
        if (group.count < 2) continue;
        const material = group.material;
        let mesh: GpuMesh | null = null;
        // Set up by the group before (its program, uniforms and textures): the first object holds nothing yet.
        let unheld = 0;
        if (before !== null && before.materialClass === group.materialClass && !material.normalMap && !material.clearcoatNormalMap) {
          mesh = this.uses.mesh(group.objects[0]!, group.data);
          if (sameInputs(mesh, beforeMesh!)) unheld = 1;
          else mesh = null;
        }
        mesh ??= preparer.prepareGathered(group.objects[0]!, group.data, identity, material, true);
        if (mesh === null) {
          for (let k = 0; k < group.count; k++) this.drawOne(preparer, group, k);
          before = beforeMesh = null;
        } else {
          mesh.drawCopies(buffer!, first, group.count);
          this.holdForCopies(group, 1 - unheld);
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

  /** Frees the buffer of gathered matrices; safe to call twice. */
  dispose(): void {
    this.buffer.dispose();
  }

  /** Draws copy `k` of `group` on its own, by its own matrix (its fourth row put back) and material. */
  private drawOne(preparer: DrawPreparer, group: CopyGroup, k: number): void {
    const matrices = group.matrices;
    for (let i = 0; i < 16; i++) copyModel[i] = matrices[k * 16 + i];
    copyModel[3] = copyModel[7] = copyModel[11] = 0;
    copyModel[15] = 1;
    preparer.prepareGathered(group.objects[k]!, group.data, copyModel, group.materials[k]!, false)?.draw();
  }

  /**
   * Every object of the group holds the mesh and textures the group's draw used, as it would
   * have by drawing alone: the first object leaving the scene must not free what the rest draw.
   * An object that held this geometry in this class at its last gathered draw, with no object
   * let go of since (GpuUses.releases), holds them still: one lookup instead of the holds'.
   * `from`: the first object to hold (1 when the group's draw set up the first one's).
   */
  private holdForCopies(group: CopyGroup, from: number): void {
    const material = group.material;
    const held = this.held;
    const releases = this.uses.releases;
    for (let k = from; k < group.count; k++) {
      const object = group.objects[k]!;
      const last = held.get(object);
      if (last !== undefined && last.data === group.data && last.materialClass === group.materialClass && last.releases === releases) continue;
      this.uses.mesh(object, group.data);
      for (let i = 0; i < MATERIAL_MAPS.length; i++) {
        const texture = material[MATERIAL_MAPS[i]];
        if (texture) this.uses.texture(object, texture);
      }
      if (last === undefined) held.set(object, { data: group.data, materialClass: group.materialClass, releases });
      else {
        last.data = group.data;
        last.materialClass = group.materialClass;
        last.releases = releases;
      }
    }
  }
}
