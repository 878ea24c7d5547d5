import { mat3, type ReadonlyMat4, type ReadonlyVec3, type ReadonlyVec4 } from 'gl-matrix';
import { environmentFromRendered } from '../math/environment-frame.js';
import type { GpuTexture } from '../gl/gpu-texture.js';
import { BRDF_TABLE_UNIT, EnvironmentMaps } from '../gl/environment-maps.js';

/** The texture unit of a draw's first material map ({@link MATERIAL_MAPS} order from there). */
const FIRST_MAP_UNIT = 4;
const MAP_SAMPLERS = ['uBaseColorMap', 'uMetalnessRoughnessMap', 'uNormalMap', 'uOcclusionMap', 'uEmissiveMap'];
const IDENTITY_UV = new Float32Array([1, 0, 0, 0, 1, 0, 0, 0, 1]);
import { DEFAULT_SHADOW_MAP_SIZE } from '../gl/shadow-target.js';
import { keepsAll } from '../math/plane.js';
import type { GLDevice } from '../gl/gl-device.js';
import { Program } from '../gl/program.js';
import type { LightingSettings } from '../scene/lighting.js';
import { MATERIAL_MAPS, type MeshMaterial } from '../scene/material.js';
import { LIT_FRAGMENT, LIT_FRAGMENT_DISCARD, LIT_VERTEX } from '../shaders/lit-shader.js';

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

/** One compiled variant of the lit program, with its uniform locations. */
class LitVariant {
  uploadedPass = -1;
  uploadedFrom: LitPass | null = null;
  readonly model: WebGLUniformLocation | null;
  readonly normal: WebGLUniformLocation | null;
  readonly color: WebGLUniformLocation | null;
  readonly metalness: WebGLUniformLocation | null;
  readonly roughness: WebGLUniformLocation | null;
  readonly emissive: WebGLUniformLocation | null;
  readonly fresnel: WebGLUniformLocation | null;
  readonly mirrorSurface: WebGLUniformLocation | null;
  readonly maps: WebGLUniformLocation | null;
  readonly uvSets: WebGLUniformLocation | null;
  readonly uvTransforms: (WebGLUniformLocation | null)[];
  readonly normalScale: WebGLUniformLocation | null;
  readonly occlusionStrength: WebGLUniformLocation | null;
  readonly unlit: WebGLUniformLocation | null;
  readonly hasVertexColors: WebGLUniformLocation | null;
  readonly alphaMode: WebGLUniformLocation | null;
  readonly alphaCutoff: WebGLUniformLocation | null;
  readonly clipPlane: WebGLUniformLocation | null;
  readonly reflection: WebGLUniformLocation | null;
  readonly viewProjection: WebGLUniformLocation | null;
  readonly shadowMatrix: WebGLUniformLocation | null;
  readonly cameraPosition: WebGLUniformLocation | null;
  readonly lightDirection: WebGLUniformLocation | null;
  readonly sunRadiance: WebGLUniformLocation | null;
  readonly shadowIntensity: WebGLUniformLocation | null;
  readonly environmentIntensity: WebGLUniformLocation | null;
  readonly exposure: WebGLUniformLocation | null;
  readonly environmentFrame: WebGLUniformLocation | null;
  readonly shadows: WebGLUniformLocation | null;
  readonly shadowTexel: WebGLUniformLocation | null;

