import { mat4, vec3, vec4 } from 'gl-matrix';
import type { AnimationClip } from '../../animation/animation-clip.js';
import { PlanarMirrorError } from '../../errors.js';
import type { NodeTree } from '../../animation/node-tree.js';
import { PoseBlender } from '../../animation/pose-blend.js';
import type { Skin } from '../../animation/skin.js';
import { boundingSphere, transformSphere } from '../../geometry/bounding-sphere.js';
import type { Bounds } from '../../geometry/mesh-data.js';
import type { DrawContext } from '../../scene/draw-context.js';
import { ModelTransform } from '../../scene/model-transform.js';
import type { SceneObject } from '../../scene/scene-object.js';
import type { ModelPart } from './model-part.js';
import type { PunctualLight, PunctualLightSet } from '../../scene/punctual-lights.js';
import { PoseBounds } from './pose-bounds.js';
import { detailLevels, prepareDetailPartsOnAdd } from '../../scene/detail-library.js';
import { canShadeWithBakedNormals } from '../../scene/baked-normals.js';
import { drawPartLevel } from './part-level.js';
import { addModelLights } from './model-light-placement.js';

const center = vec3.create();

/** What a loaded model is made of (gltf-scene.ts builds it). */
export interface GLTFModelContents {
  readonly parts: readonly ModelPart[];
  readonly nodes: NodeTree;
  readonly skins: readonly Skin[];
  readonly animations: readonly AnimationClip[];
  /** The bounds of every vertex in the rest pose, in the model's space. */
  readonly localBounds: Bounds;
  /** The bounds of every vertex in the rest pose and in every pose of every animation, in the model's space. */
  readonly motionBounds: Bounds;
  readonly problems: readonly string[];
  /** KHR_materials_variants: the variants' names, in the file's order (none: empty). */
  readonly variants?: readonly string[];
  /** KHR_lights_punctual: the lights on its nodes (none: empty). */
  readonly lights?: readonly PunctualLight[];
}

/**
 * A loaded glTF scene (`loadGLTF`): its node hierarchy, its parts (one per primitive
 * under each node, skinned and morphed where the file says), its animations, drawn under the
 * model's own `position`, `rotation` and `scale` (mutable vectors, as on the built-in shapes;
 * after changing them, `element.requestRender()`). {@link GLTFModel.pose} sets it to an animation at a
 * time (an element with `src` does this as it plays); drawing allocates nothing, and the
 * parts' matrices are rebuilt only when the model moves or is posed.
 */
export class GLTFModel implements SceneObject {
  visible = true;
  castsShadow = true;
  /**
   * Whether a rigid primitive may draw a simplified level of itself where its image is small
   * enough that the level moves its surface by under half a pixel (as a MeshObject's
   * `levelOfDetail`); the shadow map always gets the full primitive. False draws every
   * primitive in full. Skinned, morphed and instanced primitives always draw in full.
   */
  levelOfDetail = true;
  /** The primitives under their nodes, in the file's scene order. */
  readonly parts: readonly ModelPart[];
  /** The node hierarchy (names, parents, rest and current transforms, morph weights). */
  readonly nodes: NodeTree;
  readonly skins: readonly Skin[];
  /** The animations, in the file's order: each with its `name` and `duration` in seconds. */
  readonly animations: readonly AnimationClip[];
  /**
   * What was left out of the file, each a sentence naming it and why (an animation whose times
   * are not increasing, a sampler whose arrays disagree): the model is drawn without it.
   */
  readonly problems: readonly string[];
  /**
   * The names of the model's material variants (KHR_materials_variants), in the file's order;
   * empty for a model without. {@link GLTFModel.setVariant} shows one.
   */
  readonly variants: readonly string[];
  /**
   * The lights its nodes carry (KHR_lights_punctual), at most 8 (`MAX_PUNCTUAL_LIGHTS`): a
   * `<planar-mirror>` shades with them (`model-lights`), posed and placed with the model.
   */
  readonly lights: readonly PunctualLight[];
  /** The name of the variant shown, or null for the materials the file gives its primitives. */
  get variant(): string | null {
    return this.shownVariant;
  }
  private shownVariant: string | null = null;
  /** The bounds of every part in the model's own space, in the rest pose (before position, rotation, scale; as {@link GLTFModel.worldBounds} measures). */
  readonly localBounds: Bounds;
  /** The bounds of every pose of every animation and the rest pose, in the model's own space: what framing, culling and the depth fit use. */
  readonly motionBounds: Bounds;
  private readonly transform = new ModelTransform();
  /** Where the model's origin stands in the world. */
  readonly position: vec3 = this.transform.position;
  /** Radians about X, Y, Z (applied as MeshObject applies them). */
  readonly rotation: vec3 = this.transform.rotation;
  /** Per axis; a zero is drawn as 1e-6. */
  readonly scale: vec3 = this.transform.scale;
  private readonly motionSphere = vec4.create();
  private poseBounds: PoseBounds | null = null;
  /** One part per distinct deformation (parts of one node share theirs): what a pose updates. */
  private readonly posedParts: ModelPart[];
  /** Each part's bounding sphere (x, y, z, r) in its mesh's space, and in the world as last drawn. */
  private readonly partSpheres: vec4[];
  private readonly worldSpheres: vec4[];
  private builtVersion = -1;
  private posed = true;
  /** Counts poses and moves: {@link GLTFModel.drawVersion}. */
  private version = 0;
  private versionTransform = -1;
  private blender: PoseBlender | null = null;

