import { mat4, vec3, type ReadonlyMat4, type ReadonlyVec3, type ReadonlyVec4 } from 'gl-matrix';
import { PlanarMirrorError } from '../errors.js';
import type { MeshData } from '../geometry/mesh-data.js';
import type { FrameStats, GLDevice } from '../gl/gl-device.js';
import type { GLState } from '../gl/gl-state.js';
import type { GpuInstances } from '../gl/gpu-instances.js';
import type { GpuMesh } from '../gl/gpu-mesh.js';
import type { GpuTexture } from '../gl/gpu-texture.js';
import { createFrustumPlanes, sphereInFrustum, sphereInsideFrustum, type FrustumPlanes } from '../math/frustum.js';
import { KEEP_ALL_PLANE } from '../math/plane.js';
import { projectedRadius } from '../math/projected-radius.js';
import { DepthProgram } from '../programs/depth-program.js';
import { LitProgram, type LitPass } from '../programs/lit-program.js';
import { BARE, GATHERED, INSTANCES, LEAN, OBJECT_NORMALS, type VertexInputs } from '../programs/lit-variant-program.js';
import { isObjectSpaceNormalMap } from '../scene/baked-normals.js';
import type { DrawContext, PassKind } from '../scene/draw-context.js';
import { CLEARCOAT_NORMAL_MAP_SLOT, MATERIAL_MAPS, NORMAL_MAP_SLOT, type MeshMaterial } from '../scene/material.js';
import type { Texture } from '../scene/texture.js';
import type { SceneObject } from '../scene/scene-object.js';
import type { MeshObject } from '../scene/mesh-object.js';
import type { MeshDeformation } from '../scene/mesh-deformation.js';
import type { MeshInstances } from '../scene/mesh-instances.js';
import type { GpuUses } from './gpu-uses.js';
import { physicalFeatures, TRANSMISSION } from '../programs/physical-features.js';
import { DeferredDraws } from './deferred-draws.js';
import { GatheredDraws, type DrawPreparer } from './gathered-draws.js';
import { MAX_RECURSION } from './renderer-settings.js';

const renderedCenter = vec3.create();

/** The renderer's one mutable {@link DrawContext}, re-pointed at each pass (no per-frame objects). */
export class FrameContext implements DrawContext, LitPass, DrawPreparer {
  pass: PassKind = 'color';
  depth = 0;
  viewProjection: ReadonlyMat4 = mat4.create();
  reflection: ReadonlyMat4 = mat4.create();
  clipPlane: ReadonlyVec4 = KEEP_ALL_PLANE;
  readonly cameraPosition = vec3.create();
  readonly lightDirection = vec3.create();
  readonly up = vec3.fromValues(0, 1, 0);
  shadowMatrix: ReadonlyMat4 = mat4.create();
  shadowMap: WebGLTexture | null = null;
  shadows = true;
  passSerial = 0;
  pixelRadius = Infinity;
  /** The shadow pass's map texels to a world unit (ShadowPass sets it; 0 in colour passes). */
  shadowTexelsPerUnit = 0;
  /** Pixels per unit of projected y over w on this frame's view (DrawQueue.beginFrame sets it). */
  pixelScale = 0;
  /** The pass's culling frustum, in its rendered space (set by {@link beginPass}). */
  frustum: FrustumPlanes = createFrustumPlanes();
  /** Whether {@link sphereVisible} culls (the renderer's `culling` setting). */
  culling = true;
  /** Whether objects may draw simplified levels (the renderer's `levelOfDetail` setting). */
  levelOfDetail = true;
  /** The object being drawn (whose meshes {@link drawMesh} records), null between draws. */
  object: SceneObject | null = null;
  /**
   * Per recursion depth, the transmissive draws held back until the level's opaque scene is
   * copied (DrawQueue.drawTransmissive draws them, with {@link deferring} off).
   */
  readonly transmissive: DeferredDraws[] = [];
  deferring = true;
  readonly gl: WebGL2RenderingContext;
  private readonly lit: LitProgram;
  private readonly depthProgram: DepthProgram;
  private readonly state: GLState;
  private readonly stats: FrameStats;
  /** One draw's material textures on the GPU, in MATERIAL_MAPS order (reused: no per-draw array). */
  private readonly maps: (GpuTexture | null)[] = MATERIAL_MAPS.map(() => null);
  /** The instances of the draw {@link prepareDraw} set up, or null for a single copy. */
  private drawnInstances: GpuInstances | null = null;
  /** What {@link gatherObject} gathered this pass. */
  private readonly gathered: GatheredDraws;

