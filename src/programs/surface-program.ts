import { mat3, vec3, vec4, type ReadonlyVec4 } from 'gl-matrix';
import { environmentFromRendered } from '../math/environment-frame.js';
import type { GLDevice } from '../gl/gl-device.js';
import type { GpuMesh } from '../gl/gpu-mesh.js';
import { Program } from '../gl/program.js';
import { planeDistance, transformPlane } from '../math/plane.js';
import { shadowFilterTexel, type LightingSettings } from '../scene/lighting.js';
import type { MeshMaterial } from '../scene/material.js';
import { SURFACE_FRAGMENT, SURFACE_VERTEX } from '../shaders/surface-shader.js';
import { TONE_MAPPING_INDEX } from '../math/tone-mapping.js';
import { EnvironmentMaps } from '../gl/environment-maps.js';
import type { LitPass } from './lit-program.js';
import { surfaceLighting } from './surface-lighting.js';
import type { PunctualLightSet } from '../scene/punctual-lights.js';
import { extensionCode, type PunctualUploader } from '../extension-code.js';

const plane = vec4.create();
const normal = vec3.create();
const direct = vec3.create();
const diffuse = vec3.create();
const environmentFrame = mat3.create();

/**
 * Draws a mirror's surface blended over its reflection as the lit program would (a diffuse
 * film, shadowed with the same four-tap box), at a fraction of its cost: the lit shader spends
 * most of its time on terms a mirror's surface weighs by 0 (SURFACE_FRAGMENT). Surfaces cover
 * most of a recursive frame's pixels, once per level, so this is where such a frame is spent.
 * Only for passes without a discard plane and for lit materials ({@link surfaceShaderApplies}).
 */
export class SurfaceProgram {
  private readonly program: Program;
  private readonly environment: EnvironmentMaps;
  private readonly reflection: WebGLUniformLocation | null;
  private readonly viewProjection: WebGLUniformLocation | null;
  private readonly shadowMatrix: WebGLUniformLocation | null;
  private readonly environmentFrame: WebGLUniformLocation | null;
  private readonly direct: WebGLUniformLocation | null;
  private readonly sunLit: WebGLUniformLocation | null;
  private readonly diffuseColor: WebGLUniformLocation | null;
  private readonly emissive: WebGLUniformLocation | null;
  private readonly normal: WebGLUniformLocation | null;
  private readonly cameraPosition: WebGLUniformLocation | null;
  private readonly opacity: WebGLUniformLocation | null;
  private readonly fresnel: WebGLUniformLocation | null;
  private readonly shadows: WebGLUniformLocation | null;
  private readonly shadowIntensity: WebGLUniformLocation | null;
  private readonly shadowTexel: WebGLUniformLocation | null;
  private readonly environmentIntensity: WebGLUniformLocation | null;
  private readonly exposure: WebGLUniformLocation | null;
  private readonly toneMapping: WebGLUniformLocation | null;

  /** The variant with punctual lights, compiled on the first frame that has some. */
  private lit: SurfaceProgram | null = null;
  private lights: PunctualLightSet | null = null;
  private readonly punctual: PunctualUploader | null;

  constructor(private readonly device: GLDevice, punctual = false) {
    this.environment = device.cache.shared(EnvironmentMaps);
    // With lights, the shading that came with the glTF pipeline (draw() checks it is there).
    const shading = punctual ? extensionCode.punctual : null;
    const p = (this.program = shading
      ? new Program(device, 'surface with punctual lights', SURFACE_VERTEX, shading.diffuse(SURFACE_FRAGMENT))
      : new Program(device, 'surface', SURFACE_VERTEX, SURFACE_FRAGMENT));
    this.punctual = shading ? shading.uniforms(p) : null;
    this.reflection = p.uniform('uReflection');
    this.viewProjection = p.uniform('uViewProjection');
    this.shadowMatrix = p.uniform('uShadowMatrix');
    this.environmentFrame = p.uniform('uEnvironmentFrame');
    this.direct = p.uniform('uDirect');
    this.sunLit = p.uniform('uSunLit');
    this.diffuseColor = p.uniform('uDiffuseColor');
    this.emissive = p.uniform('uEmissive');
    this.normal = p.uniform('uNormal');
    this.cameraPosition = p.uniform('uCameraPosition');
    this.opacity = p.uniform('uOpacity');
    this.fresnel = p.uniform('uFresnel');
    this.shadows = p.uniform('uShadows');
    this.shadowIntensity = p.uniform('uShadowIntensity');
    this.shadowTexel = p.uniform('uShadowTexel');
    this.environmentIntensity = p.uniform('uEnvironmentIntensity');
    this.exposure = p.uniform('uExposure');
    this.toneMapping = p.uniform('uToneMapping');
    this.environment.setUp(p);
    device.gl.uniform1i(p.uniform('uShadowMap'), 1);
  }

