import { vec3, type ReadonlyMat4, type ReadonlyVec3 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { Program } from '../gl/program.js';
import type { GpuMesh } from '../gl/gpu-mesh.js';
import type { LightingSettings } from '../scene/lighting.js';
import { PANEL_FRAGMENT, PANEL_VERTEX } from '../shaders/panel-shader.js';
import { panelLighting } from './panel-lighting.js';

const ambient = vec3.create();
const direct = vec3.create();

/** Where and how a panel is seen: one recursion level's matrices and light. */
export interface PanelView {
  readonly viewProjection: ReadonlyMat4;
  readonly reflection: ReadonlyMat4;
  readonly lightDirection: ReadonlyVec3;
  readonly up: ReadonlyVec3;
}

/**
 * Draws a mirror past the recursion limit, inside a reflection, as a lit, shadowed panel at a
 * fraction of the lit shader's cost (PANEL_FRAGMENT). The deepest level is where most pixels
 * of most mirrors are drawn as panels, so this is the frame's cheapest place to save.
 */
export class PanelProgram {
  private readonly program: Program;

  constructor(private readonly device: GLDevice) {
    this.program = new Program(device, 'panel', PANEL_VERTEX, PANEL_FRAGMENT);
    this.program.use();
    device.gl.uniform1i(this.program.uniform('uShadowMap'), 1);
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
    const gl = this.device.gl;
    const p = this.program;
    panelLighting(ambient, direct, color, normal, view.lightDirection, view.up, lighting);
    p.use();
    gl.uniformMatrix4fv(p.uniform('uViewProjection'), false, view.viewProjection);
    gl.uniformMatrix4fv(p.uniform('uReflection'), false, view.reflection);
    gl.uniformMatrix4fv(p.uniform('uShadowMatrix'), false, shadowMatrix);
    gl.uniform3fv(p.uniform('uAmbient'), ambient);
    gl.uniform3fv(p.uniform('uDirect'), direct);
    gl.uniform1f(p.uniform('uShadows'), shadowMap ? 1 : 0);
    this.device.state.bindTexture(1, gl.TEXTURE_2D, shadowMap);
    quad.draw();
  }

  dispose(): void {
    this.program.dispose();
  }
}
