import { mat3, type ReadonlyMat4, type ReadonlyVec3, type ReadonlyVec4 } from 'gl-matrix';
import { environmentFromRendered } from '../math/environment-frame.js';
import type { GpuTexture } from '../gl/gpu-texture.js';
import { EnvironmentMaps } from '../gl/environment-maps.js';
import { FIRST_MAP_UNIT, LitVariant } from './lit-variant.js';
import { SHEEN, TRANSMISSION } from './physical-features.js';
import { SCENE_COPY_UNIT, SceneCopy } from '../gl/scene-copy.js';

const IDENTITY_UV = new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1]);
import { DEFAULT_SHADOW_MAP_SIZE } from '../gl/shadow-target.js';
import { keepsAll } from '../math/plane.js';
import type { GLDevice } from '../gl/gl-device.js';
import type { Program } from '../gl/program.js';
import { DEFORMS, DISCARDS, litFeatures, litVariantProgram, OBJECT_NORMALS, PUNCTUAL, TONE_SHIFT, VARIANT_COUNT, type Instancing, type VertexInputs } from './lit-variant-program.js';
import type { PunctualLightSet } from '../scene/punctual-lights.js';
import { extensionCode } from '../extension-code.js';
import { shadowFilterTexel, type LightingSettings } from '../scene/lighting.js';
import { TONE_MAPPING_INDEX } from '../math/tone-mapping.js';
import { MATERIAL_MAPS, type MeshMaterial } from '../scene/material.js';
import type { GpuDeformation } from '../gl/gpu-deformation.js';
import type { GpuMesh } from '../gl/gpu-mesh.js';

/** What the lit program takes from a pass (the renderer's frame context is one). */
export interface LitPass {
  readonly viewProjection: ReadonlyMat4;
  readonly reflection: ReadonlyMat4;
  readonly shadowMatrix: ReadonlyMat4;
  readonly shadowMap: WebGLTexture | null;
  readonly shadows: boolean;
  readonly cameraPosition: ReadonlyVec3;
  readonly lightDirection: ReadonlyVec3;
  /** The discard plane in rendered space ((0, 0, 0, 1): none). */
  readonly clipPlane: ReadonlyVec4;
  /** Increases with every pass: per-pass uniforms are uploaded once per serial. */
  readonly passSerial: number;
}

const normalMatrix = mat3.create();
const environmentFrame = mat3.create();

/**
 * The lit program (one per device, from its GPU cache), with per-pass uniforms uploaded once
 * per pass. Its variants: one that never discards (so the rasterizer keeps its early depth and
 * stencil tests) for every pass without a discard plane, one for the passes that have one, and
 * each of those with the deform vertex path (skins, morph targets) for the meshes that have
 * them; each of those with KHR_lights_punctual's lights for frames that have some; and with
 * each combination of the glTF material extensions' paths for the materials that use them
 * (physical-features.ts). All but the first compiled on first use.
 */
export class LitProgram {
  private readonly variants: (LitVariant | null)[] = new Array<LitVariant | null>(VARIANT_COUNT).fill(null);
  /** Programs of variants started in a frame that waited for no compile, until they are ready. */
  private readonly compiling: (Program | null)[] = new Array<Program | null>(VARIANT_COUNT).fill(null);
  /** The frame's punctual lights (null or empty: the variants without them), and the version last uploaded. */
  private punctual: PunctualLightSet | null = null;
  private punctualVersion = -1;
  /** The variant bound last: set by {@link bindPass}, before any draw reads it. */
  private current!: LitVariant;
  private shadowTexel = 1 / DEFAULT_SHADOW_MAP_SIZE;
  private readonly sunRadiance = new Float32Array([3, 3, 3]);
  /** Shadow intensity, environment intensity, exposure, tone mapping (TONE_MAPPING_INDEX). */
  private readonly scalars = new Float32Array([1, 1, 1, 0]);
  private shadowMapSize = DEFAULT_SHADOW_MAP_SIZE;
  private shadowSoftness = 1;
  /** The environment's turn about +Y, degrees (LightingSettings.environmentRotation). */
  private rotation = 0;
  private readonly environment: EnvironmentMaps;

  constructor(private readonly device: GLDevice) {
    this.environment = device.cache.shared(EnvironmentMaps);
    // No variant compiled here: each on first use, so only those the scene draws (issue #30).
  }

