import { mat3, vec3, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';
import { environmentFromRendered } from '../math/environment-frame.js';
import type { GLDevice } from '../gl/gl-device.js';
import { Program } from '../gl/program.js';
import type { GpuMesh } from '../gl/gpu-mesh.js';
import type { LightingSettings } from '../scene/lighting.js';
import { PANEL_FRAGMENT, PANEL_VERTEX } from '../shaders/panel-shader.js';
import { TONE_MAPPING_INDEX } from '../math/tone-mapping.js';
import { EnvironmentMaps } from '../gl/environment-maps.js';
import { panelLighting } from './panel-lighting.js';
import type { PunctualLightSet } from '../scene/punctual-lights.js';
import { extensionCode, type PunctualUploader } from '../extension-code.js';

const direct = vec3.create();
const panelNormal = vec3.create();
const environmentFrame = mat3.create();

/** Where and how a panel is seen: one recursion level's matrices and light. */
export interface PanelView {
  readonly viewProjection: ReadonlyMat4;
  readonly reflection: ReadonlyMat4;
  readonly lightDirection: ReadonlyVec3;
}

/**
 * Draws a mirror past the recursion limit, inside a reflection, as a lit, shadowed panel at a
 * fraction of the lit shader's cost (PANEL_FRAGMENT). The deepest level is where most pixels
 * of most mirrors are drawn as panels, so this is the frame's cheapest place to save. A frame
 * with punctual lights draws with a second program that adds their diffuse light, compiled on
 * the first such frame (as SurfaceProgram's).
 */
export class PanelProgram {
  private readonly program: Program;
  private readonly environment: EnvironmentMaps;
  /** The variant with punctual lights, and the frame's lights (null or empty: none). */
  private lit: PanelProgram | null = null;
  private lights: PunctualLightSet | null = null;
  private readonly punctual: PunctualUploader | null;

  constructor(private readonly device: GLDevice, punctual = false) {
    this.environment = device.cache.shared(EnvironmentMaps);
    // With lights, the shading that came with the glTF pipeline (draw() checks it is there).
    const shading = punctual ? extensionCode.punctual : null;
    const p = (this.program = shading
      ? new Program(device, 'panel with punctual lights', PANEL_VERTEX, shading.diffuse(PANEL_FRAGMENT))
      : new Program(device, 'panel', PANEL_VERTEX, PANEL_FRAGMENT));
    this.punctual = shading ? shading.uniforms(p) : null;
    this.environment.setUp(p);
    device.gl.uniform1i(p.uniform('uShadowMap'), 1);
  }

  /**
   * Draws `quad` (world-space corners) with the render state already applied.
   *
   * @param normal the panel's unit normal in the view's rendered space, towards the eye
   * @param shadowMap null when shadows are off
   */
  draw(
    quad: GpuMesh,
    view: PanelView,
    normal: ReadonlyVec3,
    color: ReadonlyVec3,
    lighting: LightingSettings,
    shadowMatrix: ReadonlyMat4,
    shadowMap: WebGLTexture | null,
  ): void {
    if (this.lights !== null && this.lights.count > 0 && this.punctual === null && extensionCode.punctual !== null) {
      this.lit ??= new PanelProgram(this.device, true);
      this.lit.lights = this.lights;
      this.lit.draw(quad, view, normal, color, lighting, shadowMatrix, shadowMap);
      return;
    }
    const gl = this.device.gl;
    const p = this.program;
    panelLighting(direct, color, normal, view.lightDirection, lighting);
    p.use();
    gl.uniformMatrix4fv(p.uniform('uViewProjection'), false, view.viewProjection);
    gl.uniformMatrix4fv(p.uniform('uReflection'), false, view.reflection);
    gl.uniformMatrix4fv(p.uniform('uShadowMatrix'), false, shadowMatrix);
    environmentFromRendered(environmentFrame, view.reflection, lighting.environmentRotation);
    gl.uniformMatrix3fv(p.uniform('uEnvironmentFrame'), false, environmentFrame);
    gl.uniform3fv(p.uniform('uDirect'), direct);
    gl.uniform3fv(p.uniform('uDiffuseColor'), color);
    // The caller may pass a plane (a, b, c, d): only its normal goes up.
    vec3.set(panelNormal, normal[0], normal[1], normal[2]);
    gl.uniform3fv(p.uniform('uNormal'), panelNormal);
    gl.uniform1f(p.uniform('uShadows'), shadowMap ? 1 : 0);
    gl.uniform1f(p.uniform('uShadowIntensity'), lighting.shadowIntensity);
    gl.uniform1f(p.uniform('uEnvironmentIntensity'), lighting.environmentIntensity * this.environment.radianceScale);
    gl.uniform1f(p.uniform('uExposure'), lighting.exposure);
    gl.uniform1i(p.uniform('uToneMapping'), TONE_MAPPING_INDEX[lighting.toneMapping]);
    if (this.punctual !== null && this.lights !== null) this.punctual.upload(gl, this.lights);
    this.device.state.bindTexture(1, gl.TEXTURE_2D, shadowMap);
    this.environment.bind();
    quad.draw();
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