  /** Made by loadGLTF from what it read and checked (a page gets its models from loadGLTF). */
  constructor(contents: GLTFModelContents) {
    this.parts = contents.parts;
    this.nodes = contents.nodes;
    this.skins = contents.skins;
    this.animations = contents.animations;
    this.problems = contents.problems;
    this.variants = contents.variants ?? [];
    this.lights = contents.lights ?? [];
    this.motionBounds = contents.motionBounds;
    this.localBounds = contents.localBounds;
    const seen = new Set<unknown>();
    this.posedParts = this.parts.filter((part) => part.deformation !== null && !seen.has(part.deformation) && seen.add(part.deformation));
    const { min, max } = this.motionBounds;
    vec4.set(
      this.motionSphere,
      (min[0] + max[0]) / 2, (min[1] + max[1]) / 2, (min[2] + max[2]) / 2,
      Math.hypot(max[0] - min[0], max[1] - min[1], max[2] - min[2]) / 2,
    );
    this.partSpheres = this.parts.map((part) => {
      const sphere = boundingSphere(vec4.create(), part.mesh.positions);
      if (!part.instances) return sphere;
      // Copies are culled as a group: a sphere around all of them, in the node's space.
      part.instances.updateBounds(sphere);
      return vec4.clone(part.instances.bounds);
    });
    this.worldSpheres = this.parts.map(() => vec4.create());
    this.syncParts();
    prepareDetailPartsOnAdd(this, () => {
      if (this.levelOfDetail) for (const part of this.parts) if (!part.deformation && !part.instances) detailLevels(part.mesh, canShadeWithBakedNormals(part.material));
    });
  }

  /** The animation named `name` (the first of that name), or at `index`; null when there is none. */
  animation(nameOrIndex: string | number): AnimationClip | null {
    if (typeof nameOrIndex === 'number') return this.animations[nameOrIndex] ?? null;
    return this.animations.find((clip) => clip.name === nameOrIndex) ?? null;
  }

  /**
   * Poses the model as `animation` is at `time` seconds (clamped to its keys: looping and
   * playing are the caller's, or the element's); null: the rest pose.
   *
   * @throws PlanarMirrorError for a name or index the model has no animation of
   */
  pose(animation: AnimationClip | string | number | null, time = 0): void {
    if (animation === null) {
      this.nodes.resetPose();
      this.nodes.updateWorlds();
    } else {
      this.clipOf(animation).pose(this.nodes, time);
    }
    this.posed = true;
    this.version++;
  }

  /** Poses the model between two animations: `from` at `fromTime` mixed with `to` at `toTime`, `amount` of the way (0 to 1). */
  crossfade(from: AnimationClip | string | number, fromTime: number, to: AnimationClip | string | number, toTime: number, amount: number): void {
    this.blender ??= new PoseBlender(this.nodes);
    this.blender.pose(this.nodes, this.clipOf(from), fromTime, this.clipOf(to), toTime, amount);
    this.posed = true;
    this.version++;
  }

  /**
   * Changes when the model is posed or moved (its position, rotation or scale): while it stays,
   * the renderer keeps the shadow map (a paused or still model costs no shadow pass).
   */
  drawVersion(): number {
    this.modelMatrix();
    if (this.versionTransform !== this.transform.version) {
      this.versionTransform = this.transform.version;
      this.version++;
    }
    return this.version;
  }

