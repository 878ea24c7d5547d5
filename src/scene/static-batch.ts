import { mat4, vec3, vec4 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import { boundingSphere } from '../geometry/bounding-sphere.js';
import { mergeMeshes, type PlacedMesh } from '../geometry/merge-meshes.js';
import type { MeshData } from '../geometry/mesh-data.js';
import type { DrawContext } from './draw-context.js';
import { InstancedMesh } from './instanced-mesh.js';
import type { MeshMaterial } from './material.js';
import { materialKey } from './material-key.js';
import { MeshObject } from './mesh-object.js';
import type { SceneObject } from './scene-object.js';

/** Options of a {@link StaticBatch}. */
export interface StaticBatchOptions {
  /**
   * The most triangles one merged draw holds (default 16,384): a material's meshes are split
   * into spatially compact pieces of at most this many (a single larger mesh stays whole). A
   * pass culls each piece, and each object in a piece partly in view, so the size does not
   * change what is drawn: larger pieces make fewer draws and more per-object tests in the
   * pieces a view cuts (on the bench's showroom 16,384 makes 268 draws a frame instead of
   * 783 for 4,096, in the same or less JS time; 65,536 gave no more).
   */
  maxTriangles?: number;
}

/** The default of {@link StaticBatchOptions.maxTriangles}. */
export const STATIC_BATCH_MAX_TRIANGLES = 16384;

/**
 * One merged draw: the meshes of one material near each other, in world space, each a run of
 * the merged index array in the order they were merged.
 */
interface Piece {
  readonly mesh: MeshData;
  readonly material: MeshMaterial;
  readonly castsShadow: boolean;
  readonly center: vec3;
  readonly radius: number;
  /** Each member's world sphere: x, y, z, radius. */
  readonly spheres: Float32Array;
  /** Each member's run of the index array: its index count, and its first index's byte offset. */
  readonly counts: Int32Array;
  readonly offsets: Int32Array;
}

/** A mesh to merge, with what the split sorts it by. */
interface Member extends PlacedMesh {
  readonly center: vec4;
  readonly triangles: number;
}

const IDENTITY = mat4.create();
const memberCenter = vec3.create();

/**
 * Many still {@link MeshObject}s drawn as a few merged meshes: the objects' triangles are
 * baked into world space once, grouped by equal material (every field equal, textures the same
 * objects) and split into spatially compact pieces, each one draw a pass and culled on its own
 * (the view's, each reflection's and the shadow map's frustum); a piece partly in view draws only
 * the runs of its objects in view, so a pass draws the triangles it would one by one. 2,000 boxes
 * in 30 colours cost a few dozen draws a pass instead of 2,000. The objects are read when the batch is made: moving
 * them, or changing their materials, afterwards changes nothing; make a new batch instead. Add
 * the batch to the scene in place of the objects.
 *
 * ```ts
 * const boxes = positions.map((position) => new MeshObject(box, { position, color }));
 * element.scene.add(new StaticBatch(boxes));
 * ```
 */
export class StaticBatch implements SceneObject {
  /** Hides or shows every piece. */
  visible = true;
  /** Whether the pieces of shadow-casting objects are drawn into the shadow map (true when any object cast one). */
  castsShadow: boolean;
  private readonly pieces: Piece[] = [];
  private readonly bounds = vec4.create();
  /** The runs one partly visible piece draws (sized for the piece with the most members). */
  private runCounts = new Int32Array(0);
  private runOffsets = new Int32Array(0);

  /**
   * @throws PlanarMirrorError when an object is not a MeshObject, is an InstancedMesh (already
   *   one draw), or is see-through (`alphaMode: 'blend'`, drawn far to near on its own)
   */
  constructor(objects: readonly MeshObject[], options: StaticBatchOptions = {}) {
    const maxTriangles = options.maxTriangles ?? STATIC_BATCH_MAX_TRIANGLES;
    if (!(Number.isFinite(maxTriangles) && maxTriangles >= 1)) {
      throw new PlanarMirrorError(`maxTriangles must be a number of at least 1 (got ${String(maxTriangles)})`);
    }
    const groups = new Map<string, { material: MeshMaterial; castsShadow: boolean; members: Member[] }>();
    for (let i = 0; i < objects.length; i++) {
      const object = objects[i];
      if (!(object instanceof MeshObject) || object instanceof InstancedMesh) {
        throw new PlanarMirrorError(`StaticBatch takes MeshObjects (object ${i} is ${object instanceof InstancedMesh ? 'an InstancedMesh' : typeof object})`);
      }
      if (object.material.alphaMode === 'blend') {
        throw new PlanarMirrorError(`StaticBatch cannot merge see-through objects (object ${i} has alphaMode 'blend'): add it to the scene on its own`);
      }
      if (!object.visible) continue;
      const mesh = object.geometry;
      const key = `${materialKey(object.material)}|${object.castsShadow}|${layout(mesh)}`;
      let group = groups.get(key);
      if (!group) {
        group = { material: copyMaterial(object.material), castsShadow: object.castsShadow, members: [] };
        groups.set(key, group);
      }
      const center = vec4.create();
      object.getBoundingSphere(center);
      group.members.push({ mesh, model: mat4.clone(object.modelMatrix()), center, triangles: mesh.indices.length / 3 });
    }
    for (const group of groups.values()) this.split(group.members, group.material, group.castsShadow, maxTriangles);
    this.castsShadow = this.pieces.some((piece) => piece.castsShadow);
    this.fitBounds();
  }

  /** How many merged meshes there are: the most draws the batch makes in one pass. */
  get pieceCount(): number {
    return this.pieces.length;
  }

  /** A sphere around every piece (false for an empty batch). */
  getBoundingSphere(out: vec4): boolean {
    vec4.copy(out, this.bounds);
    return this.pieces.length > 0;
  }

  /** Never changes: what the batch draws was fixed when it was made (the shadow map is kept). */
  drawVersion(): number {
    return 0;
  }

  /**
   * Draws what the pass can see of each piece (in the shadow pass, of each that casts
   * shadows): a piece wholly in view in one draw, a piece partly in view as the runs of its
   * members in view (one call with `WEBGL_multi_draw`), so culling is as fine as the objects'
   * own and the draws stay one a piece.
   */
  draw(context: DrawContext): void {
    const shadow = context.pass === 'shadow';
    const pieces = this.pieces;
    for (let i = 0; i < pieces.length; i++) {
      const piece = pieces[i];
      if (shadow && !piece.castsShadow) continue;
      if (!context.sphereVisible(piece.center, piece.radius)) continue;
      if (piece.counts.length === 1 || context.sphereInside(piece.center, piece.radius)) {
        context.drawMesh(piece.mesh, IDENTITY, piece.material);
        continue;
      }
      const runs = this.visibleRuns(context, piece);
      if (runs === 1 && this.runCounts[0] === piece.mesh.indices.length) context.drawMesh(piece.mesh, IDENTITY, piece.material);
      else if (runs > 0) context.drawMeshRanges(piece.mesh, IDENTITY, piece.material, this.runCounts, this.runOffsets, runs);
    }
  }

  /**
   * Fills the run arrays with the piece's members in view, neighbours joined (members lie in
   * the index array one after another, in their order); returns how many runs.
   */
  private visibleRuns(context: DrawContext, piece: Piece): number {
    const { spheres, counts, offsets } = piece;
    const runCounts = this.runCounts, runOffsets = this.runOffsets;
    let runs = 0;
    let open = false;
    for (let m = 0; m < counts.length; m++) {
      vec3.set(memberCenter, spheres[4 * m], spheres[4 * m + 1], spheres[4 * m + 2]);
      if (!context.sphereVisible(memberCenter, spheres[4 * m + 3])) {
        open = false;
        continue;
      }
      if (open) {
        runCounts[runs - 1] += counts[m];
      } else {
        runCounts[runs] = counts[m];
        runOffsets[runs] = offsets[m];
        runs++;
        open = true;
      }
    }
    return runs;
  }

  /**
   * Halves `members` at the median of their centres along the axis they spread most on, until
   * a part holds at most `maxTriangles` (or one mesh), then merges each part.
   */
  private split(members: Member[], material: MeshMaterial, castsShadow: boolean, maxTriangles: number): void {
    let triangles = 0;
    for (const member of members) triangles += member.triangles;
    if (triangles <= maxTriangles || members.length === 1) {
      const mesh = mergeMeshes(members);
      const sphere = boundingSphere(vec4.create(), mesh.positions);
      const spheres = new Float32Array(4 * members.length);
      const counts = new Int32Array(members.length);
      const offsets = new Int32Array(members.length);
      let first = 0;
      for (let m = 0; m < members.length; m++) {
        spheres.set(members[m].center, 4 * m);
        counts[m] = members[m].mesh.indices.length;
        offsets[m] = first * mesh.indices.BYTES_PER_ELEMENT;
        first += counts[m];
      }
      if (members.length > this.runCounts.length) {
        this.runCounts = new Int32Array(members.length);
        this.runOffsets = new Int32Array(members.length);
      }
      this.pieces.push({ mesh, material, castsShadow, center: vec3.fromValues(sphere[0], sphere[1], sphere[2]), radius: sphere[3], spheres, counts, offsets });
      return;
    }
    let axis = 0;
    let widest = -1;
    for (let k = 0; k < 3; k++) {
      let min = Infinity, max = -Infinity;
      for (const member of members) {
        min = Math.min(min, member.center[k]);
        max = Math.max(max, member.center[k]);
      }
      if (max - min > widest) {
        widest = max - min;
        axis = k;
      }
    }
    members.sort((a, b) => a.center[axis] - b.center[axis]);
    const half = members.length >> 1;
    this.split(members.slice(0, half), material, castsShadow, maxTriangles);
    this.split(members.slice(half), material, castsShadow, maxTriangles);
  }

  /** A sphere around every piece's sphere. */
  private fitBounds(): void {
    const min = [Infinity, Infinity, Infinity];
    const max = [-Infinity, -Infinity, -Infinity];
    for (const piece of this.pieces) {
      for (let k = 0; k < 3; k++) {
        min[k] = Math.min(min[k], piece.center[k] - piece.radius);
        max[k] = Math.max(max[k], piece.center[k] + piece.radius);
      }
    }
    if (this.pieces.length === 0) return;
    const center = vec3.fromValues((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2);
    let radius = 0;
    for (const piece of this.pieces) radius = Math.max(radius, vec3.distance(center, piece.center) + piece.radius);
    vec4.set(this.bounds, center[0], center[1], center[2], radius);
  }
}

/** Which optional vertex arrays a mesh has: meshes merge only with meshes of the same layout. */
function layout(mesh: MeshData): string {
  return `${mesh.uvs ? 'u' : ''}${mesh.uvs1 ? 'v' : ''}${mesh.tangents ? 't' : ''}${mesh.colors ? 'c' : ''}`;
}

/** A copy of the material's fields (colours copied, textures shared): later edits of the object's do not reach the batch. */
function copyMaterial(material: MeshMaterial): MeshMaterial {
  const copy: Record<string, unknown> = { ...material };
  for (const name of Object.keys(copy)) {
    const value = copy[name];
    if (value instanceof Float32Array || Array.isArray(value)) copy[name] = value.slice();
  }
  return Object.freeze(copy) as unknown as MeshMaterial;
}