  constructor(
    device: GLDevice,
    private readonly uses: GpuUses,
  ) {
    this.gathered = new GatheredDraws(device, uses);
    this.gl = device.gl;
    this.state = device.state;
    this.stats = device.stats;
    this.lit = device.cache.shared(LitProgram);
    this.depthProgram = device.cache.shared(DepthProgram);
    for (let i = 0; i <= MAX_RECURSION + 1; i++) this.transmissive.push(new DeferredDraws());
  }

  /**
   * Starts a frame: materials are sorted into classes again (a page may have edited one), and
   * the frame's gatherable objects among `objects` are listed (none unless `instancing`).
   */
  beginFrame(objects: readonly SceneObject[], instancing: boolean): void {
    this.gathered.beginFrame(objects, instancing);
  }

  beginPass(pass: PassKind, depth: number, viewProjection: ReadonlyMat4, reflection: ReadonlyMat4, frustum: FrustumPlanes): void {
    this.pass = pass;
    this.frustum = frustum;
    this.depth = depth;
    this.viewProjection = viewProjection;
    this.reflection = reflection;
    this.clipPlane = KEEP_ALL_PLANE;
    this.pixelRadius = Infinity;
    this.shadowTexelsPerUnit = 0;
    this.passSerial++;
  }

  sphereVisible(center: ReadonlyVec3, radius: number): boolean {
    if (!this.culling) return true;
    vec3.transformMat4(renderedCenter, center, this.reflection);
    if (sphereInFrustum(this.frustum, renderedCenter, radius)) return true;
    this.stats.partsCulled++;
    return false;
  }

  sphereRadiusInPixels(center: ReadonlyVec3, radius: number): number {
    if (this.pass !== 'color') return Infinity;
    vec3.transformMat4(renderedCenter, center, this.reflection);
    return projectedRadius(this.viewProjection, renderedCenter, radius, this.pixelScale);
  }

  sphereInside(center: ReadonlyVec3, radius: number): boolean {
    if (!this.culling) return true;
    vec3.transformMat4(renderedCenter, center, this.reflection);
    return sphereInsideFrustum(this.frustum, renderedCenter, radius);
  }

  drawMesh(data: MeshData, model: ReadonlyMat4, material: MeshMaterial, deformation?: MeshDeformation | null, instances?: MeshInstances): void {
    // What was gathered is drawn before anything that was not: only gathered draws change order.
    if (this.gathered.pending > 0) this.drawGathered();
    const mesh = this.prepareDraw(data, model, material, deformation, instances);
    if (mesh === null) return;
    const gpuInstances = this.drawnInstances;
    if (gpuInstances) mesh.drawInstanced(gpuInstances);
    else mesh.draw();
  }

  drawMeshRanges(data: MeshData, model: ReadonlyMat4, material: MeshMaterial, counts: Int32Array, offsets: Int32Array, rangeCount: number): void {
    if (rangeCount === 0) return;
    if (this.gathered.pending > 0) this.drawGathered();
    // A transmissive material's draw is held back whole (drawn later with every range): the same image.
    const mesh = this.prepareDraw(data, model, material, null, undefined);
    if (mesh !== null) mesh.drawRanges(counts, offsets, rangeCount);
  }

  /**
   * Gathers the draw of `object`, the scene's `slot`-th, as its own `draw` would make it (its
   * geometry at `pixelRadius`), without calling it: false, gathering nothing, when the frame's
   * copy table does not admit it (then draw it as any object).
   */
  gatherObject(slot: number, object: MeshObject, pixelRadius: number): boolean {
    const materialClass = this.gathered.table.classAt(slot, object);
    if (materialClass === null) return false;
    this.gathered.add(slot, object.geometryAt(pixelRadius, this.levelOfDetail), materialClass);
    return true;
  }

  /** Draws what {@link gatherObject} gathered since the last call, in the pass state applied now (GatheredDraws.draw). */
  drawGathered(): void {
    const drawing = this.object;
    try {
      this.gathered.draw(this);
    } finally {
      this.object = drawing;
    }
  }

  prepareGathered(object: SceneObject, data: MeshData, model: ReadonlyMat4, material: MeshMaterial, copies: boolean): GpuMesh | null {
    this.object = object;
    return this.prepareDraw(data, model, material, null, undefined, copies);
  }

  /** Frees the buffer of gathered matrices; safe to call twice. */
  dispose(): void {
    this.gathered.dispose();
  }