  /**
   * Shows the material variant named `name` (one of {@link GLTFModel.variants}), or each
   * primitive's own material (null). Only materials change: every variant's textures were read
   * with the model, so the next frame shows it (after `element.requestRender()`).
   *
   * @throws PlanarMirrorError for a name that is not one of the model's variants
   */
  setVariant(name: string | null): void {
    const index = name === null ? -1 : this.variants.indexOf(name);
    if (name !== null && index < 0) {
      throw new PlanarMirrorError(`the model has no variant ${JSON.stringify(name)} (it has ${this.variants.length}${this.variants.length ? `: ${this.variants.map((v) => JSON.stringify(v)).join(', ')}` : ''})`);
    }
    for (const part of this.parts) {
      if (part.variants === undefined || part.ownMaterial === undefined) continue;
      part.material = (index >= 0 ? part.variants[index] : null) ?? part.ownMaterial;
    }
    this.shownVariant = name;
  }

  /**
   * Adds the model's lights to `out` in world space, as the model is placed and posed now
   * (allocates nothing: the element calls it every frame).
   */
  addLightsTo(out: PunctualLightSet): void {
    addModelLights(out, this.lights, this.nodes, this.modelMatrix());
  }

  /** The model's matrix from position, rotation and scale (cached). */
  modelMatrix(): mat4 {
    return this.transform.matrix();
  }

  /**
   * The world-space bounds of the model as it is posed now, under the model's transform: exact
   * for rigid parts (every vertex), the bounds of the joints' boxes for skinned ones.
   */
  worldBounds(): Bounds {
    this.poseBounds ??= new PoseBounds(this.parts, this.skins);
    return this.poseBounds.measure(this.nodes, this.modelMatrix());
  }

  /** The bounds over every pose (motion bounds), so no animated limb is culled or cut by the depth fit. */
  getBoundingSphere(out: vec4): boolean {
    const model = this.modelMatrix();
    vec3.set(center, this.motionSphere[0], this.motionSphere[1], this.motionSphere[2]);
    vec3.transformMat4(center, center, model);
    const s = this.transform.scale;
    out[0] = center[0];
    out[1] = center[1];
    out[2] = center[2];
    out[3] = this.motionSphere[3] * Math.max(Math.abs(s[0]), Math.abs(s[1]), Math.abs(s[2]));
    return true;
  }

  draw(context: DrawContext): void {
    if (this.posed) this.syncParts();
    const parts = this.parts;
    if (this.builtVersion !== this.transform.version) {
      const model = this.modelMatrix();
      for (let i = 0; i < parts.length; i++) {
        const part = parts[i];
        if (part.skin >= 0) mat4.copy(part.world, model);
        else mat4.multiply(part.world, model, part.matrix);
        transformSphere(this.worldSpheres[i], this.partSpheres[i], part.world);
      }
      this.builtVersion = this.transform.version;
    }
    const spheres = this.worldSpheres;
    const simplify = this.levelOfDetail && context.levelOfDetail;
    for (let i = 0; i < parts.length; i++) {
      const part = parts[i];
      if (part.deformation) {
        // Posed vertices leave the rest pose's sphere: culled with the whole model's motion bounds only.
        context.drawMesh(part.mesh, part.world, part.material, part.deformation, part.instances ?? undefined);
        continue;
      }
      const sphere = spheres[i];
      vec3.set(center, sphere[0], sphere[1], sphere[2]);
      if (!context.sphereVisible(center, sphere[3])) continue;
      if (part.instances) context.drawMesh(part.mesh, part.world, part.material, null, part.instances);
      else if (simplify) drawPartLevel(context, part, context.sphereRadiusInPixels(center, sphere[3]), this.partSpheres[i][3]);
      else context.drawMesh(part.mesh, part.world, part.material);
    }
  }

  /** After a pose: each part's node matrix, then each pose's joint matrices and morph weights once (no allocation). */
  private syncParts(): void {
    const parts = this.parts;
    for (let i = 0; i < parts.length; i++) this.nodes.worldInto(parts[i].matrix, parts[i].node);
    const posed = this.posedParts;
    for (let i = 0; i < posed.length; i++) {
      const part = posed[i];
      const deformation = part.deformation!;
      if (deformation.jointMatrices) this.skins[part.skin].jointMatrices(deformation.jointMatrices, this.nodes);
      const weights = this.nodes.weights[part.node];
      const morph = deformation.morphWeights;
      if (morph && weights) for (let k = 0; k < morph.length; k++) morph[k] = weights[k] ?? 0;
      deformation.version++;
    }
    this.posed = false;
    // The parts' worlds follow their new node matrices on the next draw.
    this.builtVersion = -1;
  }

  private clipOf(animation: AnimationClip | string | number): AnimationClip {
    const clip = typeof animation === 'object' ? animation : this.animation(animation);
    if (!clip) throw new PlanarMirrorError(`the model has no animation ${JSON.stringify(animation)} (it has ${this.animations.length}${this.animations.length ? `: ${this.animations.map((a) => JSON.stringify(a.name)).join(', ')}` : ''})`);
    return clip;
  }
}