  /**
   * Binds the program and, once per pass, the pass's matrices, camera and light.
   *
   * @param discards take the variant that can discard (an alpha-masked draw) even where the pass
   *   has no discard plane
   * @param deforms take the variant with the deform vertex path (then call {@link setDeformation})
   * @param instanced take the variant that reads a matrix a copy (an instanced draw): INSTANCES,
   *   or INSTANCES | COPIES for gathered copies (world matrices, the draw's matrix the identity)
   * @param features the material's extension paths (physicalFeatures); a transmissive one
   *   samples the device's {@link SceneCopy}, which the pass must have captured
   * @param inputs what the draw's vertices hand its pixels, with no features: BARE (no texture,
   *   no vertex colours: the variant without map branches), LEAN (the first uv set only), or 0
   *   (everything)
   * @returns false, binding nothing, while the variant compiles in a frame that waits for no
   *   compile (gl/warm-budget.ts): the caller leaves the draw out
   */
  bindPass(pass: LitPass, discards = false, deforms = false, instanced: Instancing = 0, features = 0, inputs: VertexInputs = 0): boolean {
    const gl = this.device.gl;
    // The lights' code comes with the glTF pipeline (extension-code.ts): none, no lights.
    const lights = this.punctual !== null && this.punctual.count > 0 && extensionCode.punctual !== null ? PUNCTUAL : 0;
    const tone = this.scalars[3] << TONE_SHIFT;
    const v = this.variant((discards || !keepsAll(pass.clipPlane) ? DISCARDS : 0) | (deforms ? DEFORMS : 0) | instanced | lights | features | tone | (features === 0 ? inputs : inputs & OBJECT_NORMALS));
    if (v === null) return false;
    this.current = v;
    v.program.use();
    // Through the state cache, so cheap when bound: a custom object may have used the units.
    this.device.state.bindTexture(1, gl.TEXTURE_2D, pass.shadowMap);
    this.environment.bind();
    if (features & TRANSMISSION) this.device.state.bindTexture(SCENE_COPY_UNIT, gl.TEXTURE_2D, this.device.cache.shared(SceneCopy).texture);
    // Renderers of several elements share this program: a pass is theirs and its serial.
    if (v.uploadedPass === pass.passSerial && v.uploadedFrom === pass) return true;
    v.uploadedPass = pass.passSerial;
    v.uploadedFrom = pass;
    gl.uniformMatrix4fv(v.reflection, false, pass.reflection);
    gl.uniformMatrix4fv(v.viewProjection, false, pass.viewProjection);
    gl.uniformMatrix4fv(v.shadowMatrix, false, pass.shadowMatrix);
    gl.uniform3fv(v.cameraPosition, pass.cameraPosition);
    gl.uniform3fv(v.lightDirection, pass.lightDirection);
    gl.uniform3fv(v.sunRadiance, this.sunRadiance);
    gl.uniform1f(v.shadowIntensity, this.scalars[0]);
    gl.uniform1f(v.environmentIntensity, this.scalars[1]);
    gl.uniform1f(v.exposure, this.scalars[2]);
    gl.uniform1i(v.toneMapping, this.scalars[3]);
    // The environment's frame: back through the reflections (orthogonal), then its turn about +Y.
    environmentFromRendered(environmentFrame, pass.reflection, this.rotation);
    gl.uniformMatrix3fv(v.environmentFrame, false, environmentFrame);
    gl.uniform1f(v.shadows, pass.shadows && pass.shadowMap ? 1 : 0);
    gl.uniform1f(v.shadowTexel, this.shadowTexel);
    // The plain variants have no discard plane (its location is null). Every draw of a pass
    // honours it, mirror surfaces and panels included: it is the plane of the mirror the pass
    // is seen through, and any other mirror may reach behind it.
    if (v.clipPlane !== null) gl.uniform4fv(v.clipPlane, pass.clipPlane);
    if (v.punctual !== null) v.punctual.upload(gl, this.punctual!);
    return true;
  }

  /** Takes the frame's punctual lights (null: none); re-uploads them on the next pass only when they changed. */
  setPunctualLights(lights: PunctualLightSet | null): void {
    const version = lights === null ? -1 : lights.version;
    if (this.punctual === lights && this.punctualVersion === version) return;
    this.punctual = lights;
    this.punctualVersion = version;
    this.invalidate();
  }

  /** The skinned or morphed mesh's joints, targets and pose for the next draw; after {@link bindPass} with `deforms`. */
  setDeformation(mesh: GpuMesh, deformation: GpuDeformation): void {
    this.current.deform?.set(mesh, deformation);
  }

  /** Takes the scene's light; re-uploads it on the next pass only when it changed. */
  setLighting(lighting: LightingSettings): void {
    const c = lighting.sunColor;
    const i = lighting.sunIntensity;
    const turned = this.rotation !== lighting.environmentRotation;
    this.rotation = lighting.environmentRotation;
    if (
      setChanged(this.sunRadiance, c[0] * i, c[1] * i, c[2] * i) |
      setChanged(this.scalars, lighting.shadowIntensity, lighting.environmentIntensity * this.environment.radianceScale, lighting.exposure, TONE_MAPPING_INDEX[lighting.toneMapping]) |
      (turned ? 1 : 0) |
      this.setShadowFilter(this.shadowMapSize, lighting.shadowSoftness)
    ) {
      this.invalidate();
    }
  }

  /** Sets the shadow map's texel size (after a resize of the map). */
  setShadowMapSize(size: number): void {
    if (this.setShadowFilter(size, this.shadowSoftness)) this.invalidate();
  }

  /** The shadow lookup's texel step from the map's size and shadow-softness; 1 when it changed. */
  private setShadowFilter(size: number, softness: number): number {
    this.shadowMapSize = size;
    this.shadowSoftness = softness;
    const texel = shadowFilterTexel(size, softness);
    if (this.shadowTexel === texel) return 0;
    this.shadowTexel = texel;
    return 1;
  }