  /**
   * Draws `mesh` (world-space positions on `mirrorPlane`) with the render state already applied.
   *
   * @param pass the level drawn (its matrices, camera, light and shadow map)
   * @param mirrorPlane the mirror's plane in world space
   * @param opacity the surface's alpha: the material's, or 1 for a mirror drawn as an opaque panel
   * @param shadowMapSize the shadow map's size in texels
   */
  draw(
    mesh: GpuMesh,
    pass: LitPass,
    mirrorPlane: ReadonlyVec4,
    material: MeshMaterial,
    opacity: number,
    fresnel: boolean,
    lighting: LightingSettings,
    shadowMapSize: number,
  ): void {
    if (this.lights !== null && this.lights.count > 0 && this.punctual === null && extensionCode.punctual !== null) {
      this.lit ??= new SurfaceProgram(this.device, true);
      this.lit.lights = this.lights;
      this.lit.draw(mesh, pass, mirrorPlane, material, opacity, fresnel, lighting, shadowMapSize);
      return;
    }
    const gl = this.device.gl;
    // The plane in the pass's rendered space, its normal turned to the eye: the side the lit
    // shader shades (it flips the normal on back faces).
    transformPlane(plane, mirrorPlane, pass.reflection);
    const side = planeDistance(plane, pass.cameraPosition) < 0 ? -1 : 1;
    vec3.set(normal, plane[0] * side, plane[1] * side, plane[2] * side);
    const sunLit = surfaceLighting(direct, diffuse, material, normal, pass.lightDirection, lighting);
    this.program.use();
    gl.uniformMatrix4fv(this.reflection, false, pass.reflection);
    gl.uniformMatrix4fv(this.viewProjection, false, pass.viewProjection);
    gl.uniformMatrix4fv(this.shadowMatrix, false, pass.shadowMatrix);
    // The environment's frame: back through the reflections (orthogonal), then its turn about +Y.
    environmentFromRendered(environmentFrame, pass.reflection, lighting.environmentRotation);
    gl.uniformMatrix3fv(this.environmentFrame, false, environmentFrame);
    gl.uniform3fv(this.direct, direct);
    gl.uniform1f(this.sunLit, sunLit ? 1 : 0);
    gl.uniform3fv(this.diffuseColor, diffuse);
    const e = material.emissive;
    const glow = material.emissiveIntensity ?? 1;
    gl.uniform3f(this.emissive, e[0] * glow, e[1] * glow, e[2] * glow);
    gl.uniform3fv(this.normal, normal);
    gl.uniform3fv(this.cameraPosition, pass.cameraPosition);
    gl.uniform1f(this.opacity, opacity);
    gl.uniform1f(this.fresnel, fresnel ? 1 : 0);
    gl.uniform1f(this.shadows, pass.shadows && pass.shadowMap ? 1 : 0);
    gl.uniform1f(this.shadowIntensity, lighting.shadowIntensity);
    gl.uniform1f(this.shadowTexel, shadowFilterTexel(shadowMapSize, lighting.shadowSoftness));
    gl.uniform1f(this.environmentIntensity, lighting.environmentIntensity * this.environment.radianceScale);
    gl.uniform1f(this.exposure, lighting.exposure);
    if (this.punctual !== null && this.lights !== null) this.punctual.upload(gl, this.lights);
    gl.uniform1i(this.toneMapping, TONE_MAPPING_INDEX[lighting.toneMapping]);
    this.device.state.bindTexture(1, gl.TEXTURE_2D, pass.shadowMap);
    this.environment.bind();
    mesh.draw();
  }

  /** The frame's punctual lights (null or empty: none), for the draws that follow. */
  setPunctualLights(lights: PunctualLightSet | null): void {
    this.lights = lights;
  }

  /** Deletes the program (and its variant with lights); safe to call twice. */
  dispose(): void {
    this.program.dispose();
    this.lit?.dispose();
    this.lit = null;
  }
}