  /**
   * Everything of a draw but the draw call: the program bound for the pass and the material,
   * the draw's uniforms, textures and pose set ({@link drawnInstances} left for the call).
   * Null when there is nothing to draw now: a transmissive draw held back (its whole mesh), or
   * a program still compiling in a frame that waits for none.
   */
  private prepareDraw(data: MeshData, model: ReadonlyMat4, material: MeshMaterial, deformation: MeshDeformation | null | undefined, instances: MeshInstances | undefined, copies = false): GpuMesh | null {
    const object = this.object;
    if (object === null) throw new PlanarMirrorError('drawMesh() draws only from inside a SceneObject\'s draw()');
    const features = this.pass === 'color' ? physicalFeatures(material) : 0;
    if (features & TRANSMISSION && this.deferring) {
      this.transmissive[this.depth].add(object, data, model, material, deformation ?? undefined, instances, this.pixelRadius);
      return null;
    }
    const mesh = this.uses.mesh(object, data);
    // The deform path only where the mesh has something it moves: a pose for a rigid mesh is ignored.
    const deforms = deformation != null && (mesh.skinSets > 0 || mesh.morphTargets !== null);
    const gpuDeformation = deforms ? this.uses.deformation(object, deformation) : null;
    const gpuInstances = instances ? this.uses.instances(object, instances) : null;
    gpuInstances?.update();
    this.drawnInstances = gpuInstances;
    const instancing = gpuInstances !== null ? INSTANCES : copies ? GATHERED : 0;
    const instanced = instancing !== 0;
    if (copies) this.gathered.table.bind();
    this.state.setDoubleSided(material.doubleSided === true);
    // A model matrix that mirrors (an affine one's determinant is its 3 x 3's) turns the winding.
    this.state.setMirroredModel(mat4.determinant(model) < 0);
    if (this.pass === 'shadow') {
      const depth = this.depthProgram;
      if (material.alphaMode === 'mask') {
        depth.bindMasked(this.viewProjection, material, this.gpuMap(object, mesh, material.map), mesh.hasColors, deforms, instancing);
      } else if (instanced) {
        depth.bindInstanced(this.viewProjection, deforms, copies);
      } else if (deforms) {
        depth.bindDeformed(this.viewProjection);
      } else {
        depth.bind(this.viewProjection);
      }
      depth.setModel(model);
      if (gpuDeformation) depth.setDeformation(mesh, gpuDeformation);
    } else {
      const maps = this.maps;
      let mapped = false;
      let secondUvs = false;
      for (let i = 0; i < MATERIAL_MAPS.length; i++) {
        const texture = material[MATERIAL_MAPS[i]];
        maps[i] = this.gpuMap(object, mesh, texture);
        if (maps[i] === null) continue;
        mapped = true;
        if (texture!.uvSet === 1) secondUvs = true;
      }
      // An object-space normal map (a level's baked normals) needs no tangent frame.
      const normalMap = maps[NORMAL_MAP_SLOT] !== null ? material.normalMap : null;
      const objectNormals = isObjectSpaceNormalMap(normalMap);
      if (normalMap && !objectNormals) mesh.ensureTangents(normalMap.uvSet);
      if (maps[CLEARCOAT_NORMAL_MAP_SLOT] !== null && material.clearcoatNormalMap) mesh.ensureTangents(material.clearcoatNormalMap.uvSet);
      const tangentSpace = normalMap != null && !objectNormals;
      const inputs = ((mesh.hasColors ? 0 : !mapped ? BARE : secondUvs || tangentSpace ? 0 : LEAN) | (objectNormals ? OBJECT_NORMALS : 0)) as VertexInputs;
      // Left out while its program compiles, in a frame that waits for no compile (gl/warm-budget.ts).
      if (!this.lit.bindPass(this, material.alphaMode === 'mask', deforms, instancing, features, inputs)) return null;
      this.lit.setDraw(model, material, null, maps, mesh.hasColors);
      if (gpuDeformation) this.lit.setDeformation(mesh, gpuDeformation);
    }
    return mesh;
  }

  /** The GPU copy of a material's texture, or null when unset or the mesh lacks its uv set. */
  private gpuMap(object: SceneObject, mesh: GpuMesh, texture: Texture | null | undefined): GpuTexture | null {
    if (!texture) return null;
    if (!(texture.uvSet === 1 ? mesh.hasUvs1 : mesh.hasUvs)) return null;
    return this.uses.texture(object, texture);
  }
}
