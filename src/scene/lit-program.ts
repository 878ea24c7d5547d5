import { mat3, type ReadonlyMat4, type ReadonlyVec3, type ReadonlyVec4 } from 'gl-matrix';
import type { GLDevice } from '../gl/gl-device.js';
import { Program } from '../gl/program.js';
import { LIT_FRAGMENT, LIT_VERTEX } from '../shaders/lit-shader.js';
import type { DrawContext } from './draw-context.js';

/** Light colours of the default rig (linear), matching the benchmark scene's lights. */
const LIGHT_COLOR = new Float32Array([1.6, 1.6, 1.6]);
const SKY_COLOR = new Float32Array([0.4, 0.4, 0.44]);
const GROUND_COLOR = new Float32Array([0.08, 0.08, 0.08]);
const NO_CLIP = new Float32Array([0, 0, 0, 1]);

const normalMatrix = mat3.create();

/** Material values for one lit draw. */
export interface LitMaterial {
  /** Linear RGB colour. */
  readonly color: ReadonlyVec3;
  readonly opacity: number;
  readonly specular: ReadonlyVec3;
  readonly shininess: number;
  readonly fresnel: boolean;
  /** Whether this draw honours the pass's discard plane (mirror surfaces lie on it, so they don't). */
  readonly clipped: boolean;
}

/** The shared lit program, with per-pass uniforms uploaded once per pass. */
export class LitProgram {
  private readonly program: Program;
  private uploadedPass = -1;
  private shadowTexel = 1 / 1024;
  private readonly model: WebGLUniformLocation | null;
  private readonly normal: WebGLUniformLocation | null;
  private readonly color: WebGLUniformLocation | null;
  private readonly specular: WebGLUniformLocation | null;
  private readonly shininess: WebGLUniformLocation | null;
  private readonly fresnel: WebGLUniformLocation | null;
  private readonly clipPlane: WebGLUniformLocation | null;

  constructor(private readonly device: GLDevice) {
    this.program = new Program(device, 'lit', LIT_VERTEX, LIT_FRAGMENT);
    const p = this.program;
    this.model = p.uniform('uModel');
    this.normal = p.uniform('uNormalMatrix');
    this.color = p.uniform('uColor');
    this.specular = p.uniform('uSpecular');
    this.shininess = p.uniform('uShininess');
    this.fresnel = p.uniform('uFresnel');
    this.clipPlane = p.uniform('uClipPlane');
    p.use();
    device.gl.uniform1i(p.uniform('uShadowMap'), 1);
  }

  /** Binds the program and, once per pass, the pass's matrices, camera and light. */
  bindPass(context: DrawContext): void {
    const gl = this.device.gl;
    const p = this.program;
    p.use();
    if (this.uploadedPass === context.passSerial) return;
    this.uploadedPass = context.passSerial;
    gl.uniformMatrix4fv(p.uniform('uReflection'), false, context.reflection);
    gl.uniformMatrix4fv(p.uniform('uViewProjection'), false, context.viewProjection);
    gl.uniformMatrix4fv(p.uniform('uShadowMatrix'), false, context.shadowMatrix);
    gl.uniform3fv(p.uniform('uCameraPosition'), context.cameraPosition);
    gl.uniform3fv(p.uniform('uLightDirection'), context.lightDirection);
    gl.uniform3fv(p.uniform('uUp'), context.up);
    gl.uniform3fv(p.uniform('uLightColor'), LIGHT_COLOR);
    gl.uniform3fv(p.uniform('uSkyColor'), SKY_COLOR);
    gl.uniform3fv(p.uniform('uGroundColor'), GROUND_COLOR);
    gl.uniform1f(p.uniform('uShadows'), context.shadows && context.shadowMap ? 1 : 0);
    gl.uniform1f(p.uniform('uShadowTexel'), this.shadowTexel);
    this.device.state.bindTexture(1, gl.TEXTURE_2D, context.shadowMap);
  }

  /** Sets the shadow map's texel size (after a resize of the map). */
  setShadowMapSize(size: number): void {
    this.shadowTexel = 1 / size;
    this.uploadedPass = -1;
  }

  /** Sets one draw's model matrix and material; call after {@link bindPass}. */
  setDraw(model: ReadonlyMat4, material: LitMaterial, clipPlane: ReadonlyVec4): void {
    const gl = this.device.gl;
    gl.uniformMatrix4fv(this.model, false, model);
    mat3.normalFromMat4(normalMatrix, model);
    gl.uniformMatrix3fv(this.normal, false, normalMatrix);
    const c = material.color;
    gl.uniform4f(this.color, c[0], c[1], c[2], material.opacity);
    gl.uniform3fv(this.specular, material.specular);
    gl.uniform1f(this.shininess, material.shininess);
    gl.uniform1f(this.fresnel, material.fresnel ? 1 : 0);
    gl.uniform4fv(this.clipPlane, material.clipped ? clipPlane : NO_CLIP);
  }

  dispose(): void {
    this.program.dispose();
  }
}