  constructor(
    device: GLDevice,
    readonly program: Program,
  ) {
    const p = program;
    this.model = p.uniform('uModel');
    this.normal = p.uniform('uNormalMatrix');
    this.color = p.uniform('uColor');
    this.metalness = p.uniform('uMetalness');
    this.roughness = p.uniform('uRoughness');
    this.emissive = p.uniform('uEmissive');
    this.fresnel = p.uniform('uFresnel');
    this.mirrorSurface = p.uniform('uMirrorSurface');
    this.maps = p.uniform('uMaps');
    this.uvSets = p.uniform('uUvSets');
    this.uvTransforms = MAP_SAMPLERS.map((_, i) => p.uniform(`uUvTransforms[${i}]`));
    this.normalScale = p.uniform('uNormalScale');
    this.occlusionStrength = p.uniform('uOcclusionStrength');
    this.unlit = p.uniform('uUnlit');
    this.hasVertexColors = p.uniform('uHasVertexColors');
    this.alphaMode = p.uniform('uAlphaMode');
    this.alphaCutoff = p.uniform('uAlphaCutoff');
    this.clipPlane = p.uniform('uClipPlane');
    this.reflection = p.uniform('uReflection');
    this.viewProjection = p.uniform('uViewProjection');
    this.shadowMatrix = p.uniform('uShadowMatrix');
    this.cameraPosition = p.uniform('uCameraPosition');
    this.lightDirection = p.uniform('uLightDirection');
    this.sunRadiance = p.uniform('uSunRadiance');
    this.shadowIntensity = p.uniform('uShadowIntensity');
    this.environmentIntensity = p.uniform('uEnvironmentIntensity');
    this.exposure = p.uniform('uExposure');
    this.environmentFrame = p.uniform('uEnvironmentFrame');
    this.shadows = p.uniform('uShadows');
    this.shadowTexel = p.uniform('uShadowTexel');
    device.cache.shared(EnvironmentMaps).setUp(p);
    const gl = device.gl;
    gl.uniform1i(p.uniform('uShadowMap'), 1);
    gl.uniform1i(p.uniform('uBRDFTable'), BRDF_TABLE_UNIT);
    for (let i = 0; i < MAP_SAMPLERS.length; i++) gl.uniform1i(p.uniform(MAP_SAMPLERS[i]), FIRST_MAP_UNIT + i);
  }
}

/**
 * The lit program (one per device, from its GPU cache), with per-pass uniforms uploaded once
 * per pass. Two variants: one that never discards (so the rasterizer keeps its early depth and
 * stencil tests) for every pass without a discard plane, and one compiled on first use for the
 * passes that have one.
 */
export class LitProgram {
  private readonly plain: LitVariant;
  private clipping: LitVariant | null = null;
  private current: LitVariant;
  private shadowTexel = 1 / DEFAULT_SHADOW_MAP_SIZE;
  private readonly sunRadiance = new Float32Array([3, 3, 3]);
  private readonly scalars = new Float32Array([1, 1, 1]);
  /** The environment's turn about +Y, degrees (LightingSettings.environmentRotation). */
  private rotation = 0;
  private readonly environment: EnvironmentMaps;

  constructor(private readonly device: GLDevice) {
    this.environment = device.cache.shared(EnvironmentMaps);
    this.plain = new LitVariant(device, new Program(device, 'lit', LIT_VERTEX, LIT_FRAGMENT));
    this.current = this.plain;
  }

  /**
   * Binds the program and, once per pass, the pass's matrices, camera and light.
   *
   * @param discards take the variant that can discard (an alpha-masked draw) even where the pass
   *   has no discard plane
   */
  bindPass(pass: LitPass, discards = false): void {
    const gl = this.device.gl;
    const v = !discards && keepsAll(pass.clipPlane)
      ? this.plain
      : (this.clipping ??= new LitVariant(this.device, new Program(this.device, 'lit (discard)', LIT_VERTEX, LIT_FRAGMENT_DISCARD)));
    this.current = v;
    v.program.use();
    // Through the state cache, so cheap when bound: a custom object may have used the units.
    this.device.state.bindTexture(1, gl.TEXTURE_2D, pass.shadowMap);
    this.environment.bind();
    // Renderers of several elements share this program: a pass is theirs and its serial.
    if (v.uploadedPass === pass.passSerial && v.uploadedFrom === pass) return;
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
    // The environment's frame: back through the reflections (orthogonal), then its turn about +Y.
    environmentFromRendered(environmentFrame, pass.reflection, this.rotation);
    gl.uniformMatrix3fv(v.environmentFrame, false, environmentFrame);
    gl.uniform1f(v.shadows, pass.shadows && pass.shadowMap ? 1 : 0);
    gl.uniform1f(v.shadowTexel, this.shadowTexel);
    // The plain variant has no discard plane (its location is null). Every draw of a pass
    // honours it, mirror surfaces and panels included: it is the plane of the mirror the pass
    // is seen through, and any other mirror may reach behind it.
    if (v !== this.plain) gl.uniform4fv(v.clipPlane, pass.clipPlane);
  }