  /**
   * Sets one draw's model matrix and material; call after {@link bindPass}.
   *
   * @param surface for a mirror's surface: 'film' (diffuse only: its reflection pass is its
   *   specular), 'fresnel' (the same, its opacity rising towards grazing angles); null for a mesh
   * @param maps the GPU copies of the material's textures in {@link MATERIAL_MAPS} order, null
   *   where one is not applied (none set, or the mesh lacks its texture coordinates)
   * @param vertexColors whether the mesh's vertex colours multiply the base colour
   * @param opacity the alpha the material is drawn with: its own, or 1 for a mirror drawn as
   *   an opaque panel (passed, so that no draw changes the material it is given)
   */
  setDraw(
    model: ReadonlyMat4,
    material: MeshMaterial,
    surface: 'film' | 'fresnel' | null = null,
    maps: readonly (GpuTexture | null)[] | null = null,
    vertexColors = false,
    opacity = material.opacity,
  ): void {
    const gl = this.device.gl;
    const v = this.current;
    if (v.modelChanged(model)) {
      gl.uniformMatrix4fv(v.model, false, model);
      mat3.normalFromMat4(normalMatrix, model);
      gl.uniformMatrix3fv(v.normal, false, normalMatrix);
    }
    const c = material.color;
    v.vector(v.color, c[0], c[1], c[2], opacity);
    v.float(v.metalness, material.metalness);
    v.float(v.roughness, material.roughness);
    const e = material.emissive;
    const glow = material.emissiveIntensity ?? 1;
    v.vector(v.emissive, e[0] * glow, e[1] * glow, e[2] * glow);
    v.float(v.fresnel, surface === 'fresnel' ? 1 : 0);
    v.float(v.mirrorSurface, surface === null ? 0 : 1);
    v.float(v.hasVertexColors, vertexColors ? 1 : 0);
    v.float(v.unlit, material.unlit ? 1 : 0);
    v.float(v.normalScale, material.normalScale ?? 1);
    v.float(v.occlusionStrength, material.occlusionStrength ?? 1);
    // A mirror's surface is blended with its own alpha.
    const mode = surface !== null ? 'blend' : (material.alphaMode ?? 'opaque');
    v.int(v.alphaMode, mode === 'opaque' ? 0 : mode === 'mask' ? 1 : 2);
    v.float(v.alphaCutoff, material.alphaCutoff ?? 0.5);
    let bound = 0;
    let uvSets = 0;
    if (maps !== null) {
      for (let i = 0; i < MATERIAL_MAPS.length; i++) {
        const gpu = maps[i];
        const texture = material[MATERIAL_MAPS[i]];
        if (!gpu || !texture) continue;
        bound |= 1 << i;
        uvSets |= texture.uvSet << i;
        gl.uniformMatrix3fv(v.uvTransforms[i], false, texture.uvTransform ?? IDENTITY_UV);
        this.device.state.bindTexture(FIRST_MAP_UNIT + i, gl.TEXTURE_2D, gpu.texture);
      }
    }
    v.int(v.maps, bound);
    v.int(v.uvSets, uvSets);
    v.physical?.set(material, model);
  }

  /** Deletes every variant; safe to call twice. */
  dispose(): void {
    for (let i = 0; i < this.variants.length; i++) {
      this.variants[i]?.program.dispose();
      this.variants[i] = null;
      this.compiling[i]?.dispose();
      this.compiling[i] = null;
    }
  }

  /**
   * Variant `index` (bits DISCARDS, DEFORMS and the feature bits), compiled on first use; null
   * while it compiles in a frame that waits for no compile (gl/warm-budget.ts: its draw is left out).
   */
  private variant(index: number): LitVariant | null {
    let v = this.variants[index];
    if (v === null) {
      const warm = this.device.warm;
      const features = litFeatures(index);
      let program = this.compiling[index];
      if (program === null) {
        // The sheen's albedo is the BRDF table's third channel.
        if (features & SHEEN) this.environment.ensureSheenAlbedo();
        program = litVariantProgram(this.device, index, warm.limited);
      }
      if (warm.limited && !program.settled) {
        this.compiling[index] = program;
        warm.defer();
        return null;
      }
      this.compiling[index] = null;
      program.finish();
      v = new LitVariant(this.device, program, (index & DEFORMS) !== 0, (index & PUNCTUAL) !== 0, features);
      this.variants[index] = v;
    }
    return v;
  }

  /** Makes the next {@link bindPass} of each variant upload its per-pass uniforms. */
  private invalidate(): void {
    for (const v of this.variants) if (v) v.uploadedPass = -1;
  }
}

/** Writes (x, y, z) into `out`; 1 when a value changed (as float32), else 0. */
function setChanged(out: Float32Array, x: number, y: number, z: number, w = 0): number {
  if (out[0] === Math.fround(x) && out[1] === Math.fround(y) && out[2] === Math.fround(z) && (out.length < 4 || out[3] === w)) return 0;
  out[0] = x;
  out[1] = y;
  out[2] = z;
  if (out.length > 3) out[3] = w;
  return 1;
}