  /** Takes the scene's light; re-uploads it on the next pass only when it changed. */
  setLighting(lighting: LightingSettings): void {
    const c = lighting.sunColor;
    const i = lighting.sunIntensity;
    const turned = this.rotation !== lighting.environmentRotation;
    this.rotation = lighting.environmentRotation;
    if (
      setChanged(this.sunRadiance, c[0] * i, c[1] * i, c[2] * i) |
      setChanged(this.scalars, lighting.shadowIntensity, lighting.environmentIntensity * this.environment.radianceScale, lighting.exposure) |
      (turned ? 1 : 0)
    ) {
      this.invalidate();
    }
  }

  /** Sets the shadow map's texel size (after a resize of the map). */
  setShadowMapSize(size: number): void {
    if (this.shadowTexel === 1 / size) return;
    this.shadowTexel = 1 / size;
    this.invalidate();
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
    gl.uniformMatrix4fv(v.model, false, model);
    mat3.normalFromMat4(normalMatrix, model);
    gl.uniformMatrix3fv(v.normal, false, normalMatrix);
    const c = material.color;
    gl.uniform4f(v.color, c[0], c[1], c[2], opacity);
    gl.uniform1f(v.metalness, material.metalness);
    gl.uniform1f(v.roughness, material.roughness);
    const e = material.emissive;
    const glow = material.emissiveIntensity ?? 1;
    gl.uniform3f(v.emissive, e[0] * glow, e[1] * glow, e[2] * glow);
    gl.uniform1f(v.fresnel, surface === 'fresnel' ? 1 : 0);
    gl.uniform1f(v.mirrorSurface, surface === null ? 0 : 1);
    gl.uniform1f(v.hasVertexColors, vertexColors ? 1 : 0);
    gl.uniform1f(v.unlit, material.unlit ? 1 : 0);
    gl.uniform1f(v.normalScale, material.normalScale ?? 1);
    gl.uniform1f(v.occlusionStrength, material.occlusionStrength ?? 1);
    // A mirror's surface is blended with its own alpha.
    const mode = surface !== null ? 'blend' : (material.alphaMode ?? 'opaque');
    gl.uniform1i(v.alphaMode, mode === 'opaque' ? 0 : mode === 'mask' ? 1 : 2);
    gl.uniform1f(v.alphaCutoff, material.alphaCutoff ?? 0.5);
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
    gl.uniform1i(v.maps, bound);
    gl.uniform1i(v.uvSets, uvSets);
  }

  /** Deletes both variants; safe to call twice. */
  dispose(): void {
    this.plain.program.dispose();
    this.clipping?.program.dispose();
    this.clipping = null;
  }

  /** Makes the next {@link bindPass} of each variant upload its per-pass uniforms. */
  private invalidate(): void {
    this.plain.uploadedPass = -1;
    if (this.clipping) this.clipping.uploadedPass = -1;
  }
}

/** Writes (x, y, z) into `out`; 1 when a value changed (as float32), else 0. */
function setChanged(out: Float32Array, x: number, y: number, z: number): number {
  if (out[0] === Math.fround(x) && out[1] === Math.fround(y) && out[2] === Math.fround(z)) return 0;
  out[0] = x;
  out[1] = y;
  out[2] = z;
  return 1;
}
